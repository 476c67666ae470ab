// Explore mode's worker (app/studio/explore.hpp): the rounds it runs are those of `cocotte
// explore` with the same options (the files it writes are the command's, byte for byte), a
// cancel keeps the rounds finished, a pause waits between rounds, the snapshots hold what the
// window draws, and --explore's spec is checked by name.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "../support/process.hpp"
#include "../support/scratch.hpp"
#include "explore.hpp"
#include "script.hpp"

namespace cocotte::studio {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using test_support::quote;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// pusher-table with a 1 m context range, as the bench explores it.
std::map<std::string, double> wide_pusher_table() {
    return {{"x_initial_min", 1.0}, {"x_initial_max", 2.0}};
}
constexpr const char* kWideSets = "--set x_initial_min=1.0 --set x_initial_max=2.0";

ExploreRequest small_request(const std::string& strategy) {
    ExploreRequest request;
    request.scene = "pusher-table";
    request.parameters = wide_pusher_table();
    request.choices.settings.budget = 60;
    request.choices.settings.start = 30;
    request.choices.settings.batch = 15;
    request.choices.settings.seed = 3;
    request.choices.strategy = strategy;
    request.choices.test_points = 300;
    return request;
}

// Waits for `done` (a few minutes at most, so a stuck worker fails instead of hanging).
template <typename Done>
bool wait_for(Done done) {
    const auto deadline = Clock::now() + std::chrono::minutes(5);
    while (!done()) {
        if (Clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

TEST(ExploreJob, RunsTheRoundsOfCocotteExploreWithTheSameSeed) {
    test_support::ScratchDir scratch;
    ExploreRequest request = small_request("both");
    request.choices.output = (scratch.path() / "studio").string();
    ExploreJob job(request);
    ASSERT_TRUE(wait_for([&] { return job.finished(); }));
    ASSERT_EQ(job.error(), "");
    EXPECT_EQ(job.phase(), "done");
    EXPECT_EQ(job.rounds_done(), 6u) << "3 rounds (30, 45, 60 experiments) per strategy";
    EXPECT_EQ(job.rounds_total(), 6u);
    EXPECT_EQ(job.experiments_done(), 120u);

    // The studio's forest seed is its learner options' (the panel's), where the command's --seed
    // seeds the forest too unless --forest-seed is given.
    const test_support::ProcessResult cli = test_support::run_program(
        COCOTTE_CLI,
        std::string("explore --scene pusher-table --budget 60 --start 30 --batch 15 --strategy "
                    "both --seed 3 --test-points 300 --forest-seed ") +
            std::to_string(request.options.forest_seed) + " " + kWideSets + " -o " +
            quote((scratch.path() / "cli").string()),
        scratch);
    ASSERT_EQ(cli.exit_code, 0) << cli.err;
    for (const char* file : {"curve.csv", "frontier/data.csv", "frontier/structure.txt",
                             "random/data.csv", "random/structure.txt"}) {
        SCOPED_TRACE(file);
        const std::string studio = read_text(scratch.path() / "studio" / file);
        EXPECT_FALSE(studio.empty());
        EXPECT_EQ(studio, read_text(scratch.path() / "cli" / file));
    }

    // The last snapshot: both strategies, their curves over the experiments spent, a domain
    // map per strategy, and round 2's candidates (15 chosen x 40 each).
    const std::shared_ptr<const ExploreSnapshot> snapshot = job.snapshot();
    ASSERT_NE(snapshot, nullptr);
    ASSERT_EQ(snapshot->strategies.size(), 2u);
    EXPECT_EQ(snapshot->strategies[1].strategy, run::ExploreStrategy::random);
    EXPECT_EQ(snapshot->curves.x_label, "experiments spent");
    ASSERT_EQ(snapshot->curves.series.size(), 2u);
    EXPECT_EQ(snapshot->curves.series[0].name, "frontier");
    EXPECT_EQ(snapshot->curves.series[0].samples.size(), 3u);
    EXPECT_EQ(snapshot->curves.series[0].samples.back().n, 60u);
    ASSERT_EQ(snapshot->planes.size(), 2u);
    for (const ExploreSnapshot::Plane& plane : snapshot->planes) {
        ASSERT_TRUE(plane.domains.has_value());
        EXPECT_FALSE(plane.skills.empty());
        EXPECT_EQ(plane.domains->projection, views::Projection::two_inputs);
    }
    EXPECT_NE(snapshot->input_x, snapshot->input_y);
    EXPECT_EQ(snapshot->strategies[0].rounds.back().candidates.rows(), 15 * 40);
}

TEST(ExploreJob, CancelWhilePausedKeepsTheRoundsFinished) {
    test_support::ScratchDir scratch;
    ExploreRequest request = small_request("frontier");
    request.choices.pause_after = 1;
    request.choices.output = (scratch.path() / "kept").string();
    ExploreJob job(request);
    ASSERT_TRUE(wait_for([&] { return job.paused() || job.finished(); }));
    ASSERT_TRUE(job.paused()) << job.phase() << " " << job.error();
    EXPECT_EQ(job.phase(), "paused");
    EXPECT_FALSE(job.finished());
    EXPECT_EQ(job.rounds_done(), 2u);
    EXPECT_EQ(job.experiments_done(), 45u);
    // It stays paused: no round is learned while it waits.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_EQ(job.rounds_done(), 2u);
    job.cancel();
    ASSERT_TRUE(wait_for([&] { return job.finished(); }));
    EXPECT_EQ(job.phase(), "cancelled");
    EXPECT_EQ(job.error(), "");
    const std::shared_ptr<const ExploreSnapshot> snapshot = job.snapshot();
    ASSERT_NE(snapshot, nullptr);
    ASSERT_EQ(snapshot->strategies.size(), 1u);
    EXPECT_EQ(snapshot->strategies[0].rounds.size(), 2u);
    EXPECT_EQ(snapshot->strategies[0].data.size(), 45u);
    const std::string curve = read_text(scratch.path() / "kept" / "curve.csv");
    EXPECT_NE(curve.find("\nfrontier,1,45,"), std::string::npos) << curve;
    EXPECT_EQ(curve.find("\nfrontier,2,"), std::string::npos) << curve;
}

TEST(ExploreJob, ACancelDuringARoundStopsItAndKeepsTheOnesBefore) {
    ExploreRequest request = small_request("frontier");
    request.choices.settings.budget = 300;  // rounds of ~100 points: a cancel lands in one
    request.choices.settings.batch = 30;
    ExploreJob job(request);
    ASSERT_TRUE(wait_for([&] { return job.rounds_done() >= 1 || job.finished(); }));
    job.cancel();
    ASSERT_TRUE(wait_for([&] { return job.finished(); }));
    EXPECT_EQ(job.phase(), "cancelled");
    const std::shared_ptr<const ExploreSnapshot> snapshot = job.snapshot();
    ASSERT_NE(snapshot, nullptr);
    const run::ExploreProgress& progress = snapshot->strategies[0];
    EXPECT_GE(progress.rounds.size(), 1u);
    EXPECT_LT(progress.data.size(), 300u);
    EXPECT_EQ(progress.data.size(), progress.rounds.back().experiments)
        << "only finished rounds are kept";
}

TEST(ExploreJob, ResumeGoesOnFromThePause) {
    ExploreRequest request = small_request("random");
    request.choices.pause_after = 0;
    ExploreJob job(request);
    ASSERT_TRUE(wait_for([&] { return job.paused() || job.finished(); }));
    EXPECT_EQ(job.rounds_done(), 1u);
    job.set_paused(false);
    ASSERT_TRUE(wait_for([&] { return job.finished(); }));
    EXPECT_EQ(job.phase(), "done");
    EXPECT_EQ(job.rounds_done(), 3u);
}

TEST(ExploreJob, ScenesThatCannotRunExperimentsAndBadSettingsAreRefusedUpFront) {
    ExploreRequest request = small_request("frontier");
    request.scene = "no-such-scene";
    EXPECT_THROW(ExploreJob{request}, std::invalid_argument);
    request = small_request("sideways");
    EXPECT_THROW(ExploreJob{request}, std::invalid_argument);
    request = small_request("frontier");
    request.choices.settings.start = 61;
    EXPECT_THROW(ExploreJob{request}, std::invalid_argument);
}

TEST(ExploreSpec, ReadsTheCommandsOptionsAndNamesTheBadOne) {
    ExploreChoices choices;
    apply_explore_spec(
        "--budget 120 --start 40 --batch 20 --strategy both --seed 7 --test-points 500 "
        "--test-seed 9 -o out --pause-after 2",
        choices);
    EXPECT_EQ(choices.settings.budget, 120u);
    EXPECT_EQ(choices.settings.start, 40u);
    EXPECT_EQ(choices.settings.batch, 20u);
    EXPECT_EQ(choices.settings.seed, 7u);
    EXPECT_EQ(choices.strategy, "both");
    EXPECT_EQ(choices.test_points, 500u);
    EXPECT_EQ(choices.test_seed, 9u);
    EXPECT_EQ(choices.output, "out");
    EXPECT_EQ(choices.pause_after, std::optional<std::size_t>(2));

    ExploreChoices small;
    apply_explore_spec("--budget 20", small);
    EXPECT_EQ(small.settings.start, 20u) << "the default start, at most the budget";

    const struct {
        const char* spec;
        const char* names;
    } bad[] = {
        {"--budget 0", "--budget"},           {"--budget 20 --start 30", "--start"},
        {"--strategy nearest", "--strategy"}, {"--batch 0", "--batch"},
        {"--points 10", "--points"},
    };
    for (const auto& b : bad) {
        SCOPED_TRACE(b.spec);
        ExploreChoices scratch;
        try {
            apply_explore_spec(b.spec, scratch);
            ADD_FAILURE() << "accepted";
        } catch (const std::invalid_argument& error) {
            const std::string what = error.what();
            EXPECT_TRUE(what.starts_with("--explore: ")) << what;
            EXPECT_NE(what.find(b.names), std::string::npos) << what;
        }
    }
}

TEST(ExploreScript, TheExploreLineTakesOneOfItsActions) {
    const Script script = parse_script("3 explore start\n4 explore pause\n", "s.txt");
    ASSERT_EQ(script.events.size(), 2u);
    EXPECT_EQ(script.events[0].kind, ScriptEvent::Kind::explore);
    EXPECT_EQ(script.events[1].text, "pause");
    EXPECT_THROW(parse_script("3 explore\n", "s.txt"), std::invalid_argument);
    EXPECT_THROW(parse_script("3 explore faster\n", "s.txt"), std::invalid_argument);
}

}  // namespace
}  // namespace cocotte::studio
