// COCOTTE on pusher-table (300 points, default options) finds the thought experiment's three
// skills, each a line in the one input that matters, and predicts an independent 2000-point
// set of another seed with at most 2% of its points outside their precision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <cocotte/learner.hpp>
#include <cocotte/scenes/pusher_experiment.hpp>
#include <cocotte/scenes/scene.hpp>

namespace cocotte::scenes {
namespace {

Dataset pusher_table(int points, int seed) {
    auto scene = find_scene("pusher-table")->create();
    scene->set_parameter("points", points);
    scene->set_parameter("seed", seed);
    return scene->generate();
}

// The one input a skill's function depends on, or "" when it is not a line in one input.
std::string sole_input(const Skill& skill, const Model& model) {
    const DimensionModel& x_object = skill.models.at(0);
    if (x_object.complexity != 2) return "";
    const std::string family = x_object.form.family.describe(model.input_names);
    for (const std::string& input : model.input_names) {
        if (family == "degree 1 in " + input) return input;
    }
    return "";
}

TEST(PusherTableLearning, FindsThreeSkillsAndPredictsAnotherSeedWithin2Percent) {
    const Dataset training = pusher_table(300, 1);
    const Model model = learn(training, LearnOptions{});
    ASSERT_EQ(model.groups.size(), 1u);
    const GroupModel& group = model.groups[0];
    ASSERT_EQ(group.skills.size(), 3u);

    // Untouched: x_object = x_initial; pushed: x_actuator + const; fallen: x_edge + const.
    std::vector<std::string> inputs;
    for (const Skill& skill : group.skills) inputs.push_back(sole_input(skill, model));
    std::sort(inputs.begin(), inputs.end());
    EXPECT_EQ(inputs, (std::vector<std::string>{"x_actuator", "x_edge", "x_initial"}));
    for (const Skill& skill : group.skills) {
        EXPECT_GE(skill.points.size(), 60u) << "each regime holds about a third of the points";
        // Each line has slope 1: the cube ends where the cube, the pusher or the edge was.
        const Form& form = skill.models.at(0).form;
        ASSERT_EQ(form.family.inputs.size(), 1u);
        const auto dimension = static_cast<std::size_t>(form.family.inputs[0]);
        std::vector<double> at = {1.5, 5.8, 3.0};
        const double before = form.evaluate(at.data());
        at[dimension] += 0.1;
        EXPECT_NEAR((form.evaluate(at.data()) - before) / 0.1, 1.0, 0.05)
            << sole_input(skill, model);
    }

    const Dataset test = pusher_table(2000, 2);
    const Prediction prediction = model.predict(test.inputs);
    int outside = 0;
    for (Eigen::Index i = 0; i < test.outputs.rows(); ++i) {
        if (std::abs(prediction.outputs(i, 0) - test.outputs(i, 0)) > test.precisions(i, 0)) {
            ++outside;
        }
    }
    const double rate = outside / 2000.0;
    std::cout << "pusher-table: " << outside << " of 2000 test points outside precision ("
              << 100 * rate << "%)\n";
    EXPECT_LE(rate, 0.02);
}

}  // namespace
}  // namespace cocotte::scenes
