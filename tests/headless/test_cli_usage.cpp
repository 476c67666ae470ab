// Bad command lines of `cocotte`: exit 2, the unknown word named, the closest valid one offered.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

void expect_usage_error(const CliResult& result, const std::string& named,
                        const std::string& suggested) {
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("'" + named + "'"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("did you mean " + suggested + "?"), std::string::npos) << result.err;
    EXPECT_TRUE(result.out.empty()) << result.out;
}

TEST(CliUsage, AnUnknownFlagIsNamedNotTheMissingOneItMeant) {
    ScratchDir scratch("usage-data-file");
    const CliResult result = run_cli("learn --data-file x", scratch);
    expect_usage_error(result, "--data-file", "--data");
    EXPECT_NE(result.err.find("cocotte learn: error: "), std::string::npos) << result.err;
    EXPECT_EQ(result.err.find("--data is required"), std::string::npos) << result.err;
}

TEST(CliUsage, AMisspeltSubcommandIsNamed) {
    ScratchDir scratch("usage-lern");
    const CliResult result = run_cli("lern", scratch);
    expect_usage_error(result, "lern", "learn");
    EXPECT_EQ(result.err.find("A subcommand is required"), std::string::npos) << result.err;
}

TEST(CliUsage, AMisspeltFlagGetsTheClosestOne) {
    ScratchDir scratch("usage-trac");
    expect_usage_error(run_cli("learn --trac x", scratch), "--trac", "--trace");
    const CliResult full =
        run_cli("learn --data " + quote(test_support::step_data_file()) + " --structure " +
                    quote(test_support::step_structure_file()) + " -o " +
                    quote(scratch / "m.json") + " --trac t.json",
                scratch);
    expect_usage_error(full, "--trac", "--trace");
    EXPECT_FALSE(std::filesystem::exists(scratch / "m.json")) << "bad usage writes nothing";
}

TEST(CliUsage, AnUnknownSceneOrLayoutIsBadUsageWithTheClosestName) {
    ScratchDir scratch("usage-scene");
    expect_usage_error(run_cli("render --scene stpe --out " + quote(scratch / "out"), scratch),
                       "stpe", "step");
    expect_usage_error(
        run_cli("generate --scene pusher-tabel -o " + quote(scratch / "out"), scratch),
        "pusher-tabel", "pusher-table");
    const CliResult layout = run_cli(
        "render --scene step --layout presentatoin --out " + quote(scratch / "out"), scratch);
    expect_usage_error(layout, "presentatoin", "presentation");
    EXPECT_FALSE(std::filesystem::exists(scratch / "out")) << "bad usage writes nothing";
}

TEST(CliUsage, HelpStillExitsZero) {
    ScratchDir scratch("usage-help");
    const CliResult result = run_cli("learn --help", scratch);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.out.find("--trace"), std::string::npos) << result.out;
}

}  // namespace
}  // namespace cocotte::testing
