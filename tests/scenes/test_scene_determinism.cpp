// Every scene is deterministic: the same parameters and seed give byte-identical CSV text,
// and another seed gives other data.
#include <gtest/gtest.h>

#include <string>

#include <cocotte/io.hpp>
#include <cocotte/scenes/scene.hpp>

namespace cocotte::scenes {
namespace {

std::string csv_of(const std::string& scene_name, double seed) {
    auto scene = find_scene(scene_name)->create();
    scene->set_parameter("points", 60);
    scene->set_parameter("seed", seed);
    return format_csv(scene->generate());
}

TEST(SceneDeterminism, SameSeedGivesByteIdenticalCsvAndAnotherSeedDiffers) {
    ASSERT_FALSE(scene_registry().empty());
    for (const SceneEntry& entry : scene_registry()) {
        SCOPED_TRACE(entry.name);
        const std::string first = csv_of(entry.name, 7);
        EXPECT_EQ(first, csv_of(entry.name, 7));
        EXPECT_NE(first, csv_of(entry.name, 8));
    }
}

TEST(SceneDeterminism, ASceneObjectGivesTheSameDataEveryTime) {
    auto scene = find_scene("pusher-table")->create();
    scene->set_parameter("points", 40);
    const std::string first = format_csv(scene->generate());
    EXPECT_EQ(first, format_csv(scene->generate()));
}

// The seed's numbers reach the data through an explicit mapping (the top 53 bits of the first
// std::mt19937_64 draw for seed 1), so this value is the same with any standard library; a
// change here changes every dataset a seed names.
TEST(SceneDeterminism, StepSceneFirstInputIsPinned) {
    auto scene = find_scene("step")->create();
    scene->set_parameter("points", 1);
    const Dataset data = scene->generate();
    EXPECT_EQ(data.inputs(0, 0), 0.13387664401253263);
    EXPECT_EQ(data.precisions(0, 0), 0.05);
}

}  // namespace
}  // namespace cocotte::scenes
