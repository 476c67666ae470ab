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
        // The work it took, for profiles: simplex iterations over every attempt, and the
        // attempt that succeeded (a solver's own name for it; empty when none did).
        std::uint64_t iterations = 0;
        std::string attempt;
        // solve_or_refuse() only: the solver stopped before the optimum because its objective,
        // a proven lower bound of the optimum, passed the bound. `objective` is that lower
        // bound and `coefficients` the last iterate; `optimal` is false.
        bool exceeds_bound = false;
    };
    // Which of a point's two constraints a row adds: B a - w s <= r bounds the fit from above
    // the target, B a + w s >= r from below.
    enum class Side : unsigned char { above = 1, below = 2, both = 3 };
    virtual ~ChebyshevProblem() = default;
    virtual void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                          const Eigen::VectorXd& weights) = 0;
    // Only the constraint of `sides[i]` for point i: an LP of part of the constraints is a
    // relaxation, so its optimum is still a lower bound of the whole one. A solver without
    // one-sided rows adds both (a tighter LP, still a lower bound).
    virtual void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                          const Eigen::VectorXd& weights, const std::vector<Side>& sides) {
        static_cast<void>(sides);
        add_rows(basis, targets, weights);
    }
    virtual Solution solve() = 0;
    // Like solve(), but the solver may stop as soon as it proves the optimum above `bound`
    // (exceeds_bound): a caller that only asks "is the optimum above the bound?" gets the same
    // answer as from solve(). A solver without such a stop solves to the optimum.
    virtual Solution solve_or_refuse(double bound) {
        static_cast<void>(bound);
        return solve();
    }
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

enum class FitGoal {
    decide,   // stop as soon as the answer to "does it explain?" is known
    optimum,  // the Chebyshev optimum: the least max normalised error
    // The Chebyshev optimum even when it does not explain the points (status cannot_explain,
    // `form` and `max_error` set all the same): what a baseline falls back on.
    best,
};

// The learner's phase a fit runs for (profiles tell merges from artifact elimination).
enum class FitPhase { merging, artifacts, outliers };

// What a fit did after one LP solve.
enum class LpOutcome {
    added_rows,      // points outside the subset's answer joined the LP: another solve follows
    refused,         // the subset alone cannot be explained: the fit answers "cannot"
    explains,        // the last solve: the family explains the points
    cannot_explain,  // the last solve: it does not (FitGoal::best: the optimum is above 1)
    failed,          // the solver could not decide
};

// One LP solve of a fit, as a profile records it.
struct LpSolveRecord {
    std::uint64_t sequence = 0;  // 1-based position among the run's LP solves
    std::uint64_t fit = 0;       // 1-based position of its fit among the run's fits
    std::size_t round = 0;       // 1 for a fit's first LP, then one more per added batch
    FitPhase phase = FitPhase::merging;
    FitGoal goal = FitGoal::decide;
    std::size_t points = 0;  // the set's size
    Family family;
    std::size_t monomials = 0;     // the family's terms
    std::size_t lp_rows = 0;       // two per point in the active set, one per point a decide
                                   // fit added for its violated side alone
    std::size_t lp_columns = 0;    // independent terms kept, plus the error column
    std::uint64_t iterations = 0;  // simplex iterations, every attempt included
    double microseconds = 0.0;     // wall time of the solve (the only non-deterministic field)
    std::string attempt;           // the solver attempt that succeeded, empty on failure
    LpOutcome outcome = LpOutcome::failed;
};

// Receives every LP solve of the fits it is given to (FitContext::lp_sink).
class LpSolveSink {
  public:
    virtual ~LpSolveSink() = default;
    virtual void lp_solved(const LpSolveRecord& record) = 0;
};

struct FitContext {
    std::shared_ptr<LpBackend> backend;
    // Solve every LP on all points from scratch (the baseline) instead of on an active set.
    bool reference = false;
    FitCounters* counters = nullptr;
    LpSolveSink* lp_sink = nullptr;  // optional: told of every LP solve
    FitPhase phase = FitPhase::merging;
    // Polled before every fit, when set: one merge attempt on sets of thousands of points runs
    // hundreds of fits for many seconds, and a user who cancels must not wait for its end.
    // True makes the fit throw LearnCancelled.
    std::function<bool()> cancel_requested = nullptr;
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
    // cannot_explain on a subset: the subset's points whose error is at (within
    // kBindingTolerance of) its optimum, at most one more than the LP's coefficients, sorted.
    // They are where the family fails; a search starts its next decisions from them.
    std::vector<PointIndex> refusing_core;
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
