// Experiments at chosen inputs (Scene::input_ranges, run_experiments), what active exploration
// asks a scene for: the same results as generate() at the same inputs, the noise seeded, and
// inputs outside the ranges refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/scenes/scene.hpp>

namespace cocotte::scenes {
namespace {

TEST(ChosenExperiments, EveryExplorableSceneGivesGeneratesResultsAtItsInputs) {
    int explorable = 0;
    for (const SceneEntry& entry : scene_registry()) {
        SCOPED_TRACE(entry.name);
        auto scene = entry.create();
        if (scene->input_ranges().empty()) continue;
        ++explorable;
        scene->set_parameter("points", 40);
        scene->set_parameter("noise", 0);
        const Dataset generated = scene->generate();
        const std::vector<InputRange> ranges = scene->input_ranges();
        ASSERT_EQ(ranges.size(), generated.input_names.size());
        for (std::size_t j = 0; j < ranges.size(); ++j) {
            EXPECT_EQ(ranges[j].name, generated.input_names[j]);
            EXPECT_LT(ranges[j].min, ranges[j].max);
        }
        const Dataset ran = scene->run_experiments(generated.inputs, 5);
        EXPECT_EQ(format_csv(ran), format_csv(generated));
    }
    EXPECT_GE(explorable, 4);  // pusher-table, pusher-table-1d, step, planar-arm
}

TEST(ChosenExperiments, NoiseIsSeededAndInputsOutsideTheRangesAreRefused) {
    auto scene = find_scene("pusher-table")->create();
    scene->set_parameter("points", 20);
    const Dataset generated = scene->generate();
    const std::string first = format_csv(scene->run_experiments(generated.inputs, 3));
    EXPECT_EQ(first, format_csv(scene->run_experiments(generated.inputs, 3)));
    EXPECT_NE(first, format_csv(scene->run_experiments(generated.inputs, 4)));

    Eigen::MatrixXd outside = generated.inputs.topRows(2);
    outside(1, 2) = 9.5;  // x_actuator's range ends at 9
    try {
        (void)scene->run_experiments(outside, 1);
        FAIL() << "an input outside its range was run";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("experiment 2: x_actuator = 9.5 is outside"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_THROW((void)scene->run_experiments(Eigen::MatrixXd::Zero(1, 2), 1),
                 std::invalid_argument);
}

}  // namespace
}  // namespace cocotte::scenes
