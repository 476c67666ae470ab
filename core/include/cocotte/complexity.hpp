// The least complexity of a set on one output dimension, and the search for a union's.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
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
    // When set, called with an output of the group before the search reads that output's
    // function or binding points (its complexity needs no call): a learner that fits a set's
    // stored Chebyshev models only when they are read fits it there (merge.cpp).
    const std::function<void(std::size_t)>* fit_when_read = nullptr;

    // The model on output `t` of the group, as the set stores it.
    const DimensionModel& model(std::size_t t) const {
        if (fit_when_read) (*fit_when_read)(t);
        return (*models)[t];
    }
};

// The single point `p` on every output of the group: a constant, complexity 1.
std::vector<DimensionModel> singleton_models(const Dataset& data, const OutputGroup& group,
                                             PointIndex p);

// What the search found for a union on one output of the group.
struct UnionComplexity {
    enum class Outcome {
        explained,                  // `complexity` is the least found within the budget
        unexplained_within_budget,  // no family within the budget explains the union
        not_searched,               // an earlier output had already refused the merge
    };
    Outcome outcome = Outcome::not_searched;
    int complexity = 0;  // when explained

    static UnionComplexity explained_at(int complexity) { return {Outcome::explained, complexity}; }
    static UnionComplexity unexplained() { return {Outcome::unexplained_within_budget, 0}; }
    bool operator==(const UnionComplexity&) const = default;

    // The number the trace file keeps (README, "Trace file"): the complexity when explained, 0
    // when unexplained within the budget, -1 when not searched. Reading takes `value` >= -1.
    int recorded_value() const {
        switch (outcome) {
            case Outcome::explained:
                return complexity;
            case Outcome::unexplained_within_budget:
                return 0;
            case Outcome::not_searched:
                break;
        }
        return -1;
    }
    static UnionComplexity from_recorded_value(int value) {
        if (value >= 1) return explained_at(value);
        if (value == 0) return unexplained();
        return UnionComplexity{};
    }
};

struct UnionOutcome {
    bool mergeable = false;
    std::vector<DimensionModel> models;  // the union's, when mergeable
    // Per output, when mergeable: true when models[t] is a part's function kept without an LP.
    // It explains the union, so it decides the merge, but it is not the union's Chebyshev fit:
    // a set stores that one (chebyshev_model) once the union is accepted.
    std::vector<bool> kept_part_function;
    // Per output of the group: the budget, and what the search found within it.
    std::vector<UnionComplexity> complexities;
    std::vector<int> budgets;
    std::size_t failed_fits = 0;  // fits the solver could not decide (counted as "cannot")
    std::string failure;          // the first such failure's message
};

// Refusals the complexity search has proved, kept for the rest of a learning run. When the LP on
// a subset S of a union already has its optimum above 1 + kRejectMargin for a family F, no set
// that contains S can be explained by F (the optimum over a superset is at least the one over
// S), nor by any family contained in F: a lower degree on F's inputs or on a subset of them
// (Family::contained_in: its polynomials are among F's). The merge phase retries a refused pair
// every time one side has grown, and tries a large set with one neighbour after another: such a
// union then refuses without an LP instead of solving the same growing LPs again (issue 13).
class RefusalMemory {
  public:
    // True when a remembered refusal on `output` covers `family` on `points` (sorted).
    bool refuses(std::size_t output, const Family& family,
                 const std::vector<PointIndex>& points) const;
    // `subset` (sorted): points on which `family`'s LP optimum is above 1 + kRejectMargin.
    void remember(std::size_t output, const Family& family, std::vector<PointIndex> subset);

  private:
    struct Refusal {
        Family family;
        // Bit (input % 64) set for each of the family's inputs: a family whose bits are not
        // all here cannot be contained in this one, told without comparing input lists.
        std::uint64_t input_bits;
        std::vector<PointIndex> subset;
    };
    // Per output, in the order they were found, at most kRefusalsPerInputSet (complexity.cpp)
    // per input set: a lookup scans the output's list, rejecting most refusals on the degree and
    // the input bits alone.
    std::map<std::size_t, std::vector<Refusal>> refusals_;
    mutable std::mutex mutex_;  // fits may run on several threads
};

// Decides whether A u B obeys the merge rule comp_j(A u B) <= comp_j(A) + comp_j(B) on every
// dimension j of the group, and finds the union's models. `union_points` must be sorted.
// `refusals`, when given, both answers and records the search's "cannot" fits.
UnionOutcome search_union(const Dataset& data, const OutputGroup& group, const SetView& a,
                          const SetView& b, const std::vector<PointIndex>& union_points,
                          const FitContext& context, RefusalMemory* refusals = nullptr);

// The general search behind search_union: the union of several parts (their points sorted into
// `union_points`), within `budgets[j]` on output j of the group. Candidate input sets come from
// the parts' functions and, when given, from `input_hints`' (one model per output: a COCOTTE+
// remainder searches with the inputs of the tree it was cut from, VARIANTS.md A.4).
// search_union(a, b) is search_fit({a, b}) with budgets comp_j(a) + comp_j(b). `refusals` as for
// search_union.
// `level_cap` serves a caller that only wants unions of complexity <= max(level_cap, the parts'
// largest) on every output: the answer is the uncapped one whenever that one stays within it,
// and otherwise "unexplained" (possibly without the LPs the uncapped search would solve).
UnionOutcome search_fit(const Dataset& data, const OutputGroup& group,
                        const std::vector<SetView>& parts,
                        const std::vector<PointIndex>& union_points,
                        const std::vector<int>& budgets,
                        const std::vector<DimensionModel>* input_hints, const FitContext& context,
                        int level_cap = std::numeric_limits<int>::max(),
                        RefusalMemory* refusals = nullptr);

// The model a set stores on output `output`: the Chebyshev (minimax) fit of `model`'s family
// over `points`, the least max normalised error that family allows there. `model` must explain
// `points` (a part's function the search kept): a kept function can sit at the edge of the
// precision band, where values between the training points fall outside it. When the solver
// fails, or its optimum comes out above `model`'s error by rounding, `model` is kept (it
// explains the points all the same) and a failure adds one to `failed_fits`.
DimensionModel chebyshev_model(const Dataset& data, std::size_t output,
                               const std::vector<PointIndex>& points, const DimensionModel& model,
                               const FitContext& context, std::size_t& failed_fits);

// Replaces every models[t] with kept[t] by its chebyshev_model over `points`.
void store_chebyshev_models(const Dataset& data, const OutputGroup& group,
                            const std::vector<PointIndex>& points,
                            std::vector<DimensionModel>& models, const std::vector<bool>& kept,
                            const FitContext& context, std::size_t& failed_fits);

}  // namespace cocotte
