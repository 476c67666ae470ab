// The skills in words (cocotte/run/skills.hpp): points, formulas, domains from the skills' own
// points, the order, families in plain words, and the digest names stick to.
#include <gtest/gtest.h>

#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/skills.hpp>

#include "../support/datasets.hpp"

namespace cocotte::run {
namespace {

// Seven points: a = 0..6, b alternating 0 and 10 (so every three neighbours span all of b).
Dataset hand_made_data() {
    Dataset data;
    data.input_names = {"a", "b"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(7, 2);
    data.outputs.resize(7, 1);
    data.precisions = Eigen::MatrixXd::Constant(7, 1, 0.1);
    for (int p = 0; p < 7; ++p) {
        data.inputs(p, 0) = p;
        data.inputs(p, 1) = p % 2 == 0 ? 0.0 : 10.0;
        data.outputs(p, 0) = p <= 2 ? 2.0 * p : p == 3 ? 0.5 : 1.0;
    }
    return data;
}

DimensionModel constant_model(double value) {
    DimensionModel model;
    model.form = Form::constant(value);
    model.complexity = 1;
    return model;
}

// y = 2a, as the learner would store it: Chebyshev basis over a in [0, 2].
DimensionModel line_in_a() {
    DimensionModel model;
    model.form.family = Family{1, {0}};
    model.form.center = {1.0};
    model.form.half_range = {1.0};
    model.form.exponents = exponent_tuples(1, 1);
    model.form.coefficients = {2.0, 2.0};
    model.complexity = 2;
    return model;
}

// Skills 3 (point 3 alone), 5 (points 0..2, y = 2a) and 7 (points 4..6, y = 1), stored by id.
Model hand_made_model(const Dataset& data) {
    Model model;
    model.input_names = data.input_names;
    model.output_names = data.output_names;
    model.training_points = data.size();
    GroupModel group;
    group.outputs = {0};
    group.skills = {Skill{3, {3}, {constant_model(0.5)}}, Skill{5, {0, 1, 2}, {line_in_a()}},
                    Skill{7, {4, 5, 6}, {constant_model(1.0)}}};
    model.groups = {group};
    return model;
}

TEST(SkillsTable, HandMadeModelByPointsThenIdWithDomainsFromPoints) {
    const Dataset data = hand_made_data();
    const SkillsTable table = describe_skills(hand_made_model(data), data, 0);
    EXPECT_TRUE(table.final);
    EXPECT_EQ(table.outputs, std::vector<std::string>{"y"});
    ASSERT_EQ(table.skills.size(), 3u);
    // 5 and 7 both hold 3 points: the smaller id first; the singleton last.
    EXPECT_EQ(table.skills[0].id, 5u);
    EXPECT_EQ(table.skills[1].id, 7u);
    EXPECT_EQ(table.skills[2].id, 3u);
    EXPECT_EQ(table.skills[0].points, 3u);
    EXPECT_EQ(table.skills[2].points, 1u);

    const SkillDescription& line = table.skills[0];
    ASSERT_EQ(line.formulas.size(), 1u);
    EXPECT_EQ(line.formulas[0].output, "y");
    EXPECT_EQ(line.formulas[0].formula, "2*a");
    EXPECT_EQ(line.formulas[0].words, "straight line in a");
    EXPECT_EQ(line.formulas[0].family, "degree 1 in a");
    EXPECT_EQ(line.formulas[0].complexity, 2);
    // a: the model depends on it (and 0..2 is a third of 0..6); b: 0 and 10, all of its range.
    ASSERT_EQ(line.domain.size(), 1u);
    EXPECT_EQ(line.domain[0].input, 0u);
    EXPECT_EQ(line.domain[0].min, 0.0);
    EXPECT_EQ(line.domain[0].max, 2.0);
    EXPECT_EQ(line.domain_words, "a in [0, 2]");

    // A constant's domain is where its points are: a in [4, 6], b spanned.
    EXPECT_EQ(table.skills[1].formulas[0].formula, "1");
    EXPECT_EQ(table.skills[1].formulas[0].words, "constant");
    EXPECT_EQ(table.skills[1].domain_words, "a in [4, 6]");
    // One point: values, not intervals, on every input it narrows.
    EXPECT_EQ(table.skills[2].domain_words, "a = 3, b = 10");
}

TEST(SkillsTable, NamesLimitAndUnknownGroup) {
    const Dataset data = hand_made_data();
    const Model model = hand_made_model(data);
    const SkillNames names = {{7, "flat"}, {42, "not a skill here"}};
    const SkillsTable table = describe_skills(model, data, 0, &names, 2);
    ASSERT_EQ(table.skills.size(), 2u);
    EXPECT_EQ(table.left_out, 1u);
    EXPECT_EQ(table.skills[0].name, "");
    EXPECT_EQ(table.skills[1].name, "flat");
    EXPECT_THROW(describe_skills(model, data, 1), std::invalid_argument);
}

TEST(SkillsTable, StepSetsListGrownSetsAndCountSingletons) {
    const Dataset data = hand_made_data();
    TimelineGroupState state;
    auto everywhere = std::make_shared<const std::vector<DimensionModel>>(
        std::vector<DimensionModel>{constant_model(1.0)});
    state.sets[20] = TimelineSet{20, {0, 1, 2, 3, 4, 5}, everywhere};
    state.sets[6] = TimelineSet{6, {6}, everywhere};
    state.grouped = {20};
    const SkillsTable table = describe_sets(state, data, 0);
    EXPECT_FALSE(table.final);
    ASSERT_EQ(table.skills.size(), 1u);
    EXPECT_EQ(table.singletons, 1u);
    EXPECT_EQ(table.skills[0].id, 20u);
    // a 0..5 of 0..6 is 83% of its range: the set lives in part of it.
    EXPECT_EQ(table.skills[0].domain_words, "a in [0, 5]");

    state.sets.erase(6);
    state.sets[20].points = {0, 1, 2, 3, 4, 5, 6};
    EXPECT_EQ(describe_sets(state, data, 0).skills[0].domain_words, kWholeDomain);
}

TEST(SkillsTable, StepExampleHasTwoConstantsSplitAtTheStep) {
    // The step example (Fig. 4): y about 0.2 for x < 0.5, about 1 above; 20 points each, x
    // from 0.0125 by 0.025. Each constant is the midrange of its side's values (its Chebyshev
    // fit): 0.19976 and 1.00085.
    LearnedRun learned = learn_run(
        FileSource{test_support::step_data_file(), test_support::step_structure_file(), {}, {}},
        LearnOptions{}, nullptr, TraceRecording::skip);
    const SkillsTable table = describe_skills(*learned.model, learned.data, 0);
    ASSERT_EQ(table.skills.size(), 2u);
    EXPECT_EQ(table.skills[0].points, 20u);
    EXPECT_EQ(table.skills[1].points, 20u);
    EXPECT_LT(table.skills[0].id, table.skills[1].id);
    EXPECT_EQ(table.skills[0].formulas[0].formula, "0.2");
    EXPECT_EQ(table.skills[1].formulas[0].formula, "1");
    EXPECT_EQ(table.skills[0].formulas[0].words, "constant");
    EXPECT_DOUBLE_EQ(table.skills[0].domain.at(0).min, 0.0125);
    EXPECT_DOUBLE_EQ(table.skills[0].domain.at(0).max, 0.4875);
    EXPECT_DOUBLE_EQ(table.skills[1].domain.at(0).min, 0.5125);
    EXPECT_DOUBLE_EQ(table.skills[1].domain.at(0).max, 0.9875);
    EXPECT_EQ(table.skills[0].domain_words, "x in [0.0125, 0.487]");
    EXPECT_EQ(table.skills[1].domain_words, "x in [0.512, 0.988]");
}

TEST(SkillsWords, FamiliesInPlainWords) {
    const std::vector<std::string> names = {"x_actuator", "q1_4", "c"};
    EXPECT_EQ(family_in_words(Family{0, {}}, names), "constant");
    EXPECT_EQ(family_in_words(Family{2, {}}, names), "constant");
    EXPECT_EQ(family_in_words(Family{1, {0}}, names), "straight line in x_actuator");
    EXPECT_EQ(family_in_words(Family{2, {1}}, names), "curve of degree 2 in q1_4");
    EXPECT_EQ(family_in_words(Family{1, {0, 1}}, names), "flat plane in x_actuator and q1_4");
    EXPECT_EQ(family_in_words(Family{1, {0, 1, 2}}, names),
              "linear function of x_actuator, q1_4 and c");
    EXPECT_EQ(family_in_words(Family{3, {0, 2}}, names),
              "polynomial of degree 3 in x_actuator and c");
    EXPECT_EQ(family_in_words(Family{1, {5}}, names), "straight line in x5");
}

TEST(SkillsWords, NumbersAndLists) {
    EXPECT_EQ(format_3_digits(0.031234), "0.0312");
    EXPECT_EQ(format_3_digits(12.54), "12.5");
    EXPECT_EQ(format_3_digits(12345.0), "1.23e+04");
    EXPECT_EQ(join_in_words({}), "");
    EXPECT_EQ(join_in_words({"a"}), "a");
    EXPECT_EQ(join_in_words({"a", "b"}), "a and b");
    EXPECT_EQ(join_in_words({"a", "b", "c"}), "a, b and c");
}

TEST(SkillsWords, DigestFollowsThePointsAndTheirValues) {
    Dataset data = hand_made_data();
    const std::string digest = points_digest(data, {0, 1, 2});
    EXPECT_EQ(digest.size(), 16u);
    EXPECT_EQ(points_digest(data, {0, 1, 2}), digest);
    EXPECT_NE(points_digest(data, {0, 1}), digest);
    EXPECT_NE(points_digest(data, {0, 1, 3}), digest);
    data.outputs(1, 0) += 1e-9;
    EXPECT_NE(points_digest(data, {0, 1, 2}), digest);
}

}  // namespace
}  // namespace cocotte::run
