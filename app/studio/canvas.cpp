// Drawing the shared views into the window's background and turning the mouse into actions.
#include "canvas.hpp"

#include <imgui.h>

#include <cocotte/views/theme.hpp>
#include <cstdio>

namespace cocotte::studio {
namespace {

// Before the first dataset exists there is nothing to draw but a word on what is coming.
void draw_waiting(ImDrawList* draw, views::Rect area, const Session& session) {
    draw->AddRectFilled(area.min, area.max, views::theme().background);
    const char* text =
        session.job() ? "Generating the experiments..." : "Pick a scene and press Learn.";
    const ImVec2 size = ImGui::CalcTextSize(text);
    draw->AddText(ImVec2(area.min.x + (area.width() - size.x) * 0.5f,
                         area.min.y + (area.height() - size.y) * 0.5f),
                  views::theme().text_dim, text);
}

void point_tooltip(const Session& session, PointIndex point) {
    const LearnedSession& shown = *session.shown();
    const Dataset& data = shown.data;
    ImGui::BeginTooltip();
    ImGui::Text("Experiment %u", static_cast<unsigned>(point));
    ImGui::Separator();
    for (std::size_t j = 0; j < data.input_count(); ++j) {
        ImGui::Text("%s = %.4g", data.input_names[j].c_str(),
                    data.inputs(point, static_cast<Eigen::Index>(j)));
    }
    for (std::size_t o = 0; o < data.output_names.size(); ++o) {
        const auto col = static_cast<Eigen::Index>(o);
        ImGui::Text("%s = %.4g  (precision %.3g)", data.output_names[o].c_str(),
                    data.outputs(point, col), data.precisions(point, col));
    }
    ImGui::Separator();
    const std::optional<SetId> set = session.set_of(point);
    std::size_t members = 0;
    if (set) {
        const auto& sets = shown.timeline->state().groups[shown.group].sets;
        members = sets.at(*set).points.size();
    }
    if (!set || members <= 1) {
        ImGui::TextUnformatted("alone in its own set");
    } else {
        ImGui::Text("in set %llu with %zu points", static_cast<unsigned long long>(*set), members);
    }
    if (shown.scene && shown.scene->can_replay()) ImGui::TextDisabled("click to replay it");
    ImGui::EndTooltip();
}

}  // namespace

void Canvas::draw(Session& session, const CanvasInput& input) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    if (!session.shown()) {
        draw_waiting(draw, input.area, session);
        return;
    }
    views::ViewSettings settings;
    settings.data = session.view_settings();
    views::Frame frame = session.frame(input.replay_time, input.phase);
    const views::Layout layout = views::compute_layout(input.layout, input.area);
    if (input.mouse) {
        handle_mouse(session, frame, layout, settings.data);
    } else {
        session.hovered.reset();
    }
    frame.hovered = session.hovered;
    frame.selected = session.selected();
    frame.replay = session.replay();
    views::draw_layout(draw, frame, settings, input.layout, input.area);
    if (session.hovered) point_tooltip(session, *session.hovered);
}

void Canvas::handle_mouse(Session& session, const views::Frame& frame, const views::Layout& layout,
                          const views::DataViewSettings& data_settings) {
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    const bool free = !io.WantCaptureMouse;  // not over a panel
    session.hovered.reset();
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) scrubbing_ = false;
    if (layout.timeline && free && ImGui::IsMouseClicked(ImGuiMouseButton_Left) &&
        layout.timeline->contains(mouse)) {
        scrubbing_ = true;
        session.playback().pause();
    }
    if (scrubbing_ && layout.timeline) {
        session.playback().seek(views::timeline_step_at(frame, *layout.timeline, mouse.x));
        return;
    }
    if (!free || !layout.data || !layout.data->contains(mouse)) return;
    session.hovered = views::hit_test_point(frame, data_settings, *layout.data, mouse,
                                            8.0f * ImGui::GetFontSize() / 16.0f);
    if (session.hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        session.select(*session.hovered);
    }
}

}  // namespace cocotte::studio
