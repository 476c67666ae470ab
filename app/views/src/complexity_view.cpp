// The complexity view: the total complexity of each output over the steps, the current one marked.
#include <algorithm>
#include <cmath>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {

void draw_complexity_view(ImDrawList* draw, const Frame& frame, Rect rect) {
    const Rect area = detail::draw_panel(draw, rect, "Total complexity", &frame, "complexity");
    if (frame.complexity == nullptr || frame.complexity->totals.empty() ||
        frame.timeline == nullptr)
        return;
    const Theme& t = theme();
    const auto& totals = frame.complexity->totals;
    const std::size_t dims = totals.front().size();
    int high = 1;
    for (const auto& row : totals)
        for (int v : row) high = std::max(high, v);
    const double steps = std::max<double>(1.0, static_cast<double>(totals.size() - 1));
    PlotMapping m = detail::plot_mapping(area, 0, steps, 0, high * 1.05, 0.0f);
    // No y label needs the room plot_mapping keeps above the plot; a short panel (a large UI
    // scale) gives it to the plot, and then the x label "step" too, before giving up.
    const float tick = detail::font_size(t.tick_scale);
    const float label = detail::font_size(t.label_scale);
    const float enough = tick * 3.0f;
    bool x_label = true;
    if (m.plot.height() < enough) m.plot.min.y = std::round(area.min.y + tick * 0.6f);
    if (m.plot.height() < enough) {
        m.plot.max.y = std::round(m.plot.max.y + label * 1.5f);
        x_label = false;
    }
    if (m.plot.height() < 16 || m.plot.width() < 32) return;  // too small to read: leave it blank
    detail::draw_axes(draw, m, x_label ? "step" : "", "", &frame, "complexity");
    std::vector<ImVec2> line;
    for (std::size_t d = 0; d < dims; ++d) {
        line.clear();
        // One vertex per pixel column at most: thousands of steps stay cheap to draw.
        const std::size_t stride =
            std::max<std::size_t>(1, totals.size() / std::max(1, static_cast<int>(m.plot.width())));
        for (std::size_t s = 0; s < totals.size(); s += stride)
            line.push_back(m.to_screen(static_cast<double>(s), totals[s][d]));
        line.push_back(m.to_screen(steps, totals.back()[d]));
        const ImU32 colour = d == 0 ? t.axis : palette_colour(static_cast<int>(d) + 4);
        draw->AddPolyline(line.data(), static_cast<int>(line.size()), colour, 0, 2.0f);
    }
    const std::size_t current = std::min(frame.timeline->state().step, totals.size() - 1);
    const ImVec2 c = m.to_screen(static_cast<double>(current), 0);
    draw->AddLine(ImVec2(c.x, m.plot.min.y), ImVec2(c.x, m.plot.max.y), with_alpha(t.refused, 0.8f),
                  1.5f);
    // The current values, one per output, in the top-right corner: a column while the plot is
    // tall enough, else one row from the right (each in its output's colour).
    const Dataset* data = frame.data;
    const float line_h = label * 1.3f;
    const bool column = 4 + line_h * static_cast<float>(dims) <= m.plot.height();
    float y = m.plot.min.y + 4;
    float right = m.plot.max.x - 6;
    for (std::size_t k = 0; k < dims; ++k) {
        const std::size_t d = column ? k : dims - 1 - k;
        std::string name = "output " + std::to_string(d);
        if (data && frame.group < data->groups.size() &&
            d < data->groups[frame.group].outputs.size())
            name = data->output_names[data->groups[frame.group].outputs[d]];
        const ImU32 colour = d == 0 ? t.axis : palette_colour(static_cast<int>(d) + 4);
        const Rect box = detail::draw_fitted_text(
            draw, frame, ImVec2(right, y), colour, t.label_scale,
            name + ": " + std::to_string(totals[current][d]), right - m.plot.min.x - 6,
            "complexity.value", "complexity", detail::Align::right);
        if (column)
            y += line_h;
        else
            right = box.min.x - label;
    }
}

}  // namespace cocotte::views
