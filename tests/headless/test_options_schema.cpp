// The options schema shared by learn, render and generate: each command has the options of its
// parts, --seed stands for every seed the command has, and bad values are named.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <cocotte/io.hpp>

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
         {"--points", "--seed", "--forest-seed", "--trees", "--threads", "--mode", "--metric",
          "--inputs-only-distance", "--no-artifact-filter", "--reference-fit", "--drop-outliers",
          "--outlier-max-points", "--precision-scale", "--plus-passes"}) {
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

// --threads says how the forest's sub-forests are trained, not what they are.
TEST(OptionsSchema, TheThreadCountChangesNoByteOfTheModel) {
    ScratchDir scratch("schema-threads");
    std::string first;
    for (const std::string threads : {"1", "2", "4", "0"}) {
        const std::string model = scratch / ("model-" + threads + ".json");
        const CliResult result =
            run_cli("learn " + kStep + " --threads " + threads + " -o " + quote(model), scratch);
        ASSERT_EQ(result.exit_code, 0) << result.err;
        const std::string text = read_text_file(model);
        EXPECT_NE(text.find("\"trees\""), std::string::npos);
        if (first.empty()) {
            first = text;
        } else {
            EXPECT_EQ(text, first) << "--threads " << threads;
        }
    }
    const std::string model = " -o " + quote(scratch / "refused.json");
    expect_refused(run_cli("learn " + kStep + " --threads -1" + model, scratch),
                   "--threads must be a whole number from 0 to 1024, got '-1'");
    expect_refused(run_cli("learn " + kStep + " --threads many" + model, scratch),
                   "--threads must be a whole number");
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

// --mode picks the learner and the model file records it; COCOTTE+'s steals are not trace
// events yet, so every command that would write or replay a trace refuses that mode up front.
TEST(OptionsSchema, ModeSelectsTheLearnerAndCocottePlusIsTracedAndRendered) {
    ScratchDir scratch("schema-mode");
    const std::string model = " -o " + quote(scratch / "model.json");
    expect_refused(run_cli("learn " + kStep + " --mode cocotte++" + model, scratch),
                   "--mode must be cocotte or cocotte-plus, got 'cocotte++'");

    const CliResult learned =
        run_cli("learn " + kStep + " --mode cocotte-plus --stats" + model, scratch);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    EXPECT_NE(learned.out.find("pairs_popped=780 "), std::string::npos) << learned.out;  // 40 rows
    EXPECT_NE(read_text(scratch / "model.json").find("\"mode\": \"cocotte-plus\""),
              std::string::npos);

    const CliResult traced =
        run_cli("learn " + kStep + " --mode cocotte-plus -o " + quote(scratch / "traced.json") +
                    " --trace " + quote(scratch / "trace.json"),
                scratch);
    ASSERT_EQ(traced.exit_code, 0) << traced.err;
    const std::string trace = read_text(scratch / "trace.json");
    EXPECT_NE(trace.find("\"version\": 4"), std::string::npos);  // COCOTTE+'s passes
    EXPECT_NE(trace.find("\"kind\": \"pair\""), std::string::npos);
    EXPECT_NE(trace.find("\"kind\": \"pass\""), std::string::npos);
    EXPECT_EQ(read_text(scratch / "traced.json"), read_text(scratch / "model.json"));

    // Two frames (the start and the end) of a COCOTTE+ run.
    const CliResult rendered =
        run_cli("render " + kStep + " --mode cocotte-plus --every 100000 --out " +
                    quote(scratch / "frames"),
                scratch);
    ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
    EXPECT_NE(read_text(scratch / "frames/frames.csv").find(",classified,"), std::string::npos);
}

TEST(OptionsSchema, BatchesAreCheckedTracedAndWriteAModelEach) {
    ScratchDir scratch("schema-batches");
    const std::string model = " -o " + quote(scratch / "model.json");
    expect_refused(run_cli("learn " + kStep + " --batches 0" + model, scratch),
                   "--batches must be a whole number from 1 to");
    expect_refused(run_cli("learn " + kStep + " --batches 41" + model, scratch),
                   "--batches must be from 1 to the 40 points, got 41");
    expect_refused(run_cli("learn " + kStep + " --batches 2 --batches-every 10" + model, scratch),
                   "--batches and --batches-every are two ways to say the same");
    const CliResult traced =
        run_cli("learn " + kStep + " --batches 2 --trace " + quote(scratch / "trace.json") + model,
                scratch);
    ASSERT_EQ(traced.exit_code, 0) << traced.err;
    const std::string trace = read_text(scratch / "trace.json");
    EXPECT_NE(trace.find("\"kind\": \"batch\""), std::string::npos);
    EXPECT_NE(trace.find("\"kind\": \"rollback\""), std::string::npos);

    const CliResult batched = run_cli("learn " + kStep + " --batches-every 15 --batch-models " +
                                          quote(scratch / "batches") + model,
                                      scratch);
    ASSERT_EQ(batched.exit_code, 0) << batched.err;
    // 40 rows: batches of 15 and 25 (the rest joins the last).
    EXPECT_TRUE(std::filesystem::exists(scratch / "batches/batch-001.json"));
    EXPECT_EQ(read_text(scratch / "batches/batch-002.json"), read_text(scratch / "model.json"));
    EXPECT_FALSE(std::filesystem::exists(scratch / "batches/batch-003.json"));
    EXPECT_NE(read_text(scratch / "batches/batch-001.json").find("\"batches_every\": 15"),
              std::string::npos);
}

}  // namespace
}  // namespace cocotte::testing
