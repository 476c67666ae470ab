// Compare mode: two runs of the same data aligned by phase, drawn side by side.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <cocotte/views/compare.hpp>
#include <cocotte/views/theme.hpp>

#include "plot.hpp"
#include "sets.hpp"

namespace cocotte::views {
namespace {

constexpr std::size_t kPhasesPerGroup = 3;  // merging, artifacts, classifier

// The step's place in the learner's order: group by group, each group's phases in turn.
std::size_t block_of(const TraceStep& step) {
    return step.group() * kPhasesPerGroup + (static_cast<std::size_t>(step_phase(step)) - 1);
}

// Per block, the run's steps in it; throws when the steps leave the learner's order.
std::vector<std::size_t> block_lengths(const Trace& trace, const char* which) {
    std::vector<std::size_t> lengths;
    std::size_t previous = 0;
    for (std::size_t i = 0; i < trace.steps.size(); ++i) {
        const std::size_t block = block_of(trace.steps[i]);
        if (block < previous) {
            throw std::invalid_argument(std::string("compare: the ") + which + " run's step " +
                                        std::to_string(i + 1) +
                                        " comes after a later phase of learning");
        }
        previous = block;
        if (lengths.size() <= block) lengths.resize(block + 1, 0);
        ++lengths[block];
    }
    return lengths;
}

Rect rect(float x0, float y0, float x1, float y1) {
    return Rect{ImVec2(std::round(x0), std::round(y0)), ImVec2(std::round(x1), std::round(y1))};
}

void record(const CompareFrame& frame, std::string name, std::string parent, Rect box) {
    if (frame.record != nullptr)
        frame.record->boxes.push_back({std::move(name), std::move(parent), box});
}

const char* side_letter(std::size_t side) {
    return side == 0 ? "a" : "b";
}

// The timeline's marker colour for a step, as draw_timeline colours them.
ImU32 marker_colour(const TraceStep& step) {
    const Theme& t = theme();
    switch (step.kind) {
        case TraceStep::Kind::merge:
            return step.merge.accepted ? t.accepted : with_alpha(t.refused, 0.55f);
        case TraceStep::Kind::artifact:
            return t.artifact;
        case TraceStep::Kind::classifier:
            return t.classifier;
        case TraceStep::Kind::pair:
            return step.pair.outcome == PlusPairStep::Outcome::steal ? t.steal
                   : step.pair.outcome == PlusPairStep::Outcome::merge
                       ? t.accepted
                       : with_alpha(t.refused, 0.55f);
        case TraceStep::Kind::batch:
            return t.batch;
        case TraceStep::Kind::rollback:
            return t.rollback;
        case TraceStep::Kind::outliers:
            return t.outlier;
        case TraceStep::Kind::steal:
            return with_alpha(t.steal, 0.45f);
        case TraceStep::Kind::pass:
            return t.pass;
    }
    return t.accepted;
}

ImU32 phase_colour(LearningPhase phase) {
    const Theme& t = theme();
    switch (phase) {
        case LearningPhase::start:
        case LearningPhase::merging:
            return lighten(t.accepted, 0.85f);
        case LearningPhase::artifacts:
            return lighten(t.artifact, 0.85f);
        case LearningPhase::classifier:
            return lighten(t.classifier, 0.8f);
    }
    return t.grid;
}

// Both runs' steps on one axis of compare steps: the phases as bands with their names, a row
// of markers per run (each step where the run reaches it), the cursor across both rows.
void draw_compare_timeline(ImDrawList* draw, const CompareFrame& frame, Rect rect) {
    const Theme& t = theme();
    draw->AddRectFilled(rect.min, rect.max, t.panel, 4.0f);
    draw->AddRect(rect.min, rect.max, t.panel_border, 4.0f);
    if (frame.alignment == nullptr) return;
    const CompareAlignment& alignment = *frame.alignment;
    const std::size_t steps = alignment.compare_steps();
    const float label_h = detail::font_size(t.tick_scale);
    float name_w = 0.0f;
    for (const CompareSide& side : frame.sides)
        name_w = std::max(name_w, detail::text_size(side.name, t.tick_scale).x);
    const float x0 = rect.min.x + t.padding * 2 + name_w + t.padding;
    const float x1 = rect.max.x - t.padding * 2;
    const float top = rect.min.y + t.padding * 0.6f + label_h * 1.3f;
    const float bottom = rect.max.y - t.padding;
    const float row_h = (bottom - top) / 2.0f;
    const auto x_of = [&](std::size_t c) {
        const float f = steps == 0 ? 0.0f : static_cast<float>(c) / static_cast<float>(steps);
        return std::round(x0 + f * (x1 - x0));
    };
    record(frame, "compare.timeline.track", "compare.timeline",
           Rect{ImVec2(x0, top), ImVec2(x1, bottom)});
    // The phases: a band each, named where the name fits.
    for (const CompareSpan& span : alignment.spans) {
        const float a = x_of(span.first - 1);
        const float b = x_of(span.last);
        draw->AddRectFilled(ImVec2(a, top), ImVec2(b, bottom), phase_colour(span.phase));
        const std::string name(learning_phase_name(span.phase));
        const float width = detail::text_size(name, t.tick_scale).x;
        if (width + 4 <= b - a) {
            detail::draw_text(draw, ImVec2((a + b) * 0.5f, rect.min.y + t.padding * 0.6f),
                              t.text_dim, t.tick_scale, name, detail::Align::centre);
        }
    }
    for (std::size_t side = 0; side < 2; ++side) {
        const float row_top = top + row_h * static_cast<float>(side);
        const float mid = std::round(row_top + row_h * 0.5f);
        detail::draw_text(draw, ImVec2(rect.min.x + t.padding * 2, mid - label_h * 0.5f), t.text,
                          t.tick_scale, frame.sides[side].name);
        draw->AddLine(ImVec2(x0, mid), ImVec2(x1, mid), t.grid, 1.0f);
        const Timeline* timeline = frame.sides[side].frame.timeline;
        if (timeline == nullptr) continue;
        const auto& trace = timeline->trace().steps;
        // One marker per pixel column: a long run draws as the same bar.
        float last_x = -1e9f;
        for (std::size_t c = 1; c <= steps; ++c) {
            const std::size_t now = alignment.steps[c][side];
            if (now == alignment.steps[c - 1][side] || now == 0 || now > trace.size()) continue;
            const float x = x_of(c) + 0.5f;
            if (x - last_x < 1.0f && trace[now - 1].kind == TraceStep::Kind::merge) continue;
            last_x = x;
            const float half =
                row_h * (trace[now - 1].kind == TraceStep::Kind::merge ? 0.3f : 0.45f);
            draw->AddLine(ImVec2(x, mid - half), ImVec2(x, mid + half),
                          marker_colour(trace[now - 1]),
                          trace[now - 1].kind == TraceStep::Kind::classifier ? 3.0f : 1.0f);
        }
    }
    const float cx = x_of(std::min(frame.step, steps));
    draw->AddTriangleFilled(ImVec2(cx - 6, top - 7), ImVec2(cx + 6, top - 7), ImVec2(cx, top),
                            t.cursor);
    draw->AddLine(ImVec2(cx, top), ImVec2(cx, bottom), t.cursor, 2.0f);
    const std::string where = "compare step " + std::to_string(std::min(frame.step, steps)) +
                              " / " + std::to_string(steps);
    const Rect counter =
        Rect{ImVec2(rect.max.x - t.padding * 2 - detail::text_size(where, t.tick_scale).x,
                    rect.min.y + t.padding * 0.6f),
             ImVec2(rect.max.x - t.padding * 2, rect.min.y + t.padding * 0.6f + label_h)};
    draw->AddRectFilled(ImVec2(counter.min.x - t.padding, counter.min.y), counter.max, t.panel);
    detail::draw_text(draw, counter.min, t.text, t.tick_scale, where);
    record(frame, "compare.timeline.step", "compare.timeline", counter);
}

// `drawn` is the side's frame with the compare's record, where shortened lines are recorded.
void draw_summary(ImDrawList* draw, const CompareFrame& frame, std::size_t side, const Frame& drawn,
                  Rect rect) {
    const Theme& t = theme();
    draw->AddRectFilled(rect.min, rect.max, t.panel, 4.0f);
    draw->AddRect(rect.min, rect.max, t.panel_border, 4.0f);
    const std::vector<std::string> lines = compare_summary_lines(frame, side);
    const std::string parent = std::string("compare.") + side_letter(side) + ".summary";
    ImVec2 at(rect.min.x + t.padding, rect.min.y + t.padding);
    const float width = rect.width() - t.padding * 2;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const float scale = i == 0 ? t.title_scale : t.label_scale;
        if (at.y + detail::font_size(scale) > rect.max.y) break;
        detail::draw_fitted_text(draw, drawn, at, i == 0 ? t.text : t.text_dim, scale, lines[i],
                                 width, parent + (i == 0 ? ".title" : ".line"), parent);
        at.y += detail::font_size(scale) * 1.3f;
    }
}

}  // namespace

std::string_view learning_phase_name(LearningPhase phase) {
    switch (phase) {
        case LearningPhase::start:
            return "start";
        case LearningPhase::merging:
            return "merging";
        case LearningPhase::artifacts:
            return "artifacts";
        case LearningPhase::classifier:
            return "classifier";
    }
    return "start";
}

LearningPhase step_phase(const TraceStep& step) {
    switch (step.kind) {
        case TraceStep::Kind::merge:
            return LearningPhase::merging;
        case TraceStep::Kind::artifact:
            return LearningPhase::artifacts;
        case TraceStep::Kind::classifier:
            return LearningPhase::classifier;
        // COCOTTE+'s pairs and the batches' steps are merging; outliers come after artifacts.
        case TraceStep::Kind::pair:
        case TraceStep::Kind::batch:
        case TraceStep::Kind::rollback:
        case TraceStep::Kind::steal:
        case TraceStep::Kind::pass:
            return LearningPhase::merging;
        case TraceStep::Kind::outliers:
            return LearningPhase::artifacts;
    }
    return LearningPhase::merging;
}

LearningPhase phase_after(const Trace& trace, std::size_t step) {
    step = std::min(step, trace.steps.size());
    return step == 0 ? LearningPhase::start : step_phase(trace.steps[step - 1]);
}

const CompareSpan* CompareAlignment::span_at(std::size_t step) const {
    for (const CompareSpan& span : spans) {
        if (step >= span.first && step <= span.last) return &span;
    }
    return nullptr;
}

CompareAlignment align_by_phase(const Trace& first, const Trace& second) {
    const std::array<std::vector<std::size_t>, 2> lengths = {block_lengths(first, "first"),
                                                             block_lengths(second, "second")};
    const std::size_t blocks = std::max(lengths[0].size(), lengths[1].size());
    CompareAlignment alignment;
    std::array<std::size_t, 2> offset{0, 0};  // each run's steps before the block
    for (std::size_t block = 0; block < blocks; ++block) {
        std::array<std::size_t, 2> n{};
        for (std::size_t r = 0; r < 2; ++r)
            n[r] = block < lengths[r].size() ? lengths[r][block] : 0;
        const std::size_t span_length = std::max(n[0], n[1]);
        if (span_length == 0) continue;
        CompareSpan span;
        span.group = block / kPhasesPerGroup;
        span.phase = static_cast<LearningPhase>(block % kPhasesPerGroup + 1);
        span.first = alignment.steps.size();
        span.run_steps = n;
        for (std::size_t i = 1; i <= span_length; ++i) {
            std::array<std::size_t, 2> at{};
            // ceil(i * n / L): the same fraction of each run's own steps in the phase.
            for (std::size_t r = 0; r < 2; ++r)
                at[r] = offset[r] + (i * n[r] + span_length - 1) / span_length;
            alignment.steps.push_back(at);
        }
        span.last = alignment.steps.size() - 1;
        alignment.spans.push_back(span);
        for (std::size_t r = 0; r < 2; ++r) offset[r] += n[r];
    }
    return alignment;
}

CompareFrame make_compare_frame(const std::array<CompareRun, 2>& runs,
                                const CompareAlignment& alignment, const std::string& title,
                                std::size_t step, double phase) {
    CompareFrame frame;
    frame.alignment = &alignment;
    frame.step = std::min(step, alignment.compare_steps());
    frame.title = title;
    for (std::size_t side = 0; side < 2; ++side) {
        if (runs[side].run == nullptr || runs[side].caches == nullptr)
            throw std::invalid_argument("compare: a side without its run");
        FrameMoment moment;
        moment.step = alignment.steps[frame.step][side];
        moment.phase = phase;
        frame.sides[side].name = runs[side].name;
        frame.sides[side].options_text = runs[side].options_text;
        frame.sides[side].frame = make_frame(*runs[side].run, *runs[side].caches, title, moment);
    }
    return frame;
}

CompareLayout compute_compare_layout(Rect w) {
    const Theme& t = theme();
    const float gap = t.padding;
    const float title = detail::font_size(t.title_scale);
    const float label = detail::font_size(t.label_scale);
    const float tick = detail::font_size(t.tick_scale);
    CompareLayout l;
    const float x0 = w.min.x + gap, x1 = w.max.x - gap;
    float top = w.min.y + gap;
    const float bottom = w.max.y - gap;
    l.header = rect(x0, top, x1, top + title + gap * 2);
    top = l.header.max.y + gap;
    const float timeline_h = tick * 1.3f + gap * 2 + 44;
    l.timeline = rect(x0, bottom - timeline_h, x1, bottom);
    const float halves_bottom = l.timeline.min.y - gap;
    const float summary_h = title * 1.3f + label * 1.3f * 2 + gap * 2;
    const float mid = (x0 + x1) * 0.5f;
    for (std::size_t side = 0; side < 2; ++side) {
        const float a = side == 0 ? x0 : mid + gap * 0.5f;
        const float b = side == 0 ? mid - gap * 0.5f : x1;
        l.summary[side] = rect(a, top, b, top + summary_h);
        const float rest_top = l.summary[side].max.y + gap;
        const float split = rest_top + (halves_bottom - rest_top) * 0.56f;
        l.data[side] = rect(a, rest_top, b, split - gap * 0.5f);
        l.skills[side] = rect(a, split + gap * 0.5f, b, halves_bottom);
    }
    return l;
}

std::vector<std::string> compare_summary_lines(const CompareFrame& frame, std::size_t side) {
    const CompareSide& s = frame.sides[side];
    std::vector<std::string> lines;
    lines.push_back(s.name + "  \u00b7  " +
                    (s.options_text.empty() ? std::string("the default options") : s.options_text));
    const Frame& f = s.frame;
    if (f.timeline == nullptr || f.data == nullptr) return lines;
    const std::size_t step = f.timeline->state().step;
    const std::size_t steps = f.timeline->steps();
    std::string phase = "start";
    if (frame.alignment != nullptr) {
        if (const CompareSpan* span = frame.alignment->span_at(frame.step)) {
            phase = std::string(learning_phase_name(span->phase));
            if (f.data->groups.size() > 1) phase += " of group " + std::to_string(span->group + 1);
            if (span->run_steps[side] == 0) phase += " (no step in this run)";
        }
    }
    lines.push_back(phase + "  \u00b7  step " + std::to_string(step) + " / " +
                    std::to_string(steps));
    const TimelineGroupState* state = detail::group_state(f);
    if (state == nullptr || f.group >= f.data->groups.size()) return lines;
    std::string line;
    if (state->classified && f.model != nullptr && f.group < f.model->groups.size()) {
        const std::size_t skills = f.model->groups[f.group].skills.size();
        line = std::to_string(skills) + (skills == 1 ? " skill" : " skills");
    } else {
        const std::size_t grown = state->grouped.size();
        line = std::to_string(grown) + (grown == 1 ? " set" : " sets") + " of 2+ points";
    }
    line += "  \u00b7  total complexity";
    const auto& outputs = f.data->groups[f.group].outputs;
    const std::vector<int> totals = learned_total_complexity(*state, f.data->size());
    for (std::size_t d = 0; d < outputs.size() && d < totals.size(); ++d) {
        line += (d == 0 ? " " : ", ") + f.data->output_names[outputs[d]] + " " +
                std::to_string(totals[d]);
    }
    lines.push_back(line);
    return lines;
}

void draw_compare_layout(ImDrawList* draw, const CompareFrame& frame, const ViewSettings& settings,
                         Rect window) {
    const Theme& t = theme();
    draw->AddRectFilled(window.min, window.max, t.background);
    const CompareLayout l = compute_compare_layout(window);
    record(frame, "compare.header", "", l.header);
    record(frame, "compare.timeline", "", l.timeline);
    const std::string title = "Cocotte Studio  \u00b7  compare" +
                              (frame.title.empty() ? std::string() : "  \u00b7  " + frame.title);
    const ImVec2 at(l.header.min.x + 2, l.header.min.y + t.padding);
    float title_end = l.header.max.x - 2;
    if (const Dataset* data = frame.sides[0].frame.data) {
        const std::string info =
            std::to_string(data->size()) + " experiments, learned with both option sets";
        const ImVec2 size = detail::text_size(info, t.title_scale);
        if (size.x < l.header.width() * 0.5f) {
            detail::draw_text(draw, ImVec2(l.header.max.x - 2, at.y), t.text_dim, t.title_scale,
                              info, detail::Align::right);
            title_end -= size.x + t.padding * 2;
        }
    }
    detail::draw_text(draw, at, t.text, t.title_scale,
                      detail::fit_text(title, t.title_scale, title_end - at.x));
    for (std::size_t side = 0; side < 2; ++side) {
        const std::string name = std::string("compare.") + side_letter(side);
        record(frame, name + ".summary", "", l.summary[side]);
        record(frame, name + ".data", "", l.data[side]);
        record(frame, name + ".skills", "", l.skills[side]);
        Frame f = frame.sides[side].frame;
        f.record = frame.record;
        draw_summary(draw, frame, side, f, l.summary[side]);
        draw_data_view(draw, f, settings.data, l.data[side]);
        draw_skills_table(draw, f, l.skills[side]);
    }
    draw_compare_timeline(draw, frame, l.timeline);
}

}  // namespace cocotte::views
