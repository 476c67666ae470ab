// The studio's compare mode driven by `--compare` and `--script` under xvfb-run: both runs
// learned, the playback stepping the compare step with both runs in step by phase, the frame
// drawn side by side (each half its own run), the same steps as `cocotte render --compare`.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <cocotte/views/compare.hpp>

#include "../support/datasets.hpp"
#include "../support/imgui_frame.hpp"
#include "../support/process.hpp"
#include "../support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
namespace views = cocotte::views;
using cocotte::test_support::quote;

struct Image {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgb;
};

Image decode(const fs::path& png) {
    Image image;
    int channels = 0;
    unsigned char* data = stbi_load(png.c_str(), &image.width, &image.height, &channels, 3);
    if (data == nullptr) return image;
    image.rgb.assign(data, data + static_cast<std::size_t>(image.width) * image.height * 3);
    stbi_image_free(data);
    return image;
}

// The share of the pixels of `a` in box `ra` that differ from those of box `rb` (same size).
double differing_share(const Image& image, views::Rect ra, views::Rect rb) {
    const int w = static_cast<int>(ra.width());
    const int h = static_cast<int>(ra.height());
    std::size_t differ = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const auto at = [&](views::Rect r, int c) {
                const auto px = static_cast<std::size_t>(r.min.x) + static_cast<std::size_t>(x);
                const auto py = static_cast<std::size_t>(r.min.y) + static_cast<std::size_t>(y);
                return image.rgb[(py * static_cast<std::size_t>(image.width) + px) * 3 +
                                 static_cast<std::size_t>(c)];
            };
            bool same = true;
            for (int c = 0; c < 3; ++c) same = same && at(ra, c) == at(rb, c);
            differ += same ? 0 : 1;
        }
    }
    return static_cast<double>(differ) / std::max(1, w * h);
}

std::vector<std::map<std::string, std::string>> states(const std::string& out) {
    std::vector<std::map<std::string, std::string>> list;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("state ", 0) != 0) continue;
        std::map<std::string, std::string> state;
        std::istringstream words(line.substr(6));
        for (std::string word; words >> word;) {
            const std::size_t eq = word.find('=');
            if (eq != std::string::npos) state[word.substr(0, eq)] = word.substr(eq + 1);
        }
        list.push_back(state);
    }
    return list;
}

fs::path cocotte_cli() {
    return fs::path(COCOTTE_STUDIO).parent_path().parent_path().parent_path() / "headless" /
           "cocotte";
}

TEST(StudioCompare, BadOptionSetsAreRefusedBeforeAWindowOpens) {
    cocotte::test_support::ScratchDir scratch("studio-compare-usage");
    const auto run = [&](const std::string& arguments) {
        return cocotte::test_support::run_program(COCOTTE_STUDIO, arguments, scratch);
    };
    const auto one = run("--compare A=");
    EXPECT_EQ(one.exit_code, 2);
    EXPECT_NE(one.err.find("--compare expects two option sets"), std::string::npos) << one.err;
    const auto unknown = run("--compare A= 'B=--tress 3'");
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("--compare B: unknown option '--tress'"), std::string::npos)
        << unknown.err;
    const auto value = run("--compare A= 'B=--trees 0'");
    EXPECT_EQ(value.exit_code, 1);
    EXPECT_NE(value.err.find("--compare B: --trees"), std::string::npos) << value.err;
}

TEST(StudioCompare, ScriptedCompareOfTheArmDataShowsBothRunsInStep) {
    COCOTTE_SKIP_WITHOUT_XVFB();
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    cocotte::test_support::ScratchDir scratch("studio-compare");
    const fs::path dir = scratch.path();
    fs::create_directories(dir / "config");
    std::ofstream(dir / "script.txt") << "1 state\n"
                                         "3 key Right\n"
                                         "5 state\n"
                                         "7 key End\n"
                                         "9 state\n"
                                         "9 screenshot panels.png\n"
                                         "11 key Tab\n"
                                         "13 state\n"
                                         "13 screenshot compare.png\n"
                                         "14 quit\n";
    const std::string sets = "--compare A= 'B=--metric euclidean'";
    const std::string data = "--data " + quote(cocotte::test_support::arm_file("training.csv")) +
                             " --structure " +
                             quote(cocotte::test_support::arm_file("structure.txt"));
    const auto run = cocotte::test_support::run_command(
        "cd " + quote(dir.string()) + " && XDG_CONFIG_HOME=" + quote((dir / "config").string()) +
            " " + cocotte::test_support::kXvfbRun + " " + quote(COCOTTE_STUDIO) + " " + data +
            " --width 1280 --height 720 " + sets + " --script " +
            quote((dir / "script.txt").string()),
        scratch);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto seen = states(run.out);
    ASSERT_EQ(seen.size(), 4u) << run.out;
    for (const auto& state : seen) {
        EXPECT_EQ(state.at("compare"), "1");
        EXPECT_EQ(state.at("a"), "A");
        EXPECT_EQ(state.at("b"), "B");
        // The keys and the panel's playback move the compare step.
        EXPECT_EQ(state.at("step"), state.at("compare_step"));
        EXPECT_EQ(state.at("steps"), state.at("compare_steps"));
    }
    EXPECT_EQ(seen[0].at("compare_step"), "0");
    EXPECT_EQ(seen[0].at("phase"), "start");
    EXPECT_EQ(seen[1].at("compare_step"), "1");
    EXPECT_EQ(seen[1].at("phase"), "merging");
    EXPECT_EQ(seen[1].at("a_step"), "1");
    EXPECT_EQ(seen[1].at("b_step"), "1");
    EXPECT_EQ(seen[2].at("compare_step"), seen[2].at("compare_steps"));
    EXPECT_EQ(seen[2].at("phase"), "classifier");

    // The same compare headless: the same compare steps, and each run's last step.
    const auto render = cocotte::test_support::run_command(
        quote(cocotte_cli().string()) + " render " + data + " " + sets + " --every 1000000 --out " +
            quote((dir / "frames").string()),
        scratch);
    ASSERT_EQ(render.exit_code, 0) << render.err;
    std::ifstream csv(dir / "frames" / "frames.csv");
    std::string last;
    for (std::string line; std::getline(csv, line);) last = line;
    const std::string expected = "1," + seen[2].at("compare_steps") + ",classifier," +
                                 seen[2].at("a_step") + ",classified," + seen[2].at("b_step") +
                                 ",classified";
    EXPECT_EQ(last, expected);

    // With the panels hidden the compare fills the window as compute_compare_layout says: each
    // half draws its own run (four skills against five), so the halves differ.
    const Image image = decode(dir / "compare.png");
    ASSERT_EQ(image.width, 1280);
    ASSERT_EQ(image.height, 720);
    const cocotte::test_support::ImGuiFrame imgui;
    ASSERT_TRUE(imgui.theme_font_loaded());
    const views::CompareLayout layout =
        views::compute_compare_layout(views::Rect{ImVec2(0, 0), ImVec2(1280, 720)});
    EXPECT_GT(differing_share(image, layout.data[0], layout.data[1]), 0.01);
    EXPECT_GT(differing_share(image, layout.summary[0], layout.summary[1]), 0.001);
    // The panel screenshot has the side panel on the left, the compare to its right.
    const Image panels = decode(dir / "panels.png");
    ASSERT_EQ(panels.width, 1280);
}

}  // namespace
