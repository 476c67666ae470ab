// The model inspector: one set's points and, per output, its family, complexity and formula.
// It shows the set the step's explanation names, unless the user pinned a point.
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"
#include "sets.hpp"
#include "submodel_tree.hpp"

namespace cocotte::views {
namespace {

// The set the step names, when it names one that is alive in `state` after the step.
InspectedSet step_named_set(const TraceStep& step, const TimelineGroupState& state) {
    const auto alive = [&](SetId id) { return state.sets.count(id) > 0; };
    InspectedSet chosen;
    chosen.reason = InspectedSet::Reason::step;
    if (step.kind == TraceStep::Kind::merge) {
        const MergeAttempt& m = step.merge;
        if (m.accepted && alive(m.merged)) {
            chosen.set = m.merged;
            return chosen;
        }
        if (!m.accepted) {
            // The explanation names a first: so does the inspector, and it names b beside it.
            const bool a_first = alive(m.candidate.a);
            if (a_first || alive(m.candidate.b)) {
                chosen.set = a_first ? m.candidate.a : m.candidate.b;
                chosen.partner = a_first ? m.candidate.b : m.candidate.a;
                return chosen;
            }
        }
    } else if (step.kind == TraceStep::Kind::artifact) {
        const ArtifactAttempt& a = step.artifact;
        if (!a.dissolved && alive(a.set)) {
            chosen.set = a.set;
            return chosen;
        }
        // Gone: the first set the explanation says its points joined.
        if (a.dissolved && !a.updated.empty() && alive(a.updated.front().first)) {
            chosen.set = a.updated.front().first;
            chosen.dissolved = a.set;
            return chosen;
        }
    } else if (step.kind == TraceStep::Kind::pair) {
        const PlusPairStep& pair = step.pair;
        // A change: the first new model (the union, or the thief's node); a refusal: both.
        if (!pair.added.empty() && alive(pair.added.front())) {
            chosen.set = pair.added.front();
            return chosen;
        }
        if (pair.removed.size() == 2 && alive(pair.removed[0])) {
            chosen.set = pair.removed[0];
            if (alive(pair.removed[1])) chosen.partner = pair.removed[1];
            return chosen;
        }
    } else if (step.kind == TraceStep::Kind::rollback) {
        const RollbackStep& r = step.rollback;
        const SetId shown = r.kind == RollbackStep::Kind::rolled_back ? r.consumer : r.node;
        if (alive(shown)) {
            chosen.set = shown;
            return chosen;
        }
    }
    return {};
}

// Splits `text` at spaces into lines at most `width` wide; a word wider than that is a line
// of its own (shortened when drawn).
std::vector<std::string> wrap(const std::string& text, float scale, float width) {
    std::vector<std::string> lines;
    std::string line;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t stop = text.find(' ', start);
        if (stop == std::string::npos) stop = text.size();
        const std::string word = text.substr(start, stop - start);
        start = stop + 1;
        if (word.empty()) continue;
        const std::string longer = line.empty() ? word : line + " " + word;
        if (line.empty() || detail::text_size(longer, scale).x <= width) {
            line = longer;
        } else {
            lines.push_back(line);
            line = word;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

std::string step_reason(const InspectedSet& chosen, std::size_t step, const Frame& frame,
                        std::optional<PointIndex> pinned) {
    const std::string at = "step " + std::to_string(step) + ": ";
    switch (chosen.reason) {
        case InspectedSet::Reason::pinned:
            return "pinned to experiment #" + std::to_string(pinned.value_or(0)) +
                   " (Esc or a click on empty space unpins)";
        case InspectedSet::Reason::step:
            if (chosen.dissolved)
                return at + "took in the points of dissolved set " +
                       std::to_string(*chosen.dissolved);
            if (chosen.partner)
                return at + "its merge with set " + std::to_string(*chosen.partner) +
                       " was refused";
            if (frame.timeline->last_step()->kind == TraceStep::Kind::artifact)
                return at + "kept by the artifact check";
            if (const TraceStep* last = frame.timeline->last_step();
                last->kind == TraceStep::Kind::pair &&
                last->pair.outcome == PlusPairStep::Outcome::steal) {
                return at + "model " + std::to_string(last->pair.thief) + " stole submodel " +
                       std::to_string(last->pair.stolen) + " from model " +
                       std::to_string(last->pair.victim);
            }
            if (const TraceStep* last = frame.timeline->last_step();
                last->kind == TraceStep::Kind::rollback) {
                if (last->rollback.kind == RollbackStep::Kind::rolled_back) {
                    return at + "took side " + std::to_string(last->rollback.child) +
                           " of old merge " + std::to_string(last->rollback.node) +
                           " first: that merge is rolled back";
                }
                return at + "an old merge, replayed as it was";
            }
            return at + "the union just made";
        case InspectedSet::Reason::largest:
            return step == 0 ? "the start: the first set" : "the largest set";
        case InspectedSet::Reason::none:
            break;
    }
    return {};
}

}  // namespace

InspectedSet inspected_set(const Frame& frame, const ViewSettings& settings) {
    const TimelineGroupState* state = detail::group_state(frame);
    if (state == nullptr || state->sets.empty()) return {};
    InspectedSet chosen;
    if (settings.pinned_point) {
        if (const TimelineSet* set = detail::set_of(*state, *settings.pinned_point)) {
            chosen.reason = InspectedSet::Reason::pinned;
            chosen.set = set->id;
            return chosen;
        }
    }
    if (const TraceStep* step = frame.timeline->last_step();
        step != nullptr && step->group() == frame.group) {
        chosen = step_named_set(*step, *state);
        if (chosen.reason != InspectedSet::Reason::none) return chosen;
    }
    // In id order the first of the largest has the smallest id; with no union yet, that is the
    // first set.
    const TimelineSet* largest = state->grouped.empty() ? &state->sets.begin()->second : nullptr;
    for (SetId id : state->grouped) {
        const TimelineSet& set = state->sets.at(id);
        if (largest == nullptr || set.points.size() > largest->points.size()) largest = &set;
    }
    chosen = {};
    chosen.reason = InspectedSet::Reason::largest;
    chosen.set = largest->id;
    return chosen;
}

void draw_inspector(ImDrawList* draw, const Frame& frame, const ViewSettings& settings, Rect rect) {
    const Rect area = detail::draw_panel(draw, rect, "Model inspector", &frame, "inspector");
    const TimelineGroupState* state = detail::group_state(frame);
    if (state == nullptr || frame.data == nullptr) return;
    const InspectedSet chosen = inspected_set(frame, settings);
    if (chosen.reason == InspectedSet::Reason::none) return;
    const TimelineSet& set = state->sets.at(chosen.set);
    const Theme& t = theme();
    const Dataset& data = *frame.data;
    const float line = detail::font_size(t.label_scale) * 1.35f;

    // Every paragraph wrapped to the panel's width; what does not fit below is shortened into
    // the last line that does, and the studio shows it all under the pointer.
    struct Line {
        ImU32 colour;
        float indent;
        std::string text;
    };
    std::vector<Line> lines;
    const float disc = 18.0f;  // the set's colour before its name
    const auto paragraph = [&](ImU32 colour, const std::string& text, float indent) {
        for (std::string& piece : wrap(text, t.label_scale, area.width() - indent))
            lines.push_back({colour, indent, std::move(piece)});
    };
    const std::string name = run::skill_name(frame.skill_names, set.id);
    paragraph(t.text,
              "Set " + std::to_string(set.id) + (name.empty() ? "" : " (" + name + ")") + ": " +
                  std::to_string(set.points.size()) +
                  (set.points.size() == 1 ? " point" : " points"),
              disc);
    paragraph(t.text_dim,
              step_reason(chosen, frame.timeline->state().step, frame, settings.pinned_point),
              0.0f);
    // COCOTTE+: the model's tree of submodels, the one a steal just took marked.
    {
        std::vector<std::string> outputs;
        for (std::size_t o : data.groups[frame.group].outputs)
            outputs.push_back(data.output_names[o]);
        const auto tree = detail::submodel_tree(*frame.timeline, frame.group, set.id, outputs, 9);
        if (!tree.empty()) paragraph(t.text_dim, "Submodels:", 0.0f);
        for (const detail::SubmodelLine& node : tree) {
            const ImU32 colour = node.stolen ? t.steal : node.depth == 0 ? t.text : t.text_dim;
            paragraph(colour,
                      (node.stolen  ? "stolen: "
                       : node.thief ? "thief: "
                                    : "") +
                          node.text,
                      12.0f + 14.0f * static_cast<float>(std::min<std::size_t>(node.depth, 6)));
        }
    }
    if (set.models) {
        const auto& outputs = data.groups[frame.group].outputs;
        for (std::size_t d = 0; d < set.models->size() && d < outputs.size(); ++d) {
            const DimensionModel& model = (*set.models)[d];
            paragraph(t.text,
                      data.output_names[outputs[d]] + ": complexity " +
                          std::to_string(model.complexity) + ", " +
                          model.form.family.describe(data.input_names),
                      0.0f);
            paragraph(t.text_dim, "= " + run::readable_formula(model.form, data.input_names),
                      12.0f);
            // The learner measures errors in units of each point's precision.
            paragraph(
                t.text_dim,
                "largest error: " + detail::format_3_digits(model.max_error) + " of the precision",
                12.0f);
        }
    }
    draw->AddCircleFilled(ImVec2(area.min.x + 6, area.min.y + line * 0.4f), 6.0f,
                          detail::set_colour(frame, set), 12);
    const auto room = static_cast<std::size_t>(std::max(0.0f, area.height() / line));
    ImVec2 at = area.min;
    for (std::size_t i = 0; i < lines.size() && i < room; ++i) {
        std::string text = lines[i].text;
        if (i + 1 == room && room < lines.size()) {
            for (std::size_t j = i + 1; j < lines.size(); ++j) text += " " + lines[j].text;
        }
        detail::draw_fitted_text(draw, frame, ImVec2(at.x + lines[i].indent, at.y), lines[i].colour,
                                 t.label_scale, text, area.width() - lines[i].indent,
                                 "inspector.line", "inspector");
        at.y += line;
    }
}

}  // namespace cocotte::views
