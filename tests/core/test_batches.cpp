// Learning in batches (../shared/docs/VARIANTS.md, section B): the batch plan, COCOTTE's rollback
// tests (a)-(e) of B.2 at the phase level, and through learn(): one batch is one go, the bytes
// are the same run to run for both modes, every batch's model is a partition that explains.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <cocotte/explained.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/phase.hpp>

#include "../support/datasets.hpp"
#include "rule_helpers.hpp"

namespace cocotte {
namespace {

using test_support::arm_dataset;

TEST(BatchPlan, SplitsTheRowsInFileOrderTheRestInTheLastBatch) {
    EXPECT_EQ(batch_ends(10, BatchOptions{}), (std::vector<std::size_t>{10}));
    EXPECT_EQ(batch_ends(10, BatchOptions{3, 0}), (std::vector<std::size_t>{3, 6, 10}));
    EXPECT_EQ(batch_ends(10, BatchOptions{1, 4}), (std::vector<std::size_t>{4, 10}));
    EXPECT_EQ(batch_ends(12, BatchOptions{1, 4}), (std::vector<std::size_t>{4, 8, 12}));
    EXPECT_EQ(batch_ends(10, BatchOptions{10, 0}).size(), 10u);
}

TEST(BatchPlan, RefusesEmptyBatchesNamingTheOption) {
    try {
        batch_ends(5, BatchOptions{6, 0});
        FAIL() << "six batches of five points";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("--batches"), std::string::npos) << error.what();
    }
    try {
        batch_ends(5, BatchOptions{1, 6});
        FAIL() << "batches of six of five points";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("--batches-every 6"), std::string::npos)
            << error.what();
    }
}

// Records the rollback's steps.
class RollbackLog final : public LearnObserver {
  public:
    void rollback_step(const RollbackStep& step) override { steps.push_back(step); }
    std::vector<SetId> of(RollbackStep::Kind kind) const {
        std::vector<SetId> ids;
        for (const RollbackStep& step : steps) {
            if (step.kind == kind) ids.push_back(step.node);
        }
        return ids;
    }
    std::vector<RollbackStep> steps;
};

// COCOTTE's first batch (the first `old_count` points) and then one more up to `new_count`,
// called as learn() calls the phases.
struct TwoBatches {
    TwoBatches(const Dataset& dataset, std::size_t old_count)
        : data(dataset), group(data.groups[0]), distance(data, group, DistanceOptions{}) {
        partition = initial_partition(data, group, old_count);
        const PointDistance head(data.head(old_count), group, DistanceOptions{});
        PhaseContext first{data,  0,       group, head,  fit,       nullptr,
                           stats, next_id, steps, limit, &refusals, &history};
        run_merge_phase(first, partition);
        next_id = first.next_id;
        old_count_ = old_count;
    }

    void add(std::size_t new_count, LearnObserver* observer = nullptr) {
        PhaseContext context{data,  0,       group, distance, fit,       observer,
                             stats, next_id, steps, limit,    &refusals, &history};
        run_rollback_batch(context, partition, old_count_, new_count);
        next_id = context.next_id;
        old_count_ = new_count;
    }

    const Dataset& data;
    const OutputGroup& group;
    PointDistance distance;
    FitCounters counters;
    FitContext fit{make_glpk_backend(), false, &counters, nullptr, FitPhase::merging};
    LearnStats stats;
    RefusalMemory refusals;
    MergeHistory history;
    Partition partition;
    SetId next_id = static_cast<SetId>(data.size());
    std::size_t steps = 0;
    std::size_t limit = std::numeric_limits<std::size_t>::max();
    std::size_t old_count_ = 0;
};

void expect_same_set(const PointSet& expected, const PointSet& actual) {
    EXPECT_EQ(expected.id, actual.id);
    EXPECT_EQ(expected.points, actual.points);
    ASSERT_EQ(expected.models.size(), actual.models.size());
    for (std::size_t t = 0; t < expected.models.size(); ++t) {
        EXPECT_EQ(expected.models[t].complexity, actual.models[t].complexity);
        EXPECT_EQ(expected.models[t].form.coefficients, actual.models[t].form.coefficients);
        EXPECT_EQ(expected.models[t].max_error, actual.models[t].max_error);
    }
}

// Old points at y = 0 on x in [0, 1] every 0.1 (one constant set), then the points of `extra`.
Dataset flat_then(const std::vector<std::pair<double, double>>& extra) {
    std::vector<double> x;
    std::vector<double> y;
    for (int i = 0; i <= 10; ++i) {
        x.push_back(0.1 * i);
        y.push_back(0.0);
    }
    for (const auto& [xe, ye] : extra) {
        x.push_back(xe);
        y.push_back(ye);
    }
    return rules::columns({x}, {y}, 0.1);
}

// (a) New points at least B(m) from every old model leave the old top-level sets as they were.
TEST(RollbackBatch, FarNewPointsLeaveEveryOldSetUnchanged) {
    const Dataset data = flat_then({{10.0, 5.0}, {10.2, 5.0}});
    TwoBatches run(data, 11);
    const Partition old = run.partition;
    ASSERT_EQ(old.size(), 1u);
    RollbackLog log;
    run.add(13, &log);
    EXPECT_TRUE(log.of(RollbackStep::Kind::opened).empty());
    EXPECT_EQ(log.of(RollbackStep::Kind::kept), std::vector<SetId>{old.begin()->first});
    for (const auto& [id, set] : old) {
        ASSERT_EQ(run.partition.count(id), 1u) << "old set " << id;
        expect_same_set(set, run.partition.at(id));
    }
    EXPECT_EQ(run.partition.size(), 2u);  // the far pair is a set of its own
}

// (b) A node replayed is the same set, with the functions it had, not a refit. Two flat clusters
// (x in [0, 0.2] and [2, 2.1], y = 0) merged at 1.8; a new point between them, (1.1, 0.5), is
// 1.4 from both (L1 over x and y): it opens the root, joins neither (no line does), and the old
// merge is replayed.
TEST(RollbackBatch, ValidatedNodesAreTheOldSetsWithTheirFunctions) {
    const Dataset data = rules::columns({{0.0, 0.1, 0.2, 2.0, 2.05, 2.1, 1.1}},
                                        {{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5}}, 0.01);
    TwoBatches run(data, 6);
    ASSERT_EQ(run.partition.size(), 1u);
    const SetId root = run.partition.begin()->first;
    const PointSet before = run.partition.begin()->second;
    const SetId first_new_id = run.next_id;
    RollbackLog log;
    run.add(7, &log);
    EXPECT_EQ(log.of(RollbackStep::Kind::opened), std::vector<SetId>{root});
    const std::vector<SetId> validated = log.of(RollbackStep::Kind::validated);
    EXPECT_EQ(validated, std::vector<SetId>{root});
    EXPECT_TRUE(log.of(RollbackStep::Kind::rolled_back).empty());
    for (SetId id : validated) EXPECT_LT(id, first_new_id);
    ASSERT_EQ(run.partition.size(), 2u);  // the old root, and the new point alone
    ASSERT_EQ(run.partition.count(root), 1u);
    expect_same_set(before, run.partition.at(root));
}

// Every LP of a batch is a merge attempt's: the replayed old merges (validated steps) reuse the
// old sets and solve none, and a pair refused in an earlier batch is not tried again.
class LpsPerAttempt final : public LearnObserver {
  public:
    explicit LpsPerAttempt(const FitCounters& counters) : counters_(counters) {}
    void merge_tried(const MergeCandidate&) override { start_ = counters_.lp_solves; }
    void merge_accepted(const MergeAttempt&) override {
        attempt_lps += counters_.lp_solves - start_;
    }
    void merge_refused(const MergeAttempt&) override {
        attempt_lps += counters_.lp_solves - start_;
    }
    void rollback_step(const RollbackStep& step) override {
        if (step.kind == RollbackStep::Kind::validated) ++replays;
    }
    std::uint64_t attempt_lps = 0;
    int replays = 0;

  private:
    const FitCounters& counters_;
    std::uint64_t start_ = 0;
};

TEST(RollbackBatch, ReplayedMergesSolveNoLp) {
    // The two flat clusters of ValidatedNodesAreTheOldSetsWithTheirFunctions, and a new point
    // between them that opens their root and joins neither.
    const Dataset data = rules::columns({{0.0, 0.1, 0.2, 2.0, 2.05, 2.1, 1.1}},
                                        {{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5}}, 0.01);
    TwoBatches run(data, 6);
    const std::uint64_t before = run.counters.lp_solves;
    LpsPerAttempt lps(run.counters);
    run.add(7, &lps);
    EXPECT_GT(lps.replays, 0);
    EXPECT_GT(lps.attempt_lps, 0u);
    EXPECT_EQ(run.counters.lp_solves - before, lps.attempt_lps);
}

// A new point next to an old one takes it before the old merges can be replayed: every node
// above that point is rolled back.
TEST(RollbackBatch, ANewPointThatTakesAChildRollsTheNodesAboveItBack) {
    const Dataset data = flat_then({{0.55, 0.0}});
    TwoBatches run(data, 11);
    RollbackLog log;
    run.add(12, &log);
    const std::vector<SetId> opened = log.of(RollbackStep::Kind::opened);
    EXPECT_FALSE(opened.empty());
    EXPECT_EQ(log.of(RollbackStep::Kind::rolled_back).size(), opened.size());
    ASSERT_EQ(run.partition.size(), 1u);  // one constant explains all twelve points
    EXPECT_EQ(run.partition.begin()->second.points.size(), 12u);
}

// (c) A.7 invariants 1 and 2: a partition of the points so far, every set explaining its own.
void expect_partition_that_explains(const Dataset& data, const OutputGroup& group,
                                    const Partition& partition, std::size_t points) {
    std::vector<int> seen(points, 0);
    for (const auto& [id, set] : partition) {
        for (PointIndex p : set.points) {
            ASSERT_LT(p, points);
            ++seen[p];
            const std::vector<double> inputs = data.input_row(p);
            for (std::size_t t = 0; t < group.outputs.size(); ++t) {
                const std::size_t output = group.outputs[t];
                EXPECT_TRUE(
                    explains(normalised_error(set.models[t].form.evaluate(inputs.data()),
                                              data.outputs(p, output), data.precisions(p, output))))
                    << "set " << id << " point " << p;
            }
        }
    }
    for (std::size_t p = 0; p < points; ++p) EXPECT_EQ(seen[p], 1) << "point " << p;
}

TEST(RollbackBatch, EveryBatchEndsInAPartitionThatExplainsItsPoints) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = arm_dataset();
    TwoBatches run(data, 100);
    expect_partition_that_explains(data, run.group, run.partition, 100);
    RollbackLog log;
    run.add(200, &log);
    expect_partition_that_explains(data, run.group, run.partition, 200);
    run.add(300, &log);
    expect_partition_that_explains(data, run.group, run.partition, 300);
    EXPECT_FALSE(log.of(RollbackStep::Kind::opened).empty());
}

// (d) An empty batch changes nothing.
TEST(RollbackBatch, AnEmptyBatchLeavesEverythingUnchanged) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = arm_dataset(120);
    TwoBatches run(data, 120);
    const Partition before = run.partition;
    const std::size_t tried = run.stats.merges_tried;
    run.add(120);
    ASSERT_EQ(before.size(), run.partition.size());
    for (const auto& [id, set] : before) expect_same_set(set, run.partition.at(id));
    EXPECT_EQ(tried, run.stats.merges_tried);
}

// (e) When every merge succeeds (collinear points) and the distances are distinct, batches give
// what one go gives.
TEST(RollbackBatch, CollinearPointsInBatchesEqualOneGo) {
    std::mt19937 words(11);
    std::vector<double> x;
    std::vector<double> y;
    for (int i = 0; i < 40; ++i) {
        const double value = 10.0 * static_cast<double>(words()) / 4294967296.0;
        x.push_back(value);
        y.push_back(0.3 * value - 1.0);
    }
    const Dataset data = rules::columns({x}, {y}, 0.01);
    LearnOptions options;
    options.trees = 5;
    const Model one_go = learn(data, options);
    for (std::size_t batches : {2u, 3u, 7u}) {
        options.batches.count = batches;
        const Model batched = learn(data, options);
        ASSERT_EQ(one_go.groups[0].skills.size(), batched.groups[0].skills.size()) << batches;
        for (std::size_t s = 0; s < one_go.groups[0].skills.size(); ++s) {
            const Skill& a = one_go.groups[0].skills[s];
            const Skill& b = batched.groups[0].skills[s];
            EXPECT_EQ(a.points, b.points) << batches;
            EXPECT_EQ(a.models[0].complexity, b.models[0].complexity) << batches;
            EXPECT_EQ(a.models[0].form.family.inputs, b.models[0].form.family.inputs);
        }
    }
}

std::string model_bytes(const Dataset& data, const LearnOptions& options) {
    Model model = learn(data, options);
    model.learned_with = LearnRecord{options, std::nullopt};
    return model_to_json(model);
}

TEST(Batches, OneBatchIsOneGoExactly) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = arm_dataset(150);
    for (LearnMode mode : {LearnMode::cocotte, LearnMode::cocotte_plus}) {
        LearnOptions one_go;
        one_go.mode = mode;
        one_go.trees = 10;
        LearnOptions one_batch = one_go;
        one_batch.batches.count = 1;
        LearnOptions every_row = one_go;
        every_row.batches.every = data.size();
        const std::string bytes = model_bytes(data, one_go);
        EXPECT_EQ(bytes, model_bytes(data, one_batch)) << to_string(mode);
        // --batches-every n is also one batch; its record says how it was asked for.
        Model every = learn(data, every_row);
        Model plain = learn(data, one_go);
        EXPECT_EQ(model_to_json(plain).size() + std::string(" batches_every=150").size(),
                  model_to_json(every).size())
            << to_string(mode);
    }
}

TEST(Batches, ModelBytesAreTheSameRunToRunInBothModes) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset cocotte_data = arm_dataset();
    LearnOptions cocotte_options;
    cocotte_options.trees = 10;
    cocotte_options.batches.count = 3;
    const std::string cocotte = model_bytes(cocotte_data, cocotte_options);
    EXPECT_EQ(cocotte, model_bytes(cocotte_data, cocotte_options));
    EXPECT_NE(cocotte.find("\"batches\": 3"), std::string::npos);
    EXPECT_NE(cocotte.find("batches=3"), std::string::npos);

    const Dataset plus_data = arm_dataset(120);
    LearnOptions plus_options = cocotte_options;
    plus_options.mode = LearnMode::cocotte_plus;
    plus_options.batches = BatchOptions{1, 40};
    const std::string plus = model_bytes(plus_data, plus_options);
    EXPECT_EQ(plus, model_bytes(plus_data, plus_options));
    EXPECT_NE(plus.find("\"batches_every\": 40"), std::string::npos);
}

// Every batch's model covers the rows so far, and the file's record reads back.
class BatchModels final : public LearnObserver {
  public:
    bool wants_batch_models() override { return true; }
    void batch_model(std::size_t batch, const Model& model) override {
        batches.push_back(batch);
        points.push_back(model.training_points);
        skills.push_back(model.groups[0].skills);
    }
    void batch_added(const BatchAdded& added) override { added_rows.push_back(added.end_row); }
    std::vector<std::size_t> batches;
    std::vector<std::size_t> points;
    std::vector<std::size_t> added_rows;
    std::vector<std::vector<Skill>> skills;
};

TEST(Batches, EveryBatchModelIsAPartitionOfTheRowsSoFar) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = arm_dataset(160);
    for (LearnMode mode : {LearnMode::cocotte, LearnMode::cocotte_plus}) {
        LearnOptions options;
        options.mode = mode;
        options.trees = 5;
        options.batches.count = 4;
        BatchModels observer;
        const Model last = learn(data, options, &observer);
        EXPECT_EQ(observer.batches, (std::vector<std::size_t>{1, 2, 3}));
        EXPECT_EQ(observer.points, (std::vector<std::size_t>{40, 80, 120}));
        EXPECT_EQ(observer.added_rows, (std::vector<std::size_t>{40, 80, 120, 160}));
        for (std::size_t k = 0; k < observer.skills.size(); ++k) {
            Partition sets;
            for (const Skill& skill : observer.skills[k]) {
                sets.emplace(skill.id, PointSet{skill.id, skill.points, skill.models});
            }
            expect_partition_that_explains(data, data.groups[0], sets, observer.points[k]);
        }
        EXPECT_EQ(last.training_points, 160u);
        const Model read =
            model_from_json(model_to_json([&] {
                                Model copy = last;
                                copy.learned_with = LearnRecord{options, std::nullopt};
                                return copy;
                            }()),
                            "batches.json");
        ASSERT_TRUE(read.learned_with);
        EXPECT_EQ(read.learned_with->options.batches.count, 4u);
    }
}

// A later batch can take long (the rule reopens whole trees): it reports the rows learned so
// far, and a cancel stops it.
class BatchProgress final : public LearnObserver {
  public:
    void progress(std::string_view phase, double fraction) override {
        if (phase != "batches") return;  // the first batch is the merge phase's
        fractions.push_back(fraction);
        if (cancel_below && fraction > *cancel_below) cancelled = true;
    }
    bool cancel_requested() override { return cancelled; }
    std::vector<double> fractions;
    std::optional<double> cancel_below;  // cancel once past this fraction
    bool cancelled = false;
};

TEST(Batches, LaterBatchesReportTheRowsLearnedAndCanBeCancelled) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = arm_dataset(160);
    LearnOptions options;
    options.trees = 5;
    options.batches.count = 4;
    BatchProgress observer;
    learn(data, options, &observer);
    ASSERT_FALSE(observer.fractions.empty());
    // The first batch is the merge phase's; the later three start at 40, 80 and 120 rows.
    EXPECT_GE(observer.fractions.front(), 40.0 / 160.0);
    EXPECT_LE(observer.fractions.back(), 1.0);
    EXPECT_GT(observer.fractions.back(), 120.0 / 160.0);
    for (std::size_t k = 1; k < observer.fractions.size(); ++k) {
        EXPECT_LE(observer.fractions[k - 1], observer.fractions[k]) << k;
    }

    BatchProgress cancelling;
    cancelling.cancel_below = 0.5;
    try {
        learn(data, options, &cancelling);
    } catch (const LearnCancelled&) {  // an LP may see the cancel first
    }
    ASSERT_TRUE(cancelling.cancelled);
    ASSERT_FALSE(cancelling.fractions.empty());
    EXPECT_LT(cancelling.fractions.back(), 0.75) << "the third batch ran after the cancel";
}

}  // namespace
}  // namespace cocotte
