// The least complexity of a set on one output dimension, and the search for a union's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <cocotte/dataset.hpp>
#include <cocotte/fit.hpp>
#include <cocotte/polynomial.hpp>

namespace cocotte {

// A set's model on one output dimension: the least-complexity family found and its form.
struct DimensionModel {
    Form form;
    int complexity = 1;
    double max_error = 0.0;
    std::vector<PointIndex> active;  // points that determine the fit (seeds later fits)
};

// A set as the search sees it: its points (sorted) and its model on every group dimension.
struct SetView {
    const std::vector<PointIndex>* points = nullptr;
    const std::vector<DimensionModel>* models = nullptr;
};

// The single point `p` on every output of the group: a constant, complexity 1.
std::vector<DimensionModel> singleton_models(const Dataset& data, const OutputGroup& group,
                                             PointIndex p);

inline constexpr int kNotSearched = -1;

struct UnionOutcome {
    bool mergeable = false;
    std::vector<DimensionModel> models;  // the union's, when mergeable
    // Per group dimension: the budget, and the least complexity found: 0 when no family
    // within the budget explains the union, kNotSearched when an earlier dimension had already
    // refused the merge.
    std::vector<int> complexities;
    std::vector<int> budgets;
    std::size_t failed_fits = 0;  // fits the solver could not decide (counted as "cannot")
    std::string failure;          // the first such failure's message
};

// Decides whether A u B obeys the merge rule comp_j(A u B) <= comp_j(A) + comp_j(B) on every
// dimension j of the group, and finds the union's models. `union_points` must be sorted.
UnionOutcome search_union(const Dataset& data, const OutputGroup& group, const SetView& a,
                          const SetView& b, const std::vector<PointIndex>& union_points,
                          const FitContext& context);

}  // namespace cocotte
