// A frame with more than 65 536 vertices (thousands of points) renders instead of aborting in
// ImGui's 16-bit index check: the shared OpenGL 2 renderer honours vertex offsets.
#include <gtest/gtest.h>

#include <filesystem>

#include "../headless/cli_runner.hpp"

namespace cocotte::testing {
namespace {

TEST(RenderLarge, ThousandsOfPointsRenderWithoutAborting) {
    ScratchDir scratch("render-large");
    const std::string out = scratch / "frames";
    const auto result = run_cli(
        "render --scene step --points 6000 --seed 1 --every 1000000 "
        "--size 640x400 --out " +
            quote(out),
        scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    // The start and the classified state, named by their steps.
    const auto frames = frames_in(out);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames.front().filename(), "step_000000.png");
    EXPECT_NE(frames.back().filename(), "step_000000.png");
}

}  // namespace
}  // namespace cocotte::testing
