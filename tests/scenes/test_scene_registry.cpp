// The registry and the parameter contract every scene shares: points, seed and noise exist,
// set_parameter refuses unknown names and values out of range, naming the parameter.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tuple>

#include <cocotte/scenes/scene.hpp>

namespace cocotte::scenes {
namespace {

std::string message_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return "";
}

TEST(SceneRegistry, ListsTheBuiltInScenesSortedByCategoryThenName) {
    const auto& entries = scene_registry();
    std::vector<std::string> names;
    for (const auto& entry : entries) names.push_back(entry.name);
    for (const char* name : {"planar-arm", "pusher-table", "pusher-table-1d", "step"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    }
    EXPECT_TRUE(std::is_sorted(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
        return std::tie(a.category, a.name) < std::tie(b.category, b.name);
    }));
    ASSERT_NE(find_scene("step"), nullptr);
    EXPECT_EQ(find_scene("step")->category, "Paper figures");
    EXPECT_EQ(find_scene("pusher-table")->category, "Thought experiments");
    EXPECT_EQ(find_scene("planar-arm")->category, "Robot experiments");
    EXPECT_EQ(find_scene("no-such-scene"), nullptr);
}

TEST(SceneRegistry, RefusesASecondSceneOfTheSameName) {
    const std::size_t before = scene_registry().size();
    EXPECT_FALSE(register_scene({"Elsewhere", "step", "a duplicate", nullptr}));
    EXPECT_EQ(scene_registry().size(), before);
}

TEST(SceneParameters, EverySceneHasPointsSeedAndNoiseWithTheirDefaults) {
    for (const auto& entry : scene_registry()) {
        const auto parameters = entry.create()->parameters();
        const auto value_of = [&](const std::string& name) {
            const auto found = std::find_if(parameters.begin(), parameters.end(),
                                            [&](const Parameter& p) { return p.name == name; });
            EXPECT_NE(found, parameters.end()) << entry.name << " lacks " << name;
            return found == parameters.end() ? -1.0 : found->value;
        };
        EXPECT_EQ(value_of("points"), 300) << entry.name;
        EXPECT_EQ(value_of("seed"), 1) << entry.name;
        EXPECT_GT(value_of("noise"), 0) << entry.name;
        for (const Parameter& p : parameters) {
            EXPECT_LE(p.min, p.value) << entry.name << " " << p.name;
            EXPECT_LE(p.value, p.max) << entry.name << " " << p.name;
        }
    }
}

TEST(SceneParameters, SetParameterNamesTheParameterAndItsRange) {
    auto scene = find_scene("pusher-table")->create();
    EXPECT_EQ(message_of([&] { scene->set_parameter("points", -5); }),
              "parameter 'points' must be a whole number from 1 to 1000000, got -5");
    EXPECT_EQ(message_of([&] { scene->set_parameter("points", 2.5); }),
              "parameter 'points' must be a whole number from 1 to 1000000, got 2.5");
    EXPECT_EQ(message_of([&] { scene->set_parameter("noise", -0.01); }),
              "parameter 'noise' must be a number from 0 to 0.5, got -0.01");
    const std::string unknown = message_of([&] { scene->set_parameter("colour", 1); });
    EXPECT_NE(unknown.find("unknown parameter 'colour'"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("x_actuator_max"), std::string::npos) << unknown;
    scene->set_parameter("points", 12);
    scene->set_parameter("x_edge_max", 5.85);
    const auto parameters = scene->parameters();
    const auto x_edge_max = std::find_if(parameters.begin(), parameters.end(),
                                         [](const Parameter& p) { return p.name == "x_edge_max"; });
    ASSERT_NE(x_edge_max, parameters.end());
    EXPECT_EQ(x_edge_max->value, 5.85);
    EXPECT_EQ(scene->generate().size(), 12u);
}

TEST(SceneParameters, AnEmptyRangeIsRefusedWhenGenerating) {
    auto scene = find_scene("pusher-table")->create();
    scene->set_parameter("x_actuator_min", 3);
    scene->set_parameter("x_actuator_max", 3);
    EXPECT_EQ(
        message_of([&] { scene->generate(); }),
        "empty range for x_actuator: x_actuator_min (3) must be less than x_actuator_max (3)");
    auto step = find_scene("step")->create();
    step->set_parameter("x_min", 2);
    EXPECT_NE(message_of([&] { step->generate(); }).find("empty range for x"), std::string::npos);
}

TEST(SceneParameters, TheCubeMustStartOnTheTable) {
    auto scene = find_scene("pusher-table")->create();
    scene->set_parameter("x_initial_max", 5.5);
    const std::string message = message_of([&] { scene->generate(); });
    EXPECT_NE(message.find("the cube must start wholly on the table"), std::string::npos)
        << message;
}

}  // namespace
}  // namespace cocotte::scenes
