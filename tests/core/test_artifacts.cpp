// Artifact elimination on hand-made partitions: a frontier set is dissolved, others are kept.
#include <gtest/gtest.h>

#include <cocotte/phase.hpp>

namespace cocotte {
namespace {

// A step at x = 0.5 sampled at 20 points, precision 0.05.
Dataset step(std::size_t points = 20) {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(static_cast<Eigen::Index>(points), 1);
    data.outputs.resize(static_cast<Eigen::Index>(points), 1);
    data.precisions = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(points), 1, 0.05);
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
        data.inputs(i, 0) = (static_cast<double>(i) + 0.5) / static_cast<double>(points);
        data.outputs(i, 0) = data.inputs(i, 0) < 0.5 ? 0.0 : 1.0;
    }
    return data;
}

FitContext glpk() {
    return FitContext{make_glpk_backend(), false, nullptr};
}

PointSet fitted(const Dataset& data, SetId id, std::vector<PointIndex> points, Family family) {
    const FitResult fit = fit_family(data, 0, points, family, {}, FitGoal::optimum, glpk());
    EXPECT_EQ(fit.status, FitResult::Status::explains) << family.describe(data.input_names);
    return PointSet{id,
                    std::move(points),
                    {DimensionModel{fit.form, family.complexity(), fit.max_error, fit.active}}};
}

std::vector<PointIndex> range(PointIndex from, PointIndex to) {
    std::vector<PointIndex> out;
    for (PointIndex p = from; p < to; ++p) out.push_back(p);
    return out;
}

class Recorder final : public LearnObserver {
  public:
    std::vector<ArtifactAttempt> dissolved, kept;
    void artifact_dissolved(const ArtifactAttempt& a) override { dissolved.push_back(a); }
    void artifact_kept(const ArtifactAttempt& a) override { kept.push_back(a); }
};

struct Fixture {
    Dataset data = step();
    PointDistance distance{data, data.groups[0], DistanceOptions{}};
    FitContext fit = glpk();
    LearnStats stats;
    std::size_t steps = 0;
    Recorder recorder;
    PhaseContext context() {
        return PhaseContext{data,  0,   data.groups[0], distance, fit, &recorder,
                            stats, 100, steps,          1000};
    }
};

TEST(Artifacts, AFrontierSetIsDissolvedIntoItsNeighbours) {
    Fixture f;
    Partition partition;
    partition.emplace(1, fitted(f.data, 1, range(0, 9), Family{}));
    partition.emplace(2, fitted(f.data, 2, range(11, 20), Family{}));
    // The frontier pair {9, 10}: a line through a 0 and a 1 (complexity 2).
    partition.emplace(3, fitted(f.data, 3, {9, 10}, Family{1, {0}}));
    auto context = f.context();
    remove_artifacts(context, partition, true);
    ASSERT_EQ(partition.size(), 2u);
    EXPECT_EQ(partition.at(1).points, range(0, 10));
    EXPECT_EQ(partition.at(2).points, range(10, 20));
    EXPECT_EQ(partition.at(1).models[0].complexity, 1);
    EXPECT_EQ(partition.at(2).models[0].complexity, 1);
    ASSERT_EQ(f.recorder.dissolved.size(), 1u);
    const auto& attempt = f.recorder.dissolved[0];
    EXPECT_EQ(attempt.set, 3u);
    EXPECT_EQ(attempt.moves, (std::vector<std::pair<PointIndex, SetId>>{{9, 1}, {10, 2}}));
    ASSERT_EQ(attempt.updated.size(), 2u);
    EXPECT_EQ(f.stats.artifacts_dissolved, 1u);
    // The big sets are tried and kept in the pass that dissolved set 3, and again in the
    // second pass, which dissolves nothing and so ends the phase.
    EXPECT_EQ(f.recorder.kept.size(), 4u);
}

TEST(Artifacts, ASetWhosePointsNoOtherSetExplainsIsKept) {
    Fixture f;
    // Point 19 is moved far off: no constant explains it, so its set stays.
    f.data.outputs(19, 0) = 5.0;
    Partition partition;
    partition.emplace(1, fitted(f.data, 1, range(0, 10), Family{}));
    partition.emplace(2, fitted(f.data, 2, range(10, 19), Family{}));
    partition.emplace(3, fitted(f.data, 3, {19}, Family{}));
    const Partition before = partition;
    auto context = f.context();
    remove_artifacts(context, partition, true);
    ASSERT_EQ(partition.size(), 3u);
    for (const auto& [id, set] : before) EXPECT_EQ(partition.at(id).points, set.points);
    ASSERT_FALSE(f.recorder.kept.empty());
    EXPECT_EQ(f.recorder.kept[0].set, 3u);
    EXPECT_NE(f.recorder.kept[0].reason.find("point 19"), std::string::npos)
        << f.recorder.kept[0].reason;
    EXPECT_TRUE(f.recorder.dissolved.empty());
}

TEST(Artifacts, DissolvingThatWouldRaiseTheTotalIsRolledBack) {
    Fixture f;
    // Without the filter, the small right set {10..12} would have to go into the left constant
    // set, which then needs more complexity than the small set saved: everything rolls back.
    Partition partition;
    partition.emplace(1, fitted(f.data, 1, range(0, 10), Family{}));
    partition.emplace(2, fitted(f.data, 2, range(10, 20), Family{}));
    const Partition before = partition;
    auto context = f.context();
    remove_artifacts(context, partition, false);
    ASSERT_EQ(partition.size(), 2u);
    for (const auto& [id, set] : before) {
        EXPECT_EQ(partition.at(id).points, set.points);
        EXPECT_EQ(partition.at(id).models[0].complexity, set.models[0].complexity);
    }
    EXPECT_EQ(f.recorder.kept.size(), 2u);
}

TEST(Artifacts, TheStepLimitStopsThePhase) {
    Fixture f;
    Partition partition;
    partition.emplace(1, fitted(f.data, 1, range(0, 9), Family{}));
    partition.emplace(2, fitted(f.data, 2, range(11, 20), Family{}));
    partition.emplace(3, fitted(f.data, 3, {9, 10}, Family{1, {0}}));
    auto context = f.context();
    context.step_limit = 0;
    remove_artifacts(context, partition, true);
    EXPECT_EQ(partition.size(), 3u);
    EXPECT_TRUE(f.recorder.dissolved.empty() && f.recorder.kept.empty());
}

}  // namespace
}  // namespace cocotte
