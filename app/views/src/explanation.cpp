// The explanation line: the current step in plain words, and the strip that shows it.
#include <sstream>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {
namespace {

std::string output_name(const Trace& trace, std::size_t group, std::size_t dimension) {
    if (group < trace.groups.size() && dimension < trace.groups[group].outputs.size()) {
        const std::size_t o = trace.groups[group].outputs[dimension];
        if (o < trace.output_names.size()) return trace.output_names[o];
    }
    return "output " + std::to_string(dimension);
}

std::string family_words(const Family& family, const std::vector<std::string>& inputs) {
    if (family.is_constant()) return "is constant";
    return "needs " + family.describe(inputs);
}

std::string join_ids(const std::vector<SetId>& ids) {
    std::string text;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (i > 0) text += i + 1 == ids.size() ? " and " : ", ";
        text += std::to_string(ids[i]);
    }
    return text;
}

std::string explain_merge(const Trace& trace, const MergeAttempt& m) {
    std::ostringstream text;
    text << "sets " << m.candidate.a << " and " << m.candidate.b << " (distance "
         << detail::format_3_digits(m.candidate.distance) << "): ";
    bool first = true;
    for (std::size_t j = 0; j < m.budgets.size(); ++j) {
        const UnionComplexity c =
            j < m.complexity_union.size() ? m.complexity_union[j] : UnionComplexity{};
        if (c.outcome == UnionComplexity::Outcome::not_searched)
            continue;  // an earlier one said no
        if (!first) text << "; ";
        first = false;
        const int a = j < m.complexity_a.size() ? m.complexity_a[j] : 0;
        const int b = j < m.complexity_b.size() ? m.complexity_b[j] : 0;
        text << output_name(trace, m.candidate.group, j) << " ";
        if (c.outcome == UnionComplexity::Outcome::unexplained_within_budget) {
            text << "fits no polynomial of complexity <= " << a << " + " << b;
        } else {
            if (m.accepted && j < m.models.size()) {
                text << family_words(m.models[j].form.family, trace.input_names) << ", ";
            }
            text << "complexity " << c.complexity << " <= " << a << " + " << b;
        }
    }
    if (m.accepted)
        text << " \u2014 merged into set " << m.merged;
    else
        text << " \u2014 refused";
    return text.str();
}

std::string explain_artifact(const ArtifactAttempt& a) {
    std::ostringstream text;
    text << "set " << a.set << " (" << a.points << (a.points == 1 ? " point" : " points") << ") ";
    if (a.dissolved) {
        std::vector<SetId> targets;
        for (const auto& [id, models] : a.updated) targets.push_back(id);
        text << "is an artifact: its points join set" << (targets.size() == 1 ? " " : "s ")
             << join_ids(targets) << " without raising their complexity \u2014 dissolved";
    } else {
        text << "stays";
        if (!a.reason.empty()) text << ": " << a.reason;
        text << " \u2014 kept";
    }
    return text.str();
}

std::string explain_classifier(const ClassifierTrained& c) {
    std::ostringstream text;
    text << "classifier trained: ";
    if (c.sets.size() <= 1) {
        text << "one set covers every input, no forest needed";
    } else {
        text << c.trees << " trees tell the domains of sets " << join_ids(c.sets) << " apart";
    }
    return text.str();
}

}  // namespace

std::string explain_step(const Trace& trace, std::size_t step) {
    if (step == 0 || trace.steps.empty()) {
        return "the start: each of the " + std::to_string(trace.points) +
               " points is a set of its own, with a constant model";
    }
    const TraceStep& s = trace.steps[std::min(step, trace.steps.size()) - 1];
    std::string prefix;
    if (trace.groups.size() > 1) {
        prefix = "group";
        for (std::size_t o : trace.groups[s.group()].outputs) prefix += " " + trace.output_names[o];
        prefix += ": ";
    }
    switch (s.kind) {
        case TraceStep::Kind::merge:
            return prefix + explain_merge(trace, s.merge);
        case TraceStep::Kind::artifact:
            return prefix + explain_artifact(s.artifact);
        case TraceStep::Kind::classifier:
            return prefix + explain_classifier(s.classifier);
    }
    return prefix;
}

std::string_view step_event(const Trace& trace, std::size_t step) {
    if (step == 0 || trace.steps.empty()) return "start";
    const TraceStep& s = trace.steps[std::min(step, trace.steps.size()) - 1];
    switch (s.kind) {
        case TraceStep::Kind::merge:
            return s.merge.accepted ? "merged" : "refused";
        case TraceStep::Kind::artifact:
            return s.artifact.dissolved ? "dissolved" : "kept";
        case TraceStep::Kind::classifier:
            return "classified";
    }
    return "start";
}

void draw_explanation(ImDrawList* draw, const Frame& frame, Rect rect) {
    if (frame.timeline == nullptr) return;
    const Theme& t = theme();
    draw->AddRectFilled(rect.min, rect.max, t.panel, 4.0f);
    draw->AddRect(rect.min, rect.max, t.panel_border, 4.0f);
    const std::size_t step = frame.timeline->state().step;
    const std::string head =
        "Step " + std::to_string(step) + " of " + std::to_string(frame.timeline->steps());
    const float scale = t.caption_scale;
    const float y = (rect.min.y + rect.max.y - detail::font_size(scale)) * 0.5f;
    const float x = rect.min.x + t.padding * 1.5f;
    const float text_x = x + detail::text_size("Step 00000 of 00000", scale).x + t.padding * 2;
    detail::draw_fitted_text(draw, frame, ImVec2(x, y), t.text_dim, scale, head,
                             text_x - x - t.padding, "explanation.step", "explanation");
    const std::string words = explain_step(frame.timeline->trace(), step);
    detail::draw_fitted_text(draw, frame, ImVec2(text_x, y), t.text, scale, words,
                             rect.max.x - text_x - t.padding, "explanation.words", "explanation");
}

}  // namespace cocotte::views
