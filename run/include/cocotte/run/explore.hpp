// Active exploration (`cocotte explore`, the paper's future work): a scene runs K random
// experiments, COCOTTE learns them, then each round chooses B more, the scene runs them and the
// learner learns everything again from scratch, until the budget is spent. Each round is scored
// on a fixed test set. A library beside the sweep runner, so the studio can drive it too.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <cocotte/dataset.hpp>
#include <cocotte/learn_options.hpp>
#include <cocotte/model.hpp>
#include <cocotte/run/sweep.hpp>
#include <cocotte/scenes/scene.hpp>
#include <filesystem>

namespace cocotte::run {

// How a round chooses its experiments from its candidates (uniform draws over the scene's
// input ranges). `random` takes the first B candidates: uniform sampling, the baseline.
// `frontier` takes, one at a time, the candidate of highest
//     (1 - vote margin + kFrontierFloor) * min(1, distance to the nearest known input / spacing)
// where the vote margin is the smallest over the output groups of the forest's share of votes
// for its top skill minus its runner-up's (Classifier::vote_margins; 1 with one skill),
// distances are Euclidean over the inputs each scaled to [0, 1] by its range, and the spacing is
// (1 / known points)^(1 / inputs), the typical gap between that many uniform points. A chosen
// candidate becomes known at once, so the batch spreads along the frontiers instead of
// crowding one spot; the floor keeps a round with no uncertain candidate space-filling.
enum class ExploreStrategy { frontier, random };

inline constexpr double kFrontierFloor = 0.05;

// "frontier", "random".
std::vector<std::string> explore_strategy_names();
std::string to_string(ExploreStrategy strategy);
std::optional<ExploreStrategy> parse_explore_strategy(const std::string& name);

struct ExploreSettings {
    std::size_t budget = 300;  // experiments in all
    std::size_t start = 50;    // the random ones learned first (round 0)
    std::size_t batch = 25;    // chosen per later round (the last round may take fewer)
    std::uint64_t seed = 1;    // every draw: inputs, candidates and the scene's noise
    // Candidates drawn per experiment a round chooses.
    std::size_t candidates_per_choice = 40;
};

// The fixed test set every round is scored on, when none is asked for: its size and the scene
// seed it is generated with.
inline constexpr std::size_t kDefaultExploreTestPoints = 2000;
inline constexpr std::uint64_t kDefaultExploreTestSeed = 1000;

// The rounds an exploration of `settings` runs when nothing stops it: the start, then one per
// batch (the last may be smaller).
std::size_t explore_round_count(const ExploreSettings& settings);

// Throws std::invalid_argument naming the setting: start from 1 to budget, batch at least 1,
// candidates_per_choice at least 1.
void check_explore_settings(const ExploreSettings& settings);

// One finished round: its model scored on the test set.
struct ExploreRound {
    std::size_t round = 0;           // 0: the random start
    std::size_t experiments = 0;     // spent when it was learned
    std::size_t models = 0;          // skills over every output group
    std::vector<int> complexity;     // per output: the total over its group's skills
    std::vector<double> error_rate;  // per output: test values outside their precision, [0, 1]
    Eigen::MatrixXd candidates;      // the inputs the round chose from (none for round 0)
};

struct ExploreProgress {
    ExploreStrategy strategy = ExploreStrategy::frontier;
    Dataset data;                       // every experiment learned, in the order run
    std::vector<std::size_t> round_of;  // per experiment, the round that chose it
    std::vector<ExploreRound> rounds;   // finished rounds, in order
    std::optional<Model> model;         // the last round's
};

// Called after every finished round with everything so far (the caller writes its files).
using RoundFinished = std::function<void(const ExploreProgress&)>;

// Explores `scene` (which must have input_ranges()) with `strategy`, learning with `options`
// and scoring every round on `test` (a dataset of the scene). Deterministic: the same scene,
// settings and options give the same progress on any machine. Round 0 is the same for both
// strategies, and so is each round's pool of candidates. Returns early, with the rounds
// finished, when `cancel` turns true (a running learner stops at once). Throws
// std::invalid_argument for bad settings or a scene that cannot run chosen experiments.
ExploreProgress explore(const scenes::Scene& scene, const Dataset& test, ExploreStrategy strategy,
                        const ExploreSettings& settings, const LearnOptions& options,
                        const std::atomic<bool>& cancel, const RoundFinished& on_round = {});

// `strategy,round,experiments,models,` then `<output>_complexity,<output>_error_rate` per
// output, then a line end.
std::string explore_curve_header(const std::vector<std::string>& outputs);
// One line per finished round of `progress`, ended.
std::string format_explore_curve(const ExploreProgress& progress);

// data.csv of an exploration: format_csv's columns, then `round` (the round that chose the
// experiment), which the structure file does not declare, so `cocotte learn` leaves it out.
std::string format_explore_data(const ExploreProgress& progress);

// The test set of an exploration of `scene`: a new scene of its kind (`entry`) with the same
// parameters, generated with `points` points and scene seed `seed`.
Dataset generate_explore_test_set(const scenes::SceneEntry& entry, const scenes::Scene& scene,
                                  std::size_t points, std::uint64_t seed);

// Everything of the rounds finished so far, as `cocotte explore -o DIR` writes it: curve.csv
// (every strategy's rounds, in the order given), and each strategy's data.csv + structure.txt
// in `folder` (one strategy) or `folder`/STRATEGY/ (`per_strategy_folders`). A strategy without
// a finished round writes nothing.
void write_explore_files(const std::filesystem::path& folder,
                         const std::vector<ExploreProgress>& done, bool per_strategy_folders);

// The rounds as a sweep's runs (variant: the strategy, n: the experiments spent, one run per
// point): what the learning-curves view draws an exploration with.
RunsTable explore_runs_table(const std::vector<ExploreProgress>& done, std::uint64_t seed);

// The x axis of an exploration's curves.
inline constexpr const char* kExploreCurveXLabel = "experiments spent";

// The distance from every row of `points` to the nearest row of `known` (both in raw inputs),
// Euclidean over the inputs scaled to [0, 1] by `ranges`: what "nearer the frontier" is measured
// with (tests, bench) and what the frontier strategy spreads its choices by.
std::vector<double> nearest_scaled_distances(const Eigen::MatrixXd& points,
                                             const Eigen::MatrixXd& known,
                                             const std::vector<scenes::InputRange>& ranges);

}  // namespace cocotte::run
