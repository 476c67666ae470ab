// What several views read from a frame: the group's state, set colours, axis ranges, medians.
#pragma once

#include <cocotte/views/views.hpp>

#include <vector>

namespace cocotte::views::detail {

// Null when the frame has no timeline or the group does not exist.
const TimelineGroupState* group_state(const Frame& frame);

ImU32 set_colour(const Frame& frame, const TimelineSet& set);
ImU32 set_colour(const Frame& frame, SetId id, std::size_t points);

// The axis ranges of a data view (padded), the same for every step so nothing jumps.
struct Ranges {
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
};
Ranges data_ranges(const Dataset& data, std::size_t group, const DataViewSettings& settings);

// The output column shown for `settings.output` of the group (clamped to the group).
std::size_t output_column(const Dataset& data, std::size_t group, const DataViewSettings& settings);

// Per input, the median over `points` (all points when empty).
std::vector<double> input_medians(const Dataset& data, const std::vector<PointIndex>& points);

// Point `p`'s pixel under a data view's mapping.
ImVec2 point_at(const Dataset& data, const PlotMapping& mapping, std::size_t group,
                const DataViewSettings& settings, PointIndex p);

// The set that holds point `p` in `state`, or null.
const TimelineSet* set_of(const TimelineGroupState& state, PointIndex p);

}  // namespace cocotte::views::detail
