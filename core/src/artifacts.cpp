// Step 1b, artifact elimination: dissolve sets whose points all find homes at no extra cost.
#include <algorithm>
#include <cmath>
#include <limits>

#include <cocotte/explained.hpp>
#include <cocotte/phase.hpp>

namespace cocotte {
namespace {

bool set_explains_point(const PointSet& set, const Dataset& data, const OutputGroup& group,
                        PointIndex p) {
    const std::vector<double> inputs = data.input_row(p);
    for (std::size_t t = 0; t < group.outputs.size(); ++t) {
        const std::size_t output = group.outputs[t];
        const double error = normalised_error(set.models[t].form.evaluate(inputs.data()),
                                              data.outputs(p, output), data.precisions(p, output));
        if (!explains(error)) return false;
    }
    return true;
}

// The authors' cheap pre-check: every point is already explained by some other set.
std::optional<PointIndex> first_unexplained_point(const Partition& partition, const PointSet& set,
                                                  const Dataset& data, const OutputGroup& group) {
    for (PointIndex p : set.points) {
        bool explained = false;
        for (const auto& [id, other] : partition) {
            if (id != set.id && set_explains_point(other, data, group, p)) {
                explained = true;
                break;
            }
        }
        if (!explained) return p;
    }
    return std::nullopt;
}

// Other sets by single-linkage distance to `p`, closest first, ties by id.
std::vector<SetId> sets_by_distance(const Partition& partition, SetId excluded,
                                    const PointDistance& distance, PointIndex p) {
    std::vector<std::pair<double, SetId>> order;
    for (const auto& [id, set] : partition) {
        if (id == excluded) continue;
        double closest = std::numeric_limits<double>::infinity();
        for (PointIndex q : set.points) closest = std::min(closest, distance(p, q));
        order.emplace_back(closest, id);
    }
    std::sort(order.begin(), order.end());
    std::vector<SetId> ids;
    for (const auto& entry : order) ids.push_back(entry.second);
    return ids;
}

bool no_dimension_rose(const std::vector<int>& before, const std::vector<int>& after) {
    for (std::size_t t = 0; t < before.size(); ++t) {
        if (after[t] > before[t]) return false;
    }
    return true;
}

// Tries to dissolve `set_id`; on success the partition holds the change, else it is unchanged.
ArtifactAttempt try_dissolve(PhaseContext& context, const FitContext& fit, Partition& partition,
                             SetId set_id, bool use_filter) {
    const std::size_t output_count = context.group.outputs.size();
    ArtifactAttempt attempt;
    attempt.group = context.group_index;
    attempt.set = set_id;
    const PointSet removed = partition.at(set_id);
    attempt.points = removed.points.size();
    if (use_filter) {
        if (auto p = first_unexplained_point(partition, removed, context.data, context.group)) {
            attempt.reason = "point " + std::to_string(*p) + " is explained by no other set";
            return attempt;
        }
    }
    const std::vector<int> before = total_complexity(partition, output_count);
    partition.erase(set_id);
    std::map<SetId, PointSet> originals;  // sets changed so far, as they were
    // Per changed set and output: its model is a function kept from before the set's last new
    // point, not yet the Chebyshev fit over its points. Fitted only once the dissolution
    // stands: a rolled-back one changes nothing.
    std::map<SetId, std::vector<bool>> kept;
    auto roll_back = [&] {
        for (auto& [id, original] : originals) partition[id] = std::move(original);
        partition.emplace(set_id, removed);
    };
    for (PointIndex p : removed.points) {
        const auto single = singleton_models(context.data, context.group, p);
        const std::vector<PointIndex> single_points{p};
        bool homed = false;
        for (SetId target_id : sets_by_distance(partition, set_id, context.distance, p)) {
            PointSet& target = partition.at(target_id);
            auto union_points = sorted_union(target.points, single_points);
            UnionOutcome outcome =
                search_union(context.data, context.group, target.view(),
                             SetView{&single_points, &single}, union_points, fit, context.refusals);
            if (!outcome.mergeable) continue;
            originals.try_emplace(target_id, target);
            target.points = std::move(union_points);
            target.models = std::move(outcome.models);
            // An LP choice is the Chebyshev fit over the new points; a kept function is not.
            kept[target_id] = outcome.kept_part_function;
            attempt.moves.emplace_back(p, target_id);
            homed = true;
            break;
        }
        if (!homed) {
            attempt.reason = "point " + std::to_string(p) + " found no set to join";
            attempt.moves.clear();
            roll_back();
            return attempt;
        }
    }
    if (!no_dimension_rose(before, total_complexity(partition, output_count))) {
        attempt.reason = "the total complexity would rise";
        attempt.moves.clear();
        roll_back();
        return attempt;
    }
    attempt.dissolved = true;
    for (const auto& [id, original] : originals) {
        PointSet& target = partition.at(id);
        // A failed fit is in the run's counters already; the kept function stays, it explains.
        std::size_t failed_fits = 0;
        store_chebyshev_models(context.data, context.group, target.points, target.models,
                               kept.at(id), fit, failed_fits);
        attempt.updated.emplace_back(id, target.models);
    }
    return attempt;
}

}  // namespace

void remove_artifacts(PhaseContext& context, Partition& partition, bool use_filter) {
    FitContext fit = context.fit;
    fit.phase = FitPhase::artifacts;
    bool dissolved_any = true;
    while (dissolved_any && partition.size() > 1 && !context.out_of_steps()) {
        dissolved_any = false;
        std::vector<std::pair<std::size_t, SetId>> order;
        for (const auto& [id, set] : partition) order.emplace_back(set.points.size(), id);
        std::sort(order.begin(), order.end());
        std::size_t done = 0;
        for (const auto& [size, id] : order) {
            ++done;
            if (!partition.count(id) || partition.size() <= 1) continue;
            if (context.out_of_steps()) return;
            ++context.steps_taken;
            if (context.observer) context.observer->artifact_tried(context.group_index, id);
            ++context.stats.artifacts_tried;
            const ArtifactAttempt attempt = try_dissolve(context, fit, partition, id, use_filter);
            if (attempt.dissolved) {
                dissolved_any = true;
                ++context.stats.artifacts_dissolved;
                if (context.observer) context.observer->artifact_dissolved(attempt);
            } else if (context.observer) {
                context.observer->artifact_kept(attempt);
            }
            if (context.observer) {
                context.observer->progress(
                    "artifacts", static_cast<double>(done) / static_cast<double>(order.size()));
            }
        }
    }
}

}  // namespace cocotte
