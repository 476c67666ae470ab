// The model inspector: one set's points and, per output, its family, complexity and formula.
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"
#include "sets.hpp"

namespace cocotte::views {
namespace {

// The set to show: the asked one, else the selected point's, else the step's union, else the
// largest, so the panel is never empty while sets exist.
const TimelineSet* chosen_set(const Frame& frame, const ViewSettings& settings,
                              const TimelineGroupState& state) {
    if (settings.inspected_set) {
        const auto it = state.sets.find(*settings.inspected_set);
        if (it != state.sets.end()) return &it->second;
    }
    if (frame.selected) {
        if (const TimelineSet* set = detail::set_of(state, *frame.selected)) return set;
    }
    if (const TraceStep* step = frame.timeline->last_step()) {
        if (step->kind == TraceStep::Kind::merge && step->merge.accepted &&
            step->group() == frame.group) {
            const auto it = state.sets.find(step->merge.merged);
            if (it != state.sets.end()) return &it->second;
        }
    }
    const TimelineSet* largest = nullptr;
    for (const auto& [id, set] : state.sets) {
        if (largest == nullptr || set.points.size() > largest->points.size()) largest = &set;
    }
    return largest;
}

}  // namespace

void draw_inspector(ImDrawList* draw, const Frame& frame, const ViewSettings& settings, Rect rect) {
    const Rect area = detail::draw_panel(draw, rect, "Model inspector");
    const TimelineGroupState* state = detail::group_state(frame);
    if (state == nullptr || frame.data == nullptr) return;
    const TimelineSet* set = chosen_set(frame, settings, *state);
    if (set == nullptr) return;
    const Theme& t = theme();
    const Dataset& data = *frame.data;
    const float line = detail::font_size(t.label_scale) * 1.35f;
    ImVec2 at = area.min;
    const auto write = [&](ImU32 colour, const std::string& text, float indent = 0.0f) {
        if (at.y + line > area.max.y) return;
        detail::draw_text(draw, ImVec2(at.x + indent, at.y), colour, t.label_scale,
                          detail::fit_text(text, t.label_scale, area.width() - indent));
        at.y += line;
    };
    draw->AddCircleFilled(ImVec2(at.x + 6, at.y + line * 0.4f), 6.0f,
                          detail::set_colour(frame, *set), 12);
    const std::string name = run::skill_name(frame.skill_names, set->id);
    write(t.text,
          "Set " + std::to_string(set->id) + (name.empty() ? "" : " (" + name + ")") + ": " +
              std::to_string(set->points.size()) + (set->points.size() == 1 ? " point" : " points"),
          18.0f);
    if (!set->models) return;
    const auto& outputs = data.groups[frame.group].outputs;
    for (std::size_t d = 0; d < set->models->size() && d < outputs.size(); ++d) {
        const DimensionModel& model = (*set->models)[d];
        write(t.text, data.output_names[outputs[d]] + ": complexity " +
                          std::to_string(model.complexity) + ", " +
                          model.form.family.describe(data.input_names));
        write(t.text_dim, "= " + run::readable_formula(model.form, data.input_names), 12.0f);
        // The learner measures errors in units of each point's precision.
        write(t.text_dim,
              "largest error: " + detail::format_3_digits(model.max_error) + " of the precision",
              12.0f);
    }
}

}  // namespace cocotte::views
