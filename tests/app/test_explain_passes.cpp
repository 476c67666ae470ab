// Issue 15: COCOTTE+'s passes over the pairs (trace version 4) in the explanation line, in one
// word (step_event), and as the timeline's markers and key.
#include <gtest/gtest.h>

#include <algorithm>

#include <cocotte/learner.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "../core/rule_helpers.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

// Seven points a second pass changes (test_plus.cpp's second_pass_merges): pass 2 merges
// {3.0; 0.5} and {1.9; 1}, pass 3 changes nothing.
Dataset second_pass() {
    return rules::columns({{3.0, 4.2, 0.1, 1.8, 1.9, 0.2, 2.0}},
                          {{0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0}}, 0.1);
}

LearnOptions plus(PlusPasses passes) {
    LearnOptions options;
    options.mode = LearnMode::cocotte_plus;
    options.plus_passes = passes;
    options.trees = 5;
    return options;
}

Trace record(const Dataset& data, const LearnOptions& options) {
    TraceRecorder recorder(data);
    learn(data, options, &recorder);
    return recorder.take();
}

// The steps (counted from 1, as explain_step counts them) that are passes.
std::vector<std::size_t> pass_steps(const Trace& trace) {
    std::vector<std::size_t> steps;
    for (std::size_t k = 0; k < trace.steps.size(); ++k) {
        if (trace.steps[k].kind == TraceStep::Kind::pass) steps.push_back(k + 1);
    }
    return steps;
}

TEST(ExplainPasses, EachPassSaysWhichItIsAndWhyItRunsOrWhyNoneFollows) {
    const Trace trace = record(second_pass(), plus(PlusPasses::until_stable));
    const std::vector<std::size_t> at = pass_steps(trace);
    ASSERT_EQ(at.size(), 4u);
    const auto plain = [&](std::size_t i) {
        return explain_step(trace, at[i], Explanation::plain, nullptr);
    };
    const auto detail = [&](std::size_t i) {
        return explain_step(trace, at[i], Explanation::detail, nullptr);
    };
    EXPECT_EQ(step_event(trace, at[0]), "pass started");
    EXPECT_EQ(step_event(trace, at[3]), "passes ended");
    EXPECT_EQ(plain(0), "Pass 1 begins: every pair of points is tried once, the closest first");
    EXPECT_EQ(detail(0), "pass 1 started: every pair of points, closest first \u2014 pass 1");
    const PlusPass& second = trace.steps[at[1] - 1].pass;
    const std::string first_changes =
        std::to_string(second.merges) + (second.merges == 1 ? " merge" : " merges") + " and " +
        std::to_string(second.steals) + (second.steals == 1 ? " steal" : " steals");
    EXPECT_EQ(plain(1),
              "Pass 2 tries every pair again: pass 1 changed the sets (" + first_changes + ")");
    EXPECT_EQ(detail(1),
              "pass 2 started after pass 1's " + first_changes + " (until-stable) \u2014 pass 2");
    EXPECT_EQ(plain(2),
              "Pass 3 tries every pair again: pass 2 changed the sets (1 merge and 0 "
              "steals)");
    EXPECT_EQ(detail(2),
              "pass 3 started after pass 2's 1 merge and 0 steals (until-stable) \u2014 pass 3");
    EXPECT_EQ(plain(3),
              "Pass 3 changed nothing, so no pass follows: the sets are stable after 3 passes");
    EXPECT_EQ(detail(3),
              "passes ended: pass 3 made no merge and no steal (until-stable) \u2014 stable "
              "after 3 passes");
}

TEST(ExplainPasses, OnePassEndsAsTheAuthors) {
    // VARIANTS.md A.8's six points: two merges, one steal, one more merge.
    const Trace trace = record(
        rules::columns({{1.0, 2.0, 2.9, 3.0, 4.1, 5.3}}, {{0.0, 0.0, 0.0, 0.5, 0.5, 0.5}}, 0.1),
        plus(PlusPasses::once));
    const std::vector<std::size_t> at = pass_steps(trace);
    ASSERT_EQ(at.size(), 2u);
    const PlusPass& end = trace.steps[at[1] - 1].pass;
    const std::string changes = std::to_string(end.merges) + " merges and 1 steal";
    EXPECT_EQ(explain_step(trace, at[1], Explanation::plain, nullptr),
              "One pass over the pairs, as the authors: it made " + changes);
    EXPECT_EQ(explain_step(trace, at[1], Explanation::detail, nullptr),
              "passes ended: pass 1 made " + changes + " (--plus-passes once) \u2014 one pass");
}

using PassMarkers = test_support::ImGuiFixture;

// The vertices of `draw` from `first` on in colour `colour`.
std::vector<ImVec2> vertices_in(const ImDrawList& draw, int first, ImU32 colour) {
    std::vector<ImVec2> found;
    for (int v = first; v < draw.VtxBuffer.Size; ++v) {
        if (draw.VtxBuffer[v].col == colour) found.push_back(draw.VtxBuffer[v].pos);
    }
    return found;
}

bool inside(const Rect& rect, ImVec2 at) {
    return at.x >= rect.min.x && at.x <= rect.max.x && at.y >= rect.min.y && at.y <= rect.max.y;
}

// A pass begun is a marker across the track at its step, in the theme's pass colour, and the
// key shows that colour; a COCOTTE run's timeline has neither.
TEST_F(PassMarkers, APassStartIsMarkedAtItsStepAndShownInTheKey) {
    const Dataset data = second_pass();
    const Timeline timeline(data, record(data, plus(PlusPasses::until_stable)));
    Frame frame;
    frame.data = &data;
    frame.timeline = &timeline;
    DrawRecord drawn;
    frame.record = &drawn;
    const Rect rect{ImVec2(0, 600), ImVec2(1280, 660)};
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const int first = draw->VtxBuffer.Size;
    draw_timeline(draw, frame, rect);
    const std::vector<ImVec2> marks = vertices_in(*draw, first, theme().pass);
    ASSERT_FALSE(marks.empty());
    // Each pass start's marker sits where a click selects that step.
    for (std::size_t step : pass_steps(timeline.trace())) {
        if (timeline.trace().steps[step - 1].pass.kind != PlusPass::Kind::started) continue;
        const bool marked = std::any_of(marks.begin(), marks.end(), [&](ImVec2 at) {
            const std::size_t clicked = timeline_step_at(frame, rect, at.x);
            return clicked == step || clicked + 1 == step;
        });
        EXPECT_TRUE(marked) << "step " << step;
    }
    // The key's swatch in the pass colour.
    const bool keyed = std::any_of(marks.begin(), marks.end(), [&](ImVec2 at) {
        return std::any_of(drawn.boxes.begin(), drawn.boxes.end(), [&](const DrawnBox& box) {
            return box.name == "timeline.key" && inside(box.rect, at);
        });
    });
    EXPECT_TRUE(keyed);

    // COCOTTE on the same points: nothing in the pass colour.
    LearnOptions cocotte;
    cocotte.trees = 5;
    const Timeline plain(data, record(data, cocotte));
    frame.timeline = &plain;
    const int again = draw->VtxBuffer.Size;
    draw_timeline(draw, frame, rect);
    EXPECT_TRUE(vertices_in(*draw, again, theme().pass).empty());
}

}  // namespace
}  // namespace cocotte::views
