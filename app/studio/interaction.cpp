// Input decisions without ImGui's io, so a test can press keys and click points.
#include "interaction.hpp"

#include <cocotte/run/skills.hpp>

#include <algorithm>
#include <cstdio>

namespace cocotte::studio {
namespace {

std::string format(const char* pattern, const std::string& name, double value) {
    char text[160];
    std::snprintf(text, sizeof text, pattern, name.c_str(), value);
    return text;
}

}  // namespace

void apply_keys(const KeyPresses& keys, Session& session, StudioSettings& settings) {
    Playback& playback = session.playback();
    if (keys.play_pause) playback.toggle();
    if (keys.step_forward) playback.step_forward();
    if (keys.step_back) playback.step_back();
    if (keys.first) playback.first();
    if (keys.last) playback.last();
    if (keys.restart) playback.restart();
    if (keys.previous_scene) session.open_neighbour_scene(-1);
    if (keys.next_scene) session.open_neighbour_scene(+1);
    if (keys.toggle_panels) settings.panels_visible = !settings.panels_visible;
    if (keys.unpin) session.unpin();
}

void Pointer::update(const MouseState& mouse, Session& session, const views::Frame& frame,
                     const views::Layout& layout, const views::DataViewSettings& data_settings,
                     float radius) {
    const bool free = !mouse.over_panel;
    session.hovered.reset();
    if (!mouse.down) scrubbing_ = false;
    if (layout.timeline && free && mouse.clicked && layout.timeline->contains(mouse.position)) {
        scrubbing_ = true;
        session.playback().pause();
    }
    if (scrubbing_ && layout.timeline) {
        session.playback().seek(views::timeline_step_at(frame, *layout.timeline, mouse.position.x));
        return;
    }
    if (!free || !layout.data || !layout.data->contains(mouse.position)) return;
    session.hovered =
        views::hit_test_point(frame, data_settings, *layout.data, mouse.position, radius);
    if (!mouse.clicked) return;
    if (session.hovered)
        session.pin(*session.hovered);
    else
        session.unpin();
}

ImVec2 tooltip_position(ImVec2 pointer, ImVec2 size, views::Rect legend, views::Rect area) {
    const float gap = 16.0f;
    ImVec2 at(pointer.x + gap, pointer.y + gap);
    if (at.y + size.y > area.max.y) at.y = std::max(area.min.y, pointer.y - gap - size.y);
    const bool beside_legend = at.y < legend.max.y && at.y + size.y > legend.min.y;
    if ((beside_legend && at.x + size.x > legend.min.x) || at.x + size.x > area.max.x) {
        // To the left of the pointer, and of the legend's edge when the pointer is over it.
        at.x = std::min(pointer.x, legend.min.x) - gap - size.x;
    }
    return at;
}

std::vector<std::string> describe_point(const Session& session, PointIndex point) {
    std::vector<std::string> lines;
    const LearnedSession* shown = session.shown();
    if (shown == nullptr || point >= shown->run.data.size()) return lines;
    const Dataset& data = shown->run.data;
    const auto row = static_cast<Eigen::Index>(point);
    lines.push_back("Experiment " + std::to_string(point));
    for (std::size_t j = 0; j < data.input_count(); ++j) {
        lines.push_back(format("%s = %.4g", data.input_names[j],
                               data.inputs(row, static_cast<Eigen::Index>(j))));
    }
    for (std::size_t o = 0; o < data.output_names.size(); ++o) {
        const auto col = static_cast<Eigen::Index>(o);
        char precision[48];
        std::snprintf(precision, sizeof precision, "  (precision %.3g)", data.precisions(row, col));
        lines.push_back(format("%s = %.4g", data.output_names[o], data.outputs(row, col)) +
                        precision);
    }
    const std::optional<SetId> set = session.set_of(point);
    std::size_t members = 0;
    if (set)
        members =
            shown->run.timeline->state().groups[shown->views.group].sets.at(*set).points.size();
    if (!set || members <= 1) {
        lines.push_back("alone in its own set");
    } else {
        lines.push_back("in set " + std::to_string(*set) + " with " + std::to_string(members) +
                        " points");
        // The formula one hover away: what the set's model says, per output of the shown group,
        // in the words the skills table uses.
        const TimelineSet& members_set =
            shown->run.timeline->state().groups[shown->views.group].sets.at(*set);
        const auto& outputs = data.groups[shown->views.group].outputs;
        if (members_set.models) {
            for (std::size_t d = 0; d < members_set.models->size() && d < outputs.size(); ++d) {
                lines.push_back(
                    "model: " + data.output_names[outputs[d]] + " = " +
                    run::readable_formula((*members_set.models)[d].form, data.input_names));
            }
        }
    }
    return lines;
}

}  // namespace cocotte::studio
