// `cocotte render` end to end: frame sizes, byte-identical reruns, a point's pixel in its set's
// colour, and frames that change when a merge is accepted.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <array>
#include <cmath>
#include <filesystem>

#include <cocotte/learner.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/trace.hpp>
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "../headless/cli_runner.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::testing {
namespace {

namespace fs = std::filesystem;

struct Pixels {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

Pixels decode(const fs::path& png) {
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

// The learning `cocotte render --scene step --points 40 --seed 1` does, redone here.
struct StepRun {
    Dataset data;
    std::unique_ptr<Timeline> timeline;
    StepRun() {
        auto scene = scenes::find_scene("step")->create();
        scene->set_parameter("points", 40);
        scene->set_parameter("seed", 1);
        data = scene->generate();
        TraceRecorder recorder(data);
        LearnOptions options;
        options.forest_seed = 1;
        learn(data, options, &recorder);
        timeline = std::make_unique<Timeline>(data, recorder.take());
    }
};

// An ImGui context with the renderer's font, so text-dependent margins match its frames.
using test_support::ImGuiFixture;

TEST(Render, StepFramesHaveTheSizeAndRepeatExactly) {
    ScratchDir scratch("render-step");
    const std::string args =
        "render --scene step --points 40 --seed 1 --size 640x400 --captions --out ";
    ASSERT_EQ(run_cli(args + quote(scratch / "a"), scratch).exit_code, 0);
    const CliResult second = run_cli(args + quote(scratch / "b"), scratch);
    ASSERT_EQ(second.exit_code, 0) << second.err;
    EXPECT_NE(second.out.find("frames to"), std::string::npos);
    const auto a = frames_in(scratch / "a");
    const auto b = frames_in(scratch / "b");
    StepRun run;
    ASSERT_EQ(a.size(), run.timeline->steps() + 1);  // every step and the start
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.front().filename(), "step_000000.png");
    EXPECT_EQ(a.back().filename(), frame_name(run.timeline->steps()));
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Pixels image = decode(a[i]);
        EXPECT_EQ(image.width, 640);
        EXPECT_EQ(image.height, 400);
        EXPECT_EQ(read_text(a[i]), read_text(b[i])) << a[i].filename() << " differs between runs";
    }
    // The first accepted merge changes the picture.
    const auto& steps = run.timeline->trace().steps;
    const auto merge = std::find_if(steps.begin(), steps.end(), [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::merge && s.merge.accepted;
    });
    ASSERT_NE(merge, steps.end());
    const auto k = static_cast<std::size_t>(merge - steps.begin()) + 1;
    EXPECT_NE(read_text(a[k - 1]), read_text(a[k]));
}

TEST(Render, ExplainChoosesTheCaptionsWords) {
    ScratchDir scratch("render-explain");
    const std::string args =
        "render --scene step --points 40 --seed 1 --size 640x400 --every "
        "1000 --captions --out ";
    ASSERT_EQ(run_cli(args + quote(scratch / "default"), scratch).exit_code, 0);
    ASSERT_EQ(run_cli(args + quote(scratch / "class") + " --explain class", scratch).exit_code, 0);
    ASSERT_EQ(run_cli(args + quote(scratch / "detail") + " --explain detail", scratch).exit_code,
              0);
    const auto plain = frames_in(scratch / "class");
    const auto detail = frames_in(scratch / "detail");
    const auto fallback = frames_in(scratch / "default");
    ASSERT_EQ(plain.size(), 2u);
    ASSERT_EQ(detail.size(), 2u);
    ASSERT_EQ(fallback.size(), 2u);
    for (std::size_t i = 0; i < plain.size(); ++i) {
        EXPECT_EQ(read_text(fallback[i]), read_text(plain[i])) << "class is the default";
        EXPECT_NE(read_text(plain[i]), read_text(detail[i])) << "the captions' words differ";
    }
}

TEST_F(ImGuiFixture, PointPixelHasItsSetsColour) {
    ScratchDir scratch("render-pixel");
    ASSERT_EQ(run_cli("render --scene step --points 40 --seed 1 --every 1000 --out " +
                          quote(scratch / "f"),
                      scratch)
                  .exit_code,
              0);
    const Pixels image = decode(frames_in(scratch / "f").back());  // the classified state
    ASSERT_EQ(image.width, 1280);

    StepRun run;
    run.timeline->seek(run.timeline->steps());
    const views::SetColours colours = views::compute_set_colours(run.timeline->trace(), 0);
    views::Frame frame;
    frame.data = &run.data;
    frame.timeline = run.timeline.get();
    views::ViewSettings settings;
    const views::Layout layout =
        views::compute_layout("studio", views::Rect{ImVec2(0, 0), ImVec2(1280, 720)}, false);
    ASSERT_TRUE(layout.data.has_value());
    const auto& sets = run.timeline->state().groups[0].sets;
    int checked = 0;
    for (const auto& [id, set] : sets) {
        if (set.points.size() < 2) continue;
        const ImU32 expected = views::palette_colour(colours.index.at(id));
        for (PointIndex p : set.points) {
            const ImVec2 at = views::point_position(frame, settings.data, *layout.data, p);
            // Skip points whose neighbours' outlines could cross their centre.
            bool crowded = false;
            for (std::size_t q = 0; q < run.data.size(); ++q) {
                if (q == p) continue;
                const ImVec2 other = views::point_position(frame, settings.data, *layout.data,
                                                           static_cast<PointIndex>(q));
                crowded |= std::hypot(other.x - at.x, other.y - at.y) < 12.0f;
            }
            if (crowded) continue;
            const auto x = static_cast<int>(at.x), y = static_cast<int>(at.y);
            const unsigned char* px = &image.rgb[(static_cast<std::size_t>(y) * 1280 + x) * 3];
            EXPECT_NEAR(px[0], (expected >> IM_COL32_R_SHIFT) & 0xFF, 3) << "point " << p;
            EXPECT_NEAR(px[1], (expected >> IM_COL32_G_SHIFT) & 0xFF, 3) << "point " << p;
            EXPECT_NEAR(px[2], (expected >> IM_COL32_B_SHIFT) & 0xFF, 3) << "point " << p;
            ++checked;
            break;
        }
    }
    EXPECT_GE(checked, 2) << "one point of each final set";
}

// Learning in 3 batches, a frame in batch 1 draws its rows and none of the later ones: the pixel
// at a later row's place is the plot's background, at an added row's a point's colour.
TEST_F(ImGuiFixture, RowsOfLaterBatchesAreNotDrawn) {
    ScratchDir scratch("render-batches");
    ASSERT_EQ(run_cli("render --scene step --points 30 --seed 1 --batches 3 --trees 5 --every 5 "
                      "--out " +
                          quote(scratch / "f"),
                      scratch)
                  .exit_code,
              0);
    auto scene = scenes::find_scene("step")->create();
    scene->set_parameter("points", 30);
    scene->set_parameter("seed", 1);
    const Dataset data = scene->generate();
    TraceRecorder recorder(data);
    LearnOptions options;
    options.trees = 5;
    options.batches.count = 3;
    learn(data, options, &recorder);
    Timeline timeline(data, recorder.take());
    const TimelineGroupState& state = timeline.seek(5).groups[0];
    ASSERT_EQ(state.batch, 1u);
    ASSERT_EQ(state.rows, 10u);
    const Pixels image = decode(fs::path(scratch / "f") / "step_000005.png");
    ASSERT_EQ(image.width, 1280);
    views::Frame frame;
    frame.data = &data;
    frame.timeline = &timeline;
    views::ViewSettings settings;
    const views::Layout layout =
        views::compute_layout("studio", views::Rect{ImVec2(0, 0), ImVec2(1280, 720)}, false);
    ASSERT_TRUE(layout.data.has_value());
    const auto pixel = [&](PointIndex p) {
        const ImVec2 at = views::point_position(frame, settings.data, *layout.data, p);
        const auto x = static_cast<int>(at.x), y = static_cast<int>(at.y);
        const unsigned char* px = &image.rgb[(static_cast<std::size_t>(y) * 1280 + x) * 3];
        return std::array<int, 3>{px[0], px[1], px[2]};
    };
    // Clear of every other point, so no outline or ring crosses the centre.
    const auto apart = [&](PointIndex p) {
        const ImVec2 at = views::point_position(frame, settings.data, *layout.data, p);
        for (std::size_t q = 0; q < data.size(); ++q) {
            if (q == p) continue;
            const ImVec2 other = views::point_position(frame, settings.data, *layout.data,
                                                       static_cast<PointIndex>(q));
            if (std::hypot(other.x - at.x, other.y - at.y) < 14.0f) return false;
        }
        return true;
    };
    const auto is_background = [&](const std::array<int, 3>& px) {
        // The plot's white or the panel's grey; grid lines are lighter than any point colour.
        return px[0] > 225 && px[1] > 225 && px[2] > 225;
    };
    int hidden = 0;
    int drawn = 0;
    for (std::size_t i = 0; i < data.size(); ++i) {
        const auto p = static_cast<PointIndex>(i);
        if (!apart(p)) continue;
        if (state.added(p)) {
            EXPECT_FALSE(is_background(pixel(p))) << "added row " << p << " is drawn";
            ++drawn;
        } else {
            EXPECT_TRUE(is_background(pixel(p))) << "row " << p << " of a later batch is drawn";
            ++hidden;
        }
    }
    EXPECT_GE(hidden, 5);
    EXPECT_GE(drawn, 2);
}

TEST(Render, PusherTableWithReplayAndEveryLayout) {
    ScratchDir scratch("render-pusher");
    for (const char* layout : {"studio", "presentation", "data"}) {
        const fs::path out = scratch / layout;
        const CliResult r = run_cli(
            "render --scene pusher-table-1d --points 30 --seed 1 --every 7 "
            "--size 800x450 --captions --layout " +
                std::string(layout) + " --out " + quote(out.string()),
            scratch);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const auto frames = frames_in(out);
        ASSERT_GE(frames.size(), 2u);
        for (const auto& f : frames) {
            const Pixels image = decode(f);
            EXPECT_EQ(image.width, 800);
            EXPECT_EQ(image.height, 450);
        }
    }
}

}  // namespace
}  // namespace cocotte::testing
