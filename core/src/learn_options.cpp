// The learner's mode by name, as the command line and the files spell it.
#include <cocotte/learn_options.hpp>

#include <stdexcept>

namespace cocotte {

std::string to_string(LearnMode mode) {
    return mode == LearnMode::cocotte_plus ? "cocotte-plus" : "cocotte";
}

std::optional<LearnMode> parse_learn_mode(const std::string& text) {
    if (text == "cocotte") return LearnMode::cocotte;
    if (text == "cocotte-plus") return LearnMode::cocotte_plus;
    return std::nullopt;
}

std::string to_string(PlusPasses passes) {
    return passes == PlusPasses::until_stable ? "until-stable" : "once";
}

std::optional<PlusPasses> parse_plus_passes(const std::string& text) {
    if (text == "once") return PlusPasses::once;
    if (text == "until-stable") return PlusPasses::until_stable;
    return std::nullopt;
}

std::vector<std::size_t> batch_ends(std::size_t points, const BatchOptions& batches) {
    std::vector<std::size_t> ends;
    if (batches.every > 0) {
        if (batches.every > points) {
            throw std::invalid_argument("--batches-every " + std::to_string(batches.every) +
                                        " is more than the " + std::to_string(points) + " points");
        }
        // Whole batches of `every` rows; a shorter rest joins the last one.
        const std::size_t count = points / batches.every;
        for (std::size_t k = 1; k < count; ++k) ends.push_back(k * batches.every);
        ends.push_back(points);
        return ends;
    }
    if (batches.count < 1 || batches.count > points) {
        throw std::invalid_argument("--batches must be from 1 to the " + std::to_string(points) +
                                    " points, got " + std::to_string(batches.count));
    }
    const std::size_t size = points / batches.count;
    for (std::size_t k = 1; k < batches.count; ++k) ends.push_back(k * size);
    ends.push_back(points);
    return ends;
}

}  // namespace cocotte
