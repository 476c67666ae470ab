// The learner's mode by name, as the command line and the files spell it.
#include <cocotte/learn_options.hpp>

namespace cocotte {

std::string to_string(LearnMode mode) {
    return mode == LearnMode::cocotte_plus ? "cocotte-plus" : "cocotte";
}

std::optional<LearnMode> parse_learn_mode(const std::string& text) {
    if (text == "cocotte") return LearnMode::cocotte;
    if (text == "cocotte-plus") return LearnMode::cocotte_plus;
    return std::nullopt;
}

}  // namespace cocotte
