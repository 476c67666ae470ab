// Step 1a, the merging phase: closest pairs first, merged when the complexity rule holds.
#include <cocotte/phase.hpp>

#include <algorithm>
#include <functional>

namespace cocotte {

Partition initial_partition(const Dataset& data, const OutputGroup& group, std::size_t count) {
    Partition partition;
    for (PointIndex p = 0; p < count; ++p) {
        partition.emplace_hint(partition.end(), p,
                               PointSet{p, {p}, singleton_models(data, group, p)});
    }
    return partition;
}

void fit_stored_model(const Dataset& data, const OutputGroup& group, const FitContext& fit,
                      MergeHistory* history, PointSet& set, std::size_t t) {
    if (set.unfitted.empty() || !set.unfitted[t]) return;
    // A failed fit is in the run's counters already; the kept function stays, it explains.
    std::size_t failed_fits = 0;
    set.models[t] =
        chebyshev_model(data, group.outputs[t], set.points, set.models[t], fit, failed_fits);
    set.unfitted[t] = false;
    if (std::none_of(set.unfitted.begin(), set.unfitted.end(), [](bool u) { return u; })) {
        set.unfitted.clear();
    }
    if (history) history->record_fit(set, t);
}

void fit_stored_models(const Dataset& data, const OutputGroup& group, const FitContext& fit,
                       MergeHistory* history, Partition& partition) {
    for (auto& [id, set] : partition) {
        for (std::size_t t = 0; t < set.unfitted.size(); ++t) {
            fit_stored_model(data, group, fit, history, set, t);
        }
    }
}

std::optional<SetId> attempt_merge(PhaseContext& context, Partition& partition, SetId a_id,
                                   SetId b_id, double distance) {
    const std::size_t output_count = context.group.outputs.size();
    ++context.steps_taken;
    const MergeCandidate tried{context.group_index, a_id, b_id, distance};
    if (context.observer) context.observer->merge_tried(tried);
    ++context.stats.merges_tried;

    PointSet& a = partition.at(a_id);
    PointSet& b = partition.at(b_id);
    // A side's stored fit not made yet is made when the search reads that output's function:
    // the simpler side's function often decides alone, and the other's fit is then never made.
    const auto fit_when_read = [&](PointSet& side) {
        return [&context, &side](std::size_t t) {
            fit_stored_model(context.data, context.group, context.fit, context.history, side, t);
        };
    };
    const std::function<void(std::size_t)> fit_a = fit_when_read(a);
    const std::function<void(std::size_t)> fit_b = fit_when_read(b);
    SetView view_a = a.view();
    SetView view_b = b.view();
    if (!a.unfitted.empty()) view_a.fit_when_read = &fit_a;
    if (!b.unfitted.empty()) view_b.fit_when_read = &fit_b;
    const auto union_points = sorted_union(a.points, b.points);
    UnionOutcome outcome = search_union(context.data, context.group, view_a, view_b, union_points,
                                        context.fit, context.refusals);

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
    // Only on acceptance: most unions tried are refused, and a refused one needs no fit. Made
    // now when an observer records the merge's models, else when first read.
    std::vector<bool> unfitted;
    if (context.observer && context.observer->records_merge_models()) {
        store_chebyshev_models(context.data, context.group, union_points, outcome.models,
                               outcome.kept_part_function, context.fit, attempt.failed_fits);
    } else if (std::any_of(outcome.kept_part_function.begin(), outcome.kept_part_function.end(),
                           [](bool kept) { return kept; })) {
        unfitted = outcome.kept_part_function;
    }
    const SetId id = context.next_id++;
    attempt.models = outcome.models;
    attempt.merged = id;
    partition.erase(a_id);
    partition.erase(b_id);
    const PointSet& merged =
        partition
            .emplace(id, PointSet{id, union_points, std::move(outcome.models), std::move(unfitted)})
            .first->second;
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
