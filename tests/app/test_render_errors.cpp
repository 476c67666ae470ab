// `cocotte render` refuses bad arguments with a message naming what is wrong: exit 1, or 2 for
// a name outside a fixed list (bad usage).
#include <gtest/gtest.h>

#include <filesystem>

#include "../headless/cli_runner.hpp"

namespace cocotte::testing {
namespace {

TEST(RenderErrors, UnknownSceneIsNamedAsBadUsage) {
    ScratchDir scratch("render-unknown-scene");
    const CliResult r =
        run_cli("render --scene no-such-scene --out " + quote(scratch / "out"), scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("unknown scene 'no-such-scene'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("step"), std::string::npos) << "lists the known scenes: " << r.err;
}

TEST(RenderErrors, BadSizeIsRefused) {
    ScratchDir scratch("render-bad-size");
    for (const char* size : {"640", "0x480", "640x", "99999x480", "640x480x3", "ax b"}) {
        const CliResult r = run_cli(std::string("render --scene step --points 10 --size ") +
                                        quote(size) + " --out " + quote(scratch / "out"),
                                    scratch);
        EXPECT_EQ(r.exit_code, 1) << size;
        EXPECT_NE(r.err.find("--size must be WIDTHxHEIGHT"), std::string::npos) << r.err;
    }
}

TEST(RenderErrors, UnwritableOutIsRefused) {
    ScratchDir scratch("render-bad-out");
    // A folder inside a plain file cannot be made, even by root.
    write_text(scratch / "blocker", "not a folder");
    const CliResult r = run_cli(
        "render --scene step --points 10 --out " + quote(scratch / "blocker/frames"), scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

TEST(RenderErrors, SourceAndLayoutAreChecked) {
    ScratchDir scratch("render-bad-source");
    CliResult r = run_cli("render --out " + quote(scratch / "out"), scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("give --scene NAME"), std::string::npos) << r.err;
    r = run_cli("render --scene step --layout poster --out " + quote(scratch / "out"), scratch);
    EXPECT_EQ(r.exit_code, 2) << "a layout outside the list is bad usage";
    EXPECT_NE(r.err.find("--layout"), std::string::npos) << r.err;
    r = run_cli("render --scene step --points 0 --out " + quote(scratch / "out"), scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--points"), std::string::npos) << r.err;
}

TEST(RenderErrors, UnknownExplanationIsBadUsageNamingTheOption) {
    ScratchDir scratch("render-bad-explain");
    const CliResult r =
        run_cli("render --scene step --explain clas --out " + quote(scratch / "out"), scratch);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--explain: unknown explanation 'clas'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did you mean class?"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(scratch / "out")) << "refused before any frame";
}

TEST(RenderErrors, AReplaySpeedNotOfferedIsBadUsage) {
    ScratchDir scratch("render-bad-replay-speed");
    const CliResult r = run_cli(
        "render --scene pusher-table --replay-speed 4x --out " + quote(scratch / "out"), scratch);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--replay-speed must be one of 0.25x, 0.5x, 1x, 2x, got '4x'"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(scratch / "out")) << "refused before any frame";
}

}  // namespace
}  // namespace cocotte::testing
