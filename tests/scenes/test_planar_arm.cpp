// planar-arm: the three regimes appear in fair shares, a replay gives the dataset's result and
// shows the end pose, bad settings and a bad start pose are refused by name, experiments run at
// chosen inputs (`cocotte explore`), the CLI's files are byte-identical per seed, and COCOTTE
// finds the untouched, the pushed-left and the pushed-off regimes as distinct skills.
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

TEST(PlanarArm, AStartPoseOverTheCubesIsRefusedByName) {
    auto scene = planar_arm(5, 1, 0);
    // Nearly straight down, the arm's tip would start inside the cubes at the right of the range.
    scene->set_parameter("shoulder_start_min", 0.1);
    const std::string message = message_of([&] { scene->generate(); });
    EXPECT_NE(message.find("the arm must start clear of the cube"), std::string::npos) << message;
    EXPECT_NE(message.find("shoulder_start_min"), std::string::npos) << message;
    EXPECT_NE(message_of([&] { (void)scene->input_ranges(); }).find("start clear of the cube"),
              std::string::npos);
    // So is a replay that puts the cube under the arm's start.
    EXPECT_NE(message_of([&] {
                  (void)planar_arm(5, 1, 0)->replay({0.8, 0.25, 0.0, 0.0, 0.0});
              }).find("start clear of the cube"),
              std::string::npos);
    scene->set_parameter("elbow_start_min", 2.0);
    scene->set_parameter("elbow_start_max", 2.0);
    EXPECT_NE(message_of([&] { scene->generate(); }).find("empty range for elbow_start"),
              std::string::npos);
    // A value outside a setting's own range is refused as it is set, naming both.
    const std::string outside =
        message_of([&] { planar_arm(5, 1, 0)->set_parameter("shoulder_end_min", 4.0); });
    EXPECT_NE(outside.find("shoulder_end_min"), std::string::npos) << outside;
    EXPECT_NE(outside.find("3.2"), std::string::npos) << outside;
}

TEST(PlanarArm, RunsExperimentsAtChosenInputsForExploration) {
    auto scene = planar_arm(30, 2, 0);
    const std::vector<InputRange> ranges = scene->input_ranges();
    ASSERT_EQ(ranges.size(), 5u);
    EXPECT_EQ(ranges[0].name, "x_initial");
    EXPECT_EQ(ranges[0].min, -0.75);
    EXPECT_EQ(ranges[0].max, 0.45);
    EXPECT_EQ(ranges[3].name, "shoulder_end");
    EXPECT_EQ(ranges[3].min, -0.35);
    EXPECT_EQ(ranges[3].max, 0.3);
    const Dataset generated = scene->generate();
    const Dataset ran = scene->run_experiments(generated.inputs, 9);
    EXPECT_EQ(ran.input_names, generated.input_names);
    EXPECT_EQ(ran.outputs, generated.outputs);  // no noise: the very same experiments
    EXPECT_EQ(ran.precisions, generated.precisions);

    Eigen::MatrixXd outside = generated.inputs.topRows(3);
    outside(2, 3) = 0.5;  // shoulder_end's range ends at 0.3
    const std::string message = message_of([&] { (void)scene->run_experiments(outside, 1); });
    EXPECT_NE(message.find("experiment 3: shoulder_end = 0.5 is outside"), std::string::npos)
        << message;
}

TEST(PlanarArm, ExploreRunsOnTheScene) {
    using namespace cocotte::testing;
    ScratchDir scratch("planar-arm-explore");
    const CliResult result = run_cli(
        "explore --scene planar-arm --budget 30 --start 20 --batch 10 --test-points 50 "
        "--strategy frontier -o " +
            quote(scratch / "out"),
        scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const std::string curve = read_text(scratch / "out/curve.csv");
    EXPECT_NE(curve.find("\nfrontier,1,30,"), std::string::npos) << curve;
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

// The run: 400 experiments, seed 1, the default learner. COCOTTE finds one skill per
// regime, each with the formula the physics gives it, and the same model bytes on a rerun.
TEST(PlanarArmLearning, UntouchedPushedAndPushedOffAreDistinctSkills) {
    const Dataset data = planar_arm(400, 1, 0.01)->generate();
    const Model model = learn(data, LearnOptions{});
    ASSERT_EQ(model.groups.size(), 1u);
    const GroupModel& group = model.groups[0];
    const Skill* untouched = nullptr;
    const Skill* pushed = nullptr;
    const Skill* pushed_off = nullptr;
    // x_initial, shoulder_start, elbow_start, shoulder_end, elbow_end
    const std::vector<double> middle = {0.0, 0.275, 0.0, 0.0, 0.0};
    const auto slope = [&](const DimensionModel& dimension, std::size_t input) {
        std::vector<double> moved = middle;
        moved[input] += 0.1;
        return (dimension.form.evaluate(moved.data()) - dimension.form.evaluate(middle.data())) /
               0.1;
    };
    for (const Skill& skill : group.skills) {
        const DimensionModel& x = skill.models.at(0);
        const DimensionModel& y = skill.models.at(1);
        const double x_here = x.form.evaluate(middle.data());
        const double y_here = y.form.evaluate(middle.data());
        if (y.complexity != 1) continue;
        // Untouched: the cube stays where it was (x_object = x_initial) on the table.
        if (x.complexity == 2 && std::abs(slope(x, 0) - 1) < 0.05 && std::abs(x_here) < 0.03 &&
            std::abs(y_here - 0.265) < 0.02)
            untouched = &skill;
        // Pushed left: the cube ends against the arm's end pose, a plane in the end angles
        // (the tip's x, 4.1 m * shoulder_end + 2.1 m * elbow_end, less the half cube).
        if (x.complexity == 3 && std::abs(slope(x, 3) - 4.0) < 0.3 &&
            std::abs(slope(x, 4) - 2.0) < 0.3 && std::abs(y_here - 0.27) < 0.03)
            pushed = &skill;
        // Pushed off: the cube seats in the bin's notch, wherever it started.
        if (x.complexity == 1 && std::abs(x_here - kNotchX) < 0.02 && y_here < -1.0)
            pushed_off = &skill;
    }
    ASSERT_NE(untouched, nullptr) << "no skill x_object = x_initial, y_object constant";
    ASSERT_NE(pushed, nullptr) << "no skill x_object a plane in shoulder_end and elbow_end";
    ASSERT_NE(pushed_off, nullptr) << "no skill with the cube in the bin";
    EXPECT_GE(untouched->points.size(), 150u);
    EXPECT_GE(pushed->points.size(), 140u);
    EXPECT_GE(pushed_off->points.size(), 60u);
    EXPECT_EQ(group.skills.size(), 3u);
}

// `cocotte generate` then `cocotte learn`, twice: the same data and model files, byte for byte.
TEST(PlanarArmLearning, GenerateAndLearnTwiceWriteByteIdenticalFiles) {
    using namespace cocotte::testing;
    ScratchDir scratch("planar-arm-learn-twice");
    for (const char* run : {"first", "second"}) {
        const std::filesystem::path dir = scratch / run;
        const CliResult generated = run_cli(
            "generate --scene planar-arm --points 400 --scene-seed 1 -o " + quote(dir), scratch);
        ASSERT_EQ(generated.exit_code, 0) << generated.err;
        const CliResult learned =
            run_cli("learn --data " + quote(dir / "data.csv") + " --structure " +
                        quote(dir / "structure.txt") + " -o " + quote(dir / "model.json"),
                    scratch);
        ASSERT_EQ(learned.exit_code, 0) << learned.err;
        EXPECT_NE(learned.out.find("3 skills from 400 points"), std::string::npos) << learned.out;
    }
    const std::string first = read_text(scratch / "first/model.json");
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first, read_text(scratch / "second/model.json"));
}

}  // namespace
}  // namespace cocotte::scenes
