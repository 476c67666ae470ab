// The command line: help, usage errors, learn -> predict -> evaluate on the step example.
#include <gtest/gtest.h>

#include <cocotte/io.hpp>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

const std::string kStepData = test_support::step_data_file();
const std::string kStepStructure = test_support::step_structure_file();

// An input called model_y would make the skill column of output y a second model_y: the skill
// column takes the first free suffix instead, says so, and the file reads back with our reader.
TEST(CliBasics, PredictsSkillColumnNeverRepeatsAnInputsName) {
    ScratchDir scratch("predict-clash");
    std::string data = test_support::read_text(kStepData);
    data.replace(0, data.find(','), "model_y");
    const std::string data_file = scratch / "data.csv";
    const std::string structure_file = scratch / "structure.txt";
    test_support::write_text(data_file, data);
    test_support::write_text(structure_file, "model_y\ny y_prec\n\ny\n");
    const std::string model = scratch / "model.json";
    const auto learned = run_cli("learn --data " + quote(data_file) + " --structure " +
                                     quote(structure_file) + " --trees 1 -o " + quote(model),
                                 scratch);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    const std::string predicted = scratch / "predicted.csv";
    const auto prediction = run_cli("predict --model " + quote(model) + " --data " +
                                        quote(data_file) + " -o " + quote(predicted),
                                    scratch);
    ASSERT_EQ(prediction.exit_code, 0) << prediction.err;
    EXPECT_NE(prediction.out.find("the skill column model_y is named model_y_2"), std::string::npos)
        << prediction.out;
    const CsvTable table = read_csv(predicted);
    EXPECT_EQ(table.header, (std::vector<std::string>{"model_y", "y", "model_y_2"}));
    EXPECT_EQ(table.rows.size(), 40u);
}

TEST(CliBasics, HelpOnEveryCommandExitsZero) {
    ScratchDir scratch("help");
    for (const std::string command : {"", "learn ", "predict ", "evaluate "}) {
        const auto result = run_cli(command + "--help", scratch);
        EXPECT_EQ(result.exit_code, 0) << command;
        EXPECT_NE(result.out.find("--"), std::string::npos) << command;
    }
}

TEST(CliBasics, BadUsageExitsTwo) {
    ScratchDir scratch("usage");
    EXPECT_EQ(run_cli("", scratch).exit_code, 2);
    EXPECT_EQ(run_cli("frobnicate", scratch).exit_code, 2);
    EXPECT_EQ(run_cli("learn --data x.csv", scratch).exit_code, 2);  // missing options
    EXPECT_EQ(run_cli("learn --bogus", scratch).exit_code, 2);
}

TEST(CliBasics, LearnPredictEvaluateOnTheStepFunction) {
    ScratchDir scratch("step");
    const std::string model = scratch / "model.json";
    auto learned = run_cli("learn --data " + quote(kStepData) + " --structure " +
                               quote(kStepStructure) + " -o " + quote(model) + " --stats",
                           scratch);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    EXPECT_NE(learned.out.find("2 skills"), std::string::npos) << learned.out;
    EXPECT_NE(learned.out.find("lp_solves="), std::string::npos) << learned.out;

    const std::string predicted = scratch / "predicted.csv";
    auto prediction = run_cli("predict --model " + quote(model) + " --data " + quote(kStepData) +
                                  " -o " + quote(predicted),
                              scratch);
    ASSERT_EQ(prediction.exit_code, 0) << prediction.err;
    const std::string csv = read_text(predicted);
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "x, y, model_y");

    auto evaluated = run_cli("evaluate --json --model " + quote(model) + " --data " +
                                 quote(kStepData) + " --structure " + quote(kStepStructure),
                             scratch);
    ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
    const auto document = nlohmann::json::parse(evaluated.out);
    const auto& group = document.at("groups").at(0);
    EXPECT_EQ(group.at("outputs"), nlohmann::json({"y"}));
    EXPECT_EQ(group.at("models"), 2);
    const auto& dimension = group.at("dimensions").at(0);
    EXPECT_EQ(dimension.at("name"), "y");
    EXPECT_EQ(dimension.at("total_complexity"), 2);
    EXPECT_EQ(dimension.at("errors"), 0);
    EXPECT_EQ(dimension.at("points"), 40);
    EXPECT_EQ(dimension.at("error_rate"), 0.0);
    // Key order is part of the documented format.
    EXPECT_EQ(evaluated.out.rfind("{\"groups\":[{\"outputs\":[\"y\"],\"models\":2,\"dimensions\":"
                                  "[{\"name\":\"y\",\"total_complexity\":2,",
                                  0),
              0u)
        << evaluated.out;
}

TEST(CliBasics, LearnPrintsTheSkillsTable) {
    ScratchDir scratch("skills-table");
    const auto learned = run_cli("learn --data " + quote(kStepData) + " --structure " +
                                     quote(kStepStructure) + " -o " + quote(scratch / "m.json"),
                                 scratch);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    // Both skills hold 20 points, so the smaller id comes first; each domain is the x range of
    // the skill's own points (0.0125 to 0.4875, and 0.5125 to 0.9875), at 3 digits. Each
    // constant is the Chebyshev fit of its side, the midrange of its 20 values (0.19976 and
    // 1.00085).
    const std::string table =
        "skills table, group y: 2 skills by points (each domain from its points)\n"
        "  skill 76, 20 points\n"
        "    y = 0.2  (a constant)\n"
        "    domain: x in [0.0125, 0.487]\n"
        "  skill 77, 20 points\n"
        "    y = 1  (a constant)\n"
        "    domain: x in [0.512, 0.988]\n";
    EXPECT_NE(learned.out.find(table), std::string::npos) << learned.out;
    // The earlier listing stays, in id order with 6 digits, before the table.
    EXPECT_LT(learned.out.find("  skill 77 (20 points)\n    y: complexity 1, constant: 1.00085"),
              learned.out.find("skills table"))
        << learned.out;
}

}  // namespace
}  // namespace cocotte::testing
