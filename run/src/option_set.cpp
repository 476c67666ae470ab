// Named learner option sets, read by the learn command's schema.
#include <cocotte/run/option_set.hpp>

#include <CLI/CLI.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <cocotte/run/options.hpp>
#include <cocotte/run/usage.hpp>

namespace cocotte::run {
std::vector<std::string> split_words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string word; in >> word;) words.push_back(word);
    return words;
}

LearnOptions parse_option_words(const std::string& label, const std::vector<std::string>& words,
                                const LearnOptions& base, const std::string& whose_points) {
    CLI::App parser{"the learn options of " + label, label};
    SharedOptions shared{OptionGroups{.learner = true}};
    add_shared_options(parser, shared);
    std::vector<std::string> reversed(words.rbegin(), words.rend());
    try {
        parser.parse(reversed);
    } catch (const CLI::ParseError& error) {
        throw UsageError(label + ": " + usage_message(parser, error));
    }
    if (!shared.points.empty()) throw UsageError(label + ": --points is " + whose_points);
    try {
        return learn_options(shared, base);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(label + ": " + error.what());
    }
}

bool valid_option_set_name(std::string_view name) {
    if (name.empty()) return false;
    for (char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
        if (!ok) return false;
    }
    return true;
}

OptionSet parse_option_set(std::string_view flag, const std::string& text,
                           const LearnOptions& base) {
    const std::size_t equals = text.find('=');
    const std::string name = text.substr(0, equals);
    if (equals == std::string::npos || !valid_option_set_name(name)) {
        throw UsageError(std::string(flag) +
                         " expects NAME=\"LEARN OPTIONS\" with NAME made of letters, digits, "
                         "'-', '_' and '.', got '" +
                         text + "'");
    }
    OptionSet set;
    set.name = name;
    set.options =
        parse_option_words(std::string(flag) + " " + name, split_words(text.substr(equals + 1)),
                           base, "the data's, the same for both runs, not an option set's");
    set.options_text = describe_learn_options(set.options);
    return set;
}

std::array<OptionSet, 2> parse_compare_sets(std::string_view flag,
                                            const std::vector<std::string>& texts,
                                            const LearnOptions& base) {
    if (texts.size() != 2) {
        throw UsageError(std::string(flag) +
                         " expects two option sets, NAME=\"LEARN OPTIONS\" each, got " +
                         std::to_string(texts.size()));
    }
    std::array<OptionSet, 2> sets = {parse_option_set(flag, texts[0], base),
                                     parse_option_set(flag, texts[1], base)};
    if (sets[0].name == sets[1].name) {
        throw UsageError(std::string(flag) + ": both option sets are named '" + sets[0].name +
                         "': give each its own name");
    }
    return sets;
}

std::string describe_learn_options(const LearnOptions& options) {
    // Options that are the paper's where the defaults are not start from --paper, so that a
    // paper run reads as one; the rest is said against what --paper sets.
    const bool paper = follows_paper(options) && !follows_paper(LearnOptions{});
    const LearnOptions defaults = paper ? paper_options() : LearnOptions{};
    std::string text;
    const auto add = [&](const std::string& words) { text += (text.empty() ? "" : " ") + words; };
    if (paper) add("--paper");
    if (options.mode != defaults.mode) add("--mode " + to_string(options.mode));
    if (options.plus_passes != defaults.plus_passes)
        add("--plus-passes " + to_string(options.plus_passes));
    if (options.distance.metric != defaults.distance.metric)
        add("--metric " + to_string(options.distance.metric));
    if (options.distance.use_outputs != defaults.distance.use_outputs)
        add(options.distance.use_outputs ? "--distance-outputs" : "--inputs-only-distance");
    if (options.trees != defaults.trees) add("--trees " + std::to_string(options.trees));
    if (options.forest_depth != defaults.forest_depth)
        add("--forest-depth " + std::to_string(options.forest_depth));
    // The schema has only the flags that leave a default: the filter on, the reference fit off.
    if (!options.artifact_filter) add("--no-artifact-filter");
    if (options.reference_fit) add("--reference-fit");
    if (options.precision_scale != defaults.precision_scale)
        add("--precision-scale " + format_number(options.precision_scale));
    if (options.neighbours != defaults.neighbours)
        add("--neighbours " + std::to_string(options.neighbours));
    // Without the rule its margin decides nothing.
    if (options.neighbours != 0 && options.neighbour_margin != defaults.neighbour_margin)
        add("--neighbour-margin " + format_number(options.neighbour_margin));
    if (options.forest_seed != defaults.forest_seed)
        add("--forest-seed " + std::to_string(options.forest_seed));
    return text;
}

}  // namespace cocotte::run
