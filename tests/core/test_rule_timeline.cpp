// The timeline replays a run whose artifact phase dissolves a set: at every step its state is
// the state of a learner stopped there, total complexity included.
#include <gtest/gtest.h>

#include <algorithm>

#include <cocotte/learner.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/trace.hpp>

#include "rule_helpers.hpp"

namespace cocotte {
namespace {

// A step: y = 0 on x = 0, 0.1, ..., 4 and y = 1 on x = 5.05, ..., 9.05; between them a pair at
// 4.5 (y = 0) and 4.55 (y = 1), closer to each other than to either side. Over the inputs only,
// the pair merges first into a line, which neither side takes later: an artifact, dissolved
// into both sides.
Dataset frontier() {
    std::vector<double> x, y;
    for (int i = 0; i <= 40; ++i) x.push_back(i / 10.0), y.push_back(0.0);
    x.push_back(4.5), y.push_back(0.0);
    x.push_back(4.55), y.push_back(1.0);
    for (int i = 0; i <= 40; ++i) x.push_back(5.05 + i / 10.0), y.push_back(1.0);
    return rules::columns({x}, {y}, 0.05);
}

LearnOptions inputs_only() {
    LearnOptions options;
    options.distance = DistanceOptions{Metric::euclidean, false};
    options.trees = 5;
    return options;
}

TEST(RuleTimeline, EveryStepOfARunThatDissolvesAnArtifactEqualsALearnerStoppedThere) {
    const Dataset data = frontier();
    TraceRecorder recorder(data);
    LearnStats stats;
    learn(data, inputs_only(), &recorder, &stats);
    ASSERT_EQ(stats.artifacts_dissolved, 1u);
    Timeline timeline(data, recorder.take(), 9);
    for (std::size_t k = 0; k <= timeline.steps(); ++k) {
        const TimelineState& state = timeline.seek(k);
        ASSERT_EQ(state.step, k);
        // A merge step records the complexities of the two sets it found, and their sum.
        if (k < timeline.steps() && timeline.trace().steps[k].kind == TraceStep::Kind::merge) {
            const MergeAttempt& merge = timeline.trace().steps[k].merge;
            const auto& sets = state.groups.at(0).sets;
            const int a = sets.at(merge.candidate.a).models->at(0).complexity;
            const int b = sets.at(merge.candidate.b).models->at(0).complexity;
            EXPECT_EQ(merge.complexity_a, std::vector<int>{a}) << "step " << k;
            EXPECT_EQ(merge.complexity_b, std::vector<int>{b}) << "step " << k;
            EXPECT_EQ(merge.budgets, std::vector<int>{a + b}) << "step " << k;
        }
        const Partition expected = partitions_after(data, inputs_only(), k).at(0);
        const auto& sets = state.groups.at(0).sets;
        ASSERT_EQ(sets.size(), expected.size()) << "step " << k;
        for (const auto& [id, set] : expected) {
            ASSERT_EQ(sets.count(id), 1u) << "step " << k << " set " << id;
            EXPECT_EQ(sets.at(id).points, set.points) << "step " << k << " set " << id;
            EXPECT_EQ(sets.at(id).models->at(0).complexity, set.models[0].complexity)
                << "step " << k << " set " << id;
            EXPECT_EQ(sets.at(id).models->at(0).form.coefficients, set.models[0].form.coefficients)
                << "step " << k << " set " << id;
        }
        EXPECT_EQ(state.groups[0].total_complexity, total_complexity(expected, 1)) << "step " << k;
    }
    // The end: the two sides, complexity 1 each.
    EXPECT_EQ(timeline.seek(timeline.steps()).groups[0].total_complexity, std::vector<int>{2});
}

// The same step, but the pair sits 0.07 off its side's level: the point a side takes back is
// outside that side's old constant, so taking it forces a refit (to 0.035 and 0.965). The filter
// would keep such a set (no other set explains its points as they stand), so it is off here, as
// `--no-artifact-filter` sets it. A timeline that kept the receiving sets' old models would show
// constants 0 and 1 after the dissolution.
TEST(RuleTimeline, TheSetsThatTakeADissolvedSetsPointsShowTheirRefitModels) {
    std::vector<double> x, y;
    for (int i = 0; i <= 40; ++i) x.push_back(i / 10.0), y.push_back(0.0);
    x.push_back(4.5), y.push_back(0.07);
    x.push_back(4.55), y.push_back(0.93);
    for (int i = 0; i <= 40; ++i) x.push_back(5.05 + i / 10.0), y.push_back(1.0);
    const Dataset data = rules::columns({x}, {y}, 0.05);
    LearnOptions options = inputs_only();
    options.artifact_filter = false;
    TraceRecorder recorder(data);
    LearnStats stats;
    learn(data, options, &recorder, &stats);
    ASSERT_EQ(stats.artifacts_dissolved, 1u);
    Timeline timeline(data, recorder.take(), 9);
    const auto& sets = timeline.seek(timeline.steps()).groups.at(0).sets;
    ASSERT_EQ(sets.size(), 2u);
    std::vector<double> levels;
    for (const auto& [id, set] : sets) {
        ASSERT_EQ(set.models->at(0).complexity, 1) << "set " << id;
        ASSERT_EQ(set.models->at(0).form.coefficients.size(), 1u) << "set " << id;
        levels.push_back(set.models->at(0).form.coefficients[0]);
    }
    std::sort(levels.begin(), levels.end());
    // Constants of the minimax fits of {0, ..., 0, 0.07} and {0.93, 1, ..., 1}.
    EXPECT_NEAR(levels[0], 0.035, 1e-9);
    EXPECT_NEAR(levels[1], 0.965, 1e-9);
    // And the learner's own final sets agree with the timeline's.
    const Partition expected = partitions_after(data, options, timeline.steps()).at(0);
    for (const auto& [id, set] : expected) {
        ASSERT_EQ(sets.count(id), 1u) << "set " << id;
        EXPECT_EQ(sets.at(id).models->at(0).form.coefficients, set.models[0].form.coefficients)
            << "set " << id;
    }
}

}  // namespace
}  // namespace cocotte
