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
