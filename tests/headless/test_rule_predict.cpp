// `predict` and `evaluate` against hand-written models and values: predictions with every
// digit, the id of the chosen skill, per-row precisions at their edge; and scene seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cocotte/io.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

using Rows = std::vector<std::vector<std::string>>;

// A CSV as rows of fields with the spaces after commas removed, the header first.
Rows fields_of(const std::string& text) {
    Rows rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        std::vector<std::string> fields;
        std::istringstream row(line);
        for (std::string field; std::getline(row, field, ',');) {
            const auto begin = field.find_first_not_of(' ');
            fields.push_back(begin == std::string::npos ? "" : field.substr(begin));
        }
        rows.push_back(fields);
    }
    return rows;
}

// One input x; group y: one skill (id 12) z-mapped line y = c0 + c1 (x - 0.5) / 0.25; group z:
// one skill (id 30), the constant 2.
std::string hand_model(double c0, double c1) {
    return R"({"format": "cocotte-model", "version": 1, "inputs": ["x"], "outputs": ["y", "z"],
 "training_points": 2, "options": "",
 "groups": [
  {"outputs": ["y"], "forest": "", "skills": [{"id": 12, "points": [0, 1], "models": [
    {"output": "y", "complexity": 2, "max_error": 0.5, "degree": 1, "dims": ["x"],
     "center": [0.5], "half_range": [0.25], "exponents": [[0], [1]],
     "coefficients": [)" +
           format_double(c0) + ", " + format_double(c1) + R"(], "active": [0], "formula": ""}]}]},
  {"outputs": ["z"], "forest": "", "skills": [{"id": 30, "points": [0, 1], "models": [
    {"output": "z", "complexity": 1, "max_error": 0.0, "degree": 0, "dims": [],
     "center": [], "half_range": [], "exponents": [[]], "coefficients": [2.0],
     "active": [0], "formula": ""}]}]}]})";
}

constexpr double kSeventeenDigits = 0.30000000000000004;
constexpr double kOneUlpAboveOne = 1.0000000000000002;

TEST(RulePredict, PredictionsAndInputsKeepEveryDigit) {
    const ScratchDir scratch("rule-predict-digits");
    write_text(scratch / "model.json", hand_model(kSeventeenDigits, kOneUlpAboveOne));
    // At x = 0.75 the mapped input is exactly 1 (y = c0 + c1), at 0.5 exactly 0 (y = c0).
    write_text(scratch / "query.csv", "x\n0.75\n0.5\n0.30000000000000004\n");
    const CliResult result =
        run_cli("predict --model " + quote(scratch / "model.json") + " --data " +
                    quote(scratch / "query.csv") + " -o " + quote(scratch / "out.csv"),
                scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const Rows rows = fields_of(read_text(scratch / "out.csv"));
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"x", "y", "z", "model_y", "model_z"}));
    EXPECT_EQ(rows[1][1], format_double(kSeventeenDigits + kOneUlpAboveOne));
    EXPECT_EQ(std::stod(rows[1][1]), kSeventeenDigits + kOneUlpAboveOne);
    EXPECT_EQ(rows[2][1], "0.30000000000000004");
    EXPECT_EQ(rows[3][0], "0.30000000000000004");
    for (std::size_t r = 1; r < rows.size(); ++r) {
        EXPECT_EQ(rows[r][2], "2");
        EXPECT_EQ(rows[r][3], "12");
        EXPECT_EQ(rows[r][4], "30");
    }
}

TEST(RulePredict, EachRowNamesTheSkillWhoseFunctionItGets) {
    // The step example learns two constant skills; on its own training rows, each row's skill
    // column is the id (not the position) of a skill, and its y is that skill's constant.
    const ScratchDir scratch("rule-predict-skills");
    const std::string data = asset("examples/step/data.csv");
    const std::string structure = asset("examples/step/structure.txt");
    ASSERT_EQ(run_cli("learn --data " + quote(data) + " --structure " + quote(structure) + " -o " +
                          quote(scratch / "model.json"),
                      scratch)
                  .exit_code,
              0);
    ASSERT_EQ(run_cli("predict --model " + quote(scratch / "model.json") + " --data " +
                          quote(data) + " -o " + quote(scratch / "out.csv"),
                      scratch)
                  .exit_code,
              0);
    const auto model = nlohmann::json::parse(read_text(scratch / "model.json"));
    std::map<std::string, double> constant_of;
    std::map<std::size_t, std::string> skill_of_point;
    for (const auto& skill : model["groups"][0]["skills"]) {
        const std::string id = std::to_string(skill["id"].get<unsigned>());
        constant_of[id] = skill["models"][0]["coefficients"][0].get<double>();
        for (const auto& p : skill["points"]) skill_of_point[p.get<std::size_t>()] = id;
    }
    ASSERT_EQ(constant_of.size(), 2u);
    EXPECT_EQ(constant_of.count("0") + constant_of.count("1"), 0u) << "ids are not positions";
    const Rows rows = fields_of(read_text(scratch / "out.csv"));
    ASSERT_EQ(rows[0].back(), "model_y");
    std::size_t agreeing = 0;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const std::string& id = rows[r].back();
        ASSERT_EQ(constant_of.count(id), 1u) << "row " << r << ": " << id;
        EXPECT_EQ(std::stod(rows[r][1]), constant_of[id]) << "row " << r;
        agreeing += skill_of_point.at(r - 1) == id;
    }
    // The forest assigns (nearly) every training point to its own set.
    EXPECT_GE(agreeing, rows.size() - 2);
}

TEST(RuleEvaluate, EveryRowAndOutputIsJudgedByItsOwnPrecisionColumn) {
    // The model predicts y = 1 (c0 = 1, c1 = 0) and z = 2 everywhere. Per row: y's error
    // against y_prec, z's against z_prec, by the learner's rule (explained up to 1 + 1e-9 of
    // the precision): "=" exactly at the precision, "~" an ulp beyond it (both explained), ">"
    // 1e-8 beyond it or more (an error).
    const ScratchDir scratch("rule-evaluate-columns");
    write_text(scratch / "model.json", hand_model(1.0, 0.0));
    write_text(scratch / "structure.txt", "x\ny y_prec\nz z_prec\n\ny\nz\n");
    std::string csv = "x, y, y_prec, z, z_prec\n";
    csv += "0, 1.5, 0.5, 2.25, 0.25\n";  // y =, z =
    csv += "1, " + format_double(1.0 + 0.5 * (1.0 + 1e-8)) + ", 0.5, " +
           format_double(2.0 - 0.25 * (1.0 + 1e-8)) + ", 0.25\n";  // y >, z >
    csv += "2, 0.5, 0.5, 2, 0.25\n";                               // y =, z exact
    csv += "3, 1.25, 0.125, 1.5, 0.5\n";                           // y > its own 0.125, z =
    csv += "4, " + format_double(std::nextafter(1.5, 2.0)) + ", 0.5, " +
           format_double(std::nextafter(1.75, 0.0)) + ", 0.25\n";  // y ~, z ~
    write_text(scratch / "test.csv", csv);
    const CliResult result = run_cli("evaluate --json --model " + quote(scratch / "model.json") +
                                         " --data " + quote(scratch / "test.csv") +
                                         " --structure " + quote(scratch / "structure.txt"),
                                     scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.out,
              "{\"groups\":["
              "{\"outputs\":[\"y\"],\"models\":1,\"dimensions\":[{\"name\":\"y\","
              "\"total_complexity\":2,\"errors\":2,\"points\":5,\"error_rate\":0.4}]},"
              "{\"outputs\":[\"z\"],\"models\":1,\"dimensions\":[{\"name\":\"z\","
              "\"total_complexity\":1,\"errors\":1,\"points\":5,\"error_rate\":0.2}]}]}\n");
}

TEST(RuleEvaluate, TotalComplexityIsCountedPerOutputOfAGroup) {
    // One group (y, z), one skill: y a line (complexity 2), z a constant (complexity 1).
    const ScratchDir scratch("rule-evaluate-complexity");
    write_text(scratch / "model.json", R"({"format": "cocotte-model", "version": 1,
 "inputs": ["x"], "outputs": ["y", "z"], "training_points": 2, "options": "",
 "groups": [{"outputs": ["y", "z"], "forest": "", "skills": [{"id": 3, "points": [0, 1],
  "models": [
   {"output": "y", "complexity": 2, "max_error": 0.0, "degree": 1, "dims": ["x"],
    "center": [0.5], "half_range": [0.5], "exponents": [[0], [1]], "coefficients": [1.0, 0.0],
    "active": [0], "formula": ""},
   {"output": "z", "complexity": 1, "max_error": 0.0, "degree": 0, "dims": [], "center": [],
    "half_range": [], "exponents": [[]], "coefficients": [2.0], "active": [0],
    "formula": ""}]}]}]})");
    write_text(scratch / "structure.txt", "x\ny 0.5\nz 0.5\n\ny z\n");
    write_text(scratch / "test.csv", "x, y, z\n0, 1, 2\n1, 1, 3\n");
    const CliResult result = run_cli("evaluate --json --model " + quote(scratch / "model.json") +
                                         " --data " + quote(scratch / "test.csv") +
                                         " --structure " + quote(scratch / "structure.txt"),
                                     scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.out,
              "{\"groups\":[{\"outputs\":[\"y\",\"z\"],\"models\":1,\"dimensions\":["
              "{\"name\":\"y\",\"total_complexity\":2,\"errors\":0,\"points\":2,"
              "\"error_rate\":0.0},"
              "{\"name\":\"z\",\"total_complexity\":1,\"errors\":1,\"points\":2,"
              "\"error_rate\":0.5}]}]}\n");
}

TEST(RuleSceneSeed, AnotherSeedGeneratesOtherDataAndTheSameSeedTheSame) {
    const ScratchDir scratch("rule-scene-seed");
    const auto generate = [&](const std::string& scene, int seed, const std::string& folder) {
        const CliResult result =
            run_cli("generate --scene " + scene + " --points 20 --scene-seed " +
                        std::to_string(seed) + " -o " + quote(scratch / folder),
                    scratch);
        EXPECT_EQ(result.exit_code, 0) << result.err;
        return read_text(scratch / folder + "/data.csv");
    };
    for (const std::string scene : {"step", "pusher-table-1d"}) {
        const std::string one = generate(scene, 1, scene + "-1");
        ASSERT_FALSE(one.empty());
        EXPECT_EQ(generate(scene, 1, scene + "-1-again"), one) << scene;
        EXPECT_NE(generate(scene, 2, scene + "-2"), one) << scene;
    }
}

}  // namespace
}  // namespace cocotte::testing
