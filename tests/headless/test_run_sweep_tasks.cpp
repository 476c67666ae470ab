// The sweep runner of cocotte/run/sweep_runner.hpp: the same rows in task order whatever the
// thread count, a cancel that keeps the finished runs, the progress callback once per run, and a
// failing run rethrown.
#include <gtest/gtest.h>

#include <atomic>
#include <cocotte/run/sweep_runner.hpp>
#include <cocotte/run/usage.hpp>
#include <cocotte/scenes/scene.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cocotte::testing {
namespace {

Dataset pusher_points(int points, int seed) {
    auto scene = scenes::find_scene("pusher-table-1d")->create();
    scene->set_parameter("points", points);
    scene->set_parameter("seed", seed);
    return scene->generate();
}

class SweepRunner : public ::testing::Test {
  protected:
    SweepRunner()
        : training_(pusher_points(40, 1)),
          test_(run::make_sweep_test(training_, pusher_points(60, 2), "the test scene")),
          variants_(
              run::parse_variants({"euclid=--metric euclidean --trees 10"}, {"nearest-neighbour"})),
          tasks_(run::plan_tasks(variants_.size(), {15, 30}, 2)) {}

    std::vector<std::optional<run::RunRow>> sweep(std::size_t jobs,
                                                  const run::RunFinished& on_finished = {}) {
        return run::run_sweep_tasks(tasks_, variants_, kSeed, training_, test_, jobs, cancel_,
                                    on_finished);
    }

    static constexpr std::uint64_t kSeed = 5;
    Dataset training_;
    run::SweepTest test_;
    std::vector<run::Variant> variants_;
    std::vector<run::SweepTask> tasks_;
    std::atomic<bool> cancel_{false};
};

// Every field but the wall time, which differs from run to run.
void expect_same_run(const run::RunRow& a, const run::RunRow& b) {
    EXPECT_EQ(a.variant, b.variant);
    EXPECT_EQ(a.n, b.n);
    EXPECT_EQ(a.repeat, b.repeat);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.models, b.models);
    EXPECT_EQ(a.complexity, b.complexity);
    EXPECT_EQ(a.error_rate, b.error_rate);
    EXPECT_EQ(a.lp_solves, b.lp_solves);
}

TEST_F(SweepRunner, ThePlanIsVariantThenSizeThenRepeat) {
    ASSERT_EQ(variants_.size(), 3u);
    EXPECT_EQ(variants_[0].name, run::kDefaultVariant);
    EXPECT_EQ(variants_[1].options.distance.metric, Metric::euclidean);
    EXPECT_TRUE(variants_[2].baseline.has_value());
    ASSERT_EQ(tasks_.size(), 12u);
    EXPECT_EQ(tasks_[1].variant, 0u);
    EXPECT_EQ(tasks_[1].n, 15u);
    EXPECT_EQ(tasks_[1].repeat, 2u);
    EXPECT_EQ(tasks_[2].n, 30u);
    EXPECT_EQ(tasks_[4].variant, 1u);
}

TEST_F(SweepRunner, RowsAreInTaskOrderWhateverTheThreadCount) {
    const auto one = sweep(1);
    const auto three = sweep(3);
    ASSERT_EQ(one.size(), tasks_.size());
    ASSERT_EQ(three.size(), tasks_.size());
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
        ASSERT_TRUE(one[k] && three[k]) << "run " << k;
        EXPECT_EQ(one[k]->variant, variants_[tasks_[k].variant].name);
        EXPECT_EQ(one[k]->n, tasks_[k].n);
        EXPECT_EQ(one[k]->repeat, tasks_[k].repeat);
        expect_same_run(*one[k], *three[k]);
    }
    // Each run is the one run_one learns alone: the runner adds nothing of its own.
    const run::RunRow alone =
        run::run_one(tasks_[5], variants_[tasks_[5].variant], kSeed, training_, test_, nullptr);
    expect_same_run(alone, *one[5]);
    // Different subsets learn different models somewhere in the sweep.
    std::set<std::uint64_t> seeds;
    for (const auto& row : one) seeds.insert(row->seed);
    EXPECT_EQ(seeds.size(), 4u) << "two sizes x two repeats";
}

TEST_F(SweepRunner, TheProgressCallbackSeesEveryRunOnce) {
    std::vector<std::size_t> indices;
    std::vector<std::size_t> counts;
    const auto rows = sweep(2, [&](std::size_t index, const run::RunRow& row, std::size_t done) {
        EXPECT_EQ(row.n, tasks_[index].n);
        indices.push_back(index);
        counts.push_back(done);
    });
    ASSERT_EQ(indices.size(), tasks_.size());
    EXPECT_EQ(std::set<std::size_t>(indices.begin(), indices.end()).size(), tasks_.size());
    for (std::size_t k = 0; k < counts.size(); ++k) EXPECT_EQ(counts[k], k + 1);
}

TEST_F(SweepRunner, CancelKeepsTheFinishedRuns) {
    const auto all = sweep(1);
    // One thread, cancelled from the callback of the third run: no later run starts.
    const auto rows = sweep(1, [&](std::size_t, const run::RunRow&, std::size_t done) {
        if (done == 3) cancel_.store(true);
    });
    ASSERT_EQ(rows.size(), tasks_.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
        if (k < 3) {
            ASSERT_TRUE(rows[k]) << "run " << k << " finished before the cancel";
            expect_same_run(*rows[k], *all[k]);
        } else {
            EXPECT_FALSE(rows[k]) << "run " << k << " started after the cancel";
        }
    }
    // Cancelled before it starts: nothing runs.
    std::size_t calls = 0;
    const auto none = sweep(2, [&](std::size_t, const run::RunRow&, std::size_t) { ++calls; });
    EXPECT_EQ(calls, 0u);
    for (const auto& row : none) EXPECT_FALSE(row);
}

TEST_F(SweepRunner, ACancelStopsARunningLearner) {
    // Two threads: the first run's callback cancels while the second learner is running; that
    // learner stops (LearnCancelled, not a failure) and the sweep returns what finished.
    std::size_t calls = 0;
    const auto rows = sweep(2, [&](std::size_t, const run::RunRow&, std::size_t) {
        ++calls;
        cancel_.store(true);
    });
    std::size_t kept = 0;
    for (const auto& row : rows) kept += row.has_value() ? 1 : 0;
    EXPECT_EQ(kept, calls);
    EXPECT_GE(kept, 1u);
    EXPECT_LE(kept, 2u) << "at most the two runs already running finish";
}

TEST_F(SweepRunner, AFailingRunIsRethrown) {
    tasks_.push_back(run::SweepTask{0, training_.size() + 1, 1});  // more rows than there are
    EXPECT_THROW(sweep(2), std::invalid_argument);
}

TEST(SweepVariants, BadVariantsAreNamed) {
    EXPECT_THROW(run::parse_variants({"bad name=--trees 3"}, {}), run::UsageError);
    EXPECT_THROW(run::parse_variants({"a=--trees 3", "a=--trees 4"}, {}), run::UsageError);
    EXPECT_THROW(run::parse_variants({}, {"no-such-baseline"}), run::UsageError);
    EXPECT_THROW(run::parse_variants({"a=--points 10"}, {}), run::UsageError);
    EXPECT_THROW(run::parse_points("10,x"), std::invalid_argument);
    EXPECT_THROW(run::parse_points("10,10"), std::invalid_argument);
    EXPECT_EQ(run::parse_points("30,10"), (std::vector<std::size_t>{30, 10}));
}

}  // namespace
}  // namespace cocotte::testing
