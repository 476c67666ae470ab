// The model file and number formatting against hand-written expected values: numbers that need
// 17 significant digits survive exactly, and every field of a hand-built model is literal.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include <cocotte/io.hpp>
#include <cocotte/model_file.hpp>

namespace cocotte {
namespace {

using nlohmann::json;

// Each needs all 17 significant digits (or the full exponent range) to read back exactly.
constexpr double kSeventeenDigits = 0.30000000000000004;  // 0.1 + 0.2
constexpr double kOneUlpAboveOne = 1.0000000000000002;
constexpr double kSmallest = 4.9406564584124654e-324;
constexpr double kLargest = 1.7976931348623157e308;
constexpr double kMaxError = 0.12345678901234568;

DimensionModel line_model(std::vector<double> coefficients, double max_error,
                          std::vector<PointIndex> active) {
    DimensionModel model;
    model.form.family = Family{1, {0}};
    model.form.center = {0.5};
    model.form.half_range = {0.25};
    model.form.exponents = {{0}, {1}};
    model.form.coefficients = std::move(coefficients);
    model.complexity = 2;
    model.max_error = max_error;
    model.active = std::move(active);
    return model;
}

// One input x, outputs y and z in one group, one skill (id 7) over the three training points:
// y = 3 + 0.5 T1(z) = 2 + 2x, z with coefficients that need every digit.
Model hand_model() {
    Model model;
    model.input_names = {"x"};
    model.output_names = {"y", "z"};
    model.training_points = 3;
    model.options = "by hand";
    GroupModel group;
    group.outputs = {0, 1};
    Skill skill;
    skill.id = 7;
    skill.points = {0, 1, 2};
    skill.models = {line_model({3.0, 0.5}, kMaxError, {0, 2}),
                    line_model({kSeventeenDigits, kOneUlpAboveOne}, 0.0, {1})};
    group.skills = {skill};
    group.classifier = Classifier::train(Eigen::MatrixXd::Zero(1, 1), {7}, ForestOptions{}, 1);
    model.groups = {group};
    return model;
}

TEST(RuleModelFile, EveryFieldOfAHandBuiltModelIsWrittenLiterally) {
    const std::string text = model_to_json(hand_model());
    const json document = json::parse(text);
    EXPECT_EQ(document.at("format"), "cocotte-model");
    EXPECT_EQ(document.at("version"), 3);
    EXPECT_EQ(document.at("inputs"), json::array({"x"}));
    EXPECT_EQ(document.at("outputs"), json::array({"y", "z"}));
    EXPECT_EQ(document.at("training_points"), 3);
    EXPECT_EQ(document.at("options"), "by hand");
    ASSERT_EQ(document.at("groups").size(), 1u);
    const json& group = document.at("groups").at(0);
    EXPECT_EQ(group.at("outputs"), json::array({"y", "z"}));
    EXPECT_EQ(group.at("trees"), json::array());
    ASSERT_EQ(group.at("skills").size(), 1u);
    const json& skill = group.at("skills").at(0);
    EXPECT_EQ(skill.at("id"), 7);
    EXPECT_EQ(skill.at("points"), json::array({0, 1, 2}));
    const json& y = skill.at("models").at(0);
    EXPECT_EQ(y.at("output"), "y");
    EXPECT_EQ(y.at("complexity"), 2);
    EXPECT_EQ(y.at("degree"), 1);
    EXPECT_EQ(y.at("dims"), json::array({"x"}));
    EXPECT_EQ(y.at("center"), json::array({0.5}));
    EXPECT_EQ(y.at("half_range"), json::array({0.25}));
    EXPECT_EQ(y.at("exponents"), json::parse("[[0], [1]]"));
    EXPECT_EQ(y.at("coefficients"), json::array({3.0, 0.5}));
    EXPECT_EQ(y.at("active"), json::array({0, 2}));
    EXPECT_EQ(y.at("formula"), "2 + 2*x");
    EXPECT_EQ(y.at("max_error").get<double>(), kMaxError);
    const json& z = skill.at("models").at(1);
    EXPECT_EQ(z.at("output"), "z");
    EXPECT_EQ(z.at("coefficients").at(0).get<double>(), kSeventeenDigits);
    EXPECT_EQ(z.at("coefficients").at(1).get<double>(), kOneUlpAboveOne);
    // The digits themselves are in the file.
    EXPECT_NE(text.find("0.30000000000000004"), std::string::npos);
    EXPECT_NE(text.find("1.0000000000000002"), std::string::npos);
    EXPECT_NE(text.find("0.12345678901234568"), std::string::npos);
}

TEST(RuleModelFile, AHandWrittenFileLoadsToItsExactValuesAndPredictions) {
    const std::string text = R"({
 "format": "cocotte-model", "version": 1, "inputs": ["x"], "outputs": ["z"],
 "training_points": 2, "options": "",
 "groups": [{"outputs": ["z"], "forest": "", "skills": [{"id": 12, "points": [0, 1],
   "models": [{"output": "z", "complexity": 2, "max_error": 0.12345678901234568,
     "degree": 1, "dims": ["x"], "center": [0.5], "half_range": [0.25],
     "exponents": [[0], [1]], "coefficients": [0.30000000000000004, 1.0000000000000002],
     "active": [1], "formula": "ignored on reading"}]}]}]})";
    const Model model = model_from_json(text, "hand.json");
    ASSERT_EQ(model.groups.size(), 1u);
    const Skill& skill = model.groups[0].skills.at(0);
    EXPECT_EQ(skill.id, 12u);
    const DimensionModel& z = skill.models.at(0);
    EXPECT_EQ(z.form.coefficients, (std::vector<double>{kSeventeenDigits, kOneUlpAboveOne}));
    EXPECT_EQ(z.max_error, kMaxError);
    EXPECT_EQ(z.active, std::vector<PointIndex>{1});
    // At x = 0.75 the mapped input is exactly 1, so z = c0 + c1 in double arithmetic; at
    // x = 0.5 it is exactly c0.
    Eigen::MatrixXd inputs(2, 1);
    inputs << 0.75, 0.5;
    const Prediction prediction = model.predict(inputs);
    EXPECT_EQ(prediction.outputs(0, 0), kSeventeenDigits + kOneUlpAboveOne);
    EXPECT_EQ(prediction.outputs(1, 0), kSeventeenDigits);
    EXPECT_EQ(prediction.skills, (std::vector<std::vector<SetId>>{{12, 12}}));
    // Written again, the numbers come out with the same digits.
    const std::string again = model_to_json(model);
    EXPECT_NE(again.find("0.30000000000000004"), std::string::npos);
    EXPECT_NE(again.find("1.0000000000000002"), std::string::npos);
}

TEST(RuleFormatDouble, ShortestTextThatReadsBackExactly) {
    EXPECT_EQ(format_double(kSeventeenDigits), "0.30000000000000004");
    EXPECT_EQ(format_double(kOneUlpAboveOne), "1.0000000000000002");
    EXPECT_EQ(format_double(0.1), "0.1");
    EXPECT_EQ(format_double(-2.5), "-2.5");
    EXPECT_EQ(format_double(100.0), "100");
    EXPECT_EQ(format_double(kSmallest), "5e-324");
    EXPECT_EQ(format_double(kLargest), "1.7976931348623157e+308");
    EXPECT_EQ(format_double(1e-7), "1e-07");
}

TEST(RuleFormatDouble, CsvOfADatasetIsLiteral) {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(2, 1);
    data.inputs << kSeventeenDigits, 2.0;
    data.outputs.resize(2, 1);
    data.outputs << kOneUlpAboveOne, -0.5;
    data.precisions.resize(2, 1);
    data.precisions << 0.0215, 1e-3;
    EXPECT_EQ(format_csv(data),
              "x, y, y_prec\n"
              "0.30000000000000004, 1.0000000000000002, 0.0215\n"
              "2, -0.5, 0.001\n");
    EXPECT_EQ(format_structure(data), "x\ny y_prec\n\ny\n");
}

}  // namespace
}  // namespace cocotte
