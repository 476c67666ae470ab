// Compare mode: the same data learned with two option sets, drawn side by side, shared by the
// studio and `cocotte render --compare`. Views only add to an ImDrawList.
//
// Kept in step by phase. Learning goes through the same phases for every output group in
// turn: merging, artifacts, classifier (core/src/learner.cpp). A compare step maps to one step
// of each run such that both show the same phase of the same group. Each phase of a group is
// one span of compare steps as long as the longer of the two runs' steps in it; inside the span
// both runs advance by the same fraction of their own steps in that phase: after i of the
// span's L compare steps, a run with n steps in the phase has applied ceil(i * n / L) of them.
// So both runs enter and leave every phase together, the longer one moves one step per compare
// step, the shorter one never skips a step (it moves by 0 or 1), and every step of each run is
// shown, in order. A run with no step in a phase (e.g. no artifact checked) holds the state it
// reached at the end of the phase before, and its summary says the phase has no step in it.
//
// Both halves draw the same data with the same view settings, so their axes are the same (the
// data's ranges, views::DataViewSettings); the set colours are each run's own, and each data
// view has its own legend naming its sets.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <cocotte/trace.hpp>
#include <cocotte/views/views.hpp>

namespace cocotte::views {

enum class LearningPhase { start, merging, artifacts, classifier };
// "start", "merging", "artifacts", "classifier".
std::string_view learning_phase_name(LearningPhase phase);
LearningPhase step_phase(const TraceStep& step);
// The phase shown after `step` applied steps: the phase of the last step applied (start at 0).
LearningPhase phase_after(const Trace& trace, std::size_t step);

// One phase of one output group, as compare steps first..last (inclusive; first >= 1).
struct CompareSpan {
    std::size_t group = 0;
    LearningPhase phase = LearningPhase::merging;
    std::size_t first = 1;
    std::size_t last = 1;
    std::array<std::size_t, 2> run_steps{};  // each run's steps in this phase (0: none)
};

struct CompareAlignment {
    // Per compare step 0..compare_steps(): the steps applied in run 0 and in run 1.
    std::vector<std::array<std::size_t, 2>> steps{{0, 0}};
    std::vector<CompareSpan> spans;  // the phases with a step in either run, in order
    std::size_t compare_steps() const { return steps.size() - 1; }
    // The span holding compare step `step`; null at step 0 (the start).
    const CompareSpan* span_at(std::size_t step) const;
};

// Throws std::invalid_argument when a trace's steps are not in the learner's phase order.
CompareAlignment align_by_phase(const Trace& first, const Trace& second);

// One half of the compare frame.
struct CompareSide {
    std::string name;          // the option set's name, e.g. "A"
    std::string options_text;  // its options as command-line words; empty: the defaults
    Frame frame;               // seeked to the side's step
};

struct CompareFrame {
    std::array<CompareSide, 2> sides;
    const CompareAlignment* alignment = nullptr;
    std::size_t step = 0;  // the compare step
    std::string title;     // the data's name
    DrawRecord* record = nullptr;
};

// A learned run and what it is called, for make_compare_frame.
struct CompareRun {
    std::string name;
    std::string options_text;
    run::LearnedRun* run = nullptr;
    const ViewCaches* caches = nullptr;
};
// Seeks both runs to compare step `step` (clamped) of `alignment`; the frame borrows from the
// runs, their caches and the alignment until the next seek.
CompareFrame make_compare_frame(const std::array<CompareRun, 2>& runs,
                                const CompareAlignment& alignment, const std::string& title,
                                std::size_t step, double phase);

struct CompareLayout {
    Rect header;
    std::array<Rect, 2> summary;  // name, options, phase, step, skills and totals
    std::array<Rect, 2> data;
    std::array<Rect, 2> skills;
    Rect timeline;  // both runs' steps on the compare steps, the phases marked
};
CompareLayout compute_compare_layout(Rect window);

// The summary's lines for one side: "A  ·  --metric euclidean", then the phase and step, then
// the skills (or grown sets) and the total complexity per output.
std::vector<std::string> compare_summary_lines(const CompareFrame& frame, std::size_t side);

// Fills `window` with the background and draws both halves and the shared timeline. Both data
// views use `settings.data`.
void draw_compare_layout(ImDrawList* draw, const CompareFrame& frame, const ViewSettings& settings,
                         Rect window);

}  // namespace cocotte::views
