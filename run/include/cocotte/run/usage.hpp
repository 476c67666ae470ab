// Bad command lines, said the same way by `cocotte` and `cocotte-studio`: the unknown word is
// named, with the closest valid one ("did you mean --trace?"), and the exit code is 2.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cocotte::run {

// The exit code of a bad command line, for every program of the project.
inline constexpr int kExitUsage = 2;

// The candidate closest to `word` by edit distance, when it is close enough to be a typo (at
// most a third of the word's length without its dashes, at least 1, and fewer edits than that
// length); ties go to the earlier candidate. Failing that, the longest candidate `word` extends
// at a dash ("--data-file": "--data"), else the first candidate `word` abbreviates (at least 3
// letters: "--struct": "--structure").
std::optional<std::string> closest_name(std::string_view word,
                                        const std::vector<std::string>& candidates);

// Every long and short flag of `app` (e.g. "--trace", "-o") and, when `app` has subcommands,
// their names: what an unknown word on its command line may have meant.
std::vector<std::string> valid_words(const CLI::App& app);

// The program and subcommand the user was in when parsing stopped ("cocotte learn"), to start
// the message with.
std::string command_name(const CLI::App& app);

// The message for `error` raised while parsing `app`'s command line (or one of its
// subcommands'): CLI11's own, plus the unknown arguments named with a suggestion each.
std::string usage_message(const CLI::App& app, const CLI::ParseError& error);

// What both programs do when parsing throws: help (and CLI11's other successes) is printed as
// CLI11 does and exits 0; anything else prints "PROGRAM [SUBCOMMAND]: error: MESSAGE" and a
// pointer to --help on stderr and returns kExitUsage.
int report_parse_error(const CLI::App& app, const CLI::ParseError& error);

// A value the command line names that is not in a fixed list (a scene, a layout): bad usage
// like an unknown flag, so it exits kExitUsage, not 1 as bad data does.
class UsageError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

// "unknown scene 'pusher' (known scenes: step, pusher-table; did you mean pusher-table?)":
// `what` names the kind of value, `known` the valid ones in the order they are listed.
std::string unknown_name_message(const std::string& what, const std::string& word,
                                 const std::vector<std::string>& known);

// The registered scenes' names, in the registry's order: what `--scene` accepts.
std::vector<std::string> scene_names();

}  // namespace cocotte::run
