// A named set of learner options, `NAME=LEARN OPTIONS` on a command line: the two runs that
// `cocotte render --compare` and the studio's compare mode learn side by side.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <cocotte/learn_options.hpp>

namespace cocotte::run {

struct OptionSet {
    std::string name;
    // The options as learned, in the words of the command line (describe_learn_options).
    std::string options_text;
    LearnOptions options;
};

// Names are made of letters, digits, '-', '_' and '.', as a sweep's variants.
bool valid_option_set_name(std::string_view name);

// The words of `text`, split at white space.
std::vector<std::string> split_words(const std::string& text);

// Learner options in command-line words (`--metric euclidean --trees 10`), read by the learn
// command's own schema over `base`: a sweep's variant, a compare's set. `--points` is refused,
// as `whose_points` says ("the sweep's own ..."). Throws UsageError naming `label` and the option
// for an unknown option, std::invalid_argument naming both for a bad value.
LearnOptions parse_option_words(const std::string& label, const std::vector<std::string>& words,
                                const LearnOptions& base, const std::string& whose_points);

// `text` is NAME=OPTIONS: the options are any of `cocotte learn`'s learner options, read by
// the learn command's own schema over `base` (options given outside the set apply to it too).
// An unknown option or a malformed set throws UsageError naming `flag`, the set and the
// option ("--compare B: unknown option '--tress' (did you mean --trees?)"); a bad value throws
// std::invalid_argument naming both ("--compare B: --trees must be ...").
OptionSet parse_option_set(std::string_view flag, const std::string& text,
                           const LearnOptions& base = {});

// The two sets of a compare (`--compare A=... B=...`): exactly two, with two names. Throws
// UsageError naming `flag` otherwise, and as parse_option_set for each.
std::array<OptionSet, 2> parse_compare_sets(std::string_view flag,
                                            const std::vector<std::string>& texts,
                                            const LearnOptions& base = {});

// The learner options that differ from the defaults, as command-line words
// ("--metric euclidean --trees 10"); empty for the defaults. Options that follow the paper
// (follows_paper) start with "--paper" and go on with what differs from paper_options()
// ("--paper --trees 10").
std::string describe_learn_options(const LearnOptions& options);

}  // namespace cocotte::run
