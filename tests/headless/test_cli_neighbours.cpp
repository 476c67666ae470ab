// `--neighbours` and `--neighbour-margin` on the command line: listed, range-checked, recorded in
// the model file, and used by evaluate and predict; the rule is the default, `--paper` takes it
// away.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/run/option_set.hpp>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

const std::string kStep = "--data " + quote(asset("examples/step/data.csv")) + " --structure " +
                          quote(asset("examples/step/structure.txt"));

TEST(CliNeighbours, HelpListsBothOptionsWithTheirDefaults) {
    ScratchDir scratch("neighbours-help");
    const std::string help = run_cli("learn --help", scratch).out;
    EXPECT_NE(help.find("--neighbours"), std::string::npos) << help;
    EXPECT_NE(help.find("(default 5; 0: the forest alone, the paper's)"), std::string::npos)
        << help;
    EXPECT_NE(help.find("--neighbour-margin"), std::string::npos) << help;
    EXPECT_NE(help.find("(default 0.5)"), std::string::npos) << help;
    EXPECT_NE(help.find("--paper"), std::string::npos) << help;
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
    ASSERT_EQ(run_cli("learn " + kStep + " --trees 5 --neighbours 0 -o " + quote(plain), scratch)
                  .exit_code,
              0);
    EXPECT_EQ(read_text_file(plain).find("neighbour"), std::string::npos);
}

TEST(CliNeighbours, TheDefaultHasTheRuleAndPaperTakesItAway) {
    ScratchDir scratch("neighbours-paper");
    const auto learned = [&](const std::string& options) {
        const auto model = scratch / "model.json";
        const CliResult result =
            run_cli("learn " + kStep + " --trees 5 " + options + " -o " + quote(model), scratch);
        EXPECT_EQ(result.exit_code, 0) << options << ": " << result.err;
        return nlohmann::json::parse(read_text_file(model));
    };
    const nlohmann::json by_default = learned("");
    EXPECT_EQ(by_default["groups"][0]["neighbour_rule"]["neighbours"], 5);
    EXPECT_EQ(by_default["groups"][0]["neighbour_rule"]["margin"], 0.5);
    EXPECT_EQ(by_default["learned_with"]["options"]["neighbours"], 5);
    EXPECT_EQ(by_default["learned_with"]["options"]["neighbour_margin"], 0.5);

    const nlohmann::json paper = learned("--paper");
    EXPECT_FALSE(paper["groups"][0].contains("neighbour_rule"));
    EXPECT_FALSE(paper["learned_with"]["options"].contains("neighbours"));
    // The rule only predicts: the skills are the default's.
    EXPECT_EQ(paper["groups"][0]["skills"], by_default["groups"][0]["skills"]);
    // What is given beside --paper changes it from there, wherever it stands.
    const nlohmann::json paper_plus = learned("--precision-scale 0.9 --no-artifact-filter --paper");
    EXPECT_EQ(paper_plus["learned_with"]["options"]["precision_scale"], 0.9);
    EXPECT_EQ(paper_plus["learned_with"]["options"]["artifact_filter"], false);
    EXPECT_FALSE(paper_plus["learned_with"]["options"].contains("neighbours"));
    const nlohmann::json paper_rule = learned("--paper --neighbours 3");
    EXPECT_EQ(paper_rule["groups"][0]["neighbour_rule"]["neighbours"], 3);
    EXPECT_EQ(paper_rule["learned_with"]["options"]["neighbour_margin"], 0.5);
}

// A compare set or a sweep variant of --paper reads as one, and its words give its options back.
TEST(CliNeighbours, APaperOptionSetIsNamedSo) {
    const run::OptionSet paper = run::parse_option_set("--compare", "P=--paper");
    EXPECT_EQ(paper.options_text, "--paper");
    EXPECT_TRUE(follows_paper(paper.options));
    EXPECT_EQ(paper.options.neighbours, 0u);
    const run::OptionSet fewer = run::parse_option_set("--compare", "F=--trees 50 --paper");
    EXPECT_EQ(fewer.options_text, "--paper --trees 50");
    const run::OptionSet again = run::parse_option_set("--compare", "G=" + fewer.options_text);
    EXPECT_EQ(again.options_text, fewer.options_text);
    EXPECT_EQ(again.options.trees, 50);
    EXPECT_EQ(run::parse_option_set("--compare", "D=").options_text, "");
    EXPECT_EQ(run::parse_option_set("--compare", "N=--neighbours 0").options_text, "--paper");
    EXPECT_EQ(run::parse_option_set("--compare", "M=--neighbour-margin 0.3").options_text,
              "--neighbour-margin 0.3");
}

}  // namespace
}  // namespace cocotte::testing
