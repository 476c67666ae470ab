// Where the data view puts things: its axes' mapping, a point's pixel, the point under the mouse.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"
#include "sets.hpp"

namespace cocotte::views {

ImVec2 PlotMapping::to_screen(double x, double y) const {
    const double fx = x_max > x_min ? (x - x_min) / (x_max - x_min) : 0.5;
    double fy = 0.5;
    if (log_y && y_min > 0 && y_max > y_min)
        fy = std::log(std::max(y, y_min) / y_min) / std::log(y_max / y_min);
    else if (!log_y && y_max > y_min)
        fy = (y - y_min) / (y_max - y_min);
    return ImVec2(plot.min.x + static_cast<float>(fx) * plot.width(),
                  plot.max.y - static_cast<float>(fy) * plot.height());
}

PlotMapping data_view_mapping(const Frame& frame, const DataViewSettings& settings, Rect rect) {
    const Theme& t = theme();
    // The panel's title takes the same room as draw_panel gives it.
    Rect area{ImVec2(rect.min.x + t.padding,
                     rect.min.y + t.padding + detail::font_size(t.title_scale) + t.padding * 0.5f),
              ImVec2(rect.max.x - t.padding, rect.max.y - t.padding)};
    // Nine labels wide, but never more than a quarter of the view (large UI scales).
    const float legend = settings.show_legend ? std::min(detail::font_size(t.label_scale) * 9.0f,
                                                         area.width() * 0.25f)
                                              : 0.0f;
    if (frame.data == nullptr) return detail::plot_mapping(area, 0, 1, 0, 1, legend);
    const detail::Ranges r = detail::data_ranges(*frame.data, frame.group, settings);
    return detail::plot_mapping(area, r.x_min, r.x_max, r.y_min, r.y_max, legend);
}

Rect data_view_legend_rect(const Frame& frame, const DataViewSettings& settings, Rect rect) {
    const PlotMapping m = data_view_mapping(frame, settings, rect);
    // draw_legend starts 14 pixels right of the plot; the strip takes the gap too.
    return Rect{ImVec2(m.plot.max.x + 2, m.plot.min.y), ImVec2(rect.max.x, m.plot.max.y)};
}

namespace detail {

ImVec2 point_at(const Dataset& data, const PlotMapping& m, std::size_t group,
                const DataViewSettings& settings, PointIndex p) {
    const auto row = static_cast<Eigen::Index>(p);
    const auto x = static_cast<Eigen::Index>(std::min(settings.input_x, data.input_count() - 1));
    double y_value = 0.0;
    if (settings.projection == Projection::two_inputs) {
        y_value = data.inputs(
            row, static_cast<Eigen::Index>(std::min(settings.input_y, data.input_count() - 1)));
    } else if (data.outputs.cols() > 0) {
        y_value =
            data.outputs(row, static_cast<Eigen::Index>(output_column(data, group, settings)));
    }
    return m.to_screen(data.inputs(row, x), y_value);
}

}  // namespace detail

ImVec2 point_position(const Frame& frame, const DataViewSettings& settings, Rect rect,
                      PointIndex p) {
    const PlotMapping m = data_view_mapping(frame, settings, rect);
    return detail::point_at(*frame.data, m, frame.group, settings, p);
}

std::vector<int> inputs_off_axis(const Family& family, std::size_t input_x) {
    std::vector<int> off_axis;
    if (family.is_constant()) return off_axis;
    for (int k : family.inputs)
        if (k != static_cast<int>(input_x)) off_axis.push_back(k);
    return off_axis;
}

std::string model_ticks_note(const std::vector<std::string>& input_names,
                             const std::vector<int>& off_axis) {
    std::string names;
    for (std::size_t i = 0; i < off_axis.size(); ++i) {
        if (i > 0) names += i + 1 == off_axis.size() ? " and " : ", ";
        const auto k = static_cast<std::size_t>(off_axis[i]);
        names += k < input_names.size() ? input_names[k] : "input " + std::to_string(k);
    }
    return "depends on " + names;
}

std::vector<ModelCurve> model_curves(const Frame& frame, const DataViewSettings& settings) {
    std::vector<ModelCurve> curves;
    const TimelineGroupState* state = detail::group_state(frame);
    if (state == nullptr || frame.data == nullptr || frame.data->input_count() == 0 ||
        frame.group >= frame.data->groups.size() || frame.data->groups[frame.group].outputs.empty())
        return curves;
    const Dataset& data = *frame.data;
    const std::size_t dimension =
        std::min(settings.output, data.groups[frame.group].outputs.size() - 1);
    const std::size_t x_input = std::min(settings.input_x, data.input_count() - 1);
    const auto x = static_cast<Eigen::Index>(x_input);
    const auto value_column =
        static_cast<Eigen::Index>(detail::output_column(data, frame.group, settings));
    const detail::Ranges axis = detail::data_ranges(data, frame.group, settings);
    std::vector<double> inputs(data.input_count());
    const auto load = [&](PointIndex p) {
        const auto row = static_cast<Eigen::Index>(p);
        for (std::size_t k = 0; k < inputs.size(); ++k)
            inputs[k] = data.inputs(row, static_cast<Eigen::Index>(k));
    };
    for (SetId id : state->grouped) {
        const TimelineSet& set = state->sets.at(id);
        if (!set.models || dimension >= set.models->size() || set.points.empty()) continue;
        const Form& form = (*set.models)[dimension].form;
        ModelCurve curve{id, {}, {}, inputs_off_axis(form.family, x_input)};
        double low = std::numeric_limits<double>::infinity();
        double high = -low;
        for (PointIndex p : set.points) {
            low = std::min(low, data.inputs(static_cast<Eigen::Index>(p), x));
            high = std::max(high, data.inputs(static_cast<Eigen::Index>(p), x));
        }
        if (curve.off_axis.empty() && high > low) {
            // A function of x alone: the other inputs are the first point's, and do not count.
            load(set.points.front());
            std::size_t samples = 2;  // a line is its two ends
            if (!form.family.is_constant() && form.family.degree > 1) {
                const double share = (high - low) / std::max(axis.x_max - axis.x_min, high - low);
                samples = std::max<std::size_t>(
                    3, 1 + static_cast<std::size_t>(std::ceil(share * kModelSamplesAcrossAxis)));
            }
            for (std::size_t i = 0; i < samples; ++i) {
                const double at = i + 1 == samples ? high
                                                   : low + (high - low) * static_cast<double>(i) /
                                                               static_cast<double>(samples - 1);
                inputs[x_input] = at;
                curve.vertices.push_back({at, form.evaluate(inputs.data())});
            }
        } else {
            for (PointIndex p : set.points) {
                load(p);
                const auto row = static_cast<Eigen::Index>(p);
                curve.ticks.push_back(
                    {p, data.inputs(row, x), form.evaluate(inputs.data()),
                     data.outputs.cols() > value_column ? data.outputs(row, value_column) : 0.0});
            }
        }
        curves.push_back(std::move(curve));
    }
    return curves;
}

std::vector<DomainMark> domain_marks(const Frame& frame, const DataViewSettings& settings,
                                     Rect rect) {
    std::vector<DomainMark> marks;
    const TimelineGroupState* state = detail::group_state(frame);
    if (state == nullptr || !state->classified || frame.domains == nullptr ||
        frame.data == nullptr || frame.domains->point_sets.size() != frame.data->size())
        return marks;
    const PlotMapping m = data_view_mapping(frame, settings, rect);
    for (std::size_t i = 0; i < frame.data->size(); ++i) {
        const auto p = static_cast<PointIndex>(i);
        marks.push_back({p, detail::point_at(*frame.data, m, frame.group, settings, p),
                         frame.domains->point_sets[i]});
    }
    return marks;
}

std::optional<PointIndex> hit_test_point(const Frame& frame, const DataViewSettings& settings,
                                         Rect rect, ImVec2 mouse, float radius) {
    if (frame.data == nullptr || frame.data->input_count() == 0) return std::nullopt;
    const PlotMapping m = data_view_mapping(frame, settings, rect);
    if (!m.plot.contains(mouse)) return std::nullopt;
    std::optional<PointIndex> best;
    float best_distance = radius * radius;
    const TimelineGroupState* state = detail::group_state(frame);
    for (std::size_t i = 0; i < frame.data->size(); ++i) {
        const auto p = static_cast<PointIndex>(i);
        if (state != nullptr && !state->added(p)) continue;  // not drawn: a later batch's row
        const ImVec2 at = detail::point_at(*frame.data, m, frame.group, settings, p);
        const float dx = at.x - mouse.x;
        const float dy = at.y - mouse.y;
        // `<=` keeps the first of coincident points, so the answer does not depend on drawing.
        if (dx * dx + dy * dy < best_distance || (!best && dx * dx + dy * dy <= best_distance)) {
            best_distance = dx * dx + dy * dy;
            best = p;
        }
    }
    return best;
}

}  // namespace cocotte::views
