// The data a frame needs that costs more than drawing: set colours, complexity history, domains.
#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <tuple>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "sets.hpp"

namespace cocotte::views {

SetColours compute_set_colours(const Trace& trace, std::size_t group) {
    SetColours colours;
    std::map<SetId, std::size_t> sizes;
    for (std::size_t p = 0; p < trace.points; ++p) sizes[static_cast<SetId>(p)] = 1;
    // Free entries, the longest free first: a colour that just vanished with its set is not
    // handed at once to another, which a viewer would take for the same set.
    std::deque<int> free;
    for (std::size_t i = 0; i < palette_size(); ++i) free.push_back(static_cast<int>(i));
    // The colours of the sets alive after the steps so far; `colours` keeps every set's, for
    // drawing any step.
    std::map<SetId, int> alive;
    const auto colour_of = [&](SetId id) {
        const auto it = alive.find(id);
        return it == alive.end() ? -1 : it->second;
    };
    const auto forget = [&](SetId id) {
        const auto it = alive.find(id);
        if (it != alive.end()) {
            free.push_back(it->second);
            alive.erase(it);
        }
        sizes.erase(id);
    };
    for (std::size_t applied = 1; applied <= trace.steps.size(); ++applied) {
        const TraceStep& step = trace.steps[applied - 1];
        if (step.group() != group) continue;
        if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            const SetId a = step.merge.candidate.a;
            const SetId b = step.merge.candidate.b;
            const std::size_t size_a = sizes[a];
            const std::size_t size_b = sizes[b];
            // The larger parent passes its colour on (ties: the smaller id), so the growing set
            // stays recognisable; the other parent's colour is freed with it.
            const SetId heir = size_a != size_b ? (size_a > size_b ? a : b) : std::min(a, b);
            const SetId other = heir == a ? b : a;
            int colour = colour_of(heir) >= 0 ? colour_of(heir) : colour_of(other);
            for (const SetId parent : {a, b}) {
                const int own = colour_of(parent);
                if (own >= 0 && own != colour) free.push_back(own);
                alive.erase(parent);
                sizes.erase(parent);
            }
            if (colour < 0 && !free.empty()) {
                colour = free.front();
                free.pop_front();
            }
            if (colour >= 0) {
                alive[step.merge.merged] = colour;
                colours.index[step.merge.merged] = colour;
            }
            sizes[step.merge.merged] = size_a + size_b;
        } else if (step.kind == TraceStep::Kind::artifact && step.artifact.dissolved) {
            for (const auto& [point, target] : step.artifact.moves) {
                (void)point;
                ++sizes[target];
            }
            forget(step.artifact.set);
        }
        // A freed entry goes to the largest set still without one (ties: the smaller id), from
        // this step on: a set is grey only while every entry is taken.
        while (!free.empty()) {
            std::optional<SetId> largest;
            for (const auto& [id, size] : sizes) {
                if (size > 1 && !alive.count(id) && (!largest || size > sizes[*largest]))
                    largest = id;
            }
            if (!largest) break;
            alive[*largest] = free.front();
            colours.index[*largest] = free.front();
            colours.coloured_from[*largest] = applied;
            free.pop_front();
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
    map.point_sets = model.groups[group].classifier.predict(data.inputs);
    return map;
}

std::size_t default_input_x(const Model& model, std::size_t group, std::size_t dimension) {
    const std::size_t inputs = model.input_names.size();
    if (group >= model.groups.size() || inputs == 0) return 0;
    std::vector<std::size_t> models(inputs, 0);
    std::vector<int> complexity(inputs, 0);
    std::vector<std::size_t> points(inputs, 0);
    for (const Skill& skill : model.groups[group].skills) {
        if (dimension >= skill.models.size()) continue;
        const Family& family = skill.models[dimension].form.family;
        if (family.is_constant()) continue;
        for (int k : family.inputs) {
            const auto input = static_cast<std::size_t>(k);
            if (input >= inputs) continue;
            ++models[input];
            complexity[input] += skill.models[dimension].complexity;
            points[input] += skill.points.size();
        }
    }
    std::size_t best = 0;
    for (std::size_t k = 1; k < inputs; ++k) {
        const auto key = [&](std::size_t i) {
            return std::tuple(models[i], complexity[i], points[i]);
        };
        if (key(k) > key(best)) best = k;
    }
    return best;
}

bool domain_map_is_slice(const Dataset& data, const DataViewSettings& settings) {
    const std::size_t on_axes = settings.projection == Projection::two_inputs ? 2 : 1;
    return data.input_count() > on_axes;
}

}  // namespace cocotte::views
