// Active exploration (`cocotte explore`, run/explore.hpp): both strategies run, the frontier
// strategy's choices lie nearer the skills' frontiers than random ones, the files are the same
// on every run of one seed, data.csv reads back into `cocotte learn`, and bad usage exits 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cocotte/io.hpp>
#include <cocotte/run/explore.hpp>
#include <cocotte/scenes/scene.hpp>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

// pusher-table with a 1 m context (the bench): oblique frontiers the forest finds hard.
std::unique_ptr<scenes::Scene> wide_pusher_table() {
    auto scene = scenes::find_scene("pusher-table")->create();
    scene->set_parameter("x_initial_min", 1.0);
    scene->set_parameter("x_initial_max", 2.0);
    scene->set_parameter("x_edge_min", 5.3);
    scene->set_parameter("x_edge_max", 6.3);
    return scene;
}

// "Nearer the frontier", measured: the distance (inputs scaled to [0, 1] by their ranges) from
// a point to the nearest reference point that `reference` assigns another skill than the point.
double mean_frontier_distance(const Model& reference, const Eigen::MatrixXd& chosen,
                              const Eigen::MatrixXd& grid,
                              const std::vector<scenes::InputRange>& ranges) {
    const Classifier& classifier = reference.groups.at(0).classifier;
    const std::vector<SetId> grid_skills = classifier.predict(grid);
    const std::vector<SetId> chosen_skills = classifier.predict(chosen);
    double total = 0.0;
    for (Eigen::Index i = 0; i < chosen.rows(); ++i) {
        std::vector<Eigen::Index> others;
        for (Eigen::Index g = 0; g < grid.rows(); ++g) {
            if (grid_skills[static_cast<std::size_t>(g)] !=
                chosen_skills[static_cast<std::size_t>(i)]) {
                others.push_back(g);
            }
        }
        Eigen::MatrixXd other_points(static_cast<Eigen::Index>(others.size()), grid.cols());
        for (std::size_t k = 0; k < others.size(); ++k) {
            other_points.row(static_cast<Eigen::Index>(k)) = grid.row(others[k]);
        }
        total += run::nearest_scaled_distances(chosen.row(i), other_points, ranges).front();
    }
    return total / static_cast<double>(chosen.rows());
}

// The experiments chosen after the random start.
Eigen::MatrixXd chosen_after_start(const run::ExploreProgress& progress) {
    std::vector<Eigen::Index> rows;
    for (std::size_t i = 0; i < progress.round_of.size(); ++i) {
        if (progress.round_of[i] > 0) rows.push_back(static_cast<Eigen::Index>(i));
    }
    Eigen::MatrixXd chosen(static_cast<Eigen::Index>(rows.size()), progress.data.inputs.cols());
    for (std::size_t k = 0; k < rows.size(); ++k) {
        chosen.row(static_cast<Eigen::Index>(k)) = progress.data.inputs.row(rows[k]);
    }
    return chosen;
}

TEST(Explore, BothStrategiesRunAndFrontierChoosesNearerTheFrontiers) {
    const auto scene = wide_pusher_table();
    auto test_scene = wide_pusher_table();
    test_scene->set_parameter("points", 1500);
    test_scene->set_parameter("seed", 1000);
    const Dataset test = test_scene->generate();
    run::ExploreSettings settings;
    settings.budget = 120;
    settings.start = 40;
    settings.batch = 20;
    const std::atomic<bool> never{false};
    const run::ExploreProgress frontier =
        run::explore(*scene, test, run::ExploreStrategy::frontier, settings, LearnOptions{}, never);
    const run::ExploreProgress random =
        run::explore(*scene, test, run::ExploreStrategy::random, settings, LearnOptions{}, never);
    for (const run::ExploreProgress* progress : {&frontier, &random}) {
        ASSERT_EQ(progress->data.size(), 120u);
        ASSERT_EQ(progress->rounds.size(), 5u);  // 40, then 4 batches of 20
        EXPECT_EQ(progress->rounds.back().experiments, 120u);
        EXPECT_EQ(progress->round_of.front(), 0u);
        EXPECT_EQ(progress->round_of.back(), 4u);
        EXPECT_GE(progress->rounds.back().models, 2u);
    }
    // The same random start for both.
    EXPECT_EQ(frontier.data.inputs.topRows(40), random.data.inputs.topRows(40));
    // Measured against random's final model, which favours random if anything.
    const std::vector<scenes::InputRange> ranges = scene->input_ranges();
    const double frontier_distance =
        mean_frontier_distance(*random.model, chosen_after_start(frontier), test.inputs, ranges);
    const double random_distance =
        mean_frontier_distance(*random.model, chosen_after_start(random), test.inputs, ranges);
    // Measured: 0.11 against 0.17 (Release, this machine).
    EXPECT_LT(frontier_distance, 0.8 * random_distance)
        << "frontier " << frontier_distance << ", random " << random_distance;
}

TEST(Explore, CancelKeepsTheRoundsFinished) {
    auto scene = scenes::find_scene("step")->create();
    scene->set_parameter("points", 200);
    const Dataset test = scene->generate();
    run::ExploreSettings settings;
    settings.budget = 60;
    settings.start = 20;
    settings.batch = 10;
    std::atomic<bool> cancel{false};
    std::size_t rounds_seen = 0;
    const run::ExploreProgress progress =
        run::explore(*scene, test, run::ExploreStrategy::frontier, settings, LearnOptions{}, cancel,
                     [&](const run::ExploreProgress&) {
                         if (++rounds_seen == 2) cancel.store(true);
                     });
    EXPECT_EQ(progress.rounds.size(), 2u);
    EXPECT_EQ(progress.data.size(), 30u);
    EXPECT_EQ(progress.round_of.size(), 30u);
}

const char* kSmallExplore =
    "explore --scene pusher-table --budget 60 --start 30 --batch 15 --strategy both --seed 3 "
    "--test-points 300 --set x_initial_min=1.0 --set x_initial_max=2.0";

TEST(ExploreCli, SameSeedWritesIdenticalFilesAndDataReadsBackIntoLearn) {
    ScratchDir scratch;
    const CliResult first =
        run_cli(std::string(kSmallExplore) + " -o " + quote(scratch / "a"), scratch);
    ASSERT_EQ(first.exit_code, 0) << first.err;
    const CliResult second =
        run_cli(std::string(kSmallExplore) + " -o " + quote(scratch / "b"), scratch);
    ASSERT_EQ(second.exit_code, 0) << second.err;
    EXPECT_NE(first.err.find("frontier round 2: 60 of 60 experiments"), std::string::npos)
        << first.err;
    for (const char* file : {"curve.csv", "curve.png", "frontier/data.csv",
                             "frontier/structure.txt", "random/data.csv", "random/structure.txt"}) {
        SCOPED_TRACE(file);
        const std::string a = read_text(scratch.path() / "a" / file);
        EXPECT_FALSE(a.empty());
        EXPECT_EQ(a, read_text(scratch.path() / "b" / file));
    }
    EXPECT_FALSE(std::filesystem::exists(scratch.path() / "a" / ".curve-runs.csv"));
    const std::string curve = read_text(scratch.path() / "a" / "curve.csv");
    EXPECT_TRUE(curve.starts_with(
        "strategy,round,experiments,models,x_object_complexity,x_object_error_rate\n"
        "frontier,0,30,"))
        << curve;
    EXPECT_NE(curve.find("\nrandom,2,60,"), std::string::npos) << curve;
    const std::string data = read_text(scratch.path() / "a" / "frontier" / "data.csv");
    EXPECT_TRUE(data.starts_with("x_initial, x_edge, x_actuator, x_object, x_object_prec, round\n"))
        << data.substr(0, 200);
    EXPECT_TRUE(data.ends_with(", 2\n"));
    const CliResult learned = run_cli(
        "learn --data " + quote(scratch / "a/frontier/data.csv") + " --structure " +
            quote(scratch / "a/frontier/structure.txt") + " -o " + quote(scratch / "m.json"),
        scratch);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    EXPECT_NE(learned.out.find("from 60 points"), std::string::npos) << learned.out;
    EXPECT_EQ(read_text(scratch.path() / "a" / "frontier" / "data.csv").find(", round, "),
              std::string::npos);  // the round is the last column
}

TEST(ExploreCli, BadOptionsExitTwoWithAClearMessage) {
    ScratchDir scratch;
    const struct {
        const char* options;
        const char* message;
    } cases[] = {
        {"--scene pusher-table --budget 20 --strategy nearest", "--strategy"},
        {"--scene pusher-table --budget 0", "--budget must be"},
        {"--scene pusher-table --budget 20 --start 30", "--start must be"},
        {"--scene pusher-table --budget 20 --batch 0", "--batch must be"},
        {"--scene pusher-table --budget 20 --points 10", "--points does not apply"},
        {"--scene pusher-table --budget 20 --scene-seed 4", "--scene-seed does not apply"},
        {"--scene pusher --budget 20", "unknown scene 'pusher'"},
        {"--scene pusher-table --budget 20 --test-points 0", "--test-points must be"},
    };
    for (const auto& bad : cases) {
        SCOPED_TRACE(bad.options);
        const CliResult result =
            run_cli(std::string("explore ") + bad.options + " -o out", scratch);
        EXPECT_EQ(result.exit_code, 2) << result.err;
        EXPECT_NE(result.err.find(bad.message), std::string::npos) << result.err;
        EXPECT_FALSE(std::filesystem::exists(scratch.path() / "out" / "curve.csv"));
    }
}

}  // namespace
}  // namespace cocotte::testing
