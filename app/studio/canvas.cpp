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
    const std::vector<std::string> lines = describe_point(session, point);
    if (lines.empty()) return;
    ImGui::BeginTooltip();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        // Title, inputs and outputs, set: separated as the reader scans them.
        const bool last = i + 1 == lines.size();
        if (last) ImGui::Separator();
        ImGui::TextUnformatted(lines[i].c_str());
        if (i == 0) ImGui::Separator();
    }
    const LearnedSession& shown = *session.shown();
    if (shown.run.scene && shown.run.scene->can_replay()) ImGui::TextDisabled("click to replay it");
    ImGui::EndTooltip();
}

}  // namespace

void Canvas::handle_pointer(Session& session, const CanvasInput& input) {
    if (!session.shown() || !input.mouse) {
        session.hovered.reset();
        return;
    }
    const views::Frame frame = session.frame(input.replay_time, input.phase);
    const views::Layout layout =
        views::compute_layout(input.layout, input.area, true, frame.can_replay);
    pointer_.update(imgui_mouse(), session, frame, layout, session.view_settings(),
                    8.0f * ImGui::GetFontSize() / 16.0f);
}

void Canvas::draw(Session& session, const CanvasInput& input) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    if (!session.shown()) {
        draw_waiting(draw, input.area, session);
        return;
    }
    views::ViewSettings settings;
    settings.data = session.view_settings();
    settings.explanation = input.explanation;
    const views::Frame frame = session.frame(input.replay_time, input.phase);
    views::draw_layout(draw, frame, settings, input.layout, input.area);
    if (session.hovered) point_tooltip(session, *session.hovered);
}

MouseState imgui_mouse() {
    const ImGuiIO& io = ImGui::GetIO();
    MouseState mouse;
    mouse.position = io.MousePos;
    mouse.down = ImGui::IsMouseDown(ImGuiMouseButton_Left);
    mouse.clicked = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
    mouse.over_panel = io.WantCaptureMouse;
    return mouse;
}

}  // namespace cocotte::studio
