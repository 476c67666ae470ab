// The options schema shared by learn, render and generate: each command has the options of its
// parts, --seed stands for every seed the command has, and bad values are named.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

const std::string kStep = "--data " + quote(asset("examples/step/data.csv")) + " --structure " +
                          quote(asset("examples/step/structure.txt"));

void expect_refused(const CliResult& result, const std::string& message) {
    EXPECT_EQ(result.exit_code, 1) << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
}

TEST(OptionsSchema, EachCommandListsTheOptionsOfItsParts) {
    ScratchDir scratch("schema-help");
    const std::string learn = run_cli("learn --help", scratch).out;
    const std::string render = run_cli("render --help", scratch).out;
    const std::string generate = run_cli("generate --help", scratch).out;
    for (const char* option :
         {"--points", "--seed", "--forest-seed", "--trees", "--metric", "--inputs-only-distance",
          "--no-artifact-filter", "--reference-fit"}) {
        EXPECT_NE(learn.find(option), std::string::npos) << option;
        EXPECT_NE(render.find(option), std::string::npos) << option;
    }
    for (const char* option : {"--points", "--seed", "--scene-seed", "--noise", "--set"}) {
        EXPECT_NE(generate.find(option), std::string::npos) << option;
        EXPECT_NE(render.find(option), std::string::npos) << option;
    }
    EXPECT_EQ(generate.find("--forest-seed"), std::string::npos) << generate;
    EXPECT_EQ(learn.find("--scene-seed"), std::string::npos) << learn;
}

TEST(OptionsSchema, BadSeedsAreNamedByTheOptionGiven) {
    ScratchDir scratch("schema-seeds");
    const std::string model = " -o " + quote(scratch / "model.json");
    expect_refused(run_cli("learn " + kStep + " --forest-seed -1" + model, scratch),
                   "--forest-seed must be a whole number from 0 to");
    expect_refused(run_cli("learn " + kStep + " --seed x" + model, scratch),
                   "--seed must be a whole number from 0 to");
    const std::string out = " -o " + quote(scratch / "scene");
    expect_refused(run_cli("generate --scene step --scene-seed 2.5" + out, scratch),
                   "--scene-seed: parameter 'seed' must be a whole number");
    expect_refused(run_cli("generate --scene step --seed -3" + out, scratch),
                   "--seed: parameter 'seed' must be a whole number");
}

TEST(OptionsSchema, SceneOptionsNeedAScene) {
    ScratchDir scratch("schema-render-files");
    expect_refused(
        run_cli("render " + kStep + " --noise 0.1 --out " + quote(scratch / "frames"), scratch),
        "--scene-seed, --noise and --set apply to --scene only");
}

// For generate, --seed is the scene's seed; a --scene-seed beside it wins.
TEST(OptionsSchema, GenerateSeedIsTheSceneSeed) {
    ScratchDir scratch("schema-generate");
    const auto generate = [&](const std::string& name, const std::string& seeds) {
        const CliResult result = run_cli(
            "generate --scene step --points 30 " + seeds + " -o " + quote(scratch / name), scratch);
        EXPECT_EQ(result.exit_code, 0) << result.err;
        return read_text(scratch / (name + "/data.csv"));
    };
    const std::string specific = generate("specific", "--scene-seed 4");
    EXPECT_EQ(generate("shorthand", "--seed 4"), specific);
    EXPECT_EQ(generate("both", "--seed 3 --scene-seed 4"), specific);
    EXPECT_NE(generate("other", "--scene-seed 3"), specific);
}

}  // namespace
}  // namespace cocotte::testing
