// The studio driven by `--script` under xvfb-run: keys, hover and click change what it shows,
// and its frames are the very pixels `cocotte render` draws headless for the same state.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/views.hpp>

#include "../support/datasets.hpp"
#include "../support/imgui_frame.hpp"
#include "../support/process.hpp"
#include "../support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
namespace views = cocotte::views;

using cocotte::test_support::quote;

// Beside the studio in the same build tree: <build>/app/studio/cocotte-studio and
// <build>/headless/cocotte.
fs::path cocotte_cli() {
    return fs::path(COCOTTE_STUDIO).parent_path().parent_path().parent_path() / "headless" /
           "cocotte";
}

// The frames `cocotte render --every 1000000` wrote into `folder`: the start (step_000000.png)
// and the classified state (step_<steps>.png), the frames named by the step they show.
std::vector<fs::path> render_frames_in(const fs::path& folder) {
    std::vector<fs::path> frames;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name.starts_with("step_") && name.ends_with(".png")) frames.push_back(entry.path());
    }
    std::sort(frames.begin(), frames.end());
    return frames;
}

struct Image {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgb;
    unsigned char at(int x, int y, int c) const {
        return rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                       3 +
                   static_cast<std::size_t>(c)];
    }
};

// RGB only: the studio's back buffer and OSMesa's leave different alpha, which no one sees.
Image decode(const fs::path& png) {
    Image image;
    int channels = 0;
    unsigned char* data = stbi_load(png.c_str(), &image.width, &image.height, &channels, 3);
    if (data == nullptr) return image;
    image.rgb.assign(data, data + static_cast<std::size_t>(image.width) * image.height * 3);
    stbi_image_free(data);
    return image;
}

// Differing pixels inside [x0, x1) x [y0, y1), and where they are.
struct Difference {
    std::size_t pixels = 0;
    int max_channel = 0;
    int x_min = 1 << 30, y_min = 1 << 30, x_max = -1, y_max = -1;
    std::string describe() const {
        std::ostringstream text;
        text << pixels << " pixels differ (by up to " << max_channel << " in a channel), in x "
             << x_min << ".." << x_max << ", y " << y_min << ".." << y_max;
        return text.str();
    }
};

Difference compare(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
    Difference d;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            int worst = 0;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(a.at(x, y, c) - b.at(x, y, c)));
            if (worst == 0) continue;
            ++d.pixels;
            d.max_channel = std::max(d.max_channel, worst);
            d.x_min = std::min(d.x_min, x);
            d.x_max = std::max(d.x_max, x);
            d.y_min = std::min(d.y_min, y);
            d.y_max = std::max(d.y_max, y);
        }
    }
    return d;
}

Difference compare(const Image& a, const Image& b) {
    return compare(a, b, 0, 0, a.width, a.height);
}

// The `state` lines a script printed, as key=value maps.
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

using Outcome = cocotte::test_support::ProcessResult;

class StudioScript : public ::testing::Test {
  protected:
    void SetUp() override {
        COCOTTE_SKIP_WITHOUT_XVFB();
        scratch_.emplace();
        dir_ = scratch_->path();
        fs::create_directories(dir_ / "config");
    }
    void TearDown() override { scratch_.reset(); }

    // The studio on `arguments` with `script`; a private config folder keeps a person's
    // settings out of it (the default panel width and layout).
    Outcome studio(const std::string& arguments, const std::string& script,
                   const std::string& xvfb = cocotte::test_support::kXvfbRun) const {
        const fs::path file = dir_ / "script.txt";
        std::ofstream(file) << script;
        return shell("cd " + quote(dir_.string()) +
                     " && XDG_CONFIG_HOME=" + quote((dir_ / "config").string()) + " " + xvfb + " " +
                     quote(COCOTTE_STUDIO) + " " + arguments + " --script " + quote(file.string()));
    }
    Outcome render(const std::string& arguments) const {
        return shell(quote(cocotte_cli().string()) + " render " + arguments);
    }
    Outcome shell(const std::string& command) const {
        return cocotte::test_support::run_command(command, *scratch_);
    }
    std::optional<cocotte::test_support::ScratchDir> scratch_;
    fs::path dir_;
};

const std::string kPusher = "--scene pusher-table-1d --points 30 --seed 1";

TEST_F(StudioScript, KeysStepPlayAndHideThePanels) {
    const Outcome run = studio(kPusher + " --width 1280 --height 720",
                               "1 state\n"
                               "1 key End\n"
                               "3 screenshot end.png\n"
                               "3 state\n"
                               "4 key Home\n"
                               "6 screenshot home.png\n"
                               "6 state\n"
                               "7 key Space\n"
                               "8 state\n"
                               "9 key Space\n"
                               "10 key Right\n"
                               "12 key Right\n"
                               "14 key Left\n"
                               "14 state\n"
                               "15 key R\n"
                               "15 state\n"
                               "16 key Home\n"
                               "17 key Tab\n"
                               "18 screenshot tab.png\n"
                               "18 state\n"
                               "19 key ]\n"
                               "19 state\n"
                               "20 key [\n"
                               "20 state\n"
                               "20 quit\n");
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    const auto s = states(run.out);
    ASSERT_EQ(s.size(), 9u) << run.out;
    const std::string steps = s[0].at("steps");
    ASSERT_GT(std::stoi(steps), 3);
    // A state line reports the frame after its keys: frame 1 has already pressed End.
    EXPECT_EQ(s[0].at("learning"), "0");
    EXPECT_EQ(s[0].at("step"), steps) << "End";
    EXPECT_EQ(s[1].at("step"), steps) << "End stays";
    EXPECT_EQ(s[2].at("step"), "0") << "Home";
    EXPECT_EQ(s[3].at("playing"), "1") << "Space";
    EXPECT_EQ(s[4].at("playing"), "0") << "Space again, then Right, Right, Left";
    EXPECT_EQ(s[4].at("step"), "1");
    EXPECT_EQ(s[5].at("step"), "0") << "R";
    EXPECT_EQ(s[5].at("playing"), "1") << "R";
    EXPECT_EQ(s[6].at("panels"), "0") << "Tab";
    EXPECT_EQ(s[7].at("scene"), "step") << "] after pusher-table-1d wraps to the first scene";
    EXPECT_EQ(s[7].at("learning"), "1");
    EXPECT_EQ(s[8].at("scene"), "pusher-table-1d") << "[";

    const Image end = decode(dir_ / "end.png");
    const Image home = decode(dir_ / "home.png");
    const Image tab = decode(dir_ / "tab.png");
    ASSERT_EQ(end.width, 1280);
    ASSERT_EQ(home.width, 1280);
    ASSERT_EQ(tab.width, 1280);
    EXPECT_GT(compare(end, home).pixels, 1000u) << "the last step is not the first";
    // The panel is 300 pixels wide at scale 1; without it the views fill that strip.
    EXPECT_GT(compare(tab, home, 0, 0, 300, 720).pixels, 10000u);
}

// Where the studio draws point `p` of the scene it opens with `kPusher`: its data view beside
// the 300-pixel panel of a 1280x720 window.
class PointPositions {
  public:
    PointPositions() {
        auto scene = cocotte::scenes::find_scene("pusher-table-1d")->create();
        scene->set_parameter("points", 30);
        scene->set_parameter("seed", 1);
        data_ = scene->generate();
        frame_.data = &data_;
        rect_ =
            *views::compute_layout("studio", views::Rect{ImVec2(300, 0), ImVec2(1280, 720)}).data;
    }
    ImVec2 at(std::size_t p) const {
        return views::point_position(frame_, {}, rect_, static_cast<cocotte::PointIndex>(p));
    }
    // Points with no other within 20 pixels, so a click cannot pick a neighbour.
    std::vector<std::size_t> lonely() const {
        std::vector<std::size_t> list;
        for (std::size_t p = 0; p < data_.size(); ++p) {
            bool alone = true;
            for (std::size_t q = 0; q < data_.size() && alone; ++q) {
                alone = q == p || std::hypot(at(q).x - at(p).x, at(q).y - at(p).y) > 20.0f;
            }
            if (alone) list.push_back(p);
        }
        return list;
    }
    const cocotte::Dataset& data() const { return data_; }

  private:
    cocotte::test_support::ImGuiFrame imgui_{ImVec2(1280, 720)};
    cocotte::Dataset data_;
    views::Frame frame_;
    views::Rect rect_;
};

TEST_F(StudioScript, HoverReadsAPointAndClickReplaysIt) {
    const PointPositions points;
    const std::vector<std::size_t> lonely = points.lonely();
    ASSERT_GE(lonely.size(), 2u);
    // Two experiments with different results: the pusher stops short, or pushes the cube far.
    const std::size_t a = *std::min_element(lonely.begin(), lonely.end(), [&](auto p, auto q) {
        return points.data().outputs(static_cast<Eigen::Index>(p), 0) <
               points.data().outputs(static_cast<Eigen::Index>(q), 0);
    });
    const std::size_t b = *std::max_element(lonely.begin(), lonely.end(), [&](auto p, auto q) {
        return points.data().outputs(static_cast<Eigen::Index>(p), 0) <
               points.data().outputs(static_cast<Eigen::Index>(q), 0);
    });
    ASSERT_NE(a, b);
    const auto script = [&](std::size_t p, const std::string& png) {
        const auto x = std::to_string(static_cast<int>(std::lround(points.at(p).x)));
        const auto y = std::to_string(static_cast<int>(std::lround(points.at(p).y)));
        return "1 key End\n"
               "2 move " +
               x + " " + y +
               "\n"
               "2 state\n"
               "3 click " +
               x + " " + y +
               "\n"
               "3 state\n"
               "5 screenshot " +
               png +
               "\n"
               "5 move 5 5\n"
               "5 quit\n";
    };
    const std::string window = " --width 1280 --height 720";
    for (const auto& [p, png] : {std::pair{a, "a.png"}, std::pair{b, "b.png"}}) {
        const Outcome run = studio(kPusher + window, script(p, png));
        ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
        const auto s = states(run.out);
        ASSERT_EQ(s.size(), 2u) << run.out;
        EXPECT_EQ(s[0].at("hovered"), std::to_string(p)) << "hover reads point " << p;
        EXPECT_NE(s[0].at("hovered_set"), "none");
        EXPECT_EQ(s[0].at("selected"), "0") << "hovering does not select";
        EXPECT_EQ(s[1].at("selected"), std::to_string(p)) << "the click selects it";
        EXPECT_EQ(s[1].at("replay"), "1") << "and the scene replays it";
    }
    // The scene view (top right) shows each its own experiment: title, bodies and result.
    const views::Layout layout =
        views::compute_layout("studio", views::Rect{ImVec2(300, 0), ImVec2(1280, 720)});
    const views::Rect scene = *layout.scene;
    const Image first = decode(dir_ / "a.png");
    const Image second = decode(dir_ / "b.png");
    ASSERT_EQ(first.width, 1280);
    ASSERT_EQ(second.width, 1280);
    const Difference in_scene =
        compare(first, second, static_cast<int>(scene.min.x), static_cast<int>(scene.min.y),
                static_cast<int>(scene.max.x), static_cast<int>(scene.max.y));
    EXPECT_GT(in_scene.pixels, 500u) << in_scene.describe();
}

// The same state through the studio's window and through `cocotte render`: panels hidden (Tab,
// so the views fill the window in the presentation layout), at the first step and after End.
// Frames after learning are 1/60 s apart in the studio and 1/30 s in `cocotte render`, so the
// studio's frames 1 and 3 have the animation clocks of the render's frames 0 and 1.
TEST_F(StudioScript, WindowPixelsEqualHeadlessPixels) {
    ASSERT_TRUE(fs::exists(cocotte_cli())) << cocotte_cli() << ": build the cocotte target too";
    for (const std::string size : {"1280x720", "900x560"}) {
        const std::string width = size.substr(0, size.find('x'));
        const std::string height = size.substr(size.find('x') + 1);
        const Outcome shot = studio(kPusher + " --width " + width + " --height " + height,
                                    "1 key Tab\n"
                                    "1 screenshot start.png\n"
                                    "2 key End\n"
                                    "3 screenshot end.png\n"
                                    "3 quit\n");
        ASSERT_EQ(shot.exit_code, 0) << shot.out << shot.err;
        const Outcome frames =
            render(kPusher + " --every 1000000 --layout presentation --captions " + "--size " +
                   size + " --out " + quote((dir_ / "frames").string()));
        ASSERT_EQ(frames.exit_code, 0) << frames.out << frames.err;
        const std::vector<fs::path> rendered = render_frames_in(dir_ / "frames");
        ASSERT_EQ(rendered.size(), 2u) << size;
        ASSERT_EQ(rendered.front().filename(), "step_000000.png");
        for (const auto& [studio_png, render_png] :
             {std::pair{"start.png", rendered.front()}, std::pair{"end.png", rendered.back()}}) {
            const Image window = decode(dir_ / studio_png);
            const Image headless = decode(render_png);
            ASSERT_EQ(window.width, headless.width) << size;
            ASSERT_EQ(window.height, headless.height) << size;
            ASSERT_EQ(window.width, std::stoi(width));
            const Difference d = compare(window, headless);
            EXPECT_EQ(d.pixels, 0u) << size << " " << studio_png << " vs " << render_png.filename()
                                    << ": " << d.describe();
        }
    }
}

}  // namespace

namespace {

// With the panel shown, the views fill the window right of it: the same picture as a headless
// frame as wide as that area. Not quite the same bytes: shifted 300 pixels right, the vertices'
// float coordinates round differently, and a few antialiased edge pixels (21 of 705 600 when
// measured) come out one level apart. Anything else (a step, a clock, a font, a colour) moves
// far more pixels by far more.
TEST_F(StudioScript, ViewsBesideThePanelEqualAHeadlessFrameOfTheirSize) {
    ASSERT_TRUE(fs::exists(cocotte_cli())) << cocotte_cli() << ": build the cocotte target too";
    const Outcome shot = studio(kPusher + " --width 1280 --height 720 --layout studio",
                                "2 key End\n"
                                "3 screenshot end.png\n"
                                "3 quit\n");
    ASSERT_EQ(shot.exit_code, 0) << shot.out << shot.err;
    const Outcome frames = render(kPusher + " --every 1000000 --layout studio --captions " +
                                  "--size 980x720 --out " + quote((dir_ / "frames").string()));
    ASSERT_EQ(frames.exit_code, 0) << frames.out << frames.err;
    const Image window = decode(dir_ / "end.png");
    const std::vector<fs::path> rendered = render_frames_in(dir_ / "frames");
    ASSERT_EQ(rendered.size(), 2u);
    const Image headless = decode(rendered.back());  // the classified state
    ASSERT_EQ(window.width, 1280);
    ASSERT_EQ(headless.width, 980);
    ASSERT_EQ(window.height, headless.height);
    Image views;  // the window right of the panel
    views.width = 980;
    views.height = 720;
    for (int y = 0; y < 720; ++y) {
        for (int x = 300; x < 1280; ++x) {
            for (int c = 0; c < 3; ++c) views.rgb.push_back(window.at(x, y, c));
        }
    }
    const Difference d = compare(views, headless);
    EXPECT_LE(d.max_channel, 1) << d.describe();
    EXPECT_LT(d.pixels, 500u) << d.describe();
}

// `--output` picks the output plotted and its group; the x axis opens on the input most final
// models depend on (the state line names both).
TEST_F(StudioScript, OutputFlagAndDefaultAxisShowTheStory) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const std::string arm = "--data " + quote(cocotte::test_support::arm_file("training.csv")) +
                            " --structure " +
                            quote(cocotte::test_support::arm_file("structure.txt"));
    const Outcome y = studio(arm + " --output y", "1 state\n1 quit\n");
    ASSERT_EQ(y.exit_code, 0) << y.out << y.err;
    const auto on_y = states(y.out);
    ASSERT_EQ(on_y.size(), 1u) << y.out;
    EXPECT_EQ(on_y[0].at("output"), "y");
    EXPECT_EQ(on_y[0].at("x"), "q1_0");
    const Outcome first = studio(arm, "1 state\n1 quit\n");
    ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
    EXPECT_EQ(states(first.out).at(0).at("output"), "x") << "without --output: the first";
    const Outcome pusher =
        studio("--scene pusher-table --points 300 --seed 1", "1 state\n1 quit\n");
    ASSERT_EQ(pusher.exit_code, 0) << pusher.out << pusher.err;
    EXPECT_EQ(states(pusher.out).at(0).at("x"), "x_actuator");
}

}  // namespace

namespace {

// A `box` line of `FRAME boxes`: what the studio drew where at that frame.
struct Box {
    std::string name;
    std::string parent;
    views::Rect rect;
};

std::map<int, std::vector<Box>> boxes_by_frame(const std::string& out) {
    std::map<int, std::vector<Box>> frames;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("box ", 0) != 0) continue;
        std::map<std::string, std::string> words;
        std::istringstream in(line.substr(4));
        for (std::string word; in >> word;) {
            const std::size_t eq = word.find('=');
            if (eq != std::string::npos) words[word.substr(0, eq)] = word.substr(eq + 1);
        }
        frames[std::stoi(words.at("frame"))].push_back(
            {words.at("name"), words.at("parent"),
             views::Rect{ImVec2(std::stof(words.at("x0")), std::stof(words.at("y0"))),
                         ImVec2(std::stof(words.at("x1")), std::stof(words.at("y1")))}});
    }
    return frames;
}

bool overlap(const views::Rect& a, const views::Rect& b) {
    // Half a pixel of slack: text boxes are measured in fractions of a pixel.
    return std::min(a.max.x, b.max.x) - std::max(a.min.x, b.min.x) > 0.5f &&
           std::min(a.max.y, b.max.y) - std::max(a.min.y, b.min.y) > 0.5f;
}

bool inside(const views::Rect& a, const views::Rect& b, float slack = 1.0f) {
    return a.min.x >= b.min.x - slack && a.min.y >= b.min.y - slack && a.max.x <= b.max.x + slack &&
           a.max.y <= b.max.y + slack;
}

std::string describe(const Box& box) {
    std::ostringstream text;
    text << box.name << " [" << box.rect.min.x << "," << box.rect.min.y << " .. " << box.rect.max.x
         << "," << box.rect.max.y << "]";
    return text.str();
}

// Every rule a clean layout keeps, for one frame's boxes in a `window` pixels window: boxes
// side by side (the panel and the views; the parts of one view) do not overlap, except the
// annotations a plot carries inside it; each part lies inside its view; the views inside the
// window; both plots are drawn, each with two x ticks at least.
void expect_clean_layout(const std::vector<Box>& boxes, views::Rect window,
                         const std::string& where) {
    std::map<std::string, const Box*> views_by_name;  // the views, and parts holding parts
    std::map<std::string, int> x_ticks;
    for (const Box& box : boxes) {
        if (box.parent.empty() || box.name == "data.legend") views_by_name[box.name] = &box;
        if (box.name.size() > 7 && box.name.substr(box.name.size() - 7) == ".x_tick")
            ++x_ticks[box.parent];
    }
    for (const char* view :
         {"panel", "header", "data", "scene", "complexity", "inspector", "timeline", "explanation",
          "data.plot", "complexity.plot", "data.title", "inspector.title"}) {
        const bool found = views_by_name.count(view) > 0 ||
                           std::any_of(boxes.begin(), boxes.end(),
                                       [&](const Box& box) { return box.name == view; });
        EXPECT_TRUE(found) << where << ": no " << view;
    }
    EXPECT_GE(x_ticks["data"], 2) << where;
    EXPECT_GE(x_ticks["complexity"], 2) << where;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const Box& a = boxes[i];
        // A tooltip lies over the views by design; a shortened text is a box already listed.
        if (a.parent == "overlay" || a.name == "shortened") continue;
        if (a.parent.empty()) {
            EXPECT_TRUE(inside(a.rect, window)) << where << ": " << describe(a);
        } else if (views_by_name.count(a.parent)) {
            EXPECT_TRUE(inside(a.rect, views_by_name[a.parent]->rect))
                << where << ": " << describe(a) << " outside "
                << describe(*views_by_name[a.parent]);
        }
        for (std::size_t j = i + 1; j < boxes.size(); ++j) {
            const Box& b = boxes[j];
            if (b.name == "shortened" || b.parent != a.parent || !overlap(a.rect, b.rect)) continue;
            const auto is_plot = [](const Box& box) {
                return box.name.size() > 5 && box.name.substr(box.name.size() - 5) == ".plot";
            };
            if ((is_plot(a) && inside(b.rect, a.rect, 0.0f)) ||
                (is_plot(b) && inside(a.rect, b.rect, 0.0f)))
                continue;  // drawn on the plot, as the complexity view's current values are
            ADD_FAILURE() << where << ": " << describe(a) << " overlaps " << describe(b);
        }
    }
}

// --replay-speed sets the scene view's clock: 60 frames at 0.5x are half a second of the
// experiment, and the scene view draws the ruler's marks and says the speed in its caption.
TEST_F(StudioScript, TheReplaySpeedScalesTheReplaysClock) {
    const Outcome run = studio(kPusher + " --width 1280 --height 720 --replay-speed 0.5x",
                               "1 state\n61 state\n61 boxes\n61 quit\n");
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    const auto s = states(run.out);
    ASSERT_EQ(s.size(), 2u) << run.out;
    EXPECT_EQ(s[0].at("replay"), "1");
    EXPECT_EQ(s[0].at("replay_speed"), "0.5");
    EXPECT_NEAR(std::stod(s[1].at("replay_time")) - std::stod(s[0].at("replay_time")), 0.5, 1e-6);
    const std::vector<Box> boxes = boxes_by_frame(run.out).at(61);
    EXPECT_EQ(std::count_if(boxes.begin(), boxes.end(),
                            [](const Box& box) { return box.name == "scene.mark"; }),
              4)
        << run.out;
    // Without the option, the experiment runs at the speed it was simulated.
    const Outcome plain = studio(kPusher + " --width 1280 --height 720", "1 state\n1 quit\n");
    ASSERT_EQ(plain.exit_code, 0) << plain.out << plain.err;
    EXPECT_EQ(states(plain.out).at(0).at("replay_speed"), "1");
}

// On a screen larger than the studio's 1600x900 default window.
constexpr const char* kLargeXvfb = "xvfb-run -a -s '-screen 0 1700x1000x24'";

// The studio's default window at every UI scale the panel offers from 100 %: at the second
// step (a merge: the badge in the title row) and at the end (the classifier's long badge), no
// box overlaps another; then the pointer over text the views shortened shows it whole, in a
// tooltip that keeps off the legend.
TEST_F(StudioScript, LayoutBoxesDoNotOverlapAtEveryUiScale) {
    const views::Rect window{ImVec2(0, 0), ImVec2(1600, 900)};
    for (const auto& [scale, factor] : {std::pair<std::string, std::string>{"100", "1"},
                                        {"150", "1.5"},
                                        {"200", "2"},
                                        {"250", "2.5"}}) {
        const std::string arguments =
            "--scene pusher-table --points 100 --seed 1 --width 1600 --height 900 --ui-scale " +
            scale;
        const std::string steps =
            "1 key Home\n2 key Right\n4 key Right\n6 boxes\n6 screenshot merge-" + scale +
            ".png\n7 key End\n9 boxes\n9 screenshot end-" + scale + ".png\n";
        const Outcome run = studio(arguments, steps + "9 state\n9 quit\n", kLargeXvfb);
        ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
        ASSERT_EQ(states(run.out).at(0).at("ui_scale"), factor) << "--ui-scale " << scale;
        const auto frames = boxes_by_frame(run.out);
        ASSERT_EQ(frames.size(), 2u) << run.out;
        for (const auto& [frame, boxes] : frames) {
            expect_clean_layout(boxes, window, scale + "% frame " + std::to_string(frame));
        }
        // Text shortened at this scale: hovering it shows a tooltip, clear of the legend.
        const auto shortened = std::find_if(frames.at(9).begin(), frames.at(9).end(),
                                            [](const Box& box) { return box.name == "shortened"; });
        if (shortened == frames.at(9).end()) continue;
        const int x = static_cast<int>((shortened->rect.min.x + shortened->rect.max.x) * 0.5f);
        const int y = static_cast<int>((shortened->rect.min.y + shortened->rect.max.y) * 0.5f);
        const Outcome hover = studio(arguments,
                                     "1 key End\n2 move " + std::to_string(x) + " " +
                                         std::to_string(y) + "\n4 boxes\n4 quit\n",
                                     kLargeXvfb);
        ASSERT_EQ(hover.exit_code, 0) << hover.out << hover.err;
        const std::vector<Box> shown = boxes_by_frame(hover.out).at(4);
        const auto tooltip = std::find_if(shown.begin(), shown.end(),
                                          [](const Box& box) { return box.name == "tooltip"; });
        ASSERT_NE(tooltip, shown.end()) << scale << "%: no tooltip over " << describe(*shortened);
        for (const Box& box : shown) {
            if (box.name != "data.legend") continue;
            EXPECT_FALSE(overlap(tooltip->rect, box.rect))
                << scale << "%: " << describe(*tooltip) << " covers " << describe(box);
        }
    }
}

// Hovering the point closest to the legend: the one readout (the studio's tooltip) stays off
// the legend.
TEST_F(StudioScript, TheHoverTooltipKeepsOffTheLegend) {
    const PointPositions points;
    const std::vector<std::size_t> lonely = points.lonely();
    ASSERT_FALSE(lonely.empty());
    const std::size_t p = *std::max_element(lonely.begin(), lonely.end(), [&](auto a, auto b) {
        return points.at(a).x < points.at(b).x;
    });
    const std::string x = std::to_string(static_cast<int>(std::lround(points.at(p).x)));
    const std::string y = std::to_string(static_cast<int>(std::lround(points.at(p).y)));
    const Outcome run = studio(kPusher + " --width 1280 --height 720",
                               "1 key End\n2 move " + x + " " + y +
                                   "\n4 state\n4 boxes\n4 screenshot hover.png\n4 quit\n");
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    ASSERT_EQ(states(run.out).at(0).at("hovered"), std::to_string(p));
    const std::vector<Box> boxes = boxes_by_frame(run.out).at(4);
    const auto find = [&](const std::string& name) {
        return std::find_if(boxes.begin(), boxes.end(),
                            [&](const Box& box) { return box.name == name; });
    };
    ASSERT_NE(find("tooltip"), boxes.end()) << run.out;
    ASSERT_NE(find("data.legend"), boxes.end()) << run.out;
    EXPECT_FALSE(overlap(find("tooltip")->rect, find("data.legend")->rect))
        << describe(*find("tooltip")) << " covers " << describe(*find("data.legend"));
    EXPECT_EQ(std::count_if(boxes.begin(), boxes.end(),
                            [](const Box& box) { return box.name == "tooltip"; }),
              1)
        << "one hover readout";
}

// The arm data dropped on the window, as a desktop drops files: imported (structure.txt found
// beside the CSV), learned, and the scene's points, seed and noise give way to the files.
TEST_F(StudioScript, DroppedArmDataIsImportedAndLearned) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Outcome run =
        studio("--scene step --points 20", "1 state\n2 drop " +
                                               cocotte::test_support::arm_file("training.csv") +
                                               "\n3 state\n4 screenshot dropped.png\n4 quit\n");
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    const auto s = states(run.out);
    ASSERT_EQ(s.size(), 2u) << run.out;
    EXPECT_EQ(s[0].at("scene"), "step");
    EXPECT_EQ(s[0].at("imported"), "0");
    EXPECT_EQ(s[1].at("scene"), "training.csv");
    EXPECT_EQ(s[1].at("imported"), "1");
    EXPECT_EQ(s[1].at("rows"), "300");
    // The 300 points learn in tens of milliseconds: by frame 3 the drop's learning is running
    // or has already ended with the dropped rows shown.
    const bool learning = s[1].at("learning") == "1";
    const bool learned = s[1].count("points") != 0 && s[1].at("points") == "300";
    EXPECT_TRUE(learning || learned) << "a drop learns at once: " << run.out;
    EXPECT_EQ(s.back().count("error"), 0u) << run.out;
}

// A file that is no dataset, dropped: a message, and the step session stays on screen.
TEST_F(StudioScript, ABadDropKeepsTheSession) {
    std::ofstream(dir_ / "notes.csv") << "this is not\x01\x02 a table\n";
    std::ofstream(dir_ / "structure.txt") << "x\ny 0.1\n\ny\n";
    const Outcome run = studio("--scene step --points 20",
                               "2 drop " + (dir_ / "notes.csv").string() + "\n3 state\n3 quit\n");
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    const auto s = states(run.out);
    ASSERT_EQ(s.size(), 1u) << run.out;
    EXPECT_EQ(s[0].at("scene"), "step");
    EXPECT_EQ(s[0].at("imported"), "0");
    EXPECT_EQ(s[0].at("error"), "1");
    EXPECT_EQ(s[0].at("learning"), "0");
    EXPECT_NE(run.err.find("Cannot import the dataset"), std::string::npos) << run.err;
}

// A value beyond +-1e30 made a point distance infinite and the learning job crashed the
// studio (SIGSEGV, the session lost); the import now refuses it naming line and column.
TEST_F(StudioScript, ADroppedValueBeyondTheFloatRangeIsAMessageNotACrash) {
    std::ofstream(dir_ / "huge.csv") << "x, y, y_prec\n0.1, 0.2, 0.05\n1e155, 0.2, 0.05\n";
    std::ofstream(dir_ / "structure.txt") << "x\ny y_prec\n\ny\n";
    const Outcome run = studio("--scene step --points 20",
                               "2 drop " + (dir_ / "huge.csv").string() + "\n3 state\n3 quit\n");
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    const auto s = states(run.out);
    ASSERT_EQ(s.size(), 1u) << run.out;
    EXPECT_EQ(s[0].at("scene"), "step");
    EXPECT_EQ(s[0].at("error"), "1");
    EXPECT_NE(run.err.find("huge.csv:3: column 'x'"), std::string::npos) << run.err;
}

}  // namespace
