// Bad command lines, said the same way by `cocotte` and `cocotte-studio`: the unknown word is
// named, with the closest valid one ("did you mean --trace?"), and the exit code is 2.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cocotte::run {

// The exit code of a bad command line, for every program of the project.
inline constexpr int kExitUsage = 2;

// The candidate closest to `word` by edit distance, when it is close enough to be a typo
// (at most a third of the word's length, and at least 1); ties go to the earlier candidate.
std::optional<std::string> closest_name(std::string_view word,
                                        const std::vector<std::string>& candidates);

// Every long and short flag of `app` (e.g. "--trace", "-o") and, when `app` has subcommands,
// their names: what an unknown word on its command line may have meant.
std::vector<std::string> valid_words(const CLI::App& app);

// The message for `error` raised while parsing `app`'s command line (or one of its
// subcommands'): CLI11's own, plus the unknown arguments named with a suggestion each.
std::string usage_message(const CLI::App& app, const CLI::ParseError& error);

}  // namespace cocotte::run
