// The options schema: declarations (CLI11), range checks and their messages.
#include <cocotte/run/options.hpp>

#include <cocotte/neighbour_rule.hpp>

#include <charconv>
#include <limits>
#include <stdexcept>

namespace cocotte::run {
namespace {

// A seed is a whole number a 64-bit signed parser takes; scenes narrow it to their own range.
constexpr std::int64_t kMaxForestSeed = std::numeric_limits<std::int64_t>::max();

}  // namespace

std::string format_number(double value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

namespace {

double parse_number(const std::string& option, const std::string& text) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (text.empty() || error != std::errc() || stop != end) {
        throw std::invalid_argument(option + " must be a number, got '" + text + "'");
    }
    return value;
}

double parse_number(const std::string& option, const std::string& text, double low, double high) {
    const double value = parse_number(option, text);
    if (!(value >= low && value <= high)) {
        throw std::invalid_argument(option + " must be a number from " + format_number(low) +
                                    " to " + format_number(high) + ", got '" + text + "'");
    }
    return value;
}

// The scene's own message names the parameter and its range; the option is added in front.
void apply(scenes::Scene& scene, const std::string& option, const std::string& name,
           const std::string& text) {
    const double value = parse_number(option, text);
    try {
        scene.set_parameter(name, value);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(option + ": " + error.what());
    }
}

void apply_setting(scenes::Scene& scene, const std::string& setting) {
    const std::size_t equals = setting.find('=');
    if (equals == std::string::npos || equals == 0) {
        throw std::invalid_argument("--set expects NAME=VALUE, got '" + setting + "'");
    }
    apply(scene, "--set " + setting.substr(0, equals), setting.substr(0, equals),
          setting.substr(equals + 1));
}

// The specific seed when given, else the --seed shorthand; the option named in messages.
struct SeedText {
    std::string option;
    std::string text;
};
SeedText seed_text(const std::string& specific_option, const std::string& specific,
                   const std::string& shorthand) {
    if (!specific.empty()) return {specific_option, specific};
    return {"--seed", shorthand};
}

std::string seed_help(const OptionGroups& groups) {
    if (groups.learner && groups.scene) {
        return "every seed: --scene-seed and --forest-seed (a specific one given beside it wins)";
    }
    if (groups.scene) return "the scene's seed (shorthand of --scene-seed, which wins)";
    return "the classifier's seed (shorthand of --forest-seed, which wins)";
}

}  // namespace

std::int64_t parse_integer(const std::string& option, const std::string& text, std::int64_t low,
                           std::int64_t high) {
    std::int64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc() || stop != end || value < low || value > high) {
        throw std::invalid_argument(option + " must be a whole number from " + std::to_string(low) +
                                    " to " + std::to_string(high) + ", got '" + text + "'");
    }
    return value;
}

std::optional<std::size_t> parse_row_count(const std::string& text) {
    if (text.empty()) return std::nullopt;
    return static_cast<std::size_t>(parse_integer("--points", text, 1, kMaxRows));
}

void add_shared_options(CLI::App& app, SharedOptions& values) {
    const OptionGroups& groups = values.groups;
    app.add_option("--points", values.points,
                   "the number of points to learn from: the first N rows of a file, or N "
                   "experiments of a scene (default: all rows; the scene's own number)");
    app.add_option("--seed", values.seed, seed_help(groups));
    if (groups.scene) {
        app.add_option("--scene-seed", values.scene_seed,
                       "seed of the scene's experiments and noise (default: the scene's)");
        app.add_option("--noise", values.noise, "amplitude of the noise added to the outputs");
        app.add_option("--set", values.settings, "any scene parameter, as NAME=VALUE")
            ->allow_extra_args(false);
    }
    if (!groups.learner) return;
    const LearnOptions defaults;
    app.add_flag("--paper", values.paper,
                 "the paper's COCOTTE: every setting that changes what is learned or predicted "
                 "put back to the paper's (the forest alone to predict, --neighbours 0; the "
                 "authors' choices where the paper leaves one open); options given beside it "
                 "change it from there");
    app.add_option("--forest-seed", values.forest_seed,
                   "seed of the classifier's random forest (default " +
                       std::to_string(defaults.forest_seed) + ")");
    app.add_option("--trees", values.trees,
                   "trees in the random forest (default " + std::to_string(defaults.trees) + ")");
    app.add_option("--threads", values.threads,
                   "threads that may train the forest's sub-forests at once; the model is the "
                   "same on any count (default " +
                       (defaults.threads == 0 ? std::string("0: the hardware's threads")
                                              : std::to_string(defaults.threads)) +
                       ")");
    app.add_option("--forest-depth", values.forest_depth,
                   "largest depth of the forest's trees, 1 to " + std::to_string(kMaxForestDepth) +
                       " (default: twice the number of inputs, the authors' setting)");
    app.add_option("--mode", values.mode,
                   "the learner: cocotte (the paper's merging and artifact elimination) or "
                   "cocotte-plus (the authors' later point stealing) (default " +
                       to_string(defaults.mode) + ")");
    app.add_option("--plus-passes", values.plus_passes,
                   "COCOTTE+'s passes over its pairs: once (the authors') or until-stable (again "
                   "until a whole pass changes nothing; a deviation from the authors) (default " +
                       to_string(defaults.plus_passes) + ")");
    app.add_option("--metric", values.metric,
                   "set distance: euclidean or manhattan (default " +
                       to_string(defaults.distance.metric) + ")");
    // A flag function: the optional stays empty unless one of the two flags is given (the
    // negated one counts -1).
    app.add_flag_function(
        "--distance-outputs,!--inputs-only-distance",
        [&values](std::int64_t count) { values.distance_outputs = count > 0; },
        std::string("count the group's outputs in the set distance") +
            (defaults.distance.use_outputs ? " (default)" : "") + " or only the inputs" +
            (defaults.distance.use_outputs ? "" : " (default)"));
    app.add_flag("--reference-fit", values.reference_fit,
                 "solve every LP on all points (slow baseline)");
    app.add_flag("--no-artifact-filter", values.no_artifact_filter,
                 "try to dissolve every set, not only those already explained elsewhere");
    app.add_option("--precision-scale", values.precision_scale,
                   "learn as if every precision were S times the data's, S from " +
                       format_number(kMinPrecisionScale) + " to " +
                       format_number(kMaxPrecisionScale) +
                       "; below 1 the models keep a margin for unseen points (default 1, the "
                       "paper's rule)");
    app.add_option("--neighbours", values.neighbours,
                   "the neighbour rule: where the forest's vote margin is at most "
                   "--neighbour-margin, or its skill explains none of the K nearest training "
                   "points, the skill explaining most of them predicts, K 0 to " +
                       std::to_string(kMaxNeighbours) + " (default " +
                       std::to_string(defaults.neighbours) + "; 0: the forest alone, the paper's)");
    app.add_option("--neighbour-margin", values.neighbour_margin,
                   "the forest's vote margin (share of trees for its choice minus the "
                   "runner-up's), 0 to 1, at or below which the neighbour rule decides "
                   "(default " +
                       format_number(defaults.neighbour_margin) + ")");
    app.add_option("--batches", values.batches,
                   "learn in K batches of the next rows in file order, floor(n/K) each, the rest "
                   "in the last (default " +
                       std::to_string(defaults.batches.count) + ": one go)");
    app.add_option("--batches-every", values.batches_every,
                   "learn in batches of N rows in file order, the rest in the last (instead of "
                   "--batches)");
    app.add_flag("--drop-outliers", values.drop_outliers,
                 "leave the outliers (see --outlier-max-points) out of the classifier and the "
                 "skills");
    app.add_option("--outlier-max-points", values.outlier_max_points,
                   "the largest set whose points can be outliers: points no larger set takes in "
                   "(default " +
                       std::to_string(defaults.outlier_max_points) + ")");
}

LearnOptions learn_options(const SharedOptions& values, LearnOptions base) {
    if (values.paper) base = paper_options(base);
    const SeedText seed = seed_text("--forest-seed", values.forest_seed, values.seed);
    if (!seed.text.empty()) {
        base.forest_seed =
            static_cast<std::uint64_t>(parse_integer(seed.option, seed.text, 0, kMaxForestSeed));
    }
    if (!values.trees.empty()) {
        base.trees = static_cast<int>(parse_integer("--trees", values.trees, 1, kMaxTrees));
    }
    if (!values.threads.empty()) {
        base.threads =
            static_cast<unsigned>(parse_integer("--threads", values.threads, 0, kMaxThreads));
    }
    if (!values.forest_depth.empty()) {
        base.forest_depth = static_cast<int>(
            parse_integer("--forest-depth", values.forest_depth, 1, kMaxForestDepth));
    }
    if (!values.mode.empty()) {
        const auto mode = parse_learn_mode(values.mode);
        if (!mode) {
            throw std::invalid_argument("--mode must be cocotte or cocotte-plus, got '" +
                                        values.mode + "'");
        }
        base.mode = *mode;
    }
    if (!values.plus_passes.empty()) {
        const auto passes = parse_plus_passes(values.plus_passes);
        if (!passes) {
            throw std::invalid_argument("--plus-passes must be once or until-stable, got '" +
                                        values.plus_passes + "'");
        }
        base.plus_passes = *passes;
    }
    if (!values.metric.empty()) {
        const auto metric = parse_metric(values.metric);
        if (!metric) {
            throw std::invalid_argument("--metric must be euclidean or manhattan, got '" +
                                        values.metric + "'");
        }
        base.distance.metric = *metric;
    }
    if (values.distance_outputs) base.distance.use_outputs = *values.distance_outputs;
    if (values.reference_fit) base.reference_fit = true;
    if (values.no_artifact_filter) base.artifact_filter = false;
    if (!values.precision_scale.empty()) {
        base.precision_scale = parse_number("--precision-scale", values.precision_scale,
                                            kMinPrecisionScale, kMaxPrecisionScale);
    }
    if (!values.neighbours.empty()) {
        base.neighbours = static_cast<std::size_t>(parse_integer(
            "--neighbours", values.neighbours, 0, static_cast<std::int64_t>(kMaxNeighbours)));
    }
    if (!values.neighbour_margin.empty()) {
        base.neighbour_margin = parse_number("--neighbour-margin", values.neighbour_margin,
                                             kMinNeighbourMargin, kMaxNeighbourMargin);
    }
    if (!values.batches.empty() && !values.batches_every.empty()) {
        throw std::invalid_argument(
            "--batches and --batches-every are two ways to say the same: give one of them");
    }
    if (!values.batches.empty()) {
        base.batches = BatchOptions{};
        base.batches.count =
            static_cast<std::size_t>(parse_integer("--batches", values.batches, 1, kMaxRows));
    }
    if (!values.batches_every.empty()) {
        base.batches = BatchOptions{};
        base.batches.every = static_cast<std::size_t>(
            parse_integer("--batches-every", values.batches_every, 1, kMaxRows));
    }
    if (values.drop_outliers) base.drop_outliers = true;
    if (!values.outlier_max_points.empty()) {
        base.outlier_max_points = static_cast<std::size_t>(parse_integer(
            "--outlier-max-points", values.outlier_max_points, 1, kMaxOutlierSetPoints));
    }
    return base;
}

void apply_scene_options(const SharedOptions& values, scenes::Scene& scene) {
    if (!values.points.empty()) apply(scene, "--points", "points", values.points);
    const SeedText seed = seed_text("--scene-seed", values.scene_seed, values.seed);
    if (!seed.text.empty()) apply(scene, seed.option, "seed", seed.text);
    if (!values.noise.empty()) apply(scene, "--noise", "noise", values.noise);
    for (const std::string& setting : values.settings) apply_setting(scene, setting);
}

std::map<std::string, double> scene_parameters(const SharedOptions& values,
                                               const scenes::SceneEntry& entry) {
    const std::unique_ptr<scenes::Scene> scene = entry.create();
    apply_scene_options(values, *scene);
    std::map<std::string, double> parameters;
    for (const scenes::Parameter& parameter : scene->parameters()) {
        parameters[parameter.name] = parameter.value;
    }
    return parameters;
}

}  // namespace cocotte::run
