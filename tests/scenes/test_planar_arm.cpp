// planar-arm: the three regimes appear in fair shares, a replay gives the dataset's result and
// shows the end pose, a bad start pose is refused by name, the CLI's files are byte-identical
// per seed, and COCOTTE finds the untouched and the pushed-off regimes as distinct skills.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include <cocotte/learner.hpp>
#include <cocotte/scenes/scene.hpp>

#include "../headless/cli_runner.hpp"

namespace cocotte::scenes {
namespace {

// The table top is y = 0; a cube below it has fallen off the edge (at x = -1.2) and seats in
// the bin's notch, 0.8 m beyond it.
constexpr double kNotchX = -2.0;
enum class Regime { untouched, pushed_left, pushed_right, pushed_off };

Regime regime_of(double x_initial, double x_final, double y_final) {
    if (y_final < 0) return Regime::pushed_off;
    if (std::abs(x_final - x_initial) < 0.01) return Regime::untouched;
    return x_final < x_initial ? Regime::pushed_left : Regime::pushed_right;
}

std::unique_ptr<Scene> planar_arm(int points, int seed, double noise) {
    const SceneEntry* entry = find_scene("planar-arm");
    if (entry == nullptr) throw std::logic_error("planar-arm is not registered");
    auto scene = entry->create();
    scene->set_parameter("points", points);
    scene->set_parameter("seed", seed);
    scene->set_parameter("noise", noise);
    return scene;
}

std::string message_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return "";
}

TEST(PlanarArm, EveryRegimeHasAFairShareOf400Experiments) {
    const Dataset data = planar_arm(400, 1, 0)->generate();
    ASSERT_EQ(data.input_names,
              (std::vector<std::string>{"x_initial", "shoulder_start", "elbow_start",
                                        "shoulder_end", "elbow_end"}));
    ASSERT_EQ(data.output_names, (std::vector<std::string>{"x_object", "y_object"}));
    ASSERT_EQ(data.groups.size(), 1u);
    EXPECT_EQ(data.groups[0].outputs, (std::vector<std::size_t>{0, 1}));
    std::map<Regime, int> shares;
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i)
        ++shares[regime_of(data.inputs(i, 0), data.outputs(i, 0), data.outputs(i, 1))];
    std::cout << "planar-arm, 400 points, seed 1: untouched " << shares[Regime::untouched]
              << ", pushed left " << shares[Regime::pushed_left] << ", pushed right "
              << shares[Regime::pushed_right] << ", pushed off " << shares[Regime::pushed_off]
              << "\n";
    EXPECT_GE(shares[Regime::untouched], 80);
    EXPECT_GE(shares[Regime::pushed_left] + shares[Regime::pushed_right], 80);
    EXPECT_GE(shares[Regime::pushed_off], 40);
    // A fallen cube seats in the bin's notch, whatever hit it.
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
        if (data.outputs(i, 1) >= 0) continue;
        EXPECT_NEAR(data.outputs(i, 0), kNotchX, 0.01) << "experiment " << i;
    }
}

double distance_to_segment(const std::array<double, 2>& p, const std::array<double, 2>& a,
                           const std::array<double, 2>& b) {
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double along = std::clamp(
        ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / std::max(1e-12, dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(p[0] - a[0] - along * dx, p[1] - a[1] - along * dy);
}

// The link lies on the cube: one touches a corner of the other (within 3 cm).
bool resting_on_cube(const BodyPose& link, const ReplayFrame& frame) {
    constexpr double kTouch = 0.03;
    const auto touches = [&](const BodyPose& from, const BodyPose& onto) {
        for (const auto& corner : from.polygon)
            for (std::size_t k = 0; k < onto.polygon.size(); ++k)
                if (distance_to_segment(corner, onto.polygon[k],
                                        onto.polygon[(k + 1) % onto.polygon.size()]) < kTouch)
                    return true;
        return false;
    };
    for (const BodyPose& body : frame.bodies)
        if (body.label == "cube" && (touches(body, link) || touches(link, body))) return true;
    return false;
}

bool arm_rests_on_cube(const ReplayFrame& frame) {
    for (const BodyPose& body : frame.bodies)
        if ((body.label == "upper arm" || body.label == "forearm") && resting_on_cube(body, frame))
            return true;
    return false;
}

TEST(PlanarArm, AReplayGivesTheDatasetsResultAndShowsTheEndPose) {
    auto scene = planar_arm(12, 3, 0);
    const Dataset data = scene->generate();
    for (PointIndex i = 0; i < data.size(); ++i) {
        const Replay replay = scene->replay(data.input_row(i));
        EXPECT_EQ(replay.result, data.outputs(static_cast<Eigen::Index>(i), 0)) << i;
        ASSERT_EQ(replay.marks.size(), 2u);
        EXPECT_EQ(replay.marks[0].name, "x_initial");
        EXPECT_EQ(replay.marks[1].name, "x_object");
        EXPECT_EQ(replay.marks[1].x, replay.result);
        // The end pose is drawn faintly: both links, and the arm reaches it.
        ASSERT_EQ(replay.target_pose.size(), 2u);
        for (const BodyPose& target : replay.target_pose) {
            const auto moved =
                std::find_if(replay.frames.back().bodies.begin(), replay.frames.back().bodies.end(),
                             [&](const BodyPose& body) { return body.label == target.label; });
            ASSERT_NE(moved, replay.frames.back().bodies.end()) << target.label;
            // Box2D orders a polygon's corners its own way: each target corner has one near,
            // unless the arm came to rest on the cube (a motor's bounded torque cannot press
            // the cube through the table).
            if (arm_rests_on_cube(replay.frames.back())) continue;
            for (const auto& corner : target.polygon) {
                double nearest = 1e9;
                for (const auto& v : moved->polygon)
                    nearest = std::min(nearest, std::hypot(v[0] - corner[0], v[1] - corner[1]));
                EXPECT_LT(nearest, 0.01) << target.label << " in experiment " << i;
            }
        }
    }
    EXPECT_NE(message_of([&] {
                  scene->replay({0.1, 0.2});
              }).find("take 5 inputs"),
              std::string::npos);
}

TEST(PlanarArm, AStartPoseInsideTheCubesLayerIsRefusedByName) {
    auto scene = planar_arm(5, 1, 0);
    scene->set_parameter("shoulder_start_min", 0.2);
    const std::string message = message_of([&] { scene->generate(); });
    EXPECT_NE(message.find("the arm must start above the cube"), std::string::npos) << message;
    EXPECT_NE(message.find("shoulder_start_min"), std::string::npos) << message;
    scene->set_parameter("elbow_start_min", 2.0);
    scene->set_parameter("elbow_start_max", 2.0);
    EXPECT_NE(message_of([&] { scene->generate(); }).find("empty range for elbow_start"),
              std::string::npos);
}

TEST(PlanarArm, GenerateTwiceWritesByteIdenticalFiles) {
    using namespace cocotte::testing;
    ScratchDir scratch("planar-arm-twice");
    for (const char* run : {"first", "second"}) {
        const CliResult result = run_cli(
            "generate --scene planar-arm --points 400 --scene-seed 1 -o " + quote(scratch / run),
            scratch);
        ASSERT_EQ(result.exit_code, 0) << result.err;
    }
    for (const char* file : {"data.csv", "structure.txt"}) {
        const std::string first = read_text(scratch / (std::string("first/") + file));
        EXPECT_FALSE(first.empty()) << file;
        EXPECT_EQ(first, read_text(scratch / (std::string("second/") + file))) << file;
    }
}

// The first 200 of the 400 experiments keep the test to a few seconds. Both regimes are found
// as skills of their own, though the rough pushed regime's skill takes in many untouched
// points too (see the README's planar-arm note).
TEST(PlanarArmLearning, UntouchedAndPushedOffAreDistinctSkills) {
    const Dataset data = planar_arm(200, 1, 0.01)->generate();
    const Model model = learn(data, LearnOptions{});
    ASSERT_EQ(model.groups.size(), 1u);
    const GroupModel& group = model.groups[0];
    const Skill* untouched = nullptr;
    const Skill* pushed_off = nullptr;
    for (const Skill& skill : group.skills) {
        const DimensionModel& x = skill.models.at(0);
        const DimensionModel& y = skill.models.at(1);
        const std::vector<double> middle = {0.0, 0.0, 2.1, -0.1, 0.0};
        std::vector<double> moved = middle;
        moved[0] += 0.5;
        const double x_here = x.form.evaluate(middle.data());
        const double slope = (x.form.evaluate(moved.data()) - x_here) / 0.5;
        const double y_here = y.form.evaluate(middle.data());
        // Untouched: the cube stays where it was (x_object = x_initial) on the table.
        if (x.complexity == 2 && std::abs(slope - 1) < 0.05 && std::abs(x_here) < 0.03 &&
            std::abs(y_here - 0.265) < 0.02 && y.complexity == 1)
            untouched = &skill;
        // Pushed off: the cube seats in the bin's notch, wherever it started.
        if (x.complexity == 1 && std::abs(x_here - kNotchX) < 0.02 && y.complexity == 1 &&
            y_here < -1.0)
            if (pushed_off == nullptr || skill.points.size() > pushed_off->points.size())
                pushed_off = &skill;
    }
    ASSERT_NE(untouched, nullptr) << "no skill x_object = x_initial, y_object constant";
    ASSERT_NE(pushed_off, nullptr) << "no skill with the cube in the bin";
    EXPECT_NE(untouched, pushed_off);
    EXPECT_GE(untouched->points.size(), 15u);
    EXPECT_GE(pushed_off->points.size(), 20u);
}

}  // namespace
}  // namespace cocotte::scenes
