// Drawing the shared views into the window's background and turning the mouse into actions.
#include "canvas.hpp"

#include <imgui.h>

#include <algorithm>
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

// The tooltip's lines for `point`: title, inputs and outputs, set.
std::vector<std::string> point_lines(const Session& session, PointIndex point) {
    std::vector<std::string> lines = describe_point(session, point);
    const LearnedSession* shown = session.shown();
    if (!lines.empty() && shown->run.scene && shown->run.scene->can_replay())
        lines.push_back("click to replay it and pin its set");
    else if (!lines.empty())
        lines.push_back("click to pin its set in the inspector");
    return lines;
}

// The size ImGui's auto-resized tooltip takes for `lines` (text, padding, the separators).
ImVec2 tooltip_size(const std::vector<std::string>& lines, float wrap) {
    const ImGuiStyle& style = ImGui::GetStyle();
    float width = 0.0f;
    float height = 0.0f;
    for (const std::string& line : lines) {
        const ImVec2 size = ImGui::CalcTextSize(line.c_str(), nullptr, false, wrap);
        width = std::max(width, size.x);
        height += size.y + style.ItemSpacing.y;
    }
    height += 2.0f * (style.ItemSpacing.y + 1.0f);  // the separators
    return ImVec2(width + style.WindowPadding.x * 2.0f, height + style.WindowPadding.y * 2.0f);
}

// A tooltip of `lines` beside the pointer and away from the legend; the first line is its
// title and, with `sections`, the last one is set apart too. Recorded as "tooltip".
void show_tooltip(views::DrawRecord& record, const std::vector<std::string>& lines, bool sections,
                  views::Rect legend, views::Rect area) {
    const float wrap = ImGui::GetFontSize() * 32.0f;
    const ImVec2 size = tooltip_size(lines, wrap);
    ImGui::SetNextWindowPos(tooltip_position(ImGui::GetIO().MousePos, size, legend, area));
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(wrap);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        // Title, inputs and outputs, set, hint: separated as the reader scans them.
        if (sections && i + 2 == lines.size()) ImGui::Separator();
        if (sections && i + 1 == lines.size())
            ImGui::TextDisabled("%s", lines[i].c_str());
        else
            ImGui::TextUnformatted(lines[i].c_str());
        if (sections && i == 0) ImGui::Separator();
    }
    ImGui::PopTextWrapPos();
    const ImVec2 at = ImGui::GetWindowPos();
    const ImVec2 actual = ImGui::GetWindowSize();
    record.boxes.push_back(
        {"tooltip", "overlay", views::Rect{at, ImVec2(at.x + actual.x, at.y + actual.y)}});
    ImGui::EndTooltip();
}

}  // namespace

void Canvas::handle_pointer(Session& session, const CanvasInput& input) {
    if (!session.shown() || !input.mouse || session.compare().showing()) {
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
    record_.clear();
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    if (session.compare().showing()) {
        views::CompareFrame frame = session.compare().frame(input.phase);
        frame.record = &record_;
        views::ViewSettings settings = session.frame_settings();
        settings.data = session.compare().view_settings();
        views::draw_compare_layout(draw, frame, settings, input.area);
        return;
    }
    if (!session.shown()) {
        draw_waiting(draw, input.area, session);
        return;
    }
    views::ViewSettings settings = session.frame_settings();
    settings.explanation = input.explanation;
    views::Frame frame = session.frame(input.replay_time, input.phase);
    frame.replay_speed = input.replay_speed;
    frame.record = &record_;
    views::draw_layout(draw, frame, settings, input.layout, input.area);
    const views::Layout layout =
        views::compute_layout(input.layout, input.area, settings.captions, frame.can_replay);
    // Nothing to keep clear of without a data view: an empty strip at the window's right edge.
    const views::Rect legend =
        layout.data ? views::data_view_legend_rect(frame, settings.data, *layout.data)
                    : views::Rect{ImVec2(input.area.max.x, input.area.min.y), input.area.max};
    if (session.hovered) {
        const std::vector<std::string> lines = point_lines(session, *session.hovered);
        if (!lines.empty()) show_tooltip(record_, lines, true, legend, input.area);
        return;
    }
    // Text the views had to shorten, read whole under the pointer.
    const MouseState mouse = imgui_mouse();
    if (!input.mouse || mouse.over_panel) return;
    for (const views::ShortenedText& text : record_.shortened) {
        if (!text.rect.contains(mouse.position)) continue;
        show_tooltip(record_, {text.full}, false, legend, input.area);
        return;
    }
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
