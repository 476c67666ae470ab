// The options schema: the learner's options, a scene's parameters and the seeds, declared once
// for `cocotte learn`, `render`, `generate` and the studio. Defaults are not written here: an
// option left out keeps LearnOptions' struct default or the scene's own.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <cocotte/learner.hpp>
#include <cocotte/scenes/scene.hpp>

namespace cocotte::run {

// The most trees --trees accepts: beyond it a forest costs minutes and gains nothing.
inline constexpr int kMaxTrees = 100000;
// The most threads --threads accepts.
inline constexpr int kMaxThreads = 1024;
// The most rows --points, --batches and --batches-every accept.
inline constexpr std::int64_t kMaxRows = 1'000'000'000;
// The largest --outlier-max-points: a set of more points than this is a skill, not "a few"
// points.
inline constexpr std::int64_t kMaxOutlierSetPoints = 1000;
// --neighbour-margin is a difference of two shares of the trees' votes.
inline constexpr double kMinNeighbourMargin = 0.0;
inline constexpr double kMaxNeighbourMargin = 1.0;

// Which parts of the schema a command takes. The seeds follow: the learner's part brings
// --forest-seed, the scene's part --scene-seed, and --seed S sets every seed the command has
// (a specific seed given beside it wins for its own seed).
struct OptionGroups {
    bool learner =
        false;           // --mode, --metric, --distance-outputs, --trees, --no-artifact-filter, ...
    bool scene = false;  // --noise, --set NAME=VALUE, --scene-seed
};

// The shared options as typed. Empty text (or an empty optional) means "not given".
struct SharedOptions {
    explicit SharedOptions(OptionGroups command_groups) : groups(command_groups) {}

    OptionGroups groups;
    // The number of points to learn from: the first N rows of a file, or N experiments of a
    // scene.
    std::string points;
    bool paper = false;  // --paper: paper_options() under the options given beside it
    std::string mode;
    std::string plus_passes;
    std::string metric;
    std::optional<bool> distance_outputs;
    std::string trees;
    std::string threads;
    std::string forest_depth;
    bool no_artifact_filter = false;
    std::string precision_scale;
    std::string neighbours;        // --neighbours K
    std::string neighbour_margin;  // --neighbour-margin M
    bool reference_fit = false;
    std::string batches;        // --batches K
    std::string batches_every;  // --batches-every N
    bool drop_outliers = false;
    std::string outlier_max_points;
    std::string seed;
    std::string forest_seed;
    std::string scene_seed;
    std::string noise;
    std::vector<std::string> settings;  // NAME=VALUE
};

// Adds the options of `values.groups` (and always --points and --seed) to `app`, bound to
// `values`, which must outlive the parse.
void add_shared_options(CLI::App& app, SharedOptions& values);

// `values`' learner options over `base` (with --paper, over paper_options(base)). Throws
// std::invalid_argument naming the option and its range, e.g. "--trees must be a whole number from
// 1 to 100000, got '0'".
LearnOptions learn_options(const SharedOptions& values, LearnOptions base = {});

// The shortest text that reads back as `value` ("0.97", "10"), as options are written.
std::string format_number(double value);

// --points as a row count of a file: the first N rows; empty text means all of them.
std::optional<std::size_t> parse_row_count(const std::string& text);

// Sets the given scene options (--points, the scene seed, --noise, --set) on `scene`, in that
// order. Throws std::invalid_argument prefixed with the option, e.g. "--points: parameter
// 'points' must be ...".
void apply_scene_options(const SharedOptions& values, scenes::Scene& scene);

// Every parameter of a new `entry` scene once the given scene options are set, checked as
// apply_scene_options does: what a SceneSource takes.
std::map<std::string, double> scene_parameters(const SharedOptions& values,
                                               const scenes::SceneEntry& entry);

// A whole number in [low, high], or std::invalid_argument naming the option and the range (so
// "-1" or an overflowing count is refused instead of wrapping around).
std::int64_t parse_integer(const std::string& option, const std::string& text, std::int64_t low,
                           std::int64_t high);

}  // namespace cocotte::run
