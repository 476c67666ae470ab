// The studio itself under xvfb-run: it opens the default scene, plays, writes a screenshot
// that is not blank, and exits 0; plus the command-line errors that need no display.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "../support/process.hpp"
#include "../support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
using cocotte::test_support::quote;
using cocotte::test_support::read_text;
using StudioResult = cocotte::test_support::ProcessResult;

class StudioRun : public ::testing::Test {
  protected:
    void SetUp() override { fs::create_directories(dir_ / "config"); }

    // A private config folder, so a test never reads or rewrites a person's settings.
    StudioResult run(const std::string& arguments, bool with_display) const {
        std::string command = "XDG_CONFIG_HOME=" + quote((dir_ / "config").string()) + " ";
        if (with_display) command += std::string(cocotte::test_support::kXvfbRun) + " ";
        command += quote(COCOTTE_STUDIO) + " " + arguments;
        return cocotte::test_support::run_command(command, scratch_);
    }
    cocotte::test_support::ScratchDir scratch_;
    fs::path dir_ = scratch_.path();
};

TEST_F(StudioRun, UnknownSceneIsBadUsageWithAMessage) {
    const StudioResult result = run("--scene no-such-scene", false);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.err.find("unknown scene 'no-such-scene'"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("pusher-table"), std::string::npos) << result.err;
}

// Bad usage fails before a window opens, so these need no display.
TEST_F(StudioRun, AnUnknownFlagIsBadUsageNamedLikeCocottesOwn) {
    const StudioResult result = run("--scen step", false);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("cocotte-studio: error: unknown option '--scen' (did you mean "
                              "--scene?)"),
              std::string::npos)
        << result.err;
    // A value out of range is bad input, as in `cocotte generate --points 0`: exit 1, named
    // by the scene's own range before any window opens.
    const StudioResult range = run("--points 0", false);
    EXPECT_EQ(range.exit_code, 1) << range.err;
    EXPECT_NE(range.err.find("--points: parameter 'points' must be"), std::string::npos)
        << range.err;
}

TEST_F(StudioRun, AnUnknownLayoutIsBadUsage) {
    const StudioResult result = run("--layout presentatoin", false);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("did you mean presentation?"), std::string::npos) << result.err;
}

TEST_F(StudioRun, AnUnknownExplanationIsBadUsage) {
    const StudioResult result = run("--explain detial", false);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("--explain: unknown explanation 'detial'"), std::string::npos)
        << result.err;
    EXPECT_NE(result.err.find("did you mean detail?"), std::string::npos) << result.err;
}

TEST_F(StudioRun, AReplaySpeedNotOfferedIsBadUsage) {
    const StudioResult result = run("--replay-speed 3", false);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("--replay-speed must be one of 0.25x, 0.5x, 1x, 2x, got '3'"),
              std::string::npos)
        << result.err;
}

TEST_F(StudioRun, HelpExitsZero) {
    const StudioResult result = run("--help", false);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.out.find("--scene"), std::string::npos) << result.out;
}

TEST_F(StudioRun, PlaysTheDefaultSceneAndWritesAScreenshot) {
    COCOTTE_SKIP_WITHOUT_XVFB();
    const fs::path png = dir_ / "studio.png";
    const StudioResult result =
        run("--scene pusher-table --points 120 --seed 3 --play --width 1280 "
            "--height 720 --quit-after-frames 90 --screenshot " +
                quote(png.string()),
            true);
    ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
    ASSERT_TRUE(fs::exists(png)) << result.out << result.err;

    int width = 0;
    int height = 0;
    int channels = 0;
    unsigned char* pixels = stbi_load(png.c_str(), &width, &height, &channels, 4);
    ASSERT_NE(pixels, nullptr);
    EXPECT_EQ(width, 1280);
    EXPECT_EQ(height, 720);
    // Not blank: the panels, axes, points in several set colours and the scene's bodies.
    std::set<std::uint32_t> colours;
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    for (std::size_t i = 0; i < count; ++i) {
        const unsigned char* p = pixels + 4 * i;
        colours.insert((std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2]);
    }
    stbi_image_free(pixels);
    EXPECT_GT(colours.size(), 50u);
}

TEST_F(StudioRun, DamagedSettingsFallBackAndAreKeptAside) {
    COCOTTE_SKIP_WITHOUT_XVFB();
    const fs::path settings = dir_ / "config" / "cocotte-studio" / "settings.json";
    fs::create_directories(settings.parent_path());
    std::ofstream(settings) << "{ not json";
    const StudioResult result = run("--scene step --points 30 --quit-after-frames 2", true);
    EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
    fs::path aside = settings;
    aside += ".bad";
    EXPECT_EQ(read_text(aside), "{ not json");
}

}  // namespace
