// Replaying a trace: keyframes every interval, steps applied forward from the nearest one.
#include <cocotte/timeline.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <cocotte/complexity.hpp>

namespace cocotte {
namespace {

[[noreturn]] void inconsistent(std::size_t step, const std::string& what) {
    throw std::invalid_argument("trace step " + std::to_string(step) + ": " + what);
}

TimelineSet& find_set(TimelineGroupState& group, SetId id, std::size_t step) {
    const auto it = group.sets.find(id);
    if (it == group.sets.end()) inconsistent(step, "set " + std::to_string(id) + " does not exist");
    return it->second;
}

void add_complexity(std::vector<int>& totals, const std::vector<DimensionModel>& models, int sign) {
    for (std::size_t t = 0; t < totals.size(); ++t) totals[t] += sign * models.at(t).complexity;
}

}  // namespace

Timeline::Timeline(const Dataset& data, Trace trace, std::size_t keyframe_interval)
    : trace_(std::move(trace)) {
    if (trace_.points != data.size() || trace_.input_names != data.input_names ||
        trace_.output_names != data.output_names || trace_.groups.size() != data.groups.size()) {
        throw std::invalid_argument("the trace was not recorded on this dataset");
    }
    for (std::size_t g = 0; g < data.groups.size(); ++g) {
        if (trace_.groups[g].outputs != data.groups[g].outputs) {
            throw std::invalid_argument("the trace's output groups differ from the dataset's");
        }
    }
    const std::size_t steps = trace_.steps.size();
    step_models_.resize(steps);
    for (std::size_t k = 0; k < steps; ++k) {
        const TraceStep& step = trace_.steps[k];
        if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            step_models_[k].push_back(
                std::make_shared<const std::vector<DimensionModel>>(step.merge.models));
        } else if (step.kind == TraceStep::Kind::artifact && step.artifact.dissolved) {
            for (const auto& entry : step.artifact.updated) {
                step_models_[k].push_back(
                    std::make_shared<const std::vector<DimensionModel>>(entry.second));
            }
        }
    }
    interval_ = keyframe_interval > 0
                    ? keyframe_interval
                    : std::max<std::size_t>(
                          16, static_cast<std::size_t>(std::sqrt(static_cast<double>(steps))));
    TimelineState state = initial_state(data);
    keyframes_.push_back(state);
    for (std::size_t k = 0; k < steps; ++k) {
        apply(state);
        if (state.step % interval_ == 0) keyframes_.push_back(state);
    }
    current_ = keyframes_.front();
}

const TimelineSet* set_holding(const TimelineGroupState& state, PointIndex p) {
    for (SetId id : state.grouped) {
        const TimelineSet& set = state.sets.at(id);
        if (std::binary_search(set.points.begin(), set.points.end(), p)) return &set;
    }
    // In no union: alone, in the set named after it.
    const auto it = state.sets.find(p);
    return it != state.sets.end() && it->second.points.size() == 1 && it->second.points[0] == p
               ? &it->second
               : nullptr;
}

TimelineState Timeline::initial_state(const Dataset& data) const {
    TimelineState state;
    for (const OutputGroup& group : data.groups) {
        TimelineGroupState group_state;
        group_state.total_complexity.assign(group.outputs.size(), static_cast<int>(data.size()));
        for (PointIndex p = 0; p < data.size(); ++p) {
            group_state.sets.emplace_hint(
                group_state.sets.end(), p,
                TimelineSet{p,
                            {p},
                            std::make_shared<const std::vector<DimensionModel>>(
                                singleton_models(data, group, p))});
        }
        state.groups.push_back(std::move(group_state));
    }
    return state;
}

void Timeline::apply(TimelineState& state) const {
    const std::size_t index = state.step;
    const TraceStep& step = trace_.steps[index];
    if (step.group() >= state.groups.size()) inconsistent(index, "no such output group");
    TimelineGroupState& group = state.groups[step.group()];
    switch (step.kind) {
        case TraceStep::Kind::merge: {
            const MergeAttempt& merge = step.merge;
            TimelineSet& a = find_set(group, merge.candidate.a, index);
            TimelineSet& b = find_set(group, merge.candidate.b, index);
            if (!merge.accepted) break;
            if (group.sets.count(merge.merged)) inconsistent(index, "merged id already in use");
            if (merge.models.size() != group.total_complexity.size()) {
                inconsistent(index, "the union needs one model per output");
            }
            TimelineSet merged{merge.merged, {}, step_models_[index].front()};
            std::merge(a.points.begin(), a.points.end(), b.points.begin(), b.points.end(),
                       std::back_inserter(merged.points));
            add_complexity(group.total_complexity, *a.models, -1);
            add_complexity(group.total_complexity, *b.models, -1);
            add_complexity(group.total_complexity, *merged.models, +1);
            group.sets.erase(merge.candidate.a);
            group.sets.erase(merge.candidate.b);
            group.grouped.erase(merge.candidate.a);
            group.grouped.erase(merge.candidate.b);
            group.grouped.insert(merged.id);
            group.sets.emplace(merged.id, std::move(merged));
            break;
        }
        case TraceStep::Kind::artifact: {
            const ArtifactAttempt& artifact = step.artifact;
            TimelineSet& removed = find_set(group, artifact.set, index);
            if (!artifact.dissolved) break;
            if (artifact.moves.size() != removed.points.size()) {
                inconsistent(index, "every point of a dissolved set must move");
            }
            add_complexity(group.total_complexity, *removed.models, -1);
            const std::vector<PointIndex> moved = removed.points;
            group.sets.erase(artifact.set);
            group.grouped.erase(artifact.set);
            for (const auto& [point, target_id] : artifact.moves) {
                if (!std::binary_search(moved.begin(), moved.end(), point)) {
                    inconsistent(index, "a moved point was not in the dissolved set");
                }
                TimelineSet& target = find_set(group, target_id, index);
                target.points.insert(
                    std::upper_bound(target.points.begin(), target.points.end(), point), point);
                group.grouped.insert(target_id);
            }
            for (std::size_t u = 0; u < artifact.updated.size(); ++u) {
                TimelineSet& target = find_set(group, artifact.updated[u].first, index);
                if (artifact.updated[u].second.size() != group.total_complexity.size()) {
                    inconsistent(index, "an updated set needs one model per output");
                }
                add_complexity(group.total_complexity, *target.models, -1);
                target.models = step_models_[index][u];
                add_complexity(group.total_complexity, *target.models, +1);
            }
            break;
        }
        case TraceStep::Kind::classifier:
            group.classified = true;
            break;
    }
    ++state.step;
}

const TimelineState& Timeline::seek(std::size_t step) {
    step = std::min(step, steps());
    const bool forward_is_short = step >= current_.step && step - current_.step <= interval_;
    if (!forward_is_short) current_ = keyframes_.at(step / interval_);
    while (current_.step < step) apply(current_);
    return current_;
}

const TraceStep* Timeline::last_step() const {
    return current_.step == 0 ? nullptr : &trace_.steps[current_.step - 1];
}

}  // namespace cocotte
