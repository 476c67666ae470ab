// Usage messages with suggestions: Levenshtein distance over the parser's own option names.
#include <cocotte/run/usage.hpp>

#include <algorithm>
#include <cocotte/scenes/scene.hpp>
#include <iostream>
#include <iterator>

namespace cocotte::run {
namespace {

// Levenshtein distance with a swap of two neighbours as one edit ("stpe" is one from "step"),
// the commonest typo (optimal string alignment).
std::size_t edit_distance(std::string_view a, std::string_view b) {
    const std::size_t width = b.size() + 1;
    std::vector<std::size_t> d((a.size() + 1) * width);
    const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * width + j]; };
    for (std::size_t i = 0; i <= a.size(); ++i) at(i, 0) = i;
    for (std::size_t j = 0; j <= b.size(); ++j) at(0, j) = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t change = a[i - 1] != b[j - 1];
            at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + change});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
            }
        }
    }
    return at(a.size(), b.size());
}

// The subcommand the user was in when parsing stopped: the deepest one parsed so far.
const CLI::App& innermost(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands()) {
        if (sub->parsed()) return innermost(*sub);
    }
    return app;
}

// The words CLI11 could not place: ExtrasError lists them after the colon.
std::vector<std::string> unexpected_words(const CLI::ParseError& error) {
    std::vector<std::string> words;
    const std::string text = error.what();
    const std::size_t colon = text.rfind(": ");
    if (colon == std::string::npos) return words;
    std::string rest = text.substr(colon + 2);
    std::size_t start = 0;
    while (start < rest.size()) {
        std::size_t end = rest.find(' ', start);
        if (end == std::string::npos) end = rest.size();
        if (end > start) words.push_back(rest.substr(start, end - start));
        start = end + 1;
    }
    return words;
}

}  // namespace

std::optional<std::string> closest_name(std::string_view word,
                                        const std::vector<std::string>& candidates) {
    const std::size_t bare = word.size() - std::min(word.find_first_not_of('-'), word.size());
    if (bare == 0) return std::nullopt;
    const std::size_t limit = std::max<std::size_t>(1, bare / 3);
    std::optional<std::string> best;
    std::size_t best_distance = limit + 1;
    for (const std::string& candidate : candidates) {
        const std::size_t distance = edit_distance(word, candidate);
        // A one-letter flag is one edit from every other: a suggestion must share something.
        if (distance < best_distance && distance < bare) {
            best = candidate;
            best_distance = distance;
        }
    }
    if (best) return best;
    // Not a typo but a valid name lengthened ("--data-file" for "--data") or cut short
    // ("--struct" for "--structure"): the longest one the word extends, else the first it starts.
    for (const std::string& candidate : candidates) {
        const bool extends = word.size() > candidate.size() && word.starts_with(candidate) &&
                             word[candidate.size()] == '-' &&
                             candidate.find_first_not_of('-') < candidate.size();
        if (extends && (!best || candidate.size() > best->size())) best = candidate;
    }
    if (best || bare < 3) return best;
    for (const std::string& candidate : candidates) {
        if (candidate.size() > word.size() && std::string_view(candidate).starts_with(word)) {
            return candidate;
        }
    }
    return std::nullopt;
}

std::vector<std::string> valid_words(const CLI::App& app) {
    std::vector<std::string> words;
    for (const CLI::Option* option : app.get_options()) {
        for (const std::string& name : option->get_lnames()) words.push_back("--" + name);
        for (const std::string& name : option->get_snames()) words.push_back("-" + name);
    }
    for (const CLI::App* sub : app.get_subcommands({})) words.push_back(sub->get_name());
    return words;
}

std::string command_name(const CLI::App& app) {
    std::string name = app.get_name();
    for (const CLI::App* sub : app.get_subcommands()) {
        if (sub->parsed()) return name + " " + command_name(*sub);
    }
    return name;
}

std::string usage_message(const CLI::App& app, const CLI::ParseError& error) {
    const CLI::App& where = innermost(app);
    const bool wants_subcommand = !app.get_subcommands({}).empty() && &where == &app;
    std::string message = error.what();
    std::vector<std::string> unknown;
    if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) unknown = unexpected_words(error);
    // CLI11 reports a missing subcommand or a missing required option even when the user typed
    // a misspelt word: the words left over are what the user needs to hear about.
    if (unknown.empty()) unknown = where.remaining();
    // The words after an unknown flag are its values: naming the flags alone says it all.
    std::vector<std::string> flags;
    std::copy_if(unknown.begin(), unknown.end(), std::back_inserter(flags),
                 [](const std::string& word) { return word.starts_with('-'); });
    const auto list = [](const std::string& what, const std::vector<std::string>& words) {
        std::string text = what + (words.size() > 1 ? "s" : "");
        for (std::size_t i = 0; i < words.size(); ++i) {
            text += (i == 0 ? " '" : ", '") + words[i] + "'";
        }
        return text;
    };
    if (wants_subcommand && !unknown.empty() && !unknown.front().starts_with('-')) {
        unknown.resize(1);
        message = "unknown subcommand '" + unknown.front() + "'";
    } else if (!flags.empty()) {
        unknown = flags;
        message = list("unknown option", flags);
    } else if (!unknown.empty()) {
        message = list("unexpected argument", unknown);
    }
    const std::vector<std::string> candidates = valid_words(where);
    for (const std::string& word : unknown) {
        const std::string bare = word.substr(0, word.find('='));
        if (const auto suggestion = closest_name(bare, candidates)) {
            message += " (did you mean " + *suggestion + "?)";
            break;
        }
    }
    return message;
}

int report_parse_error(const CLI::App& app, const CLI::ParseError& error) {
    if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(error);
    std::cerr << command_name(app) << ": error: " << usage_message(app, error)
              << "\nRun with --help for more information.\n";
    return kExitUsage;
}

std::string unknown_name_message(const std::string& what, const std::string& word,
                                 const std::vector<std::string>& known) {
    std::string message = "unknown " + what + " '" + word + "' (known " + what + "s: ";
    for (std::size_t i = 0; i < known.size(); ++i) message += (i == 0 ? "" : ", ") + known[i];
    if (const auto suggestion = closest_name(word, known)) {
        message += "; did you mean " + *suggestion + "?";
    }
    return message + ")";
}

std::vector<std::string> scene_names() {
    std::vector<std::string> names;
    for (const auto& entry : scenes::scene_registry()) names.push_back(entry.name);
    return names;
}

}  // namespace cocotte::run
