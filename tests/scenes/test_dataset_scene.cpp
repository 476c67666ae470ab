// An imported CSV + structure pair as a scene: all rows or the first N, optional added noise.
#include <gtest/gtest.h>

#include <string>

#include <cocotte/io.hpp>
#include <cocotte/scenes/scene.hpp>

#include "../support/datasets.hpp"

namespace cocotte::scenes {
namespace {

const std::string kStep = test_support::asset("examples/step/");

TEST(DatasetScene, GivesTheFileOrItsFirstRows) {
    auto scene = open_dataset_scene(kStep + "data.csv", kStep + "structure.txt");
    EXPECT_FALSE(scene->can_replay());
    const Dataset file = read_dataset(kStep + "data.csv", kStep + "structure.txt");
    const Dataset all = scene->generate();  // points = 0: all rows
    EXPECT_EQ(format_csv(all), format_csv(file));
    scene->set_parameter("points", 10);
    EXPECT_EQ(format_csv(scene->generate()), format_csv(file.head(10)));
    EXPECT_THROW(scene->set_parameter("points", 41), std::invalid_argument);  // 40 rows
}

TEST(DatasetScene, NoiseIsAddedToOutputsAndPrecisionsDeterministically) {
    auto scene = open_dataset_scene(kStep + "data.csv", kStep + "structure.txt");
    scene->set_parameter("noise", 0.1);
    const Dataset noisy = scene->generate();
    const Dataset file = read_dataset(kStep + "data.csv", kStep + "structure.txt");
    EXPECT_EQ(noisy.inputs, file.inputs);
    EXPECT_NE(noisy.outputs, file.outputs);
    EXPECT_LE((noisy.outputs - file.outputs).cwiseAbs().maxCoeff(), 0.1);
    EXPECT_NEAR(noisy.precisions(0, 0), file.precisions(0, 0) + 0.1, 1e-12);
    EXPECT_EQ(format_csv(noisy), format_csv(scene->generate()));
    EXPECT_THROW(scene->set_parameter("noise", -1), std::invalid_argument);
}

TEST(DatasetScene, AMissingFileIsAnInputError) {
    EXPECT_THROW(open_dataset_scene(kStep + "missing.csv", kStep + "structure.txt"), InputError);
}

}  // namespace
}  // namespace cocotte::scenes
