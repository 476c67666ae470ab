// pusher-table-1d (the paper's Fig. 3): the three regimes in order along x_actuator, their
// frontiers where the geometry puts them, the simulation's spread, and replays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include <cocotte/scenes/pusher_experiment.hpp>
#include <cocotte/scenes/scene.hpp>

namespace cocotte::scenes {
namespace {

using namespace pusher;

constexpr double kInitial = 1.5;  // the scene's defaults
constexpr double kEdge = 5.8;
// Box2D keeps a 1 cm skin around every polygon, so pusher and cube touch up to 2 cm early.
constexpr double kSkinTolerance = 0.03;
// A decelerating cube pitches over the edge when it comes to rest with its centre within
// friction * size / 2 of it (its support force must lie that far ahead of its centre).
constexpr double kPitchTolerance = kTableFriction * kCubeSize / 2;

enum Regime { untouched = 0, pushed = 1, fallen = 2, unexplained = 3 };

struct Experiment {
    double x_actuator;
    double x_object;
    double precision;
};

double pushed_result(double x_actuator) {
    return x_actuator + kCubeSize / 2 + kSlideDistance;
}

Regime regime_of(const Experiment& e) {
    if (std::abs(e.x_object - kInitial) <= e.precision) return untouched;
    if (std::abs(e.x_object - (kEdge + kBinNotchOffset)) <= e.precision) return fallen;
    if (std::abs(e.x_object - pushed_result(e.x_actuator)) <= e.precision + 0.02) return pushed;
    return unexplained;
}

std::vector<Experiment> sorted_experiments(int points, double noise) {
    auto scene = find_scene("pusher-table-1d")->create();
    scene->set_parameter("points", points);
    scene->set_parameter("noise", noise);
    const Dataset data = scene->generate();
    EXPECT_EQ(data.input_names, std::vector<std::string>{"x_actuator"});
    std::vector<Experiment> experiments;
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
        experiments.push_back({data.inputs(i, 0), data.outputs(i, 0), data.precisions(i, 0)});
    }
    std::sort(experiments.begin(), experiments.end(),
              [](const auto& a, const auto& b) { return a.x_actuator < b.x_actuator; });
    return experiments;
}

TEST(PusherTable1d, ShowsUntouchedPushedFallenInThatOrder) {
    const std::vector<Experiment> experiments = sorted_experiments(300, 0.01);
    std::vector<int> count(4, 0);
    Regime previous = untouched;
    for (const Experiment& e : experiments) {
        const Regime regime = regime_of(e);
        ASSERT_NE(regime, unexplained) << "x_actuator " << e.x_actuator << " -> " << e.x_object;
        EXPECT_GE(regime, previous) << "x_actuator " << e.x_actuator;
        previous = std::max(previous, regime);
        ++count[regime];
    }
    for (int regime : {untouched, pushed, fallen}) {
        EXPECT_GE(count[regime], 60) << "regime " << regime << ": each should hold ~1/3";
    }
}

// The last point of a regime and the first of the next bracket the frontier the geometry
// predicts: first contact where the pusher's front meets the cube's left face; the fall where
// a pushed cube would come to rest with its centre over the edge.
TEST(PusherTable1d, FrontiersMatchTheGeometry) {
    const std::vector<Experiment> experiments = sorted_experiments(300, 0.01);
    double last[3] = {-1e9, -1e9, -1e9};
    double first[3] = {1e9, 1e9, 1e9};
    for (const Experiment& e : experiments) {
        const Regime regime = regime_of(e);
        ASSERT_NE(regime, unexplained);
        last[regime] = std::max(last[regime], e.x_actuator);
        first[regime] = std::min(first[regime], e.x_actuator);
    }
    const double contact = kInitial - kCubeSize / 2;
    EXPECT_LE(last[untouched], contact + kSkinTolerance);
    EXPECT_GE(first[pushed], contact - kSkinTolerance);
    const double fall = kEdge - kCubeSize / 2 - kSlideDistance;
    EXPECT_LE(last[pushed], fall + kSkinTolerance);
    EXPECT_GE(first[fallen], fall - kPitchTolerance - kSkinTolerance);
    // Points are about 4 cm apart: the brackets are tight, not just ordered.
    EXPECT_LT(first[pushed] - last[untouched], 0.2);
    EXPECT_LT(first[fallen] - last[pushed], 0.2);
}

// The precision's simulation part covers the simulation: without added noise, each regime's
// results lie within kSimulationSpread of its middle (all but the few that only just fall).
TEST(PusherTable1d, SimulationSpreadIsWithinItsDocumentedBound) {
    const std::vector<Experiment> experiments = sorted_experiments(1000, 0.0);
    std::vector<double> offsets[3];
    for (const Experiment& e : experiments) {
        const Regime regime = regime_of(e);
        ASSERT_NE(regime, unexplained);
        const double expected = regime == untouched ? kInitial
                                : regime == fallen  ? kEdge + kBinNotchOffset
                                                    : pushed_result(e.x_actuator);
        offsets[regime].push_back(e.x_object - expected);
    }
    for (auto& regime : offsets) {
        ASSERT_FALSE(regime.empty());
        std::sort(regime.begin(), regime.end());
        // The middle of the central 98%, so that the few that only just fall cannot move it.
        const double low = regime[regime.size() / 100];
        const double high = regime[regime.size() - 1 - regime.size() / 100];
        EXPECT_LE(high - low, 2 * kSimulationSpread);
        const auto outside = std::count_if(regime.begin(), regime.end(), [&](double offset) {
            return std::abs(offset - (low + high) / 2) > kSimulationSpread;
        });
        EXPECT_LE(outside, static_cast<long>(regime.size() / 100 + 1))
            << "from " << regime.front() << " to " << regime.back();
    }
}

TEST(PusherTable1d, ReplayGivesTheDatasetsResultAndPosesAtAFixedStep) {
    auto scene = find_scene("pusher-table-1d")->create();
    ASSERT_TRUE(scene->can_replay());
    scene->set_parameter("points", 4);
    scene->set_parameter("noise", 0);
    const Dataset data = scene->generate();
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
        const Replay replay = scene->replay({data.inputs(i, 0)});
        EXPECT_EQ(replay.result, data.outputs(i, 0));
        ASSERT_GE(replay.frames.size(), 2u);
        EXPECT_EQ(replay.frames.front().time, 0.0);
        EXPECT_NEAR(replay.frames[1].time, kTimeStep, 1e-12);
        std::vector<std::string> labels;
        for (const BodyPose& body : replay.frames.back().bodies) labels.push_back(body.label);
        for (const char* label : {"table", "bin", "floor", "cube", "pusher"}) {
            EXPECT_NE(std::find(labels.begin(), labels.end(), label), labels.end()) << label;
        }
        for (const BodyPose& body : replay.frames.back().bodies) {
            if (body.label != "pusher") continue;
            EXPECT_EQ(body.kind, BodyPose::Kind::kinematic);
            double front = -1e9;
            for (const auto& corner : body.polygon) front = std::max(front, corner[0]);
            EXPECT_NEAR(front, data.inputs(i, 0), 1e-3);  // it stopped at x_actuator
        }
    }
    EXPECT_THROW(scene->replay({1.0, 2.0}), std::invalid_argument);
    EXPECT_FALSE(find_scene("step")->create()->can_replay());
    EXPECT_THROW(find_scene("step")->create()->replay({0.5}), std::logic_error);
}

// The fixed context is marked as well as the varying stop: the ruler shows the edge the cube
// falls from, whatever the experiment.
TEST(PusherTable1d, ReplayMarksTheFixedContextTheStopAndTheResult) {
    auto scene = find_scene("pusher-table-1d")->create();
    scene->set_parameter("x_edge", 6.1);
    const Replay replay = scene->replay({7.5});
    ASSERT_EQ(replay.marks.size(), 4u);
    EXPECT_EQ(replay.marks[0].name, "x_initial");
    EXPECT_DOUBLE_EQ(replay.marks[0].x, 1.5);
    EXPECT_EQ(replay.marks[1].name, "x_edge");
    EXPECT_DOUBLE_EQ(replay.marks[1].x, 6.1);
    EXPECT_EQ(replay.marks[2].name, "x_actuator");
    EXPECT_DOUBLE_EQ(replay.marks[2].x, 7.5);
    EXPECT_EQ(replay.marks[3].name, "x_object");
    EXPECT_DOUBLE_EQ(replay.marks[3].x, replay.result);
    EXPECT_NEAR(replay.result, 6.1 + kBinNotchOffset, 0.05) << "pushed off into the bin's notch";
}

}  // namespace
}  // namespace cocotte::scenes
