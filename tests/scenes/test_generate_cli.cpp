// `cocotte scenes` and `cocotte generate` through the binary: the listing, files that
// `cocotte learn` reads, and bad parameters refused with exit 1, a message naming the option
// or parameter, and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/scenes/scene.hpp>

#include "../headless/cli_runner.hpp"

namespace cocotte::testing {
namespace {

namespace fs = std::filesystem;

TEST(ScenesCommand, ListsEverySceneWithItsParameters) {
    ScratchDir scratch("scenes-list");
    const CliResult result = run_cli("scenes", scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    // Every registered scene survives linking into the binary (an OBJECT library).
    for (const auto& entry : scenes::scene_registry()) {
        EXPECT_NE(result.out.find("  " + entry.name + ": "), std::string::npos) << entry.name;
        EXPECT_NE(result.out.find(entry.category + "\n"), std::string::npos) << entry.category;
    }
    EXPECT_NE(result.out.find("pusher-table-1d"), std::string::npos);
    EXPECT_NE(result.out.find("x_actuator_min"), std::string::npos);
    EXPECT_NE(result.out.find("[1, 1000000]"), std::string::npos) << result.out;
}

TEST(GenerateCommand, WritesFilesThatLearnReads) {
    ScratchDir scratch("generate-ok");
    const std::string out = scratch / "step-data";
    const CliResult generated =
        run_cli("generate --scene step --points 80 --seed 3 --noise 0.02 --set step_at=0.4 -o " +
                    quote(out),
                scratch);
    ASSERT_EQ(generated.exit_code, 0) << generated.err;
    EXPECT_NE(generated.out.find("data.csv (80 points)"), std::string::npos) << generated.out;
    EXPECT_NE(generated.out.find("step_at=0.4"), std::string::npos) << generated.out;
    const Dataset data = read_dataset(out + "/data.csv", out + "/structure.txt");
    EXPECT_EQ(data.size(), 80u);
    EXPECT_EQ(data.precisions(0, 0), 0.03);

    const CliResult learned =
        run_cli("learn --data " + quote(out + "/data.csv") + " --structure " +
                    quote(out + "/structure.txt") + " -o " + quote(scratch / "model.json"),
                scratch);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    EXPECT_NE(learned.out.find("2 skills"), std::string::npos) << learned.out;
}

struct BadCase {
    std::string arguments;
    std::string message;  // a piece the error must contain
};

TEST(GenerateCommand, BadParametersExitOneWithAClearMessageAndWriteNothing) {
    const BadCase cases[] = {
        {"--scene pusher-table --points=-5",
         "--points: parameter 'points' must be a whole number from 1 to 1000000, got -5"},
        {"--scene pusher-table --points -5", "--points: parameter 'points'"},
        {"--scene pusher-table --points 0", "--points: parameter 'points'"},
        {"--scene pusher-table --points 2.5", "--points: parameter 'points'"},
        {"--scene pusher-table --points many", "--points must be a number, got 'many'"},
        {"--scene step --noise=-0.1",
         "--noise: parameter 'noise' must be a number from 0 to 10, got -0.1"},
        {"--scene pusher-table --set x_actuator_min=5 --set x_actuator_max=5",
         "empty range for x_actuator: x_actuator_min (5) must be less than x_actuator_max (5)"},
        {"--scene step --set x_min=1", "empty range for x: x_min (1) must be less than x_max (1)"},
        {"--scene pusher-table --set colour=3", "unknown parameter 'colour'"},
        {"--scene pusher-table --set x_edge_max=50",
         "--set x_edge_max: parameter 'x_edge_max' must be a number from -10 to 20, got 50"},
        {"--scene pusher-table --set x_edge_max", "--set expects NAME=VALUE"},
        {"--scene pusher-table --set x_initial_max=5.5", "the cube must start wholly on the table"},
    };
    for (const BadCase& bad : cases) {
        SCOPED_TRACE(bad.arguments);
        ScratchDir scratch("generate-bad");
        const std::string out = scratch / "out";
        const CliResult result =
            run_cli("generate " + bad.arguments + " -o " + quote(out), scratch);
        EXPECT_EQ(result.exit_code, 1) << result.err;
        EXPECT_NE(result.err.find("cocotte generate: error: "), std::string::npos) << result.err;
        EXPECT_NE(result.err.find(bad.message), std::string::npos) << result.err;
        EXPECT_FALSE(fs::exists(out)) << "nothing may be written";
    }
}

TEST(GenerateCommand, MissingSceneOrOutputIsAUsageError) {
    ScratchDir scratch("generate-usage");
    EXPECT_EQ(run_cli("generate -o " + quote(scratch / "out"), scratch).exit_code, 2);
    EXPECT_EQ(run_cli("generate --scene step", scratch).exit_code, 2);
}

TEST(GenerateCommand, UnknownSceneIsAUsageErrorThatListsTheScenesAndWritesNothing) {
    ScratchDir scratch("generate-unknown-scene");
    const std::string out = scratch / "out";
    const CliResult result = run_cli("generate --scene no-such-scene -o " + quote(out), scratch);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("cocotte generate: error: "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("unknown scene 'no-such-scene' (known scenes: "), std::string::npos)
        << result.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing may be written";
}

}  // namespace
}  // namespace cocotte::testing
