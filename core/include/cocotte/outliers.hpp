// Outliers (the paper's future work): points left in tiny sets because every larger set refuses
// them (README, "Outliers").
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <cocotte/complexity.hpp>
#include <cocotte/ids.hpp>

namespace cocotte {

// Why one set would not take an outlier point in: the rule for one point,
// comp_j(T u {p}) <= comp_j(T) + 1, fails on some output j of the group.
struct OutlierRefusal {
    SetId set = 0;
    double distance = 0.0;  // single linkage from the point to the set
    // Per output of the group: the set's own function's normalised error at the point (above 1
    // where the set's function misses it), the budget comp_j(T) + 1, and what the search found
    // within that budget (`not_searched` after an earlier output refused).
    std::vector<double> errors;
    std::vector<int> budgets;
    std::vector<UnionComplexity> complexities;
};

struct Outlier {
    PointIndex point = 0;
    SetId set = 0;  // the small set it sits in
    // Every set of more than `max_points` points, closest first (ties by id): all refused.
    std::vector<OutlierRefusal> refusals;
};

// One output group's outliers, found after merging (and artifact elimination, for COCOTTE).
struct OutlierReport {
    std::size_t group = 0;
    std::size_t max_points = 0;     // "a few": the largest set whose points can be outliers
    bool dropped = false;           // left out of the classifier and the skills
    std::vector<SetId> sets;        // the small sets that hold an outlier, by id
    std::vector<Outlier> outliers;  // by point
    // When dropped: the other points of those sets, each moved to the closest larger set that
    // takes it in (or left alone in a set named after it when none does any more), and the
    // sets that took points in, with their models afterwards (by id).
    std::vector<std::pair<PointIndex, SetId>> moves;
    std::vector<std::pair<SetId, std::vector<DimensionModel>>> updated;
};

}  // namespace cocotte
