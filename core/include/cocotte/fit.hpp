// The weighted Chebyshev (L-infinity) fit of a family to a set, as linear programs.
#pragma once

#include <cocotte/cancelled.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <cocotte/dataset.hpp>
#include <cocotte/explained.hpp>
#include <cocotte/polynomial.hpp>

namespace cocotte {

// One LP: minimise s >= 0 over free a subject to -w_i s <= B_i a - r_i <= w_i s.
// Rows are only ever added, so a solver can warm-start from its last basis.
class ChebyshevProblem {
  public:
    struct Solution {
        bool optimal = false;
        Eigen::VectorXd coefficients;
        double objective = 0.0;
        std::string failure;  // why, when not optimal
    };
    virtual ~ChebyshevProblem() = default;
    virtual void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                          const Eigen::VectorXd& weights) = 0;
    virtual Solution solve() = 0;
};

// Creates problems; the seam where tests inject solver faults.
class LpBackend {
  public:
    virtual ~LpBackend() = default;
    virtual std::unique_ptr<ChebyshevProblem> create(std::size_t coefficient_count) = 0;
};

// GLPK, dual simplex on data the caller has scaled, no presolve and no GLPK scaling (both gave
// wrong "optimal" answers on these LPs), iteration and time limits, a KKT check; on a failure
// it retries with the primal simplex from a fresh basis, then with exact arithmetic.
std::shared_ptr<LpBackend> make_glpk_backend();

// Counters shared by every fit of one learning run (atomic: fits may run on several threads).
struct FitCounters {
    std::atomic<std::uint64_t> lp_solves{0};
    std::atomic<std::uint64_t> fits{0};
    std::atomic<std::uint64_t> failures{0};
};

struct FitContext {
    std::shared_ptr<LpBackend> backend;
    // Solve every LP on all points from scratch (the baseline) instead of on an active set.
    bool reference = false;
    FitCounters* counters = nullptr;
    // Polled before every fit, when set: one merge attempt on sets of thousands of points runs
    // hundreds of fits for many seconds, and a user who cancels must not wait for its end.
    // True makes the fit throw LearnCancelled.
    std::function<bool()> cancel_requested = nullptr;
};

enum class FitGoal {
    decide,   // stop as soon as the answer to "does it explain?" is known
    optimum,  // the Chebyshev optimum: the least max normalised error
    // The Chebyshev optimum even when it does not explain the points (status cannot_explain,
    // `form` and `max_error` set all the same): what a baseline falls back on.
    best,
};

struct FitResult {
    enum class Status { explains, cannot_explain, failed };
    Status status = Status::failed;
    // explains: the max normalised error of `form` (the optimum with FitGoal::optimum);
    // cannot_explain: a lower bound (the optimum on a subset that already fails), or with
    // FitGoal::best the optimum over all points, whose `form` is then set too.
    double max_error = 0.0;
    Form form;
    std::vector<PointIndex> active;  // the binding points, or the subset that fails
    std::string failure;
};

// Fits `family` to `points` on output column `output`; the family explains the points when
// explains() holds for its max normalised error, computed from the solution's own residuals in
// double precision. `seed` points (e.g. the parts' active
// sets) start the active set.
FitResult fit_family(const Dataset& data, std::size_t output, const std::vector<PointIndex>& points,
                     const Family& family, const std::vector<PointIndex>& seed, FitGoal goal,
                     const FitContext& context);

}  // namespace cocotte
