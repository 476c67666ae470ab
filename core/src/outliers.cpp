// Outliers: the points of tiny sets that no larger set takes in under the rule for one point.
#include <algorithm>
#include <limits>
#include <map>

#include <cocotte/explained.hpp>
#include <cocotte/outliers.hpp>
#include <cocotte/phase.hpp>

namespace cocotte {
namespace {

// The sets of more than `max_points` points, by single-linkage distance to `p`, ties by id.
std::vector<std::pair<double, SetId>> larger_sets_by_distance(const Partition& partition,
                                                              const PointDistance& distance,
                                                              std::size_t max_points,
                                                              PointIndex p) {
    std::vector<std::pair<double, SetId>> order;
    for (const auto& [id, set] : partition) {
        if (set.points.size() <= max_points) continue;
        double closest = std::numeric_limits<double>::infinity();
        for (PointIndex q : set.points) closest = std::min(closest, distance(p, q));
        order.emplace_back(closest, id);
    }
    std::sort(order.begin(), order.end());
    return order;
}

// Whether `target` takes `p` in, and when not, why: its own function's error at p on every
// output, and what the search found within comp_j(target) + 1.
std::optional<OutlierRefusal> refusal_of(const PhaseContext& context, const FitContext& fit,
                                         const PointSet& target, double distance, PointIndex p) {
    const std::vector<DimensionModel> single = singleton_models(context.data, context.group, p);
    const std::vector<PointIndex> single_points{p};
    const std::vector<PointIndex> union_points = sorted_union(target.points, single_points);
    const UnionOutcome outcome =
        search_union(context.data, context.group, target.view(), SetView{&single_points, &single},
                     union_points, fit, context.refusals);
    if (outcome.mergeable) return std::nullopt;
    OutlierRefusal refusal;
    refusal.set = target.id;
    refusal.distance = distance;
    refusal.budgets = outcome.budgets;
    refusal.complexities = outcome.complexities;
    const std::vector<double> inputs = context.data.input_row(p);
    for (std::size_t t = 0; t < context.group.outputs.size(); ++t) {
        const std::size_t output = context.group.outputs[t];
        refusal.errors.push_back(normalised_error(target.models[t].form.evaluate(inputs.data()),
                                                  context.data.outputs(p, output),
                                                  context.data.precisions(p, output)));
    }
    return refusal;
}

}  // namespace

OutlierReport find_outliers(PhaseContext& context, const Partition& partition,
                            std::size_t max_points) {
    FitContext fit = context.fit;
    fit.phase = FitPhase::outliers;
    OutlierReport report;
    report.group = context.group_index;
    report.max_points = max_points;
    for (const auto& [id, set] : partition) {
        if (set.points.size() > max_points) continue;
        bool holds_outlier = false;
        for (PointIndex p : set.points) {
            const auto candidates =
                larger_sets_by_distance(partition, context.distance, max_points, p);
            // With no larger set there is nothing to be inconsistent with.
            if (candidates.empty()) break;
            Outlier outlier{p, id, {}};
            for (const auto& [distance, target_id] : candidates) {
                auto refusal = refusal_of(context, fit, partition.at(target_id), distance, p);
                if (!refusal) break;
                outlier.refusals.push_back(std::move(*refusal));
            }
            if (outlier.refusals.size() < candidates.size()) continue;  // a larger set takes it
            holds_outlier = true;
            report.outliers.push_back(std::move(outlier));
        }
        if (holds_outlier) report.sets.push_back(id);
    }
    std::sort(report.outliers.begin(), report.outliers.end(),
              [](const Outlier& a, const Outlier& b) { return a.point < b.point; });
    return report;
}

void drop_outliers(PhaseContext& context, Partition& partition, OutlierReport& report) {
    FitContext fit = context.fit;
    fit.phase = FitPhase::outliers;
    std::vector<PointIndex> outliers;
    for (const Outlier& outlier : report.outliers) outliers.push_back(outlier.point);
    std::vector<PointIndex> companions;
    for (SetId id : report.sets) {
        for (PointIndex p : partition.at(id).points) {
            if (!std::binary_search(outliers.begin(), outliers.end(), p)) companions.push_back(p);
        }
        partition.erase(id);
    }
    std::sort(companions.begin(), companions.end());
    // Per set that took points in: which of its models are kept functions, not yet its fit.
    std::map<SetId, std::vector<bool>> kept;
    for (PointIndex p : companions) {
        const std::vector<DimensionModel> single = singleton_models(context.data, context.group, p);
        const std::vector<PointIndex> single_points{p};
        bool homed = false;
        for (const auto& [distance, target_id] :
             larger_sets_by_distance(partition, context.distance, report.max_points, p)) {
            PointSet& target = partition.at(target_id);
            std::vector<PointIndex> union_points = sorted_union(target.points, single_points);
            UnionOutcome outcome =
                search_union(context.data, context.group, target.view(),
                             SetView{&single_points, &single}, union_points, fit, context.refusals);
            if (!outcome.mergeable) continue;
            target.points = std::move(union_points);
            target.models = std::move(outcome.models);
            std::vector<bool>& flags = kept[target_id];
            if (flags.empty()) flags.assign(target.models.size(), false);
            for (std::size_t t = 0; t < flags.size(); ++t) {
                flags[t] = flags[t] || outcome.kept_part_function[t];
            }
            report.moves.emplace_back(p, target_id);
            homed = true;
            break;
        }
        if (!homed) {
            // A set named after the point: merged sets' ids start at the point count.
            partition.emplace(p, PointSet{p, {p}, single});
            report.moves.emplace_back(p, p);
        }
    }
    for (const auto& [id, flags] : kept) {
        PointSet& target = partition.at(id);
        // A failed fit is in the run's counters already; the kept function stays, it explains.
        std::size_t failed_fits = 0;
        store_chebyshev_models(context.data, context.group, target.points, target.models, flags,
                               fit, failed_fits);
        report.updated.emplace_back(id, target.models);
    }
}

}  // namespace cocotte
