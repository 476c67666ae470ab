// Step 1a, the merging phase: closest pairs first, merged when the complexity rule holds.
#include <cocotte/phase.hpp>

namespace cocotte {

Partition initial_partition(const Dataset& data, const OutputGroup& group, std::size_t count) {
    Partition partition;
    for (PointIndex p = 0; p < count; ++p) {
        partition.emplace_hint(partition.end(), p,
                               PointSet{p, {p}, singleton_models(data, group, p)});
    }
    return partition;
}

std::optional<SetId> attempt_merge(PhaseContext& context, Partition& partition, SetId a_id,
                                   SetId b_id, double distance) {
    const std::size_t output_count = context.group.outputs.size();
    ++context.steps_taken;
    const MergeCandidate tried{context.group_index, a_id, b_id, distance};
    if (context.observer) context.observer->merge_tried(tried);
    ++context.stats.merges_tried;

    const PointSet& a = partition.at(a_id);
    const PointSet& b = partition.at(b_id);
    const auto union_points = sorted_union(a.points, b.points);
    UnionOutcome outcome = search_union(context.data, context.group, a.view(), b.view(),
                                        union_points, context.fit, context.refusals);

    MergeAttempt attempt;
    attempt.candidate = tried;
    attempt.accepted = outcome.mergeable;
    attempt.failed_fits = outcome.failed_fits;
    for (std::size_t t = 0; t < output_count; ++t) {
        attempt.complexity_a.push_back(a.models[t].complexity);
        attempt.complexity_b.push_back(b.models[t].complexity);
    }
    attempt.complexity_union = outcome.complexities;
    attempt.budgets = outcome.budgets;
    if (!outcome.mergeable) {
        if (context.history) context.history->record_refusal(a_id, b_id);
        if (context.observer) context.observer->merge_refused(attempt);
        return std::nullopt;
    }
    // Only on acceptance: most unions tried are refused, and a refused one needs no fit.
    store_chebyshev_models(context.data, context.group, union_points, outcome.models,
                           outcome.kept_part_function, context.fit, attempt.failed_fits);
    const SetId id = context.next_id++;
    attempt.models = outcome.models;
    attempt.merged = id;
    partition.erase(a_id);
    partition.erase(b_id);
    const PointSet& merged =
        partition.emplace(id, PointSet{id, union_points, std::move(outcome.models)}).first->second;
    if (context.history) {
        context.history->record(a_id, b_id, static_cast<float>(distance), merged);
    }
    ++context.stats.merges_accepted;
    if (context.observer) context.observer->merge_accepted(attempt);
    return id;
}

void run_merge_phase(PhaseContext& context, Partition& partition) {
    LinkageQueue queue(context.distance);
    const double total = static_cast<double>(std::max<std::size_t>(partition.size(), 2) - 1);
    const std::size_t start = partition.size();
    while (!context.out_of_steps()) {
        const auto candidate = queue.next();
        if (!candidate) break;
        const auto merged =
            attempt_merge(context, partition, candidate->a, candidate->b, candidate->distance);
        if (merged) {
            queue.merged(candidate->a, candidate->b, *merged);
        } else {
            queue.refused(candidate->a, candidate->b);
        }
        if (context.observer) {
            context.observer->progress("merging",
                                       static_cast<double>(start - partition.size()) / total);
        }
    }
}

}  // namespace cocotte
