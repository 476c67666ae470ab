// Usage messages with suggestions: Levenshtein distance over the parser's own option names.
#include <cocotte/run/usage.hpp>

#include <algorithm>
#include <numeric>

namespace cocotte::run {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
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
    const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
    std::optional<std::string> best;
    std::size_t best_distance = limit + 1;
    for (const std::string& candidate : candidates) {
        const std::size_t distance = edit_distance(word, candidate);
        if (distance < best_distance) {
            best = candidate;
            best_distance = distance;
        }
    }
    return best;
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

std::string usage_message(const CLI::App& app, const CLI::ParseError& error) {
    const CLI::App& where = innermost(app);
    const bool wants_subcommand = !app.get_subcommands({}).empty() && &where == &app;
    std::string message = error.what();
    std::vector<std::string> unknown;
    if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) unknown = unexpected_words(error);
    // CLI11 reports a missing subcommand or a missing required option even when the user typed
    // a misspelt word: the words left over are what the user needs to hear about.
    if (unknown.empty()) unknown = where.remaining();
    if (wants_subcommand && !unknown.empty() && unknown.front().rfind('-', 0) != 0) {
        message = "unknown subcommand '" + unknown.front() + "'";
    } else if (!unknown.empty()) {
        message = "unknown option" + std::string(unknown.size() > 1 ? "s" : "");
        for (std::size_t i = 0; i < unknown.size(); ++i) {
            message += (i == 0 ? " '" : ", '") + unknown[i] + "'";
        }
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

}  // namespace cocotte::run
