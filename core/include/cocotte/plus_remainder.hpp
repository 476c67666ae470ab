// What a COCOTTE+ steal leaves of its victim (../shared/docs/VARIANTS.md A.4), and the bound that
// spares most of its refits: R = T minus S never costs more than T, and is proved to cost exactly
// cost(T) when no output of it can be explained below T's complexity there.
#pragma once

#include <vector>

#include <cocotte/complexity.hpp>
#include <cocotte/dataset.hpp>
#include <cocotte/ids.hpp>
#include <cocotte/observer.hpp>
#include <cocotte/plus_forest.hpp>

namespace cocotte {

struct PlusRemainder {
    PlusChange::Remainder kind = PlusChange::Remainder::orphan;
    std::vector<SetId> orphans;          // in id order
    std::vector<PointIndex> points;      // sorted
    std::vector<DimensionModel> models;  // the orphan's, the refit's, or T's (fallback)
    std::vector<bool> kept_part_function;
    int cost = 0;
};

// The orphans of `stolen` in the tree `victim` (A.4), in id order: S's siblings, its parent's,
// and so on up to the other children of T.
std::vector<SetId> plus_orphans(const PlusForest& forest, SetId victim, SetId stolen);

// T minus S: one orphan as it is, or the orphans under one flat node refitted within comp_j(T)
// with T's inputs among the candidates (D.3), or, when that refit is refused, T's functions.
PlusRemainder plus_remainder(const Dataset& data, const OutputGroup& group,
                             const PlusForest& forest, SetId victim, SetId stolen,
                             const FitContext& fit, RefusalMemory* refusals);

// True when plus_remainder(victim, stolen) is proved, without its refit, to cost cost(T): for
// every output j with comp_j(T) >= 2, the same search over the orphans on that output alone,
// within comp_j(T) - 1, explains nothing (a part function the refit would keep there is one
// this search keeps, and a family of complexity c <= comp_j(T) - 1 the refit would choose lies
// in this search's family of the same inputs at that level), so the refit comes in at comp_j(T)
// on every output or is refused and falls back on T's functions. False for a lone orphan (known
// without a fit) and when a solver failure leaves the answer open.
bool plus_remainder_costs_the_tree(const Dataset& data, const OutputGroup& group,
                                   const PlusForest& forest, SetId victim, SetId stolen,
                                   const FitContext& fit, RefusalMemory* refusals);

}  // namespace cocotte
