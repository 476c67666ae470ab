// The studio's keys, pointer and tooltip over a real learned session, without a window: the
// functions keys.cpp and canvas.cpp feed from ImGui's io, called with hand-made input.
#include <gtest/gtest.h>

#include <cocotte/run/skills.hpp>

#include <chrono>
#include <cmath>
#include <thread>

#include <optional>

#include "../support/imgui_frame.hpp"
#include "interaction.hpp"
#include "session.hpp"

namespace cocotte::studio {
namespace {

// The studio's views area beside its 300-pixel panel in a 1280x720 window.
const views::Rect kArea{ImVec2(300, 0), ImVec2(1280, 720)};

// A session on `scene` with `points` experiments, learned.
class LearnedStudio : public ::testing::Test {
  protected:
    void learn(const std::string& scene, int points) {
        ASSERT_TRUE(session_.open_scene(scene));
        session_.set_parameter("points", points);
        session_.learn();
        wait();
    }
    void wait() {
        const std::size_t runs = session_.finished_runs();
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while (session_.finished_runs() == runs && std::chrono::steady_clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            session_.poll();
        }
        ASSERT_GT(session_.finished_runs(), runs) << "learning did not finish";
        ASSERT_NE(session_.shown(), nullptr);
        ASSERT_TRUE(session_.shown()->run.model.has_value()) << session_.error;
    }
    void press(void (*set)(KeyPresses&)) {
        KeyPresses keys;
        set(keys);
        apply_keys(keys, session_, settings_);
    }
    StudioSettings settings_;
    Session session_{settings_};
};

// The data view's geometry needs the font the studio draws with.
class PointerTest : public LearnedStudio {
  protected:
    void SetUp() override {
        imgui_.emplace();
        ASSERT_TRUE(imgui_->theme_font_loaded());
    }
    void TearDown() override { imgui_.reset(); }
    std::optional<test_support::ImGuiFrame> imgui_;
    views::Layout layout() const { return views::compute_layout("studio", kArea); }
    void move(ImVec2 at, bool down = false, bool clicked = false, bool over_panel = false) {
        MouseState mouse;
        mouse.position = at;
        mouse.down = down || clicked;
        mouse.clicked = clicked;
        mouse.over_panel = over_panel;
        const views::Frame frame = session_.frame(0.0, 0.0);
        pointer_.update(mouse, session_, frame, layout(), session_.view_settings(), 8.0f);
    }
    // A point with no other point within 20 pixels, so the hit test cannot pick a neighbour.
    PointIndex lonely_point(PointIndex after = 0) {
        const views::Frame frame = session_.frame(0.0, 0.0);
        const auto& data = session_.shown()->run.data;
        const auto at = [&](std::size_t p) {
            return views::point_position(frame, session_.view_settings(), *layout().data,
                                         static_cast<PointIndex>(p));
        };
        for (std::size_t p = after; p < data.size(); ++p) {
            bool alone = true;
            for (std::size_t q = 0; q < data.size() && alone; ++q) {
                alone = q == p || std::hypot(at(q).x - at(p).x, at(q).y - at(p).y) > 20.0f;
            }
            if (alone) return static_cast<PointIndex>(p);
        }
        ADD_FAILURE() << "no lonely point after " << after;
        return 0;
    }
    ImVec2 position(PointIndex p) {
        return views::point_position(session_.frame(0.0, 0.0), session_.view_settings(),
                                     *layout().data, p);
    }
    Pointer pointer_;
};

TEST_F(LearnedStudio, PlaybackKeys) {
    learn("step", 40);
    const Playback& playback = session_.playback();
    const std::size_t steps = playback.steps();
    ASSERT_GT(steps, 3u);
    EXPECT_EQ(playback.step(), 0u);
    press([](KeyPresses& k) { k.last = true; });
    EXPECT_EQ(playback.step(), steps);
    EXPECT_FALSE(playback.playing());
    press([](KeyPresses& k) { k.first = true; });
    EXPECT_EQ(playback.step(), 0u);
    press([](KeyPresses& k) { k.play_pause = true; });
    EXPECT_TRUE(playback.playing());
    press([](KeyPresses& k) { k.play_pause = true; });
    EXPECT_FALSE(playback.playing());
    press([](KeyPresses& k) { k.step_forward = true; });
    press([](KeyPresses& k) { k.step_forward = true; });
    EXPECT_EQ(playback.step(), 2u);
    press([](KeyPresses& k) { k.step_back = true; });
    EXPECT_EQ(playback.step(), 1u);
    press([](KeyPresses& k) { k.last = true; });
    press([](KeyPresses& k) { k.step_forward = true; });  // stays at the end
    EXPECT_EQ(playback.step(), steps);
    press([](KeyPresses& k) { k.restart = true; });
    EXPECT_EQ(playback.step(), 0u);
    EXPECT_TRUE(playback.playing());
    press([](KeyPresses& k) { k.first = true; });
    press([](KeyPresses& k) { k.step_back = true; });  // stays at the start
    EXPECT_EQ(playback.step(), 0u);
}

TEST_F(LearnedStudio, TabHidesAndShowsThePanels) {
    learn("step", 20);
    ASSERT_TRUE(settings_.panels_visible);
    press([](KeyPresses& k) { k.toggle_panels = true; });
    EXPECT_FALSE(settings_.panels_visible);
    press([](KeyPresses& k) { k.toggle_panels = true; });
    EXPECT_TRUE(settings_.panels_visible);
}

TEST_F(LearnedStudio, BracketsOpenTheNeighbourScenesAndLearnThem) {
    learn("step", 20);
    const auto& registry = scenes::scene_registry();
    ASSERT_GE(registry.size(), 2u);
    std::size_t index = 0;
    while (registry[index].name != "step") ++index;
    const std::string next = registry[(index + 1) % registry.size()].name;
    const std::string previous = registry[(index + registry.size() - 1) % registry.size()].name;
    press([](KeyPresses& k) { k.next_scene = true; });
    EXPECT_EQ(session_.source_name(), next);
    EXPECT_NE(session_.job(), nullptr) << "] starts learning the next scene";
    press([](KeyPresses& k) { k.previous_scene = true; });
    EXPECT_EQ(session_.source_name(), "step");
    press([](KeyPresses& k) { k.previous_scene = true; });
    EXPECT_EQ(session_.source_name(), previous);
    EXPECT_EQ(settings_.scene, previous) << "remembered for the next run";
    session_.cancel_learning();
}

TEST_F(PointerTest, HoverReadsAPointAndClickReplaysIt) {
    learn("pusher-table-1d", 30);
    const PointIndex p = lonely_point(1);
    ASSERT_NE(p, 0u);
    const ImVec2 at = position(p);
    EXPECT_EQ(session_.selected(), PointIndex{0}) << "a new session opens on experiment 0";
    const std::size_t selections = session_.selections();

    move(ImVec2(at.x + 3, at.y - 2));
    ASSERT_EQ(session_.hovered, p);
    EXPECT_EQ(session_.selected(), PointIndex{0}) << "hovering does not select";
    move(at, false, false, true);
    EXPECT_FALSE(session_.hovered.has_value()) << "over a panel, the views do not see the mouse";
    move(ImVec2(at.x + 40, at.y + 40));
    EXPECT_NE(session_.hovered, p);

    move(at, true, true);
    EXPECT_EQ(session_.hovered, p);
    EXPECT_EQ(session_.selected(), p);
    EXPECT_EQ(session_.selections(), selections + 1);
    ASSERT_NE(session_.replay(), nullptr);
    EXPECT_FALSE(session_.replay()->frames.empty());
    // The replay is that experiment's: its result is the point's output, up to the noise.
    EXPECT_NEAR(session_.replay()->result, session_.shown()->run.data.outputs(p, 0), 0.05);
    const views::Frame frame = session_.frame(0.0, 0.0);
    EXPECT_EQ(frame.selected, p);
    EXPECT_EQ(frame.replay, session_.replay());
    EXPECT_TRUE(frame.can_replay);
}

TEST_F(PointerTest, TheTooltipNamesTheValuesAndTheSet) {
    learn("pusher-table-1d", 30);
    const PointIndex p = lonely_point(1);
    const Dataset& data = session_.shown()->run.data;
    std::vector<std::string> lines = describe_point(session_, p);
    ASSERT_GE(lines.size(), 4u);
    EXPECT_EQ(lines.front(), "Experiment " + std::to_string(p));
    char expected[64];
    std::snprintf(expected, sizeof expected, "x_actuator = %.4g", data.inputs(p, 0));
    EXPECT_EQ(std::count(lines.begin(), lines.end(), std::string(expected)), 1) << expected;
    EXPECT_EQ(lines.back(), "alone in its own set") << "at step 0 every point is alone";

    session_.playback().last();
    session_.frame(0.0, 0.0);  // seeks the timeline, as every drawn frame does
    lines = describe_point(session_, p);
    const std::optional<SetId> set = session_.set_of(p);
    ASSERT_TRUE(set.has_value());
    const std::size_t members =
        session_.shown()->run.timeline->state().groups[0].sets.at(*set).points.size();
    ASSERT_GT(members, 1u);
    const std::string set_line =
        "in set " + std::to_string(*set) + " with " + std::to_string(members) + " points";
    EXPECT_EQ(std::count(lines.begin(), lines.end(), set_line), 1) << set_line;
    // The set's formula follows its line, as the skills table writes it.
    const auto& model = session_.shown()->run.timeline->state().groups[0].sets.at(*set).models;
    ASSERT_TRUE(model);
    EXPECT_EQ(lines.back(),
              "model: x_object = " + run::readable_formula(model->at(0).form, data.input_names));
    const auto output = std::find_if(lines.begin(), lines.end(), [](const std::string& line) {
        return line.rfind("x_object = ", 0) == 0;
    });
    ASSERT_NE(output, lines.end());
    EXPECT_NE(output->find("(precision "), std::string::npos) << *output;
}

// The inspector follows the step until a click pins a point; Escape or a click on empty space
// in the data view unpins (and keeps the selection, whose experiment the scene replays).
TEST_F(PointerTest, AClickPinsAPointAndEscapeOrEmptySpaceUnpins) {
    learn("pusher-table-1d", 30);
    Playback& playback = session_.playback();
    // A step whose explanation names a set; then a point of another set.
    std::size_t step = 1;
    views::InspectedSet followed;
    PointIndex other = 0;
    for (; step <= playback.steps(); ++step) {
        playback.seek(step);
        followed = session_.inspected_set();
        if (followed.reason != views::InspectedSet::Reason::step) continue;
        bool found = false;
        for (PointIndex p = 0; p < session_.shown()->run.data.size() && !found; ++p) {
            found = session_.set_of(p) != followed.set && lonely_point(p) == p;
            if (found) other = p;
        }
        if (found) break;
    }
    ASSERT_LE(step, playback.steps()) << "no step names a set beside a lonely point of another";
    EXPECT_FALSE(session_.pinned().has_value()) << "the session opens on point 0, unpinned";
    EXPECT_EQ(session_.selected(), PointIndex{0});

    move(position(other), true, true);
    EXPECT_EQ(session_.pinned(), other);
    EXPECT_EQ(session_.selected(), other);
    const views::InspectedSet pinned = session_.inspected_set();
    EXPECT_EQ(pinned.reason, views::InspectedSet::Reason::pinned);
    EXPECT_EQ(pinned.set, session_.set_of(other));
    EXPECT_NE(pinned.set, followed.set);

    press([](KeyPresses& k) { k.unpin = true; });
    EXPECT_FALSE(session_.pinned().has_value());
    EXPECT_EQ(session_.selected(), other) << "the replayed experiment stays";
    EXPECT_EQ(session_.inspected_set().set, followed.set) << "back to the step's set";

    move(position(other), true, true);
    ASSERT_EQ(session_.pinned(), other);
    const views::Rect data = *layout().data;
    move(ImVec2(data.min.x + 2, data.max.y - 2), true, true);  // a corner: no point there
    EXPECT_FALSE(session_.hovered.has_value());
    EXPECT_FALSE(session_.pinned().has_value()) << "a click on empty space unpins";
}

// Wherever the pointer is, the tooltip keeps off the legend (and inside the window's width when
// the pointer leaves it room).
TEST(TooltipPosition, NeverCoversTheLegend) {
    const views::Rect area{ImVec2(300, 0), ImVec2(1280, 720)};
    const views::Rect legend{ImVec2(1000, 80), ImVec2(1100, 600)};
    const ImVec2 size(260, 180);
    for (float x = 310; x < 1000; x += 37) {
        for (float y = 5; y < 715; y += 41) {
            const ImVec2 at = tooltip_position(ImVec2(x, y), size, legend, area);
            const bool overlaps = at.x < legend.max.x && at.x + size.x > legend.min.x &&
                                  at.y < legend.max.y && at.y + size.y > legend.min.y;
            EXPECT_FALSE(overlaps)
                << "pointer " << x << "," << y << " tooltip at " << at.x << "," << at.y;
            EXPECT_LE(at.y + size.y, area.max.y) << "pointer " << x << "," << y;
            EXPECT_FALSE(at.x <= x && x <= at.x + size.x && at.y <= y && y <= at.y + size.y)
                << "the tooltip hides the pointed point at " << x << "," << y;
        }
    }
    // Far from the legend it sits below and to the right, as tooltips do.
    const ImVec2 free = tooltip_position(ImVec2(400, 100), size, legend, area);
    EXPECT_GT(free.x, 400);
    EXPECT_GT(free.y, 100);
}

TEST_F(PointerTest, ClickingTheTimelineSeeksAndDraggingFollows) {
    learn("step", 40);
    ASSERT_TRUE(layout().timeline.has_value());
    const views::Rect timeline = *layout().timeline;
    const float y = (timeline.min.y + timeline.max.y) * 0.5f;
    const views::Frame frame = session_.frame(0.0, 0.0);
    const float x1 = timeline.min.x + timeline.width() * 0.25f;
    const float x2 = timeline.min.x + timeline.width() * 0.75f;
    const std::size_t at1 = views::timeline_step_at(frame, timeline, x1);
    const std::size_t at2 = views::timeline_step_at(frame, timeline, x2);
    ASSERT_LT(at1, at2);
    session_.playback().toggle();
    move(ImVec2(x1, y), true, true);
    EXPECT_EQ(session_.playback().step(), at1);
    EXPECT_FALSE(session_.playback().playing()) << "seeking pauses";
    EXPECT_TRUE(pointer_.scrubbing());
    move(ImVec2(x2, 5.0f), true);  // dragged off the timeline, still held
    EXPECT_EQ(session_.playback().step(), at2);
    move(ImVec2(x1, 5.0f));  // released
    EXPECT_FALSE(pointer_.scrubbing());
    EXPECT_EQ(session_.playback().step(), at2);
}

}  // namespace
}  // namespace cocotte::studio
