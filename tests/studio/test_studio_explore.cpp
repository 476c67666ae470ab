// Explore mode in the studio under xvfb-run: `--explore` starts the exploration once the scene
// is learned, the window draws it while the worker runs (a screenshot mid-run, paused after
// round 1, shows that round's chosen experiments marked), and it goes on to the end when
// resumed, with the files of `cocotte explore`.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.hpp"
#include "../support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
using cocotte::test_support::quote;
using Words = std::map<std::string, std::string>;

std::vector<Words> lines_of(const std::string& out, const std::string& kind) {
    std::vector<Words> list;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(kind + " ", 0) != 0) continue;
        Words words;
        std::istringstream in(line.substr(kind.size() + 1));
        for (std::string word; in >> word;) {
            const std::size_t eq = word.find('=');
            if (eq != std::string::npos) words[word.substr(0, eq)] = word.substr(eq + 1);
        }
        list.push_back(words);
    }
    return list;
}

// Pixels of the chosen experiments' red (the theme's `refused`, 215, 25, 28) inside a box.
int chosen_red_pixels(const fs::path& png, const Words& box) {
    int width = 0, height = 0, channels = 0;
    unsigned char* data = stbi_load(png.c_str(), &width, &height, &channels, 3);
    if (data == nullptr) return -1;
    int count = 0;
    for (int y = static_cast<int>(std::stof(box.at("y0"))); y < std::stof(box.at("y1")); ++y) {
        for (int x = static_cast<int>(std::stof(box.at("x0"))); x < std::stof(box.at("x1")); ++x) {
            const unsigned char* p =
                data + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                        static_cast<std::size_t>(x)) *
                           3;
            if (std::abs(p[0] - 215) < 8 && std::abs(p[1] - 25) < 8 && std::abs(p[2] - 28) < 8)
                ++count;
        }
    }
    stbi_image_free(data);
    return count;
}

TEST(StudioExplore, AScreenshotMidRunThenTheRestOnResume) {
    COCOTTE_SKIP_WITHOUT_XVFB();
    cocotte::test_support::ScratchDir scratch;
    const fs::path dir = scratch.path();
    fs::create_directories(dir / "config");
    std::ofstream(dir / "script.txt") << "1 wait\n"
                                         "2 state\n"
                                         "2 boxes\n"
                                         "2 screenshot mid.png\n"
                                         "3 explore resume\n"
                                         "4 wait\n"
                                         "5 state\n"
                                         "5 quit\n";
    const std::string spec =
        "--budget 60 --start 30 --batch 15 --strategy frontier --seed 3 --test-points 300 "
        "--pause-after 1 -o out";
    // --max-frames: an exploration that never ends fails the test instead of hanging it.
    const auto result = cocotte::test_support::run_command(
        "cd " + quote(dir.string()) + " && XDG_CONFIG_HOME=" + quote((dir / "config").string()) +
            " " + cocotte::test_support::kXvfbRun + " " + quote(COCOTTE_STUDIO) +
            " --scene pusher-table --points 60 --set x_initial_min=1.0 --set x_initial_max=2.0 "
            "--width 1280 --height 720 --explore " +
            quote(spec) + " --max-frames 100000 --script " + quote((dir / "script.txt").string()),
        scratch);
    ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
    const auto states = lines_of(result.out, "state");
    ASSERT_EQ(states.size(), 2u) << result.out;
    // Mid-run: paused after round 1 (30 random, then 15 chosen), round 2 still to come.
    EXPECT_EQ(states[0].at("explore"), "1");
    EXPECT_EQ(states[0].at("explore_phase"), "paused");
    EXPECT_EQ(states[0].at("explore_rounds"), "2/3");
    EXPECT_EQ(states[0].at("explore_experiments"), "45/60");
    EXPECT_EQ(states[0].at("explore_visible"), "1");
    EXPECT_EQ(states[1].at("explore_phase"), "done");
    EXPECT_EQ(states[1].at("explore_rounds"), "3/3");
    EXPECT_EQ(states[1].at("explore_experiments"), "60/60");

    std::map<std::string, Words> boxes;
    for (const Words& box : lines_of(result.out, "box")) boxes[box.at("name")] = box;
    ASSERT_TRUE(boxes.contains("explore_inputs")) << result.out;
    ASSERT_TRUE(boxes.contains("explore_curves")) << result.out;
    EXPECT_GE(std::stof(boxes.at("explore_inputs").at("x0")), 250.0f) << "right of the panel";
    EXPECT_LE(std::stof(boxes.at("explore_inputs").at("x1")),
              std::stof(boxes.at("explore_curves").at("x0")));
    // Round 1's 15 chosen experiments are marked (plus the legend's swatch): discs of radius 5
    // have about 80 pixels each, some hidden under others or at the plot's edge.
    const int red = chosen_red_pixels(dir / "mid.png", boxes.at("explore_inputs"));
    EXPECT_GT(red, 15 * 30) << "the chosen experiments' markers";
    EXPECT_EQ(chosen_red_pixels(dir / "mid.png", boxes.at("explore_curves")), 0)
        << "the curves use the palette, not the chosen red";
    // The files of every finished round, as `cocotte explore -o` writes them.
    std::ifstream curve(dir / "out" / "curve.csv");
    std::string header, round0, round1, round2;
    std::getline(curve, header);
    std::getline(curve, round0);
    std::getline(curve, round1);
    std::getline(curve, round2);
    EXPECT_TRUE(round2.starts_with("frontier,2,60,")) << round2;
}

TEST(StudioExploreOptions, ABadSpecExitsTwoNamingTheOption) {
    cocotte::test_support::ScratchDir scratch;
    const auto bad = cocotte::test_support::run_program(
        COCOTTE_STUDIO, "--scene pusher-table --explore '--budget 10 --start 20'", scratch);
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_NE(bad.err.find("--explore: --start must be"), std::string::npos) << bad.err;
}

}  // namespace
