// pusher-table replays: the same experiment as the dataset's, inputs in the dataset's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <cocotte/scenes/pusher_experiment.hpp>
#include <cocotte/scenes/scene.hpp>

namespace cocotte::scenes {
namespace {

TEST(PusherTableReplay, GivesTheDatasetsResultForItsInputs) {
    auto scene = find_scene("pusher-table")->create();
    ASSERT_TRUE(scene->can_replay());
    scene->set_parameter("points", 5);
    scene->set_parameter("noise", 0);
    const Dataset data = scene->generate();
    ASSERT_EQ(data.input_names, (std::vector<std::string>{"x_initial", "x_edge", "x_actuator"}));
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
        const Replay replay =
            scene->replay({data.inputs(i, 0), data.inputs(i, 1), data.inputs(i, 2)});
        EXPECT_EQ(replay.result, data.outputs(i, 0));
        EXPECT_EQ(data.precisions(i, 0), pusher::kSimulationSpread);
        ASSERT_FALSE(replay.frames.empty());
        const ReplayFrame& last = replay.frames.back();
        EXPECT_NEAR(last.time, (replay.frames.size() - 1) * pusher::kTimeStep, 1e-9);
    }
}

// The ruler's marks are the experiment's own inputs and its result, so a viewer reads the
// numbers the data view plots.
TEST(PusherTableReplay, MarksTheInputsAndTheFinalPosition) {
    auto scene = find_scene("pusher-table")->create();
    const Replay replay = scene->replay({1.45, 5.75, 3.2});
    ASSERT_EQ(replay.marks.size(), 4u);
    const std::vector<std::pair<std::string, double>> expected = {
        {"x_initial", 1.45}, {"x_edge", 5.75}, {"x_actuator", 3.2}, {"x_object", replay.result}};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(replay.marks[i].name, expected[i].first);
        EXPECT_DOUBLE_EQ(replay.marks[i].x, expected[i].second) << expected[i].first;
    }
    // Pushed along: the cube came to rest past where the pusher stopped, and the mark says so.
    EXPECT_GT(replay.marks[3].x, 3.2 + 0.5);
    // The mark is where the cube is drawn at the end, not a number beside the picture.
    double left = 1e9, right = -1e9;
    for (const BodyPose& body : replay.frames.back().bodies) {
        if (body.label != "cube") continue;
        for (const auto& corner : body.polygon) {
            left = std::min(left, corner[0]);
            right = std::max(right, corner[0]);
        }
    }
    EXPECT_NEAR((left + right) / 2, replay.marks[3].x, 0.01);
}

TEST(PusherTableReplay, RefusesInputsItCannotRun) {
    auto scene = find_scene("pusher-table")->create();
    EXPECT_THROW(scene->replay({1.5, 5.8}), std::invalid_argument);
    EXPECT_THROW(scene->replay({5.5, 5.8, 3.0}), std::invalid_argument);  // cube off the table
}

}  // namespace
}  // namespace cocotte::scenes
