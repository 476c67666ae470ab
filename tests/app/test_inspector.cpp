// The model inspector follows the step: the set it shows is the set the explanation line names,
// unless a point is pinned; and what the views record of their boxes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cocotte/learner.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/views.hpp>
#include <optional>
#include <string>

#include "../../app/views/src/plot.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

class InspectorTest : public ::testing::Test {
  protected:
    void SetUp() override {
        imgui_.emplace();
        ASSERT_TRUE(imgui_->theme_font_loaded());
        auto scene = scenes::find_scene("pusher-table")->create();
        scene->set_parameter("points", 60);
        data_ = scene->generate();
        TraceRecorder recorder(data_);
        model_ = learn(data_, LearnOptions{}, &recorder);
        timeline_ = std::make_unique<Timeline>(data_, recorder.take());
        colours_ = compute_set_colours(timeline_->trace(), 0);
        complexity_ = compute_complexity_history(*timeline_, 0);
        frame_.data = &data_;
        frame_.timeline = timeline_.get();
        frame_.model = &model_;
        frame_.colours = &colours_;
        frame_.complexity = &complexity_;
    }
    void TearDown() override { imgui_.reset(); }

    // A point of a set other than `other` at the current step.
    PointIndex point_outside(SetId other) const {
        for (const auto& [id, set] : timeline_->state().groups[0].sets) {
            if (id != other) return set.points.front();
        }
        ADD_FAILURE() << "only one set";
        return 0;
    }

    std::optional<test_support::ImGuiFrame> imgui_;
    Dataset data_;
    Model model_;
    std::unique_ptr<Timeline> timeline_;
    SetColours colours_;
    ComplexityHistory complexity_;
    Frame frame_;
};

TEST_F(InspectorTest, ShowsTheSetTheExplanationNamesAtEveryStep) {
    const Trace& trace = timeline_->trace();
    std::size_t merges = 0;
    std::size_t refusals = 0;
    for (std::size_t step = 1; step <= timeline_->steps(); ++step) {
        timeline_->seek(step);
        const TraceStep& s = trace.steps[step - 1];
        const InspectedSet chosen = inspected_set(frame_, ViewSettings{});
        const std::string words = explain_step(trace, step, Explanation::detail);
        if (s.kind == TraceStep::Kind::merge && s.merge.accepted) {
            ++merges;
            EXPECT_EQ(chosen.reason, InspectedSet::Reason::step) << words;
            EXPECT_EQ(chosen.set, s.merge.merged) << words;
            EXPECT_NE(words.find("merged into set " + std::to_string(chosen.set)),
                      std::string::npos)
                << words;
        } else if (s.kind == TraceStep::Kind::merge) {
            ++refusals;
            EXPECT_EQ(chosen.reason, InspectedSet::Reason::step) << words;
            EXPECT_EQ(chosen.set, s.merge.candidate.a) << words;
            EXPECT_EQ(chosen.partner, s.merge.candidate.b) << words;
            EXPECT_EQ(words.rfind("sets " + std::to_string(chosen.set) + " and ", 0), 0u) << words;
        } else if (s.kind == TraceStep::Kind::artifact) {
            const SetId named = chosen.dissolved.value_or(chosen.set);
            EXPECT_EQ(named, s.artifact.set) << words;
            EXPECT_NE(words.find("set " + std::to_string(named)), std::string::npos) << words;
        } else {
            EXPECT_EQ(chosen.reason, InspectedSet::Reason::largest) << words;
        }
    }
    EXPECT_GT(merges, 0u);
    EXPECT_GT(refusals, 0u) << "the run should refuse a merge, or this test checks less";
}

TEST_F(InspectorTest, APinnedPointKeepsItsSetUntilUnpinned) {
    // The first accepted merge: its union is what the step names.
    std::size_t step = 1;
    while (!(timeline_->trace().steps[step - 1].kind == TraceStep::Kind::merge &&
             timeline_->trace().steps[step - 1].merge.accepted))
        ++step;
    timeline_->seek(step);
    ViewSettings settings;
    const InspectedSet followed = inspected_set(frame_, settings);
    ASSERT_EQ(followed.reason, InspectedSet::Reason::step);
    const PointIndex pinned = point_outside(followed.set);
    settings.pinned_point = pinned;
    const InspectedSet chosen = inspected_set(frame_, settings);
    EXPECT_EQ(chosen.reason, InspectedSet::Reason::pinned);
    EXPECT_NE(chosen.set, followed.set);
    const auto& sets = timeline_->state().groups[0].sets;
    ASSERT_TRUE(sets.count(chosen.set));
    EXPECT_TRUE(std::binary_search(sets.at(chosen.set).points.begin(),
                                   sets.at(chosen.set).points.end(), pinned));
    // Later steps: still the pinned point's set, whatever it has grown into.
    timeline_->seek(timeline_->steps());
    const InspectedSet later = inspected_set(frame_, settings);
    EXPECT_EQ(later.reason, InspectedSet::Reason::pinned);
    const auto& final_sets = timeline_->state().groups[0].sets;
    EXPECT_TRUE(std::binary_search(final_sets.at(later.set).points.begin(),
                                   final_sets.at(later.set).points.end(), pinned));
    settings.pinned_point.reset();
    EXPECT_NE(inspected_set(frame_, settings).reason, InspectedSet::Reason::pinned);
}

TEST_F(InspectorTest, TheInspectorRecordsItsLinesInsideItsPanel) {
    timeline_->seek(timeline_->steps());
    DrawRecord record;
    frame_.record = &record;
    const Rect window{ImVec2(0, 0), ImVec2(1280, 720)};
    ViewSettings settings;
    settings.pinned_point = 0;
    draw_layout(ImGui::GetBackgroundDrawList(), frame_, settings, "studio", window);
    const auto panel = std::find_if(record.boxes.begin(), record.boxes.end(),
                                    [](const DrawnBox& box) { return box.name == "inspector"; });
    ASSERT_NE(panel, record.boxes.end());
    std::size_t lines = 0;
    for (const DrawnBox& box : record.boxes) {
        if (box.name != "inspector.line") continue;
        ++lines;
        EXPECT_EQ(box.parent, "inspector");
        EXPECT_GE(box.rect.min.x, panel->rect.min.x);
        EXPECT_LE(box.rect.max.x, panel->rect.max.x);
        EXPECT_LE(box.rect.max.y, panel->rect.max.y);
    }
    EXPECT_GE(lines, 3u) << "the set, why it is shown (pinned), a model";
}

// A single tick names no scale ("an x axis with one tick" at a large UI scale): the spacing gets
// finer until the range holds two.
TEST(NiceTicks, EveryAxisGetsTwoTicksAtLeast) {
    for (const auto& [low, high] : {std::pair{0.05, 0.95}, std::pair{1.41, 1.59},
                                    std::pair{-0.3, 0.4}, std::pair{3.1, 3.9}}) {
        const std::vector<double> ticks = detail::nice_ticks(low, high, 2);
        ASSERT_GE(ticks.size(), 2u) << low << ".." << high;
        EXPECT_GE(ticks.front(), low);
        EXPECT_LE(ticks.back(), high);
    }
    // Where two already fit, the spacing is the round one asked for.
    EXPECT_EQ(detail::nice_ticks(0.0, 10.0, 2), (std::vector<double>{0.0, 5.0, 10.0}));
}

}  // namespace
}  // namespace cocotte::views
