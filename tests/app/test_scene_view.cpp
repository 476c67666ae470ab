// The scene view of a replay: the pose shown at a time (the hold before the loop), the replay
// speeds, the ruler's marks, and labels that keep clear of each other and of the bodies.
#include <gtest/gtest.h>
#include <iostream>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/views.hpp>

#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

scenes::Replay three_frames() {
    scenes::Replay replay;
    replay.result = 0;
    for (double time : {0.0, 0.5, 1.0}) replay.frames.push_back({time, {}});
    return replay;
}

TEST(ReplayPose, PlaysThenHoldsTheLastPoseForASecondThenLoops) {
    const scenes::Replay replay = three_frames();
    const auto at = [&](double time) { return replay_pose_at(replay, time)->time; };
    EXPECT_EQ(at(-3.0), 0.0);
    EXPECT_EQ(at(0.0), 0.0);
    EXPECT_EQ(at(0.3), 0.5);
    EXPECT_EQ(at(0.5), 0.5);
    EXPECT_EQ(at(1.0), 1.0);
    // The hold: a second on the last pose, where an unheld loop would be back at the start.
    EXPECT_EQ(at(1.2), 1.0);
    EXPECT_EQ(at(1.0 + kReplayHoldSeconds - 1e-6), 1.0);
    // Then the loop, every duration + hold.
    EXPECT_EQ(at(1.0 + kReplayHoldSeconds + 0.01), 0.5);
    EXPECT_EQ(at(2 * (1.0 + kReplayHoldSeconds) + 0.2), 0.5);
    EXPECT_EQ(kReplayHoldSeconds, 1.0);
    EXPECT_EQ(replay_pose_at(scenes::Replay{}, 1.0), nullptr);
}

TEST(ReplayPose, HoldsARealExperimentsRestingPose) {
    const auto scene = scenes::find_scene("pusher-table")->create();
    const scenes::Replay replay = scene->replay({1.5, 5.8, 3.0});
    const double duration = replay.frames.back().time;
    EXPECT_EQ(replay_pose_at(replay, duration + 0.5), &replay.frames.back());
    EXPECT_EQ(replay_pose_at(replay, duration + kReplayHoldSeconds + 1e-3),
              &replay.frames.front() + 1);
}

TEST(ReplaySpeed, OffersQuarterToDoubleWithOneAsTheDefault) {
    EXPECT_EQ(replay_speeds(), (std::vector<double>{0.25, 0.5, 1.0, 2.0}));
    EXPECT_TRUE(is_replay_speed(kDefaultReplaySpeed));
    EXPECT_EQ(kDefaultReplaySpeed, 1.0);
    EXPECT_FALSE(is_replay_speed(3.0));
    EXPECT_FALSE(is_replay_speed(0.0));
    EXPECT_EQ(replay_speed_name(0.25), "0.25x");
    EXPECT_EQ(replay_speed_name(2.0), "2x");
    EXPECT_EQ(replay_speed_list(), "0.25x, 0.5x, 1x, 2x");
    EXPECT_EQ(parse_replay_speed("0.5"), 0.5);
    EXPECT_EQ(parse_replay_speed("0.25x"), 0.25);
    EXPECT_EQ(parse_replay_speed("2"), 2.0);
    for (const char* bad : {"", "x", "3", "0.3", "1.0.0", "fast", "-1"})
        EXPECT_FALSE(parse_replay_speed(bad).has_value()) << bad;
}

bool overlap(const Rect& a, const Rect& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

bool inside(const Rect& inner, const Rect& outer) {
    return inner.min.x >= outer.min.x - 0.5f && inner.max.x <= outer.max.x + 0.5f &&
           inner.min.y >= outer.min.y - 0.5f && inner.max.y <= outer.max.y + 0.5f;
}

std::string describe(const DrawnBox& box) {
    std::ostringstream text;
    text << box.name << " [" << box.rect.min.x << "," << box.rect.min.y << " - " << box.rect.max.x
         << "," << box.rect.max.y << "]";
    return text.str();
}

Rect screen_bounds(const SceneMapping& m, const scenes::BodyPose& body) {
    Rect r{ImVec2(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()),
           ImVec2(-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max())};
    for (const auto& v : body.polygon) {
        const ImVec2 p = m.to_screen(v[0], v[1]);
        r.min = ImVec2(std::min(r.min.x, p.x), std::min(r.min.y, p.y));
        r.max = ImVec2(std::max(r.max.x, p.x), std::max(r.max.y, p.y));
    }
    return r;
}

// The scene view alone, as the layout places it in a window of `size` at `ui_scale`.
struct Drawn {
    Rect panel;
    std::vector<DrawnBox> boxes;  // the scene's own, the panel's title and caption among them
    std::vector<DrawnBox> named(const std::string& name) const {
        std::vector<DrawnBox> list;
        for (const DrawnBox& box : boxes)
            if (box.name == name) list.push_back(box);
        return list;
    }
};

Drawn draw_scene(const Frame& base, const std::string& layout, ImVec2 size) {
    const Layout l = compute_layout(layout, Rect{ImVec2(0, 0), size});
    DrawRecord record;
    Frame frame = base;
    frame.record = &record;
    draw_scene_view(ImGui::GetBackgroundDrawList(), frame, *l.scene);
    Drawn drawn{*l.scene, {}};
    for (const DrawnBox& box : record.boxes)
        if (box.parent == "scene") drawn.boxes.push_back(box);
    return drawn;
}

// Untouched, pushed along, and pushed off into the bin; and a stop right at the cube, whose
// result sits on x_initial and whose labels must stack.
const std::vector<std::vector<double>> kExperiments = {
    {1.5, 5.8, -2.0}, {1.45, 5.75, 3.2}, {1.6, 5.7, 8.5}, {1.5, 5.8, 0.98}};

TEST(SceneView, TheRulerMarksTheInputsAndTheResultUnderTheBodies) {
    test_support::ImGuiFrame imgui;
    ASSERT_TRUE(imgui.theme_font_loaded());
    const auto scene = scenes::find_scene("pusher-table")->create();
    const scenes::Replay replay = scene->replay(kExperiments[1]);
    Frame frame;
    frame.replay = &replay;
    frame.selected = 7;
    const Drawn drawn = draw_scene(frame, "studio", ImVec2(1280, 720));
    const auto mapping = scene_view_mapping(frame, drawn.panel);
    ASSERT_TRUE(mapping.has_value());
    const std::vector<DrawnBox> marks = drawn.named("scene.mark");
    ASSERT_EQ(marks.size(), replay.marks.size());
    ASSERT_EQ(replay.marks.size(), 4u);
    for (const scenes::ReplayMark& mark : replay.marks) {
        // Each mark's label spans its place on the ruler, under the bodies.
        const float x = mapping->to_screen(mark.x, 0).x;
        const auto found = std::find_if(marks.begin(), marks.end(), [&](const DrawnBox& box) {
            return box.rect.min.x <= x && x <= box.rect.max.x;
        });
        ASSERT_NE(found, marks.end()) << mark.name << " at " << x;
        EXPECT_GT(found->rect.min.y, mapping->view.max.y) << describe(*found);
    }
    // The numbers yield to the marks' labels, which carry their own; some find room.
    EXPECT_GE(drawn.named("scene.ruler_tick").size(), 1u) << "numbers along the ruler";
    // The moving bodies are named: the cube and the pusher.
    EXPECT_EQ(drawn.named("scene.label").size(), 2u);
}

// planar-arm's end pose is drawn faintly (both links, inside the view), and the names of the
// cube and the links keep off each other, the bodies and the faint pose at every frame.
TEST(SceneView, DrawsTheArmsTargetPoseAndKeepsNamesOffIt) {
    test_support::ImGuiFrame imgui;
    ASSERT_TRUE(imgui.theme_font_loaded());
    const auto scene = scenes::find_scene("planar-arm")->create();
    const scenes::Replay replay = scene->replay({0.3, 0.85, 0.0, -0.2, 0.1});
    ASSERT_EQ(replay.target_pose.size(), 2u);
    for (const double time : {0.0, 1.0, replay.frames.back().time}) {
        Frame frame;
        frame.replay = &replay;
        frame.replay_time = time;
        const Drawn drawn = draw_scene(frame, "studio", ImVec2(1280, 720));
        const auto mapping = scene_view_mapping(frame, drawn.panel);
        ASSERT_TRUE(mapping.has_value());
        const std::vector<DrawnBox> targets = drawn.named("scene.target");
        ASSERT_EQ(targets.size(), 2u) << "t = " << time;
        std::vector<Rect> solid;
        for (const DrawnBox& target : targets) {
            EXPECT_GE(target.rect.min.x, mapping->view.min.x);
            EXPECT_LE(target.rect.max.x, mapping->view.max.x);
            EXPECT_GE(target.rect.min.y, mapping->view.min.y);
            solid.push_back(target.rect);
        }
        for (const scenes::BodyPose& body : replay_pose_at(replay, time)->bodies)
            solid.push_back(screen_bounds(*mapping, body));
        const std::vector<DrawnBox> labels = drawn.named("scene.label");
        EXPECT_GE(labels.size(), 1u) << "t = " << time;
        for (std::size_t i = 0; i < labels.size(); ++i) {
            for (const Rect& other : solid) EXPECT_FALSE(overlap(labels[i].rect, other));
            for (std::size_t j = i + 1; j < labels.size(); ++j)
                EXPECT_FALSE(overlap(labels[i].rect, labels[j].rect));
        }
    }
}

// Every experiment, at the start, mid-push, the end and in the hold, in the studio's and the
// presentation layout at 1280x720 and 1920x1080 and several UI scales: no label box overlaps
// another, the title, the caption or a body's bounding box, and all stay inside the panel.
TEST(SceneView, LabelsNeverOverlapEachOtherNorTheBodies) {
    struct Size {
        ImVec2 window;
        float ui_scale;
        // A panel too low for the ruler leaves it out and shows the bodies alone; these sizes,
        // each window's default scale among them, have room for it.
        bool ruler;
    };
    const auto scene = scenes::find_scene("pusher-table")->create();
    std::vector<scenes::Replay> replays;
    for (const auto& inputs : kExperiments) replays.push_back(scene->replay(inputs));
    int labelled_bodies = 0;
    int frames = 0;
    for (const Size size :
         {Size{ImVec2(1280, 720), 1.0f, true}, Size{ImVec2(1920, 1080), 1.5f, true},
          Size{ImVec2(1920, 1080), 1.0f, true}, Size{ImVec2(1280, 720), 1.5f, false},
          Size{ImVec2(1600, 900), 2.0f, false}}) {
        test_support::ImGuiFrame imgui(size.window, size.ui_scale);
        ASSERT_TRUE(imgui.theme_font_loaded());
        for (const std::string layout : {"studio", "presentation"}) {
            for (std::size_t e = 0; e < replays.size(); ++e) {
                const scenes::Replay& replay = replays[e];
                const double duration = replay.frames.back().time;
                for (const double time : {0.0, duration * 0.3, duration * 0.6, duration + 0.5}) {
                    std::ostringstream where;
                    where << size.window.x << "x" << size.window.y << " at " << size.ui_scale
                          << ", " << layout << ", experiment " << e << ", t " << time;
                    Frame frame;
                    frame.replay = &replay;
                    frame.selected = e;
                    frame.replay_time = time;
                    frame.replay_speed = 0.5;
                    const Drawn drawn = draw_scene(frame, layout, size.window);
                    const auto mapping = scene_view_mapping(frame, drawn.panel);
                    ASSERT_TRUE(mapping.has_value()) << where.str();
                    std::vector<Rect> bodies;
                    for (const auto& body : replay_pose_at(replay, time)->bodies)
                        bodies.push_back(screen_bounds(*mapping, body));
                    if (size.ruler || !drawn.named("scene.mark").empty()) {
                        EXPECT_EQ(drawn.named("scene.mark").size(), 4u) << where.str();
                    }
                    ++frames;
                    labelled_bodies += static_cast<int>(drawn.named("scene.label").size());
                    for (std::size_t i = 0; i < drawn.boxes.size(); ++i) {
                        const DrawnBox& a = drawn.boxes[i];
                        EXPECT_TRUE(inside(a.rect, drawn.panel)) << where.str() << describe(a);
                        for (std::size_t j = i + 1; j < drawn.boxes.size(); ++j) {
                            EXPECT_FALSE(overlap(a.rect, drawn.boxes[j].rect))
                                << where.str() << ": " << describe(a) << " overlaps "
                                << describe(drawn.boxes[j]);
                        }
                        if (a.name == "scene.title") continue;
                        for (const Rect& body : bodies) {
                            EXPECT_FALSE(overlap(a.rect, body))
                                << where.str() << ": " << describe(a) << " covers a body at "
                                << body.min.x << "," << body.min.y << " - " << body.max.x << ","
                                << body.max.y;
                        }
                    }
                }
            }
        }
    }
    // Moving bodies are named wherever there is room: most frames name both.
    EXPECT_GT(labelled_bodies, frames * 2 * 3 / 4);
}

// Close marks stack into rows rather than share one: x_initial and x_object of a cube the
// pusher only touched are the same number.
TEST(SceneView, CloseMarksStackIntoRows) {
    test_support::ImGuiFrame imgui;
    ASSERT_TRUE(imgui.theme_font_loaded());
    const auto scene = scenes::find_scene("pusher-table")->create();
    const scenes::Replay replay = scene->replay(kExperiments[3]);
    ASSERT_NEAR(replay.marks[0].x, replay.marks[3].x, 0.05);
    Frame frame;
    frame.replay = &replay;
    const std::vector<DrawnBox> marks =
        draw_scene(frame, "studio", ImVec2(1280, 720)).named("scene.mark");
    std::vector<float> rows;
    for (const DrawnBox& box : marks) rows.push_back(box.rect.min.y);
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    EXPECT_GE(rows.size(), 2u);
}

}  // namespace
}  // namespace cocotte::views
