// Compare mode's views: the alignment by phase (both runs in the same phase at every compare
// step, every step of each run shown in order) and the side-by-side frame.
#include <gtest/gtest.h>

#include <algorithm>

#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/option_set.hpp>
#include <cocotte/views/compare.hpp>

#include "../support/datasets.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

TraceStep step_of(TraceStep::Kind kind, std::size_t group, bool accepted = false) {
    TraceStep step;
    step.kind = kind;
    step.merge.candidate.group = group;
    step.merge.accepted = accepted;
    step.artifact.group = group;
    step.classifier.group = group;
    return step;
}

// `merges` merge steps, `artifacts` artifact steps and a classifier per group, in that order.
Trace trace_of(const std::vector<std::array<std::size_t, 2>>& groups) {
    Trace trace;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        for (std::size_t i = 0; i < groups[g][0]; ++i)
            trace.steps.push_back(step_of(TraceStep::Kind::merge, g, i % 2 == 0));
        for (std::size_t i = 0; i < groups[g][1]; ++i)
            trace.steps.push_back(step_of(TraceStep::Kind::artifact, g));
        trace.steps.push_back(step_of(TraceStep::Kind::classifier, g));
    }
    return trace;
}

// What the header promises, checked at every compare step: both runs show the phase (and
// group) of the compare step's span, or a run with no step in that phase holds the state it
// reached before it; each run moves by 0 or 1 step, from 0 to its last.
void expect_in_step(const Trace& first, const Trace& second, const CompareAlignment& alignment) {
    const std::array<const Trace*, 2> traces = {&first, &second};
    ASSERT_FALSE(alignment.steps.empty());
    EXPECT_EQ(alignment.steps.front()[0], 0u);
    EXPECT_EQ(alignment.steps.front()[1], 0u);
    for (std::size_t r = 0; r < 2; ++r)
        EXPECT_EQ(alignment.steps.back()[r], traces[r]->steps.size()) << "run " << r;
    for (std::size_t c = 1; c <= alignment.compare_steps(); ++c) {
        const CompareSpan* span = alignment.span_at(c);
        ASSERT_NE(span, nullptr) << "compare step " << c;
        for (std::size_t r = 0; r < 2; ++r) {
            const std::size_t now = alignment.steps[c][r];
            const std::size_t before = alignment.steps[c - 1][r];
            ASSERT_TRUE(now == before || now == before + 1)
                << "run " << r << " skips from step " << before << " to " << now;
            if (span->run_steps[r] == 0) {
                EXPECT_EQ(now, before) << "run " << r << " has no step in this phase";
                continue;
            }
            ASSERT_GE(now, 1u);
            const TraceStep& shown = traces[r]->steps[now - 1];
            EXPECT_EQ(step_phase(shown), span->phase) << "run " << r << " at compare step " << c;
            EXPECT_EQ(shown.group(), span->group) << "run " << r << " at compare step " << c;
        }
    }
    // Both runs enter each phase at its first compare step and leave it at its last.
    for (const CompareSpan& span : alignment.spans) {
        EXPECT_EQ(span.last - span.first + 1, std::max(span.run_steps[0], span.run_steps[1]));
    }
}

TEST(CompareAlignment, BothRunsAreInTheSamePhaseAtEveryStep) {
    const Trace first = trace_of({{7, 3}, {2, 0}});
    const Trace second = trace_of({{4, 0}, {5, 2}});
    const CompareAlignment alignment = align_by_phase(first, second);
    expect_in_step(first, second, alignment);
    // Two groups of three phases; the artifacts of group 1 are the first run's alone, those of
    // group 2 the second's.
    ASSERT_EQ(alignment.spans.size(), 6u);
    EXPECT_EQ(alignment.compare_steps(), 7u + 3u + 1u + 5u + 2u + 1u);
    EXPECT_EQ(alignment.spans[1].phase, LearningPhase::artifacts);
    EXPECT_EQ(alignment.spans[1].run_steps[1], 0u);
    // The shorter run is halfway through merging when the longer one is: ceil(i * 4 / 7).
    EXPECT_EQ(alignment.steps[4][0], 4u);
    EXPECT_EQ(alignment.steps[4][1], 3u);
    EXPECT_EQ(alignment.steps[7][1], 4u);
}

TEST(CompareAlignment, IdenticalRunsMoveTogether) {
    const Trace trace = trace_of({{5, 2}});
    const CompareAlignment alignment = align_by_phase(trace, trace);
    ASSERT_EQ(alignment.compare_steps(), trace.steps.size());
    for (std::size_t c = 0; c <= alignment.compare_steps(); ++c) {
        EXPECT_EQ(alignment.steps[c][0], c);
        EXPECT_EQ(alignment.steps[c][1], c);
    }
}

TEST(CompareAlignment, RefusesStepsOutOfThePhaseOrder) {
    Trace trace = trace_of({{3, 1}});
    std::swap(trace.steps[0], trace.steps[3]);  // an artifact before a merge
    EXPECT_THROW(align_by_phase(trace, trace_of({{2, 0}})), std::invalid_argument);
}

TEST(CompareAlignment, EmptyTracesHaveOnlyTheStart) {
    const CompareAlignment alignment = align_by_phase(Trace{}, Trace{});
    EXPECT_EQ(alignment.compare_steps(), 0u);
    EXPECT_EQ(alignment.span_at(0), nullptr);
}

// Two real runs of the arm data, the defaults against --metric euclidean.
class CompareArm : public test_support::ImGuiFixture {
  protected:
    void SetUp() override {
        test_support::ImGuiFixture::SetUp();
        COCOTTE_SKIP_WITHOUT_ARM_DATA();
        sets_ = {run::parse_option_set("--compare", "A="),
                 run::parse_option_set("--compare", "B=--metric euclidean")};
        for (std::size_t r = 0; r < 2; ++r) {
            runs_[r] = run::learn_run(
                run::DataSource{run::FileSource{test_support::arm_file("training.csv"),
                                                test_support::arm_file("structure.txt"),
                                                std::nullopt,
                                                {}}},
                sets_[r].options, nullptr);
            caches_[r] = compute_view_caches(runs_[r], 0, settings_.data);
        }
        alignment_ = align_by_phase(runs_[0].timeline->trace(), runs_[1].timeline->trace());
    }
    CompareFrame frame_at(std::size_t step) {
        std::array<CompareRun, 2> runs;
        for (std::size_t r = 0; r < 2; ++r)
            runs[r] = CompareRun{sets_[r].name, sets_[r].options_text, &runs_[r], &caches_[r]};
        return make_compare_frame(runs, alignment_, "training.csv", step, 0.0);
    }

    std::array<run::OptionSet, 2> sets_;
    std::array<run::LearnedRun, 2> runs_;
    std::array<ViewCaches, 2> caches_;
    ViewSettings settings_;
    CompareAlignment alignment_;
};

TEST_F(CompareArm, RealRunsStayInStepByPhase) {
    expect_in_step(runs_[0].timeline->trace(), runs_[1].timeline->trace(), alignment_);
    // The metric changes the merges: the runs differ in length, so the alignment is not trivial.
    EXPECT_NE(runs_[0].timeline->steps(), runs_[1].timeline->steps());
}

TEST_F(CompareArm, EachHalfSummarisesItsOwnRun) {
    const CompareFrame last = frame_at(alignment_.compare_steps());
    const std::vector<std::string> a = compare_summary_lines(last, 0);
    const std::vector<std::string> b = compare_summary_lines(last, 1);
    ASSERT_EQ(a.size(), 3u);
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(a[0], "A  \u00b7  the default options");
    EXPECT_EQ(b[0], "B  \u00b7  --metric euclidean");
    // The classified states: the defaults give the paper's four skills, euclidean five, and
    // their totals as `cocotte evaluate` prints them.
    EXPECT_EQ(a[1], "classifier  \u00b7  step " + std::to_string(runs_[0].timeline->steps()) +
                        " / " + std::to_string(runs_[0].timeline->steps()));
    EXPECT_EQ(a[2], "4 skills  \u00b7  total complexity x 4, y 9, z 4");
    EXPECT_EQ(b[2], "5 skills  \u00b7  total complexity x 5, y 14, z 5");
    // Midway both are merging, at their own steps.
    const std::size_t middle = alignment_.spans.front().last / 2;
    const CompareFrame mid = frame_at(middle);
    EXPECT_EQ(compare_summary_lines(mid, 0)[1].rfind("merging", 0), 0u);
    EXPECT_EQ(compare_summary_lines(mid, 1)[1].rfind("merging", 0), 0u);
    EXPECT_EQ(mid.sides[0].frame.timeline->state().step, alignment_.steps[middle][0]);
    EXPECT_EQ(mid.sides[1].frame.timeline->state().step, alignment_.steps[middle][1]);
}

TEST_F(CompareArm, BothHalvesDrawTheirViewsApartAndOnTheSameAxes) {
    const Rect window{ImVec2(0, 0), ImVec2(1280, 720)};
    DrawRecord record;
    CompareFrame frame = frame_at(alignment_.compare_steps() / 2);
    frame.record = &record;
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    draw_compare_layout(draw, frame, settings_, window);
    EXPECT_GT(draw->VtxBuffer.Size, 1000);
    const CompareLayout layout = compute_compare_layout(window);
    for (std::size_t side = 0; side < 2; ++side) {
        for (const Rect& box : {layout.summary[side], layout.data[side], layout.skills[side]}) {
            EXPECT_GT(box.width(), 500.0f);
            EXPECT_GT(box.height(), 40.0f);
            EXPECT_LE(box.max.y, layout.timeline.min.y);
            EXPECT_GE(box.min.y, layout.header.max.y);
        }
    }
    EXPECT_LE(layout.data[0].max.x, layout.data[1].min.x);
    EXPECT_GT(layout.data[0].height(), 250.0f);
    // The same data, the same settings: one mapping for both halves, shifted by the half's x.
    const PlotMapping a = data_view_mapping(frame.sides[0].frame, settings_.data, layout.data[0]);
    const PlotMapping b = data_view_mapping(frame.sides[1].frame, settings_.data, layout.data[1]);
    EXPECT_EQ(a.x_min, b.x_min);
    EXPECT_EQ(a.x_max, b.x_max);
    EXPECT_EQ(a.y_min, b.y_min);
    EXPECT_EQ(a.y_max, b.y_max);
    EXPECT_FLOAT_EQ(a.plot.width(), b.plot.width());
    const auto named = [&](const std::string& name) {
        return std::count_if(record.boxes.begin(), record.boxes.end(),
                             [&](const DrawnBox& box) { return box.name == name; });
    };
    EXPECT_EQ(named("compare.a.data"), 1);
    EXPECT_EQ(named("compare.b.data"), 1);
    EXPECT_EQ(named("data.plot"), 2) << "one data view per half";
    EXPECT_EQ(named("compare.timeline.track"), 1);
}

}  // namespace
}  // namespace cocotte::views
