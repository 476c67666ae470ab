// Lookups several views share: the group's state, set colours, axis ranges and medians.
#include "sets.hpp"

#include <algorithm>

#include <cocotte/views/theme.hpp>

#include "plot.hpp"

namespace cocotte::views::detail {

const TimelineGroupState* group_state(const Frame& frame) {
    if (frame.timeline == nullptr) return nullptr;
    const TimelineState& state = frame.timeline->state();
    return frame.group < state.groups.size() ? &state.groups[frame.group] : nullptr;
}

}  // namespace cocotte::views::detail

namespace cocotte::views {

int SetColours::at(SetId id, std::size_t step) const {
    const auto it = index.find(id);
    if (it == index.end()) return -1;
    const auto from = coloured_from.find(id);
    return from == coloured_from.end() || step >= from->second ? it->second : -1;
}

}  // namespace cocotte::views

namespace cocotte::views::detail {

ImU32 set_colour(const Frame& frame, SetId id, std::size_t points) {
    if (points <= 1) return theme().singleton;
    if (frame.colours != nullptr) {
        const std::size_t step = frame.timeline ? frame.timeline->state().step : 0;
        const int index = frame.colours->at(id, step);
        if (index >= 0) return palette_colour(index);
    }
    return theme().uncoloured_set;
}

ImU32 set_colour(const Frame& frame, const TimelineSet& set) {
    return set_colour(frame, set.id, set.points.size());
}

std::size_t output_column(const Dataset& data, std::size_t group,
                          const DataViewSettings& settings) {
    if (group >= data.groups.size() || data.groups[group].outputs.empty()) return 0;
    const auto& outputs = data.groups[group].outputs;
    return outputs[std::min(settings.output, outputs.size() - 1)];
}

Ranges data_ranges(const Dataset& data, std::size_t group, const DataViewSettings& settings) {
    Ranges r;
    if (data.size() == 0 || data.input_count() == 0) return r;
    const auto x = static_cast<Eigen::Index>(std::min(settings.input_x, data.input_count() - 1));
    r.x_min = data.inputs.col(x).minCoeff();
    r.x_max = data.inputs.col(x).maxCoeff();
    if (settings.projection == Projection::two_inputs) {
        const auto y =
            static_cast<Eigen::Index>(std::min(settings.input_y, data.input_count() - 1));
        r.y_min = data.inputs.col(y).minCoeff();
        r.y_max = data.inputs.col(y).maxCoeff();
    } else if (data.outputs.cols() > 0) {
        const auto y = static_cast<Eigen::Index>(output_column(data, group, settings));
        r.y_min = data.outputs.col(y).minCoeff();
        r.y_max = data.outputs.col(y).maxCoeff();
    }
    pad_range(r.x_min, r.x_max, 0.04);
    pad_range(r.y_min, r.y_max, 0.08);
    return r;
}

std::vector<double> input_medians(const Dataset& data, const std::vector<PointIndex>& points) {
    std::vector<double> medians(data.input_count(), 0.0);
    std::vector<double> values;
    for (std::size_t k = 0; k < data.input_count(); ++k) {
        values.clear();
        const auto column = static_cast<Eigen::Index>(k);
        if (points.empty()) {
            for (Eigen::Index i = 0; i < data.inputs.rows(); ++i)
                values.push_back(data.inputs(i, column));
        } else {
            for (PointIndex p : points)
                values.push_back(data.inputs(static_cast<Eigen::Index>(p), column));
        }
        if (values.empty()) continue;
        const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
        std::nth_element(values.begin(), middle, values.end());
        medians[k] = *middle;
    }
    return medians;
}

const TimelineSet* set_of(const TimelineGroupState& state, PointIndex p) {
    return set_holding(state, p);
}

}  // namespace cocotte::views::detail
