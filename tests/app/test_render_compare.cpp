// `cocotte render --compare`: two option sets learned on the same data, drawn side by side:
// the frames repeat byte for byte, each half shows its own run, the phases stay in step, and
// bad usage names the option.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <sstream>

#include <cocotte/views/compare.hpp>

#include "../headless/cli_runner.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::testing {
namespace {

struct Pixels {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

Pixels decode(const std::filesystem::path& png) {
    const std::string bytes = read_text(png);
    Pixels image;
    int channels = 0;
    unsigned char* data = stbi_load_from_memory(
        reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()),
        &image.width, &image.height, &channels, 3);
    if (data == nullptr) return image;
    image.rgb.assign(data, data + static_cast<std::size_t>(image.width) * image.height * 3);
    stbi_image_free(data);
    return image;
}

// The pixels of `box`, row by row.
std::vector<unsigned char> crop(const Pixels& image, views::Rect box) {
    std::vector<unsigned char> pixels;
    for (int y = static_cast<int>(box.min.y); y < static_cast<int>(box.max.y); ++y) {
        const auto row =
            image.rgb.begin() +
            (static_cast<std::ptrdiff_t>(y) * image.width + static_cast<int>(box.min.x)) * 3;
        pixels.insert(pixels.end(), row, row + static_cast<std::ptrdiff_t>(box.width()) * 3);
    }
    return pixels;
}

// The share of pixels of two crops of one size that differ.
double differing_share(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    if (a.size() != b.size() || a.empty()) return 1.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < a.size(); i += 3)
        count += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
    return static_cast<double>(count) / static_cast<double>(a.size() / 3);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> fields;
        std::istringstream fields_in(line);
        for (std::string field; std::getline(fields_in, field, ',');) fields.push_back(field);
        rows.push_back(fields);
    }
    return rows;
}

TEST(RenderCompare, FramesRepeatExactlyAndFollowBothRunsInStep) {
    ScratchDir scratch("render-compare");
    const std::string args =
        "render --scene pusher-table --points 30 --seed 1 --size 640x400 --every 4 "
        "--compare A= 'B=--metric euclidean --trees 10' --out ";
    const CliResult first = run_cli(args + quote(scratch / "a"), scratch);
    ASSERT_EQ(first.exit_code, 0) << first.err;
    ASSERT_EQ(run_cli(args + quote(scratch / "b"), scratch).exit_code, 0);
    const auto a = frames_in(scratch / "a");
    const auto b = frames_in(scratch / "b");
    ASSERT_GT(a.size(), 3u);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Pixels image = decode(a[i]);
        EXPECT_EQ(image.width, 640);
        EXPECT_EQ(image.height, 400);
        EXPECT_EQ(read_text(a[i]), read_text(b[i])) << a[i].filename() << " differs between runs";
    }
    const std::string csv = read_text(scratch.path() / "a" / "frames.csv");
    EXPECT_EQ(csv, read_text(scratch.path() / "b" / "frames.csv"));
    const auto rows = csv_rows(csv);
    ASSERT_EQ(rows.size(), a.size() + 1);
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "frame,step,phase,a_step,a_event,b_step,b_event");
    // Every 4th compare step and the last; both runs in the frame's phase: the start at 0,
    // the classifier at the end; each run's own step never goes back.
    std::size_t a_step = 0, b_step = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 7u) << "line " << i + 1;
        EXPECT_EQ(rows[i][0], std::to_string(i - 1));
        EXPECT_EQ(a[i - 1].filename(), frame_name(std::stoul(rows[i][1])));
        EXPECT_GE(std::stoul(rows[i][3]), a_step);
        EXPECT_GE(std::stoul(rows[i][5]), b_step);
        a_step = std::stoul(rows[i][3]);
        b_step = std::stoul(rows[i][5]);
    }
    EXPECT_EQ(rows[1][2], "start");
    EXPECT_EQ(rows.back()[2], "classifier");
    EXPECT_EQ(rows.back()[4], "classified");
    EXPECT_EQ(rows.back()[6], "classified");
    EXPECT_NE(first.err.find("compare steps"), std::string::npos) << first.err;
}

// The same options on both sides draw the same halves; --metric euclidean on the arm data
// (four skills against five) draws another right half, while the left half stays the same.
TEST(RenderCompare, EachHalfDrawsItsOwnRun) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    ScratchDir scratch("render-compare-arm");
    const std::string args = "render --data " + quote(arm_file("training.csv")) + " --structure " +
                             quote(arm_file("structure.txt")) +
                             " --size 1280x720 --every 100000 --compare A= ";
    const CliResult same = run_cli(args + "B= --out " + quote(scratch / "same"), scratch);
    ASSERT_EQ(same.exit_code, 0) << same.err;
    const CliResult other =
        run_cli(args + "'B=--metric euclidean' --out " + quote(scratch / "other"), scratch);
    ASSERT_EQ(other.exit_code, 0) << other.err;
    const auto same_frames = frames_in(scratch / "same");
    const auto other_frames = frames_in(scratch / "other");
    ASSERT_EQ(same_frames.size(), 2u);  // the start and the classified state
    ASSERT_EQ(other_frames.size(), 2u);
    const Pixels same_last = decode(same_frames.back());
    const Pixels other_last = decode(other_frames.back());
    ASSERT_EQ(same_last.width, 1280);
    ASSERT_EQ(other_last.width, 1280);
    const test_support::ImGuiFrame imgui;  // the renderer's font, for the layout's text sizes
    ASSERT_TRUE(imgui.theme_font_loaded());
    const views::CompareLayout layout =
        views::compute_compare_layout(views::Rect{ImVec2(0, 0), ImVec2(1280, 720)});
    ASSERT_EQ(layout.data[0].width(), layout.data[1].width());
    for (const auto& [name, box] : {std::pair{"data", layout.data}, {"skills", layout.skills}}) {
        // The halves' float coordinates round apart at a few anti-aliased edges (the same
        // circle 636 px to the right covers its pixels by other fractions): 0.2 % at most
        // (0.18 % in the skills since their note names the neighbour rule over two lines).
        EXPECT_LT(differing_share(crop(same_last, box[0]), crop(same_last, box[1])), 0.002)
            << "the same options draw the same " << name << " in both halves";
        EXPECT_EQ(differing_share(crop(same_last, box[0]), crop(other_last, box[0])), 0.0)
            << "the defaults' " << name << " stay the same";
        EXPECT_GT(differing_share(crop(other_last, box[0]), crop(other_last, box[1])), 0.01)
            << "euclidean's " << name << " differ from the defaults'";
    }
    // Their own numbers: the frames.csv's last line names each run's last step.
    const auto rows = csv_rows(read_text(scratch.path() / "other" / "frames.csv"));
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_NE(rows.back()[3], rows.back()[5]) << "the metric changes the run's length";
}

TEST(RenderCompare, BadUsageNamesTheOption) {
    ScratchDir scratch("render-compare-usage");
    const std::string args = "render --scene step --points 20 --out " + quote(scratch / "f") + " ";
    struct Case {
        std::string arguments;
        int exit_code;
        std::string message;
    };
    for (const Case& c : std::vector<Case>{
             {"--compare A=", 2, "--compare expects two option sets"},
             {"--compare 'A B=' B=", 2, "--compare expects NAME="},
             {"--compare =--trees B=", 2, "--compare expects NAME="},
             {"--compare A= 'B=--tress 3'", 2, "--compare B: unknown option '--tress'"},
             {"--compare A= 'B=--points 3'", 2, "--compare B: --points"},
             {"--compare A= A=--no-artifact-filter", 2, "both option sets are named 'A'"},
             {"--compare A= 'B=--trees 0'", 1, "--compare B: --trees"},
             {"--compare A= B= --save-model m.json", 2, "--save-model"},
         }) {
        const CliResult result = run_cli(args + c.arguments, scratch);
        EXPECT_EQ(result.exit_code, c.exit_code) << c.arguments << "\n" << result.err;
        EXPECT_NE(result.err.find(c.message), std::string::npos) << c.arguments << "\n"
                                                                 << result.err;
    }
    EXPECT_FALSE(std::filesystem::exists(scratch.path() / "f" / "frames.csv"));
}

}  // namespace
}  // namespace cocotte::testing
