// The complexity view: the total complexity of each output over the steps on a logarithmic axis,
// the current step marked and each output's current total named beside the plot.
#include <algorithm>
#include <cmath>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {
namespace {

std::string output_name(const Frame& frame, std::size_t d) {
    const Dataset* data = frame.data;
    if (data && frame.group < data->groups.size() && d < data->groups[frame.group].outputs.size())
        return data->output_names[data->groups[frame.group].outputs[d]];
    return "output " + std::to_string(d);
}

ImU32 output_colour(std::size_t d) {
    return d == 0 ? theme().axis : palette_colour(static_cast<int>(d) + 4);
}

std::string value_label(const Frame& frame, std::size_t d, int value) {
    return output_name(frame, d) + " " + std::to_string(value);
}

// The widest label any step can show, so the plot keeps one width while the values change.
float label_column_width(const Frame& frame) {
    const auto& totals = frame.complexity->totals;
    float widest = 0.0f;
    for (std::size_t d = 0; d < totals.front().size(); ++d) {
        int high = 1;
        for (const auto& row : totals) high = std::max(high, row[d]);
        widest =
            std::max(widest, detail::text_size(value_label(frame, d, high), theme().label_scale).x);
    }
    return widest + 10.0f;
}

bool has_history(const Frame& frame) {
    return frame.complexity != nullptr && !frame.complexity->totals.empty() &&
           !frame.complexity->totals.front().empty() && frame.timeline != nullptr;
}

Rect content_area(Rect rect) {
    const Theme& t = theme();
    return Rect{
        ImVec2(rect.min.x + t.padding,
               rect.min.y + t.padding + detail::font_size(t.title_scale) + t.padding * 0.5f),
        ImVec2(rect.max.x - t.padding, rect.max.y - t.padding)};
}

}  // namespace

PlotMapping complexity_view_mapping(const Frame& frame, Rect rect) {
    const Rect area = content_area(rect);
    if (!has_history(frame)) return detail::plot_mapping(area, 0, 1, 1, 10, 0.0f);
    const auto& totals = frame.complexity->totals;
    int high = 1;
    for (const auto& row : totals)
        for (int v : row) high = std::max(high, v);
    const double steps = std::max<double>(1.0, static_cast<double>(totals.size() - 1));
    // Half a decade above the largest total keeps its curve off the top edge.
    PlotMapping m = detail::plot_mapping(area, 0, steps, 1, std::max(3.0, high * 1.4),
                                         std::min(label_column_width(frame), area.width() * 0.4f));
    m.log_y = true;
    // No y label needs the room plot_mapping keeps above the plot; a short panel (a large UI
    // scale) gives it to the plot, and then the x label "step" too.
    const Theme& t = theme();
    const float tick = detail::font_size(t.tick_scale);
    const float enough = tick * 3.0f;
    if (m.plot.height() < enough) m.plot.min.y = std::round(area.min.y + tick * 0.6f);
    if (m.plot.height() < enough)
        m.plot.max.y = std::round(m.plot.max.y + detail::font_size(t.label_scale) * 1.5f);
    return m;
}

void draw_complexity_view(ImDrawList* draw, const Frame& frame, Rect rect) {
    const Rect area = detail::draw_panel(draw, rect, "Total complexity", &frame, "complexity");
    if (!has_history(frame)) return;
    const Theme& t = theme();
    const auto& totals = frame.complexity->totals;
    const std::size_t dims = totals.front().size();
    const PlotMapping m = complexity_view_mapping(frame, rect);
    if (m.plot.height() < 16 || m.plot.width() < 32) return;  // too small to read: leave it blank
    const bool x_label = m.plot.max.y + detail::font_size(t.tick_scale) * 1.5f +
                             detail::font_size(t.label_scale) * 1.2f <=
                         area.max.y + 1.0f;
    detail::draw_axes(draw, m, x_label ? "step" : "", "", &frame, "complexity");
    const double steps = m.x_max;
    draw->PushClipRect(m.plot.min, ImVec2(m.plot.max.x + 1, m.plot.max.y + 1), true);
    std::vector<ImVec2> line;
    // A total of 0 (in batches, before the first batch: no row yet) has no place on the log
    // axis: the curve starts at the first step with rows.
    const auto flush = [&](std::size_t d) {
        if (line.size() > 1)
            draw->AddPolyline(line.data(), static_cast<int>(line.size()), output_colour(d), 0,
                              2.0f);
        line.clear();
    };
    for (std::size_t d = 0; d < dims; ++d) {
        // One vertex per pixel column at most: thousands of steps stay cheap to draw.
        const std::size_t stride =
            std::max<std::size_t>(1, totals.size() / std::max(1, static_cast<int>(m.plot.width())));
        const auto vertex = [&](double step, int total) {
            if (total < 1) return flush(d);
            line.push_back(m.to_screen(step, total));
        };
        for (std::size_t s = 0; s < totals.size(); s += stride)
            vertex(static_cast<double>(s), totals[s][d]);
        vertex(steps, totals.back()[d]);
        flush(d);
    }
    const std::size_t current = std::min(frame.timeline->state().step, totals.size() - 1);
    const float cx = m.to_screen(static_cast<double>(current), 1).x;
    draw->AddLine(ImVec2(cx, m.plot.min.y), ImVec2(cx, m.plot.max.y), with_alpha(t.refused, 0.8f),
                  1.5f);
    // Where a total of 0 sits: the bottom of the axis, with its label saying 0.
    const auto current_y = [&](std::size_t d) {
        return m.to_screen(static_cast<double>(current), std::max(1, totals[current][d])).y;
    };
    for (std::size_t d = 0; d < dims; ++d) {
        if (totals[current][d] >= 1)
            draw->AddCircleFilled(ImVec2(cx, current_y(d)), 3.5f, output_colour(d), 10);
    }
    draw->PopClipRect();
    // One label per output right of the plot, at the height of its current total, pushed apart
    // where totals are close: the labels never cross a curve and never cover each other.
    const float label_h = detail::font_size(t.label_scale);
    struct Label {
        std::size_t output;
        float top;
    };
    std::vector<Label> labels;
    for (std::size_t d = 0; d < dims; ++d) labels.push_back({d, current_y(d) - label_h * 0.5f});
    std::stable_sort(labels.begin(), labels.end(),
                     [](const Label& a, const Label& b) { return a.top < b.top; });
    const float gap = label_h * 1.1f;
    for (std::size_t k = 0; k < labels.size(); ++k) {
        labels[k].top = std::max(labels[k].top, m.plot.min.y - label_h * 0.5f);
        if (k > 0) labels[k].top = std::max(labels[k].top, labels[k - 1].top + gap);
    }
    // Too low for the panel: the stack moves up as one.
    const float bottom = area.max.y - label_h;
    for (std::size_t k = labels.size(); k-- > 0;) {
        const float limit = k + 1 < labels.size() ? labels[k + 1].top - gap : bottom;
        labels[k].top = std::min(labels[k].top, limit);
    }
    const float x = m.plot.max.x + 6;
    for (const Label& label : labels) {
        if (label.top < area.min.y - 0.5f) continue;  // more outputs than the panel has room for
        detail::draw_fitted_text(draw, frame, ImVec2(x, label.top), output_colour(label.output),
                                 t.label_scale,
                                 value_label(frame, label.output, totals[current][label.output]),
                                 area.max.x - x, "complexity.value", "complexity");
    }
}

}  // namespace cocotte::views
