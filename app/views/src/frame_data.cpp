// The data a frame needs that costs more than drawing: set colours, complexity history, domains.
#include <algorithm>
#include <map>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "sets.hpp"

namespace cocotte::views {

SetColours compute_set_colours(const Trace& trace, std::size_t group) {
    SetColours colours;
    std::map<SetId, std::size_t> sizes;
    for (std::size_t p = 0; p < trace.points; ++p) sizes[static_cast<SetId>(p)] = 1;
    std::vector<int> used(palette_size(), 0);
    const auto least_used = [&] {
        return static_cast<int>(std::min_element(used.begin(), used.end()) - used.begin());
    };
    const auto forget = [&](SetId id) {
        const auto it = colours.index.find(id);
        if (it != colours.index.end()) {
            --used[static_cast<std::size_t>(it->second)];
            colours.index.erase(it);
        }
        sizes.erase(id);
    };
    for (const TraceStep& step : trace.steps) {
        if (step.group() != group) continue;
        if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            const SetId a = step.merge.candidate.a;
            const SetId b = step.merge.candidate.b;
            const std::size_t size_a = sizes[a];
            const std::size_t size_b = sizes[b];
            // The larger parent passes its colour on; ties go to the older (smaller) id.
            const SetId heir = size_b > size_a ? b : a;
            const SetId other = heir == a ? b : a;
            int colour = -1;
            if (colours.index.count(heir))
                colour = colours.index[heir];
            else if (colours.index.count(other))
                colour = colours.index[other];
            forget(a);
            forget(b);
            if (colour < 0) colour = least_used();
            colours.index[step.merge.merged] = colour;
            ++used[static_cast<std::size_t>(colour)];
            sizes[step.merge.merged] = size_a + size_b;
        } else if (step.kind == TraceStep::Kind::artifact && step.artifact.dissolved) {
            for (const auto& [point, target] : step.artifact.moves) {
                (void)point;
                ++sizes[target];
            }
            forget(step.artifact.set);
        }
    }
    return colours;
}

ComplexityHistory compute_complexity_history(Timeline& timeline, std::size_t group) {
    const std::size_t back_to = timeline.state().step;
    ComplexityHistory history;
    history.totals.reserve(timeline.steps() + 1);
    for (std::size_t s = 0; s <= timeline.steps(); ++s) {
        const TimelineState& state = timeline.seek(s);
        history.totals.push_back(group < state.groups.size() ? state.groups[group].total_complexity
                                                             : std::vector<int>{});
    }
    timeline.seek(back_to);
    return history;
}

DomainMap compute_domain_map(const Dataset& data, const Model& model, std::size_t group,
                             const DataViewSettings& settings, int resolution) {
    DomainMap map;
    if (group >= model.groups.size() || data.size() == 0 || data.input_count() == 0) return map;
    const detail::Ranges r = detail::data_ranges(data, group, settings);
    map.projection = settings.projection;
    map.input_x = std::min(settings.input_x, data.input_count() - 1);
    map.input_y = std::min(settings.input_y, data.input_count() - 1);
    map.x_min = r.x_min;
    map.x_max = r.x_max;
    map.y_min = r.y_min;
    map.y_max = r.y_max;
    map.columns = std::max(resolution, 1);
    map.rows = settings.projection == Projection::two_inputs ? map.columns : 1;
    const std::vector<double> medians = detail::input_medians(data, {});
    Eigen::MatrixXd grid(map.columns * map.rows, static_cast<Eigen::Index>(data.input_count()));
    for (int row = 0; row < map.rows; ++row) {
        for (int column = 0; column < map.columns; ++column) {
            const Eigen::Index i = row * map.columns + column;
            for (std::size_t k = 0; k < medians.size(); ++k)
                grid(i, static_cast<Eigen::Index>(k)) = medians[k];
            // Cell centres, so the map and the plot agree on where a cell is.
            grid(i, static_cast<Eigen::Index>(map.input_x)) =
                r.x_min + (r.x_max - r.x_min) * (column + 0.5) / map.columns;
            if (map.rows > 1) {
                grid(i, static_cast<Eigen::Index>(map.input_y)) =
                    r.y_min + (r.y_max - r.y_min) * (row + 0.5) / map.rows;
            }
        }
    }
    map.cells = model.groups[group].classifier.predict(grid);
    return map;
}

}  // namespace cocotte::views
