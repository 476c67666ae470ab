// pusher-table replays: the same experiment as the dataset's, inputs in the dataset's order.
#include <gtest/gtest.h>

#include <stdexcept>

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

TEST(PusherTableReplay, RefusesInputsItCannotRun) {
    auto scene = find_scene("pusher-table")->create();
    EXPECT_THROW(scene->replay({1.5, 5.8}), std::invalid_argument);
    EXPECT_THROW(scene->replay({5.5, 5.8, 3.0}), std::invalid_argument);  // cube off the table
}

}  // namespace
}  // namespace cocotte::scenes
