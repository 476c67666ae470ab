// `cocotte render --projection`: the data view's two projections from the command line, with
// unknown input names refused before any learning.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "../headless/cli_runner.hpp"

namespace cocotte::testing {
namespace {

namespace fs = std::filesystem;

// Start and classified state only: enough to see the projection, quick to learn.
const std::string kRender =
    "render --scene pusher-table --points 60 --seed 2 --every 1000000 --size 640x400 ";

TEST(RenderProjection, TwoInputsDiffersFromTheDefaultAndRepeatsExactly) {
    ScratchDir scratch("render-projection");
    const auto render = [&](const std::string& extra, const std::string& folder) {
        const CliResult r = run_cli(kRender + extra + " --out " + quote(scratch / folder), scratch);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return frames_in(scratch / folder);
    };
    const auto standard = render("", "default");
    const auto two = render("--projection inputs:x_actuator,x_edge", "two");
    const auto again = render("--projection inputs:x_actuator,x_edge", "again");
    const auto result = render("--projection result:x_actuator", "result");
    ASSERT_EQ(standard.size(), 2u);
    ASSERT_EQ(two.size(), 2u);
    ASSERT_EQ(again.size(), 2u);
    ASSERT_EQ(result.size(), 2u);
    for (std::size_t i = 0; i < two.size(); ++i) {
        EXPECT_EQ(read_text(two[i]), read_text(again[i])) << two[i].filename();
        EXPECT_NE(read_text(two[i]), read_text(standard[i])) << two[i].filename();
        EXPECT_NE(read_text(result[i]), read_text(standard[i])) << result[i].filename();
        EXPECT_NE(read_text(result[i]), read_text(two[i])) << result[i].filename();
    }
}

TEST(RenderProjection, UnknownInputIsNamedWithTheValidOnes) {
    ScratchDir scratch("render-projection-bad");
    for (const char* projection : {"inputs:x_actuator,nope", "result:nope"}) {
        const CliResult r = run_cli(
            kRender + "--projection " + quote(projection) + " --out " + quote(scratch / "out"),
            scratch);
        EXPECT_EQ(r.exit_code, 1) << projection;
        EXPECT_NE(r.err.find("--projection: unknown input 'nope'"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("inputs: x_initial, x_edge, x_actuator"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(scratch / "out/step_000000.png"));
    }
}

TEST(RenderProjection, MalformedProjectionIsRefused) {
    ScratchDir scratch("render-projection-malformed");
    for (const char* projection :
         {"sideways", "result", "result:", "inputs:x_edge", "inputs:x_edge,x_edge"}) {
        const CliResult r = run_cli(
            kRender + "--projection " + quote(projection) + " --out " + quote(scratch / "out"),
            scratch);
        EXPECT_EQ(r.exit_code, 1) << projection;
        EXPECT_NE(r.err.find("--projection"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("x_actuator"), std::string::npos) << "lists the inputs: " << r.err;
    }
}

// Two output groups: `--output` picks the group drawn (its sets, models and domains) and the
// output plotted; an output the data does not have is refused with the valid names.
TEST(RenderOutput, PicksTheOutputAndItsGroup) {
    ScratchDir scratch("render-output");
    write_text(scratch / "structure.txt", "u\nstep step_prec\nline line_prec\n\nstep\nline\n");
    std::string csv = "u,step,step_prec,line,line_prec\n";
    for (int i = 0; i < 40; ++i) {
        const double u = i / 40.0;
        csv += std::to_string(u) + "," + (u < 0.5 ? "0" : "1") + ",0.01," +
               std::to_string(2 * u + 1) + ",0.01\n";
    }
    write_text(scratch / "data.csv", csv);
    const std::string base = "render --data " + quote(scratch / "data.csv") + " --structure " +
                             quote(scratch / "structure.txt") +
                             " --every 1000000 --size 640x400 --layout data";
    const auto render = [&](const std::string& extra, const std::string& folder) {
        const CliResult r = run_cli(base + extra + " --out " + quote(scratch / folder), scratch);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return frames_in(scratch / folder);
    };
    const auto standard = render("", "default");
    const auto step = render(" --output step", "step");
    const auto line = render(" --output line", "line");
    ASSERT_EQ(standard.size(), 2u);
    ASSERT_EQ(step.size(), 2u);
    ASSERT_EQ(line.size(), 2u);
    // The first output is the default; the other group's final frame is another picture.
    EXPECT_EQ(read_text(standard[1]), read_text(step[1]));
    EXPECT_NE(read_text(line[1]), read_text(step[1]));

    const CliResult bad = run_cli(base + " --output nope --out " + quote(scratch / "bad"), scratch);
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.err.find("--output: unknown output 'nope' (outputs: step, line)"),
              std::string::npos)
        << bad.err;
    EXPECT_FALSE(fs::exists(scratch / "bad/step_000000.png"));
}

}  // namespace
}  // namespace cocotte::testing
