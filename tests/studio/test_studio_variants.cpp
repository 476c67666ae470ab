// The studio on COCOTTE+ and on batches, under xvfb-run with --script: a steal and a rolled-back
// merge shown step by step, the very pixels `cocotte render` draws headless for those steps.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.hpp"
#include "../support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
using cocotte::test_support::quote;
using cocotte::test_support::read_text;
using Outcome = cocotte::test_support::ProcessResult;

fs::path cocotte_cli() {
    return fs::path(COCOTTE_STUDIO).parent_path().parent_path().parent_path() / "headless" /
           "cocotte";
}

struct Image {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgb;
    int at(int x, int y, int c) const {
        return rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                       3 +
                   static_cast<std::size_t>(c)];
    }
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

// Pixels of `colour` (within 40 per channel) in the image: a ring colour drawn or not.
std::size_t pixels_near(const Image& image, int r, int g, int b) {
    std::size_t count = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (std::abs(image.at(x, y, 0) - r) < 40 && std::abs(image.at(x, y, 1) - g) < 40 &&
                std::abs(image.at(x, y, 2) - b) < 40)
                ++count;
        }
    }
    return count;
}

// The step (steps applied) of the first frame whose event is `event`, in render's frames.csv.
std::optional<std::size_t> step_of_event(const fs::path& frames_csv, const std::string& event) {
    std::istringstream lines(read_text(frames_csv));
    std::string line;
    std::getline(lines, line);  // frame,step,event,caption
    while (std::getline(lines, line)) {
        std::vector<std::string> fields;
        std::istringstream row(line);
        for (std::string field; fields.size() < 3 && std::getline(row, field, ',');)
            fields.push_back(field);
        if (fields.size() == 3 && fields[2] == event) return std::stoul(fields[1]);
    }
    return std::nullopt;
}

class StudioVariants : public ::testing::Test {
  protected:
    void SetUp() override {
        COCOTTE_SKIP_WITHOUT_XVFB();
        scratch_.emplace();
        dir_ = scratch_->path();
        fs::create_directories(dir_ / "config");
    }
    void TearDown() override { scratch_.reset(); }

    // x, y with precision 0.1 on y: data.csv and structure.txt in the scratch folder.
    std::string write_data(const std::vector<std::pair<double, double>>& rows) const {
        std::ofstream csv(dir_ / "data.csv");
        csv << "x, y, y_prec\n";
        for (const auto& [x, y] : rows) csv << x << ", " << y << ", 0.1\n";
        std::ofstream(dir_ / "structure.txt") << "x\ny y_prec\n\ny\n";
        return "--data " + quote((dir_ / "data.csv").string()) + " --structure " +
               quote((dir_ / "structure.txt").string());
    }

    // Every step rendered (its event in frames.csv), and the frame of step `step`.
    Outcome render(const std::string& arguments, std::size_t every) const {
        return shell(quote(cocotte_cli().string()) + " render " + arguments +
                     " --layout studio --captions --size 980x720 --every " + std::to_string(every) +
                     " --out " + quote((dir_ / "frames").string()));
    }

    // The studio at step `step` (Home, then Right that many times), its screenshot `png`.
    Outcome studio_at(const std::string& arguments, std::size_t step, const std::string& png) {
        std::ostringstream script;
        // One key every other frame: a key each frame right after the learning ends loses one.
        script << "1 wait\n2 key Home\n";
        std::size_t frame = 4;
        for (std::size_t k = 0; k < step; ++k, frame += 2) script << frame << " key Right\n";
        script << frame + 1 << " screenshot " << png << "\n" << frame + 1 << " quit\n";
        const fs::path file = dir_ / "script.txt";
        std::ofstream(file) << script.str();
        return shell("cd " + quote(dir_.string()) + " && XDG_CONFIG_HOME=" +
                     quote((dir_ / "config").string()) + " " + cocotte::test_support::kXvfbRun +
                     " " + quote(COCOTTE_STUDIO) + " " + arguments +
                     " --width 1280 --height 720 --layout studio --script " + quote(file.string()));
    }

    Outcome shell(const std::string& command) const {
        return cocotte::test_support::run_command(command, *scratch_);
    }

    // The studio's views right of its 300-pixel panel against render's frame of that step:
    // the same picture (ViewsBesideThePanelEqualAHeadlessFrameOfTheirSize's tolerance).
    // `blinking`: a rolled-back merge's ring blinks with the studio's clock, which the studio's
    // keys and render's frames reach at different phases; only those ring pixels may differ.
    void expect_same_as_render(const Image& window, const Image& headless,
                               bool blinking = false) const {
        ASSERT_EQ(window.width, 1280);
        ASSERT_EQ(headless.width, 980);
        ASSERT_EQ(window.height, headless.height);
        std::size_t differing = 0;
        int worst = 0;
        for (int y = 0; y < 720; ++y) {
            for (int x = 0; x < 980; ++x) {
                int d = 0;
                for (int c = 0; c < 3; ++c)
                    d = std::max(d, std::abs(window.at(x + 300, y, c) - headless.at(x, y, c)));
                if (d > 0) ++differing;
                worst = std::max(worst, d);
            }
        }
        if (!blinking) {
            EXPECT_LE(worst, 1) << differing << " pixels differ";
        }
        EXPECT_LT(differing, 500u);
    }

    std::optional<cocotte::test_support::ScratchDir> scratch_;
    fs::path dir_;
};

// VARIANTS.md A.8's six points: the second pair popped is the steal of p3 by p2.
TEST_F(StudioVariants, AStealIsShownWithTheStolenPointsAndTheTree) {
    ASSERT_TRUE(fs::exists(cocotte_cli())) << cocotte_cli() << ": build the cocotte target too";
    const std::string data =
        write_data({{1.0, 0.0}, {2.0, 0.0}, {2.9, 0.0}, {3.0, 0.5}, {4.1, 0.5}, {5.3, 0.5}});
    const std::string options = data + " --mode cocotte-plus --trees 10 --explain detail";
    const Outcome frames = render(options, 1);
    ASSERT_EQ(frames.exit_code, 0) << frames.out << frames.err;
    const std::optional<std::size_t> steal = step_of_event(dir_ / "frames/frames.csv", "stolen");
    ASSERT_TRUE(steal.has_value()) << read_text(dir_ / "frames/frames.csv");
    // After the tries of the second pair popped, the steal of A.8.
    EXPECT_GT(*steal, 2u);
    const Outcome shot = studio_at(options, *steal, "steal.png");
    ASSERT_EQ(shot.exit_code, 0) << shot.out << shot.err;
    const Image window = decode(dir_ / "steal.png");
    char name[32];
    std::snprintf(name, sizeof name, "step_%06zu.png", *steal);
    const Image headless = decode(dir_ / "frames" / name);
    expect_same_as_render(window, headless);
    // The theme's steal orange (230, 110, 0): the stolen point's ring and the tree's line.
    EXPECT_GT(pixels_near(headless, 230, 110, 0), 40u);
    if (const char* keep = std::getenv("COCOTTE_KEEP_SHOTS")) {
        fs::copy_file(dir_ / "steal.png", fs::path(keep) / "studio-steal.png",
                      fs::copy_options::overwrite_existing);
    }
}

// The same six points: the try that wins (leaf p3 of A into p2), a step before the steal, as the
// headless render draws it; and the first batch of two, its later rows hidden.
TEST_F(StudioVariants, AStealTriedAndALaterBatchsRowsAreShownAsRender) {
    ASSERT_TRUE(fs::exists(cocotte_cli())) << cocotte_cli() << ": build the cocotte target too";
    const std::string data =
        write_data({{1.0, 0.0}, {2.0, 0.0}, {2.9, 0.0}, {3.0, 0.5}, {4.1, 0.5}, {5.3, 0.5}});
    const std::string options = data + " --mode cocotte-plus --trees 10 --explain detail";
    ASSERT_EQ(render(options, 1).exit_code, 0);
    const std::optional<std::size_t> steal = step_of_event(dir_ / "frames/frames.csv", "stolen");
    ASSERT_TRUE(steal.has_value());
    const std::size_t tried = *steal - 1;
    ASSERT_EQ(step_of_event(dir_ / "frames/frames.csv", "steal tried").has_value(), true);
    const Outcome shot = studio_at(options, tried, "tried.png");
    ASSERT_EQ(shot.exit_code, 0) << shot.out << shot.err;
    char name[32];
    std::snprintf(name, sizeof name, "step_%06zu.png", tried);
    expect_same_as_render(decode(dir_ / "tried.png"), decode(dir_ / "frames" / name));
    const std::string batches = data + " --mode cocotte-plus --batches 2 --trees 10";
    fs::remove_all(dir_ / "frames");
    ASSERT_EQ(render(batches, 1).exit_code, 0);
    const Outcome first = studio_at(batches, 2, "batch.png");
    ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
    expect_same_as_render(decode(dir_ / "batch.png"), decode(dir_ / "frames/step_000002.png"));
    if (const char* keep = std::getenv("COCOTTE_KEEP_SHOTS")) {
        fs::copy_file(dir_ / "tried.png", fs::path(keep) / "studio-steal-tried.png",
                      fs::copy_options::overwrite_existing);
        fs::copy_file(dir_ / "batch.png", fs::path(keep) / "studio-batch-1.png",
                      fs::copy_options::overwrite_existing);
    }
}

// Issue 15: COCOTTE+'s second pass over the pairs (--plus-passes until-stable) begins at a step
// of its own: the studio shows it as `render` draws it, the pass marker in the timeline's teal.
// Seven points (test_plus.cpp's second_pass_merges): pass 1 leaves two points apart that pass 2
// merges.
TEST_F(StudioVariants, ASecondPassStartIsShownAsRender) {
    ASSERT_TRUE(fs::exists(cocotte_cli())) << cocotte_cli() << ": build the cocotte target too";
    const std::string data = write_data(
        {{3.0, 0.5}, {4.2, 0.0}, {0.1, 0.0}, {1.8, 0.0}, {1.9, 1.0}, {0.2, 0.0}, {2.0, 0.0}});
    const std::string options =
        data + " --mode cocotte-plus --plus-passes until-stable --trees 10 --explain detail";
    ASSERT_EQ(render(options, 1).exit_code, 0);
    // The second "pass started" row of frames.csv (every step is a frame: row k is step k).
    std::istringstream lines(read_text(dir_ / "frames/frames.csv"));
    std::vector<std::size_t> starts;
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
        std::vector<std::string> fields;
        std::istringstream row(line);
        for (std::string field; fields.size() < 3 && std::getline(row, field, ',');)
            fields.push_back(field);
        if (fields.size() == 3 && fields[2] == "pass started")
            starts.push_back(std::stoul(fields[1]));
    }
    ASSERT_EQ(starts.size(), 3u) << read_text(dir_ / "frames/frames.csv");
    EXPECT_EQ(starts[0], 1u);
    const Outcome shot = studio_at(options, starts[1], "pass.png");
    ASSERT_EQ(shot.exit_code, 0) << shot.out << shot.err;
    char name[32];
    std::snprintf(name, sizeof name, "step_%06zu.png", starts[1]);
    const Image headless = decode(dir_ / "frames" / name);
    expect_same_as_render(decode(dir_ / "pass.png"), headless);
    // The theme's pass teal (0, 135, 150): the markers, the key's swatch and the badge.
    EXPECT_GT(pixels_near(headless, 0, 135, 150), 40u);
    if (const char* keep = std::getenv("COCOTTE_KEEP_SHOTS")) {
        fs::copy_file(dir_ / "pass.png", fs::path(keep) / "studio-pass-2.png",
                      fs::copy_options::overwrite_existing);
    }
}

// The state line's word `key=VALUE` of the first line holding `frame=FRAME`, or "".
std::string state_word(const std::string& out, int frame, const std::string& key) {
    std::istringstream lines(out);
    const std::string tag = "state frame=" + std::to_string(frame) + " ";
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(tag, 0) != 0) continue;
        const std::size_t at = line.find(" " + key + "=");
        if (at == std::string::npos) return "";
        const std::size_t start = at + key.size() + 2;
        return line.substr(start, line.find(' ', start) - start);
    }
    return "";
}

// Issue 15: COCOTTE+ chosen in the panel (the script's `learner` line sets what its mode combo
// sets), learned with its Learn button: the six points of VARIANTS.md A.8 end in two constants
// where COCOTTE made one set of complexity 6, and the steal is drawn as `render --mode
// cocotte-plus` draws it. The studio's own flags fill the same panel.
TEST_F(StudioVariants, CocottePlusChosenInThePanelLearnsAndShowsTheSteal) {
    ASSERT_TRUE(fs::exists(cocotte_cli())) << cocotte_cli() << ": build the cocotte target too";
    const std::string data =
        write_data({{1.0, 0.0}, {2.0, 0.0}, {2.9, 0.0}, {3.0, 0.5}, {4.1, 0.5}, {5.3, 0.5}});
    const std::string options = data + " --trees 10 --explain detail";
    ASSERT_EQ(render(options + " --mode cocotte-plus", 1).exit_code, 0);
    const std::optional<std::size_t> steal = step_of_event(dir_ / "frames/frames.csv", "stolen");
    ASSERT_TRUE(steal.has_value()) << read_text(dir_ / "frames/frames.csv");
    std::ostringstream script;
    script << "1 state\n1 screenshot cocotte.png\n"
           << "2 learner --mode cocotte-plus\n3 learn\n4 wait\n5 state\n6 key Home\n";
    // The steal tried just before the steal: its caption whole, "shortened" boxes none there.
    ASSERT_GE(*steal, 2u);
    const int tried_frame = 8 + 2 * static_cast<int>(*steal - 2) + 1;
    script << tried_frame << " state\n" << tried_frame << " boxes\n";
    int frame = 8;
    for (std::size_t k = 0; k < *steal; ++k, frame += 2) script << frame << " key Right\n";
    script << frame + 1 << " state\n"
           << frame + 1 << " boxes\n"
           << frame + 1 << " screenshot steal.png\n"
           << frame + 1 << " quit\n";
    std::ofstream(dir_ / "panel.txt") << script.str();
    const std::string studio = "cd " + quote(dir_.string()) +
                               " && XDG_CONFIG_HOME=" + quote((dir_ / "config").string()) + " " +
                               cocotte::test_support::kXvfbRun + " " + quote(COCOTTE_STUDIO) +
                               " --width 1280 --height 720 --layout studio ";
    const Outcome run =
        shell(studio + options + " --script " + quote((dir_ / "panel.txt").string()));
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    EXPECT_EQ(state_word(run.out, 1, "mode"), "cocotte") << run.out;
    EXPECT_EQ(state_word(run.out, 1, "models"), "1") << run.out;
    EXPECT_EQ(state_word(run.out, 1, "complexity"), "6") << run.out;
    EXPECT_EQ(state_word(run.out, 5, "mode"), "cocotte-plus") << run.out;
    EXPECT_EQ(state_word(run.out, 5, "learning"), "0") << run.out;
    EXPECT_EQ(state_word(run.out, 5, "models"), "2") << run.out;
    EXPECT_EQ(state_word(run.out, 5, "complexity"), "2") << run.out;
    EXPECT_EQ(state_word(run.out, frame + 1, "step"), std::to_string(*steal)) << run.out;
    EXPECT_EQ(state_word(run.out, tried_frame, "step"), std::to_string(*steal - 1)) << run.out;
    // Its box's corners, " x0=... y1=...": a shortened text records the same box again.
    const auto caption_shortened = [&](int at) {
        const std::string boxes = "box frame=" + std::to_string(at) + " name=";
        const std::size_t words = run.out.find(boxes + "explanation.words ");
        if (words == std::string::npos) return std::optional<bool>();
        const std::size_t corners = run.out.find(" x0=", words);
        const std::string rect = run.out.substr(corners, run.out.find('\n', corners) - corners);
        return std::optional<bool>(run.out.find(boxes + "shortened parent=" + rect + "\n") !=
                                   std::string::npos);
    };
    EXPECT_EQ(caption_shortened(tried_frame), std::optional<bool>(false)) << run.out;
    // The steal's own sentence is longer than its line: shortened before its verdict.
    EXPECT_EQ(caption_shortened(frame + 1), std::optional<bool>(true)) << run.out;
    char name[32];
    std::snprintf(name, sizeof name, "step_%06zu.png", *steal);
    expect_same_as_render(decode(dir_ / "steal.png"), decode(dir_ / "frames" / name));
    // The panel greys out what COCOTTE+ does not have: its pixels differ between the two modes.
    const Image before = decode(dir_ / "cocotte.png");
    const Image after = decode(dir_ / "steal.png");
    ASSERT_EQ(before.width, after.width);
    std::size_t panel_changes = 0;
    for (int y = 0; y < 720; ++y)
        for (int x = 0; x < 300; ++x) panel_changes += before.at(x, y, 0) != after.at(x, y, 0);
    EXPECT_GT(panel_changes, 100u);
    if (const char* keep = std::getenv("COCOTTE_KEEP_SHOTS")) {
        fs::copy_file(dir_ / "cocotte.png", fs::path(keep) / "studio-panel-cocotte.png",
                      fs::copy_options::overwrite_existing);
        fs::copy_file(dir_ / "steal.png", fs::path(keep) / "studio-panel-plus-steal.png",
                      fs::copy_options::overwrite_existing);
    }
    // The same options as the studio's flags: the panel shows them, the run learns them.
    std::ofstream(dir_ / "flags.txt") << "1 state\n1 quit\n";
    const Outcome flags = shell(studio + options +
                                " --mode cocotte-plus --plus-passes until-stable --batches-every 3 "
                                "--script " +
                                quote((dir_ / "flags.txt").string()));
    ASSERT_EQ(flags.exit_code, 0) << flags.out << flags.err;
    EXPECT_EQ(state_word(flags.out, 1, "mode"), "cocotte-plus") << flags.out;
    EXPECT_EQ(state_word(flags.out, 1, "plus_passes"), "until-stable") << flags.out;
    EXPECT_EQ(state_word(flags.out, 1, "batches_every"), "3") << flags.out;
    EXPECT_EQ(state_word(flags.out, 1, "models"), "2") << flags.out;
}

// Eleven old points on one constant; batch 2's point at 0.55 takes a side of an old merge first:
// the merges above it roll back.
TEST_F(StudioVariants, ARolledBackMergeIsShownAsSuch) {
    ASSERT_TRUE(fs::exists(cocotte_cli())) << cocotte_cli() << ": build the cocotte target too";
    std::vector<std::pair<double, double>> rows;
    for (int i = 0; i <= 10; ++i) rows.emplace_back(0.1 * i, 0.0);
    rows.emplace_back(0.55, 0.0);
    for (int i = 0; i < 10; ++i) rows.emplace_back(10.0 + 0.1 * i, 5.0);
    const std::string options =
        write_data(rows) + " --batches-every 11 --trees 10 --explain detail";
    const Outcome frames = render(options, 1);
    ASSERT_EQ(frames.exit_code, 0) << frames.out << frames.err;
    const std::optional<std::size_t> rolled =
        step_of_event(dir_ / "frames/frames.csv", "rolled back");
    ASSERT_TRUE(rolled.has_value()) << read_text(dir_ / "frames/frames.csv");
    const Outcome shot = studio_at(options, *rolled, "rollback.png");
    ASSERT_EQ(shot.exit_code, 0) << shot.out << shot.err;
    char name[32];
    std::snprintf(name, sizeof name, "step_%06zu.png", *rolled);
    const Image headless = decode(dir_ / "frames" / name);
    expect_same_as_render(decode(dir_ / "rollback.png"), headless, true);
    // The rollback colour (190, 30, 120): the badge, the ring of the old merge's points.
    EXPECT_GT(pixels_near(headless, 190, 30, 120), 40u);
    if (const char* keep = std::getenv("COCOTTE_KEEP_SHOTS")) {
        fs::copy_file(dir_ / "rollback.png", fs::path(keep) / "studio-rollback.png",
                      fs::copy_options::overwrite_existing);
    }
}

}  // namespace
