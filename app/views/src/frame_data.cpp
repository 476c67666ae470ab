// The data a frame needs that costs more than drawing: set colours, complexity history, domains.
#include <algorithm>
#include <array>
#include <deque>
#include <map>
#include <optional>
#include <set>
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
    // Sets that were alive once: one that comes back (a COCOTTE+ orphan, an opened merge's
    // side) keeps the colour it had, or is grey up to now.
    std::set<SetId> seen;
    for (const auto& [id, size] : sizes) seen.insert(id);
    // COCOTTE's merges as made (children, size), for the batches' opened and replayed merges.
    std::map<SetId, std::pair<std::array<SetId, 2>, std::size_t>> made;
    const auto made_size = [&](SetId id) {
        const auto it = made.find(id);
        return it == made.end() ? std::size_t{1} : it->second.second;
    };
    // `removed` leave; `added` (id, size) arrive, the i-th taking the colour of `heirs[i]` (the
    // others' colours are freed).
    const auto pass_colours = [&](const std::vector<SetId>& removed,
                                  const std::vector<SetId>& heirs,
                                  const std::vector<std::pair<SetId, std::size_t>>& added,
                                  std::size_t applied) {
        std::vector<int> inherited;
        for (SetId heir : heirs) inherited.push_back(colour_of(heir));
        for (SetId id : removed) {
            const int own = colour_of(id);
            if (own >= 0 && std::find(inherited.begin(), inherited.end(), own) == inherited.end())
                free.push_back(own);
            alive.erase(id);
            sizes.erase(id);
        }
        for (std::size_t i = 0; i < added.size(); ++i) {
            const auto [id, size] = added[i];
            sizes[id] = size;
            int colour = i < inherited.size() ? inherited[i] : -1;
            const auto known = colours.index.find(id);
            if (known != colours.index.end() && known->second != colour) {
                // Back with the colour it had: the inherited one is free again.
                if (colour >= 0) free.push_back(colour);
                colour = known->second;
                std::erase(free, colour);
            }
            if (colour < 0 || size <= 1) {
                if (colour >= 0 && known == colours.index.end()) free.push_back(colour);
                seen.insert(id);
                continue;
            }
            if (known == colours.index.end()) {
                colours.index[id] = colour;
                if (seen.count(id)) colours.coloured_from[id] = applied;
            }
            alive[id] = colour;
            seen.insert(id);
        }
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
        } else if (step.kind == TraceStep::Kind::pair &&
                   step.pair.outcome != PlusPairStep::Outcome::refused &&
                   step.pair.removed.size() == 2 && !step.pair.added.empty()) {
            // A merge passes colours on as COCOTTE's; a steal leaves the thief's colour to its
            // new node and the victim's to what is left of it.
            const PlusPairStep& pair = step.pair;
            const SetId a = pair.removed[0];
            const SetId b = pair.removed[1];
            const std::size_t size_a = sizes[a];
            const std::size_t size_b = sizes[b];
            std::vector<std::pair<SetId, std::size_t>> added;
            std::vector<SetId> heirs;
            if (pair.outcome == PlusPairStep::Outcome::merge) {
                heirs.push_back(size_a != size_b ? (size_a > size_b ? a : b) : std::min(a, b));
                added.emplace_back(pair.added[0], size_a + size_b);
            } else if (pair.added.size() == 2) {
                const std::size_t stolen = pair.stolen_points.size();
                const std::size_t victim = pair.victim == a ? size_a : size_b;
                heirs = {pair.thief, pair.victim};
                added.emplace_back(pair.added[0], size_a + size_b - victim + stolen);
                added.emplace_back(pair.added[1], victim > stolen ? victim - stolen : 0);
            }
            pass_colours({a, b}, heirs, added, applied);
        } else if (step.kind == TraceStep::Kind::rollback) {
            const RollbackStep& r = step.rollback;
            const auto node = made.find(r.node);
            if (node != made.end() && r.kind == RollbackStep::Kind::opened) {
                const auto [children, size] = node->second;
                const std::size_t first = made_size(children[0]);
                const std::size_t second = made_size(children[1]);
                const SetId larger = first >= second ? children[0] : children[1];
                pass_colours({r.node}, {r.node},
                             {{larger, made_size(larger)},
                              {larger == children[0] ? children[1] : children[0],
                               larger == children[0] ? second : first}},
                             applied);
            } else if (node != made.end() && r.kind == RollbackStep::Kind::validated) {
                const auto [children, size] = node->second;
                const SetId heir =
                    sizes[children[0]] >= sizes[children[1]] ? children[0] : children[1];
                pass_colours({children[0], children[1]}, {heir}, {{r.node, size}}, applied);
            }
        } else if (step.kind == TraceStep::Kind::outliers && step.outliers.dropped) {
            for (SetId id : step.outliers.sets) forget(id);
            for (const auto& [point, target] : step.outliers.moves) {
                if (target == point) {
                    sizes[target] = 1;
                } else {
                    ++sizes[target];
                }
            }
        }
        if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            const MergeAttempt& m = step.merge;
            made[m.merged] = {{m.candidate.a, m.candidate.b}, sizes[m.merged]};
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

std::vector<int> learned_total_complexity(const TimelineGroupState& state, std::size_t points) {
    std::vector<int> totals = state.total_complexity;
    const auto waiting = static_cast<int>(state.rows_to_come(points));
    for (int& total : totals) total -= waiting;
    return totals;
}

ComplexityHistory compute_complexity_history(Timeline& timeline, std::size_t group) {
    const std::size_t back_to = timeline.state().step;
    ComplexityHistory history;
    history.totals.reserve(timeline.steps() + 1);
    // Every row is a set of its own at step 0.
    const TimelineState& start = timeline.seek(0);
    const std::size_t points = group < start.groups.size() ? start.groups[group].sets.size() : 0;
    for (std::size_t s = 0; s <= timeline.steps(); ++s) {
        const TimelineState& state = timeline.seek(s);
        history.totals.push_back(group < state.groups.size()
                                     ? learned_total_complexity(state.groups[group], points)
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
    map.cells = model.groups[group].choose_skills(grid);
    map.point_sets = model.groups[group].choose_skills(data.inputs);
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
