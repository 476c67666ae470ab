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

// Takes set `id` out of the state (its complexity too) and returns it.
TimelineSet take_set(TimelineGroupState& group, SetId id, std::size_t step) {
    TimelineSet set = std::move(find_set(group, id, step));
    add_complexity(group.total_complexity, *set.models, -1);
    group.sets.erase(id);
    group.grouped.erase(id);
    return set;
}

void put_set(TimelineGroupState& group, TimelineSet set, std::size_t step) {
    if (group.sets.count(set.id)) inconsistent(step, "set " + std::to_string(set.id) + " exists");
    if (set.models->size() != group.total_complexity.size()) {
        inconsistent(step, "a set needs one model per output");
    }
    add_complexity(group.total_complexity, *set.models, +1);
    if (set.points.size() > 1) group.grouped.insert(set.id);
    const SetId id = set.id;
    group.sets.emplace(id, std::move(set));
}

bool needs_made_sets(const Trace& trace) {
    return std::any_of(trace.steps.begin(), trace.steps.end(), [](const TraceStep& step) {
        return step.kind == TraceStep::Kind::pair || step.kind == TraceStep::Kind::rollback ||
               step.kind == TraceStep::Kind::steal;
    });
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
        } else if (step.kind == TraceStep::Kind::pair) {
            for (const TraceNode& node : step.pair.nodes) {
                step_models_[k].push_back(
                    std::make_shared<const std::vector<DimensionModel>>(node.models));
            }
        } else if (step.kind == TraceStep::Kind::outliers && step.outliers.dropped) {
            for (const auto& entry : step.outliers.updated) {
                step_models_[k].push_back(
                    std::make_shared<const std::vector<DimensionModel>>(entry.second));
            }
        }
    }
    learner_steps_.assign(1, 0);
    for (const TraceStep& step : trace_.steps) {
        learner_steps_.push_back(learner_steps_.back() + (step.counts_as_learner_step() ? 1 : 0));
    }
    interval_ = keyframe_interval > 0
                    ? keyframe_interval
                    : std::max<std::size_t>(
                          16, static_cast<std::size_t>(std::sqrt(static_cast<double>(steps))));
    TimelineState state = initial_state(data);
    for (const TimelineGroupState& group : state.groups) {
        std::vector<SharedModels> leaves;
        leaves.reserve(group.sets.size());
        for (const auto& [id, set] : group.sets) leaves.push_back(set.models);
        leaf_models_.push_back(std::move(leaves));
    }
    made_.resize(state.groups.size());
    if (needs_made_sets(trace_)) build_made_sets(state);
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

TimelineSet Timeline::made_set(std::size_t group, SetId id, std::size_t step) const {
    const auto& made = made_.at(group);
    if (const auto found = made.find(id); found != made.end()) return found->second;
    if (id < leaf_models_.at(group).size())
        return TimelineSet{id, {id}, leaf_models_[group][id], {}};
    inconsistent(step, "set " + std::to_string(id) + " was never made");
}

void Timeline::build_made_sets(const TimelineState& initial) {
    for (std::size_t k = 0; k < trace_.steps.size(); ++k) {
        const TraceStep& step = trace_.steps[k];
        const std::size_t g = step.group();
        if (g >= initial.groups.size()) inconsistent(k, "no such output group");
        const auto make = [&](SetId id, std::vector<SetId> children, SharedModels models) {
            if (id < leaf_models_[g].size() || made_[g].count(id)) {
                inconsistent(k, "set " + std::to_string(id) + " is made twice");
            }
            TimelineSet set{id, {}, std::move(models), std::move(children)};
            for (SetId child : set.children) {
                const TimelineSet part = made_set(g, child, k);
                const std::size_t before = set.points.size();
                std::vector<PointIndex> merged;
                std::merge(set.points.begin(), set.points.end(), part.points.begin(),
                           part.points.end(), std::back_inserter(merged));
                set.points = std::move(merged);
                if (std::adjacent_find(set.points.begin(), set.points.end()) != set.points.end() ||
                    set.points.size() != before + part.points.size()) {
                    inconsistent(k, "the children of set " + std::to_string(id) + " overlap");
                }
            }
            if (set.models->size() != initial.groups[g].total_complexity.size()) {
                inconsistent(k, "a set needs one model per output");
            }
            made_[g].emplace(id, std::move(set));
        };
        if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            const MergeCandidate& c = step.merge.candidate;
            make(step.merge.merged, {std::min(c.a, c.b), std::max(c.a, c.b)},
                 step_models_[k].front());
        } else if (step.kind == TraceStep::Kind::pair) {
            for (std::size_t i = 0; i < step.pair.nodes.size(); ++i) {
                make(step.pair.nodes[i].id, step.pair.nodes[i].children, step_models_[k][i]);
            }
        }
    }
}

const TimelineSet* Timeline::node(std::size_t group, SetId id) const {
    if (group >= made_.size()) return nullptr;
    const auto found = made_[group].find(id);
    if (found != made_[group].end()) return &found->second;
    if (id >= leaf_models_[group].size()) return nullptr;
    const auto& initial = keyframes_.front().groups[group].sets;
    const auto leaf = initial.find(id);
    return leaf == initial.end() ? nullptr : &leaf->second;
}

std::size_t Timeline::learner_steps(std::size_t step) const {
    return learner_steps_.at(std::min(step, steps()));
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
    // Learning in batches, no row is added before the first batch.
    for (const TraceStep& step : trace_.steps) {
        if (step.kind != TraceStep::Kind::batch || step.group() >= state.groups.size()) continue;
        TimelineGroupState& group = state.groups[step.group()];
        if (group.batches == 0) group.batches = step.batch.batches;
    }
    return state;
}

void Timeline::apply_pair(TimelineGroupState& group, const PlusPairStep& pair,
                          std::size_t index) const {
    for (SetId id : pair.removed) find_set(group, id, index);
    if (pair.outcome == PlusPairStep::Outcome::refused) return;
    std::vector<PointIndex> removed_points;
    for (SetId id : pair.removed) {
        const TimelineSet set = take_set(group, id, index);
        removed_points.insert(removed_points.end(), set.points.begin(), set.points.end());
    }
    std::sort(removed_points.begin(), removed_points.end());
    std::vector<PointIndex> added_points;
    for (SetId id : pair.added) {
        TimelineSet set = made_set(pair.group, id, index);
        added_points.insert(added_points.end(), set.points.begin(), set.points.end());
        put_set(group, std::move(set), index);
    }
    std::sort(added_points.begin(), added_points.end());
    if (added_points != removed_points) {
        inconsistent(index, "the new top-level models do not hold the old ones' points");
    }
}

void Timeline::apply_rollback(TimelineGroupState& group, const RollbackStep& rollback,
                              std::size_t index) const {
    switch (rollback.kind) {
        case RollbackStep::Kind::opened: {
            take_set(group, rollback.node, index);
            const TimelineSet opened = made_set(rollback.group, rollback.node, index);
            if (opened.children.size() != 2) {
                inconsistent(index, "an opened set must be a merge of two");
            }
            for (SetId child : opened.children) {
                put_set(group, made_set(rollback.group, child, index), index);
            }
            break;
        }
        case RollbackStep::Kind::kept:
            find_set(group, rollback.node, index);
            break;
        case RollbackStep::Kind::validated: {
            TimelineSet replayed = made_set(rollback.group, rollback.node, index);
            if (replayed.children.size() != 2) inconsistent(index, "a replay needs a merge of two");
            for (SetId child : replayed.children) take_set(group, child, index);
            put_set(group, std::move(replayed), index);
            break;
        }
        case RollbackStep::Kind::rolled_back:
            break;
    }
}

void Timeline::apply_outliers(TimelineGroupState& group, const OutlierReport& report,
                              std::size_t index) const {
    group.outliers.clear();
    for (const Outlier& outlier : report.outliers) group.outliers.push_back(outlier.point);
    std::sort(group.outliers.begin(), group.outliers.end());
    group.outliers_dropped = report.dropped;
    if (!report.dropped) return;
    std::vector<PointIndex> companions;
    for (SetId id : report.sets) {
        const TimelineSet set = take_set(group, id, index);
        for (PointIndex p : set.points) {
            if (!std::binary_search(group.outliers.begin(), group.outliers.end(), p)) {
                companions.push_back(p);
            }
        }
    }
    std::sort(companions.begin(), companions.end());
    if (report.moves.size() != companions.size()) {
        inconsistent(index, "every other point of a dropped set must move");
    }
    for (const auto& [point, target_id] : report.moves) {
        if (!std::binary_search(companions.begin(), companions.end(), point)) {
            inconsistent(index, "a moved point was not in a dropped set");
        }
        if (target_id == point) {
            put_set(group, made_set(report.group, point, index), index);
            continue;
        }
        TimelineSet& target = find_set(group, target_id, index);
        target.points.insert(std::upper_bound(target.points.begin(), target.points.end(), point),
                             point);
        group.grouped.insert(target_id);
    }
    for (std::size_t u = 0; u < report.updated.size(); ++u) {
        TimelineSet& target = find_set(group, report.updated[u].first, index);
        if (report.updated[u].second.size() != group.total_complexity.size()) {
            inconsistent(index, "an updated set needs one model per output");
        }
        add_complexity(group.total_complexity, *target.models, -1);
        target.models = step_models_[index][u];
        add_complexity(group.total_complexity, *target.models, +1);
    }
}

void Timeline::check_steal(TimelineGroupState& group, const StealTry& tried,
                           std::size_t index) const {
    // A try changes nothing, but must name two top-level models and a submodel of the victim.
    const TimelineSet& victim = find_set(group, tried.victim, index);
    find_set(group, tried.thief, index);
    const TimelineSet stolen = made_set(tried.group, tried.stolen, index);
    if (stolen.points.size() >= victim.points.size() ||
        !std::includes(victim.points.begin(), victim.points.end(), stolen.points.begin(),
                       stolen.points.end())) {
        inconsistent(index, "the stolen set " + std::to_string(tried.stolen) +
                                " is not a submodel of set " + std::to_string(tried.victim));
    }
}

void Timeline::apply_pass(TimelineGroupState& group, const PlusPass& pass,
                          std::size_t index) const {
    // A pass follows the one before it in its batch, and says what that one changed: the pairs
    // between them.
    const std::string number = std::to_string(pass.pass);
    const bool first = pass.kind == PlusPass::Kind::started && pass.pass == 1;
    if (first ? group.pass != 0 && !group.passes_ended
              : group.passes_ended ||
                    group.pass + (pass.kind == PlusPass::Kind::started) != pass.pass) {
        inconsistent(index, "pass " + number + " " + pass_step_name(pass.kind) +
                                " out of order (the latest pass begun is " +
                                std::to_string(group.pass) +
                                (group.passes_ended ? ", and it ended)" : ")"));
    }
    if (!first && (pass.merges != group.pass_merges || pass.steals != group.pass_steals)) {
        inconsistent(index, "pass " + number + " " + pass_step_name(pass.kind) + " counts " +
                                std::to_string(pass.merges) + " merges and " +
                                std::to_string(pass.steals) + " steals, the pass's pairs " +
                                std::to_string(group.pass_merges) + " and " +
                                std::to_string(group.pass_steals));
    }
    if (pass.kind == PlusPass::Kind::ended) {
        group.passes_ended = true;
        return;
    }
    group.pass = pass.pass;
    group.passes_ended = false;
    group.pass_merges = 0;
    group.pass_steals = 0;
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
            TimelineSet merged{merge.merged,
                               {},
                               step_models_[index].front(),
                               {std::min(merge.candidate.a, merge.candidate.b),
                                std::max(merge.candidate.a, merge.candidate.b)}};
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
        case TraceStep::Kind::pair:
            apply_pair(group, step.pair, index);
            group.pass_merges += step.pair.outcome == PlusPairStep::Outcome::merge;
            group.pass_steals += step.pair.outcome == PlusPairStep::Outcome::steal;
            break;
        case TraceStep::Kind::batch:
            group.batch = step.batch.batch;
            group.batches = step.batch.batches;
            group.rows = step.batch.end_row;
            break;
        case TraceStep::Kind::rollback:
            apply_rollback(group, step.rollback, index);
            break;
        case TraceStep::Kind::outliers:
            apply_outliers(group, step.outliers, index);
            break;
        case TraceStep::Kind::steal:
            check_steal(group, step.steal, index);
            break;
        case TraceStep::Kind::pass:
            apply_pass(group, step.pass, index);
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
