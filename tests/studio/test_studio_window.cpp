// The studio itself under xvfb-run: it opens the default scene, plays, writes a screenshot
// that is not blank, and exits 0; plus the command-line errors that need no display.
#include <gtest/gtest.h>
#include <stb_image.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct StudioResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

std::string quote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

bool have_xvfb() {
    return std::system("command -v xvfb-run >/dev/null 2>&1") == 0;
}

class StudioRun : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("cocotte-studio-test-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "config");
    }
    void TearDown() override { fs::remove_all(dir_); }

    // A private config folder, so a test never reads or rewrites a person's settings.
    StudioResult run(const std::string& arguments, bool with_display) const {
        std::string command = "XDG_CONFIG_HOME=" + quote((dir_ / "config").string()) + " ";
        if (with_display) command += "xvfb-run -a -s '-screen 0 1400x900x24' ";
        command += quote(COCOTTE_STUDIO) + " " + arguments + " >" +
                   quote((dir_ / "out.txt").string()) + " 2>" + quote((dir_ / "err.txt").string());
        const int status = std::system(command.c_str());
        StudioResult result;
        result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        result.out = read(dir_ / "out.txt");
        result.err = read(dir_ / "err.txt");
        return result;
    }
    fs::path dir_;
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

TEST_F(StudioRun, HelpExitsZero) {
    const StudioResult result = run("--help", false);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.out.find("--scene"), std::string::npos) << result.out;
}

TEST_F(StudioRun, PlaysTheDefaultSceneAndWritesAScreenshot) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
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
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    const fs::path settings = dir_ / "config" / "cocotte-studio" / "settings.json";
    fs::create_directories(settings.parent_path());
    std::ofstream(settings) << "{ not json";
    const StudioResult result = run("--scene step --points 30 --quit-after-frames 2", true);
    EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
    fs::path aside = settings;
    aside += ".bad";
    EXPECT_EQ(read(aside), "{ not json");
}

}  // namespace
