// Artifact elimination by its outcome, the partition: the authors' filter (every point already
// explained by another set's function, up to the tolerance) on and off where they must differ,
// and the rule that a dissolution stands when no output's total complexity rose.
#include <gtest/gtest.h>

#include <cocotte/learner.hpp>
#include <cocotte/phase.hpp>

#include "rule_helpers.hpp"

namespace cocotte {
namespace {

class Recorder final : public LearnObserver {
  public:
    std::vector<ArtifactAttempt> dissolved, kept;
    void artifact_dissolved(const ArtifactAttempt& a) override { dissolved.push_back(a); }
    void artifact_kept(const ArtifactAttempt& a) override { kept.push_back(a); }
};

// The sets of a partition as point lists, in id order.
std::vector<std::vector<PointIndex>> sets_of(const Partition& partition) {
    std::vector<std::vector<PointIndex>> sets;
    for (const auto& [id, set] : partition) sets.push_back(set.points);
    return sets;
}

struct PhaseRun {
    Partition partition;
    Recorder recorder;
};

// Runs the artifact phase on `partition` (ids as given, new ids from 100).
PhaseRun remove(const Dataset& data, Partition partition, bool use_filter) {
    const PointDistance distance(data, data.groups[0], DistanceOptions{});
    const FitContext fit = rules::glpk();
    LearnStats stats;
    std::size_t steps = 0;
    PhaseRun run{std::move(partition), {}};
    PhaseContext context{data,  0,   data.groups[0], distance, fit, &run.recorder,
                         stats, 100, steps,          1000};
    remove_artifacts(context, run.partition, use_filter);
    return run;
}

PointSet fitted(const Dataset& data, SetId id, std::vector<PointIndex> points, Family family) {
    DimensionModel model = rules::fitted_model(data, points, family);
    return PointSet{id, std::move(points), {std::move(model)}};
}

// Set 1: x = 0..4 at y = 0; set 2: x = 5 at y = `value`; set 3: x = 6..10 at y = 10.
// Precision 0.5: set 1's constant explains point 5 with error value / 0.5.
Dataset shelf(double value) {
    std::vector<double> x, y;
    for (int i = 0; i <= 10; ++i) {
        x.push_back(i);
        y.push_back(i < 5 ? 0.0 : (i == 5 ? value : 10.0));
    }
    return rules::columns({x}, {y}, 0.5);
}

Partition shelf_sets(const Dataset& data) {
    Partition partition;
    partition.emplace(1, fitted(data, 1, rules::range(0, 5), Family{}));
    partition.emplace(2, fitted(data, 2, {5}, Family{}));
    partition.emplace(3, fitted(data, 3, rules::range(6, 11), Family{}));
    return partition;
}

const std::vector<std::vector<PointIndex>> kShelfDissolved{{0, 1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}};
const std::vector<std::vector<PointIndex>> kShelfKept{{0, 1, 2, 3, 4}, {5}, {6, 7, 8, 9, 10}};

TEST(RuleArtifactFilter, APointExplainedAtExactlyItsPrecisionPassesTheFilter) {
    for (const double value : {0.5, 0.5 * (1.0 + 1e-10)}) {
        const Dataset data = shelf(value);
        const PhaseRun run = remove(data, shelf_sets(data), true);
        EXPECT_EQ(sets_of(run.partition), kShelfDissolved) << value;
        ASSERT_EQ(run.recorder.dissolved.size(), 1u) << value;
        EXPECT_EQ(run.recorder.dissolved[0].set, 2u);
        EXPECT_EQ(run.recorder.dissolved[0].moves,
                  (std::vector<std::pair<PointIndex, SetId>>{{5, 1}}));
    }
}

TEST(RuleArtifactFilter, ASetWhosePointsNoOtherSetExplainsIsKeptThoughItCouldBeDissolved) {
    // Point 5 is 1e-8 beyond set 1's constant: the filter keeps set 2, though a refitted
    // constant of set 1 would take it in at no cost (as the unfiltered run shows).
    const Dataset data = shelf(0.5 * (1.0 + 1e-8));
    const PhaseRun filtered = remove(data, shelf_sets(data), true);
    EXPECT_EQ(sets_of(filtered.partition), kShelfKept);
    EXPECT_TRUE(filtered.recorder.dissolved.empty());
    ASSERT_FALSE(filtered.recorder.kept.empty());
    EXPECT_EQ(filtered.recorder.kept[0].set, 2u);
    EXPECT_EQ(filtered.recorder.kept[0].reason, "point 5 is explained by no other set");

    const PhaseRun unfiltered = remove(data, shelf_sets(data), false);
    EXPECT_EQ(sets_of(unfiltered.partition), kShelfDissolved);
    ASSERT_EQ(unfiltered.recorder.dissolved.size(), 1u);
    EXPECT_EQ(unfiltered.recorder.dissolved[0].set, 2u);
    const PointSet& grown = unfiltered.partition.at(1);
    EXPECT_EQ(grown.models[0].complexity, 1);
    EXPECT_NEAR(grown.models[0].form.coefficients[0], 0.25, 1e-6);
}

// x = (i + 0.5) / 20; set 1 = points 0..8 on y = 2.4 x^2, which a line explains (error 0.048
// of 0.05); point 9 on the same parabola, beyond the line's reach; set 3 = points 10..19 at 5.
Dataset bend() {
    std::vector<double> x, y;
    for (int i = 0; i < 20; ++i) {
        x.push_back((i + 0.5) / 20.0);
        y.push_back(i < 10 ? 2.4 * x.back() * x.back() : 5.0);
    }
    return rules::columns({x}, {y}, 0.05);
}

Partition bend_sets(const Dataset& data) {
    Partition partition;
    partition.emplace(1, fitted(data, 1, rules::range(0, 9), Family{1, {0}}));
    partition.emplace(2, fitted(data, 2, {9}, Family{}));
    partition.emplace(3, fitted(data, 3, rules::range(10, 20), Family{}));
    return partition;
}

TEST(RuleArtifactTotal, ADissolutionThatKeepsTheTotalStands) {
    // Unfiltered, point 9 joins set 1 as a quadratic (2 -> 3, within comp + 1) while set 2
    // (complexity 1) goes: the total stays 4, so the change is kept.
    const Dataset data = bend();
    ASSERT_FALSE(rules::explains(data, rules::range(0, 10), Family{1, {0}}));
    const PhaseRun run = remove(data, bend_sets(data), false);
    EXPECT_EQ(sets_of(run.partition),
              (std::vector<std::vector<PointIndex>>{rules::range(0, 10), rules::range(10, 20)}));
    EXPECT_EQ(run.partition.at(1).models[0].complexity, 3);
    EXPECT_EQ(total_complexity(run.partition, 1), std::vector<int>{4});
    // Filtered, set 1's line does not reach point 9, so set 2 is kept.
    const PhaseRun filtered = remove(data, bend_sets(data), true);
    EXPECT_EQ(filtered.partition.size(), 3u);
    EXPECT_EQ(filtered.partition.at(2).points, std::vector<PointIndex>{9});
}

// Set 1 (the far one) at x = 10..14, y = 0.4; set 2 (the near one) at x = 0..4, y = -0.4; set
// 3, the artifact, one point at x = `artifact_x`, y = 0. Precision 0.5: either constant takes
// the artifact's point, neither takes the other's.
Dataset two_homes(double artifact_x) {
    std::vector<double> x, y;
    for (int i = 0; i < 5; ++i) x.push_back(10.0 + i), y.push_back(0.4);
    for (int i = 0; i < 5; ++i) x.push_back(i), y.push_back(-0.4);
    x.push_back(artifact_x);
    y.push_back(0.0);
    return rules::columns({x}, {y}, 0.5);
}

Partition two_homes_sets(const Dataset& data) {
    Partition partition;
    partition.emplace(1, fitted(data, 1, rules::range(0, 5), Family{}));
    partition.emplace(2, fitted(data, 2, rules::range(5, 10), Family{}));
    partition.emplace(3, fitted(data, 3, {10}, Family{}));
    return partition;
}

TEST(RuleArtifactHome, APointGoesToTheClosestSetThatTakesIt) {
    // Both sets would take point 10 at no cost; at x = 5 the near set (id 2) is closer.
    const Dataset data = two_homes(5.0);
    const PhaseRun run = remove(data, two_homes_sets(data), true);
    ASSERT_EQ(run.recorder.dissolved.size(), 1u);
    EXPECT_EQ(run.recorder.dissolved[0].moves,
              (std::vector<std::pair<PointIndex, SetId>>{{10, 2}}));
    EXPECT_EQ(run.partition.at(2).points, (std::vector<PointIndex>{5, 6, 7, 8, 9, 10}));
    EXPECT_EQ(run.partition.at(1).points, rules::range(0, 5));
}

TEST(RuleArtifactHome, EqualDistancesGoToTheSmallerId) {
    // At x = 7 both sets are 3 away: set 1 (the smaller id) takes the point.
    const Dataset data = two_homes(7.0);
    const PhaseRun run = remove(data, two_homes_sets(data), true);
    ASSERT_EQ(run.recorder.dissolved.size(), 1u);
    EXPECT_EQ(run.recorder.dissolved[0].moves,
              (std::vector<std::pair<PointIndex, SetId>>{{10, 1}}));
}

TEST(RuleArtifactHome, TwoSetsCanBecomeOne) {
    // No stop at two sets (the authors' code stops there): the artifact still dissolves.
    const Dataset data = two_homes(5.0);
    Partition partition;
    partition.emplace(2, fitted(data, 2, rules::range(5, 10), Family{}));
    partition.emplace(3, fitted(data, 3, {10}, Family{}));
    const PhaseRun run = remove(data, partition, true);
    EXPECT_EQ(sets_of(run.partition), (std::vector<std::vector<PointIndex>>{{5, 6, 7, 8, 9, 10}}));
}

TEST(RuleArtifactFilter, LearnHonoursTheOption) {
    // Learning the shelf: with the filter, a set of points no other set explains is kept with
    // the filter's reason, without trying to rehome its points; without it, it is tried.
    const Dataset data = shelf(0.5 * (1.0 + 1e-8));
    const auto reasons = [&](bool filter) {
        LearnOptions options;
        options.artifact_filter = filter;
        options.trees = 5;
        Recorder recorder;
        learn(data, options, &recorder);
        std::vector<std::string> out;
        for (const auto& attempt : recorder.kept) out.push_back(attempt.reason);
        return out;
    };
    const auto with_filter = reasons(true);
    const auto without = reasons(false);
    ASSERT_FALSE(with_filter.empty());
    for (const auto& reason : with_filter) {
        EXPECT_NE(reason.find("explained by no other set"), std::string::npos) << reason;
    }
    for (const auto& reason : without) {
        EXPECT_EQ(reason.find("explained by no other set"), std::string::npos) << reason;
    }
}

}  // namespace
}  // namespace cocotte
