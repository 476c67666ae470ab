// The complexity view: the total complexity of each output over the steps, the current one marked.
#include <algorithm>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {

void draw_complexity_view(ImDrawList* draw, const Frame& frame, Rect rect) {
    const Rect area = detail::draw_panel(draw, rect, "Total complexity");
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
    const PlotMapping m = detail::plot_mapping(area, 0, steps, 0, high * 1.05, 0.0f);
    if (m.plot.height() < 16 || m.plot.width() < 32) return;  // too small to read: leave it blank
    detail::draw_axes(draw, m, "step", "");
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
    // The current values, one per output, in the top-right corner.
    const Dataset* data = frame.data;
    float y = m.plot.min.y + 4;
    for (std::size_t d = 0; d < dims; ++d) {
        std::string name = "output " + std::to_string(d);
        if (data && frame.group < data->groups.size() &&
            d < data->groups[frame.group].outputs.size())
            name = data->output_names[data->groups[frame.group].outputs[d]];
        const ImU32 colour = d == 0 ? t.axis : palette_colour(static_cast<int>(d) + 4);
        detail::draw_text(draw, ImVec2(m.plot.max.x - 6, y), colour, t.label_scale,
                          name + ": " + std::to_string(totals[current][d]), detail::Align::right);
        y += detail::font_size(t.label_scale) * 1.3f;
    }
}

}  // namespace cocotte::views
