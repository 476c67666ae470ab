// `--neighbours` and `--neighbour-margin` on the command line: listed, range-checked, recorded in
// the model file, and used by evaluate and predict.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include <cocotte/io.hpp>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

const std::string kStep = "--data " + quote(asset("examples/step/data.csv")) + " --structure " +
                          quote(asset("examples/step/structure.txt"));

TEST(CliNeighbours, HelpListsBothOptionsWithTheirDefaults) {
    ScratchDir scratch("neighbours-help");
    const std::string help = run_cli("learn --help", scratch).out;
    EXPECT_NE(help.find("--neighbours"), std::string::npos) << help;
    EXPECT_NE(help.find("(default 0: the forest alone, the paper)"), std::string::npos) << help;
    EXPECT_NE(help.find("--neighbour-margin"), std::string::npos) << help;
}

TEST(CliNeighbours, BadValuesAreNamed) {
    ScratchDir scratch("neighbours-bad");
    const std::string model = " -o " + quote(scratch / "model.json");
    for (const char* value : {"-1", "1001", "x", "2.5"}) {
        const CliResult result =
            run_cli("learn " + kStep + " --neighbours " + value + model, scratch);
        EXPECT_EQ(result.exit_code, 1) << value;
        EXPECT_NE(result.err.find("--neighbours must be a whole number from 0 to 1000"),
                  std::string::npos)
            << result.err;
    }
    for (const char* value : {"-0.1", "1.5", "nan"}) {
        const CliResult result =
            run_cli("learn " + kStep + " --neighbour-margin " + value + model, scratch);
        EXPECT_EQ(result.exit_code, 1) << value;
        EXPECT_NE(result.err.find("--neighbour-margin"), std::string::npos) << result.err;
    }
}

TEST(CliNeighbours, TheRuleIsRecordedAndPredicts) {
    ScratchDir scratch("neighbours-learn");
    const auto model = scratch / "model.json";
    const CliResult learned = run_cli(
        "learn " + kStep + " --trees 5 --neighbours 3 --neighbour-margin 0.4 -o " + quote(model),
        scratch);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    const nlohmann::json document = nlohmann::json::parse(read_text_file(model));
    const auto& rule = document["groups"][0]["neighbour_rule"];
    EXPECT_EQ(rule["neighbours"], 3);
    EXPECT_EQ(rule["margin"], 0.4);
    EXPECT_EQ(rule["inputs"].size(), rule["explained_by"].size());
    EXPECT_EQ(document["learned_with"]["options"]["neighbours"], 3);
    EXPECT_EQ(document["learned_with"]["options"]["neighbour_margin"], 0.4);
    const CliResult evaluated =
        run_cli("evaluate --model " + quote(model) + " " + kStep + " --json", scratch);
    ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
    const CliResult predicted = run_cli("predict --model " + quote(model) + " --data " +
                                            quote(asset("examples/step/data.csv")) + " -o " +
                                            quote(scratch / "predicted.csv"),
                                        scratch);
    EXPECT_EQ(predicted.exit_code, 0) << predicted.err;

    const auto plain = scratch / "plain.json";
    ASSERT_EQ(run_cli("learn " + kStep + " --trees 5 -o " + quote(plain), scratch).exit_code, 0);
    EXPECT_EQ(read_text_file(plain).find("neighbour"), std::string::npos);
}

}  // namespace
}  // namespace cocotte::testing
