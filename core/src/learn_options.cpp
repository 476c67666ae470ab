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

LearnOptions paper_options(LearnOptions options) {
    options.mode = LearnMode::cocotte;
    options.plus_passes = PlusPasses::once;
    options.distance = DistanceOptions{Metric::manhattan, true};
    options.forest_depth = 0;
    options.artifact_filter = true;
    options.precision_scale = 1.0;
    options.neighbours = 0;
    options.batches = BatchOptions{};
    options.drop_outliers = false;
    return options;
}

bool follows_paper(const LearnOptions& options) {
    const LearnOptions paper = paper_options(options);
    // The margin is the rule's; without a rule it decides nothing.
    return options.mode == paper.mode && options.plus_passes == paper.plus_passes &&
           options.distance.metric == paper.distance.metric &&
           options.distance.use_outputs == paper.distance.use_outputs &&
           options.forest_depth == paper.forest_depth &&
           options.artifact_filter == paper.artifact_filter &&
           options.precision_scale == paper.precision_scale &&
           options.neighbours == paper.neighbours && options.batches.count == paper.batches.count &&
           options.batches.every == paper.batches.every &&
           options.drop_outliers == paper.drop_outliers;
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
