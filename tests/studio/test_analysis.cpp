// The Analysis panel's state without a window: `--analysis` words, the request from the panel's
// settings (a scene's test data is the scene with another seed; an import needs a held-out
// file), the repeat a curve point opens, and the sweep job (its rows those of the runner, in
// task order; a cancel that ends it with what finished).
#include <gtest/gtest.h>

#include <chrono>
#include <cocotte/io.hpp>
#include <cocotte/run/sweep_runner.hpp>
#include <cocotte/scenes/scene.hpp>
#include <stdexcept>
#include <string>
#include <thread>

#include "../support/datasets.hpp"
#include "analysis.hpp"
#include "script.hpp"

namespace cocotte::studio {
namespace {

run::RunRow row(const std::string& variant, std::size_t n, std::size_t repeat,
                std::int64_t complexity, double error) {
    run::RunRow r;
    r.variant = variant;
    r.n = n;
    r.repeat = repeat;
    r.complexity = {complexity};
    r.error_rate = {error};
    return r;
}

TEST(AnalysisRepeat, TheRepeatNearestTheMeanOfTheClickedQuantity) {
    run::RunsTable runs{{"y"}, {}};
    // Complexities 2, 9, 4 (mean 5: repeat 3 is nearest); errors 0.1, 0.5, 0.9 (mean 0.5).
    runs.rows = {row("default", 10, 1, 2, 0.1), row("default", 10, 2, 9, 0.5),
                 row("default", 10, 3, 4, 0.9), row("other", 10, 1, 5, 0.5)};
    EXPECT_EQ(repeat_nearest_mean(runs, "default", 10, 0, views::CurveMetric::complexity), 3u);
    EXPECT_EQ(repeat_nearest_mean(runs, "default", 10, 0, views::CurveMetric::error_rate), 2u);
    EXPECT_EQ(repeat_nearest_mean(runs, "other", 10, 0, views::CurveMetric::complexity), 1u);
    EXPECT_FALSE(repeat_nearest_mean(runs, "default", 20, 0, views::CurveMetric::complexity));
    // A tie (3 and 7 around 5) goes to the lower repeat, whatever the order of the rows.
    run::RunsTable tie{{"y"}, {row("v", 5, 2, 7, 0.0), row("v", 5, 1, 3, 0.0)}};
    EXPECT_EQ(repeat_nearest_mean(tie, "v", 5, 0, views::CurveMetric::complexity), 1u);
}

TEST(AnalysisSpec, WordsSetTheSweepAndBadOnesAreNamed) {
    AnalysisSettings settings;
    apply_analysis_spec(
        "--points 10,20 --repeats 3 --seed 7 --test-seed 9 --test-points 40 "
        "--variant euclidean=\"--metric euclidean\" --baseline global-polynomial "
        "--baseline nearest-neighbour --jobs 2",
        settings);
    EXPECT_EQ(settings.points, "10,20");
    EXPECT_EQ(settings.repeats, 3);
    EXPECT_EQ(settings.seed, 7u);
    EXPECT_EQ(settings.test_scene_seed, 9u);
    EXPECT_EQ(settings.test_points, 40);
    EXPECT_EQ(settings.variants, "euclidean=--metric euclidean\n");
    EXPECT_EQ(settings.baselines,
              (std::vector<std::string>{"global-polynomial", "nearest-neighbour"}));
    EXPECT_EQ(settings.jobs, 2);
    // Without variants or baselines: the default variant alone.
    AnalysisSettings bare;
    apply_analysis_spec("--points 5", bare);
    EXPECT_EQ(bare.variants, "");
    EXPECT_TRUE(bare.baselines.empty());

    const auto error_of = [](const std::string& spec) {
        AnalysisSettings scratch;
        try {
            apply_analysis_spec(spec, scratch);
        } catch (const std::invalid_argument& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error_of("--points 10,x").find("--analysis: --points"), std::string::npos)
        << error_of("--points 10,x");
    EXPECT_NE(error_of("--repeats 0").find("--repeats"), std::string::npos);
    EXPECT_NE(error_of("--baseline magic").find("magic"), std::string::npos);
    EXPECT_NE(error_of("--variant bad").find("NAME=\"LEARN OPTIONS\""), std::string::npos);
    EXPECT_NE(error_of("--colour red").find("--colour"), std::string::npos);
    EXPECT_NE(error_of("--variant \"a=--trees 3").find("quote"), std::string::npos);
    // Quotes around the whole word work as well.
    AnalysisSettings quoted;
    apply_analysis_spec("--variant 'fast=--trees 3'", quoted);
    EXPECT_EQ(quoted.variants, "fast=--trees 3\n");
}

LearnRequest scene_request(const std::string& scene, int points, int seed) {
    LearnRequest request;
    request.title = scene;
    request.source = run::SceneSource{scene, {{"points", points}, {"seed", seed}}};
    return request;
}

TEST(AnalysisRequestFromSettings, ASceneIsTestedOnItselfWithAnotherSeed) {
    AnalysisSettings settings;
    settings.variants = "euclidean=--metric euclidean\n\n";
    const AnalysisRequest request =
        make_analysis_request(settings, scene_request("pusher-table-1d", 30, 4));
    const auto& test = std::get<run::SceneSource>(request.test);
    EXPECT_EQ(test.name, "pusher-table-1d");
    EXPECT_EQ(test.parameters.at("seed"), 5.0) << "the scene's seed + 1 by default";
    EXPECT_EQ(test.parameters.at("points"), 30.0) << "as many test points as training points";
    ASSERT_EQ(request.variants.size(), 3u) << "default, euclidean, nearest-neighbour";
    EXPECT_EQ(request.variants[1].name, "euclidean");
    EXPECT_TRUE(request.variants[2].baseline);

    settings.test_scene_seed = 11;
    settings.test_points = 80;
    const AnalysisRequest again =
        make_analysis_request(settings, scene_request("pusher-table-1d", 30, 4));
    const auto& chosen = std::get<run::SceneSource>(again.test);
    EXPECT_EQ(chosen.parameters.at("seed"), 11.0);
    EXPECT_EQ(chosen.parameters.at("points"), 80.0);

    settings.repeats = 0;
    EXPECT_THROW(make_analysis_request(settings, scene_request("pusher-table-1d", 30, 4)),
                 std::invalid_argument);
}

TEST(AnalysisRequestFromSettings, AnImportNeedsAHeldOutFile) {
    LearnRequest imported;
    imported.title = "training.csv";
    imported.source = run::FileSource{"training.csv", "structure.txt", {}, {}};
    AnalysisSettings settings;
    try {
        (void)make_analysis_request(settings, imported);
        FAIL() << "an import without a test file was accepted";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("held-out file"), std::string::npos);
    }
    settings.test_csv = "dev.csv";
    settings.test_structure = "dev-structure.txt";
    const AnalysisRequest request = make_analysis_request(settings, imported);
    const auto& test = std::get<run::FileSource>(request.test);
    EXPECT_EQ(test.csv, "dev.csv");
    EXPECT_EQ(test.structure, "dev-structure.txt");
}

TEST(AnalysisSizes, AQuarterAHalfAndThreeQuarters) {
    EXPECT_EQ(default_sizes(60), (std::vector<std::size_t>{15, 30, 45}));
    EXPECT_EQ(default_sizes(4), (std::vector<std::size_t>{2, 3}));
}

void wait_for(const AnalysisJob& job) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while (!job.finished() && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(job.finished()) << "the sweep did not end in 2 minutes";
}

Dataset scene_points(int points, int seed) {
    auto scene = scenes::find_scene("pusher-table-1d")->create();
    scene->set_parameter("points", points);
    scene->set_parameter("seed", seed);
    return scene->generate();
}

TEST(AnalysisSweep, TheJobsRowsAreTheRunnersInTaskOrder) {
    AnalysisSettings settings;
    settings.points = "10,20";
    settings.repeats = 2;
    settings.seed = 3;
    settings.variants = "";  // default and the nearest neighbour
    settings.jobs = 2;
    const AnalysisJob job(make_analysis_request(settings, scene_request("pusher-table-1d", 30, 1)));
    wait_for(job);
    EXPECT_EQ(job.error(), "");
    EXPECT_EQ(job.phase(), "done");
    ASSERT_EQ(job.total(), 8u) << "(default, nearest-neighbour) x 2 sizes x 2 repeats";
    EXPECT_EQ(job.done(), 8u);
    const run::RunsTable runs = job.runs();
    ASSERT_EQ(runs.rows.size(), 8u);

    // The same sweep through the runner alone, on one thread: the same rows, in the same order.
    const Dataset training = scene_points(30, 1);
    const run::SweepTest test = run::make_sweep_test(training, scene_points(30, 2), "test");
    const auto variants = run::parse_variants({}, {"nearest-neighbour"});
    const auto tasks = run::plan_tasks(variants.size(), {10, 20}, 2);
    const std::atomic<bool> no_cancel{false};
    const auto expected = run::run_sweep_tasks(tasks, variants, 3, training, test, 1, no_cancel);
    for (std::size_t k = 0; k < tasks.size(); ++k) {
        ASSERT_TRUE(expected[k]);
        EXPECT_EQ(runs.rows[k].variant, expected[k]->variant);
        EXPECT_EQ(runs.rows[k].n, expected[k]->n);
        EXPECT_EQ(runs.rows[k].repeat, expected[k]->repeat);
        EXPECT_EQ(runs.rows[k].seed, expected[k]->seed);
        EXPECT_EQ(runs.rows[k].complexity, expected[k]->complexity);
        EXPECT_EQ(runs.rows[k].error_rate, expected[k]->error_rate);
    }
}

TEST(AnalysisSweep, ACancelEndsTheJobWithTheRunsFinished) {
    AnalysisSettings settings;
    settings.points = "100,200,300";
    settings.repeats = 20;
    settings.baselines.clear();
    settings.jobs = 1;
    AnalysisJob job(make_analysis_request(settings, scene_request("pusher-table", 300, 1)));
    const auto started = std::chrono::steady_clock::now();
    const auto give_up = started + std::chrono::minutes(1);
    while (job.done() == 0 && !job.finished() && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_GE(job.done(), 1u);
    job.cancel();
    const auto cancelled = std::chrono::steady_clock::now();
    wait_for(job);
    const auto since = [](auto from) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
    };
    const double after_cancel = since(cancelled);
    const double first_run = std::chrono::duration<double>(cancelled - started).count();
    // The sweep ends within the time its first run took (which also generated the points), on
    // any machine and under the sanitizers alike, where the 59 runs left would take some 59
    // times as long. (That the running learner itself stops is SweepRunner's test.)
    EXPECT_LT(after_cancel, first_run + 0.5) << "a cancel ends the sweep at once";
    EXPECT_EQ(job.phase(), "cancelled");
    EXPECT_EQ(job.error(), "");
    EXPECT_LT(job.done(), 60u);
    EXPECT_EQ(job.runs().rows.size(), job.done()) << "every finished run is kept";
    EXPECT_EQ(job.runs().rows.front().repeat, 1u) << "the first run, n 100 repeat 1, finished";
}

// An import is swept as `cocotte sweep` sweeps its files: the studio's points of the file (read
// as an import) and the held-out file give the rows the runner gives on read_dataset's points.
TEST(AnalysisSweep, AnImportIsSweptOnItsHeldOutFileAsTheCommandLineDoes) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const std::string csv = test_support::arm_file("training.csv");
    const std::string structure = test_support::arm_file("structure.txt");
    LearnRequest imported;
    imported.title = "training.csv";
    imported.source =
        run::FileSource{csv, structure, {}, {{"points", 0}, {"seed", 1}, {"noise", 0}}};
    AnalysisSettings settings;
    settings.points = "40";
    settings.repeats = 2;
    settings.variants = "";
    settings.test_csv = test_support::arm_file("dev.csv");
    settings.test_structure = test_support::arm_file("dev-structure.txt");
    const AnalysisJob job(make_analysis_request(settings, imported));
    wait_for(job);
    ASSERT_EQ(job.error(), "");
    const run::RunsTable runs = job.runs();
    ASSERT_EQ(runs.rows.size(), 4u) << "default and nearest-neighbour x 2 repeats";

    const Dataset training = read_dataset(csv, structure);
    const run::SweepTest test =
        run::read_sweep_test(training, settings.test_csv, settings.test_structure, csv);
    const auto variants = run::parse_variants({}, {"nearest-neighbour"});
    const auto tasks = run::plan_tasks(variants.size(), {40}, 2);
    const std::atomic<bool> no_cancel{false};
    const auto expected = run::run_sweep_tasks(tasks, variants, 1, training, test, 2, no_cancel);
    for (std::size_t k = 0; k < tasks.size(); ++k) {
        ASSERT_TRUE(expected[k]);
        EXPECT_EQ(runs.rows[k].seed, expected[k]->seed);
        EXPECT_EQ(runs.rows[k].models, expected[k]->models);
        EXPECT_EQ(runs.rows[k].complexity, expected[k]->complexity);
        EXPECT_EQ(runs.rows[k].error_rate, expected[k]->error_rate);
    }
}

TEST(AnalysisScript, WaitIsAScriptLine) {
    const Script script = parse_script("1 wait\n2 state\n", "test");
    ASSERT_EQ(script.events.size(), 2u);
    EXPECT_EQ(script.events[0].kind, ScriptEvent::Kind::wait);
    EXPECT_THROW(parse_script("1 wait now\n", "test"), std::invalid_argument);
}

}  // namespace
}  // namespace cocotte::studio
