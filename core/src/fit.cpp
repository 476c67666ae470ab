// Chebyshev fits by constraint generation over GLPK linear programs.
#include <cocotte/fit.hpp>

#include <glpk.h>

#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <vector>

namespace cocotte {
namespace {

constexpr int kIterationLimit = 200000;
// The dual simplex stalls on some cold-started LPs of many terms (arm data, degree 8 in 3
// inputs: 110 000-230 000 iterations for 318 rows and 126 columns, 40 s) where it otherwise
// takes at most 9 iterations per row and column. Past this many it gives way to the next
// attempt: a count, not a time, so the attempt that answers is the same on any machine load.
constexpr int kStallIterationsPerRowOrColumn = 20;
constexpr int kStallIterationFloor = 2000;
constexpr int kSimplexTimeLimitMs = 20000;
// Exact arithmetic took 8-40 s on a 600-row LP here: a last resort with a short leash.
constexpr int kExactTimeLimitMs = 10000;
constexpr double kKktRelativeLimit = 1e-6;
// How far past a bound (relative, at least absolute 1e-9) the dual simplex's objective must be
// for solve_or_refuse() to stop there.
constexpr double kBoundSlack = 1e-9;
// Basis columns whose part independent of the others is below this share of the largest are
// left out of the LP. Such a column (near-collinear inputs, e.g. joints that move together, or
// values rounded to 6 digits) could only matter through coefficients 1e7 times the others,
// i.e. by fitting rounding noise, and it makes the simplex report nonsense such as
// "unbounded" for an LP whose objective is bounded by 0.
constexpr double kIndependenceThreshold = 1e-7;

// GLPK keeps one environment per thread, made by the thread's first glp_* call and never freed
// by itself: every learning thread (the studio's worker, a learn() on a std::thread) would leak
// it, about 5 KB. The first problem made on a thread therefore plants this thread_local, whose
// destructor frees the environment when the thread ends, after every problem on it is gone. The
// terminal is silenced here too because that setting belongs to the environment.
struct GlpEnvironmentOwner {
    GlpEnvironmentOwner() { glp_term_out(GLP_OFF); }
    ~GlpEnvironmentOwner() { glp_free_env(); }
    GlpEnvironmentOwner(const GlpEnvironmentOwner&) = delete;
    GlpEnvironmentOwner& operator=(const GlpEnvironmentOwner&) = delete;
};

// The last few problems a thread finished with, emptied for the next one of as many columns:
// making and freeing a problem (its rows, columns and basis factorization) costs more than the
// small LPs solved on most of them (arm-2016: 1 247 problems for 1 655 solves, a third of the
// instructions of their solves). An emptied problem keeps its columns with their bounds and
// objective, has no rows, no scaling and the standard basis: GLPK solves from it what it
// solves from a new problem given the same rows.
class GlpProblemPool {
  public:
    GlpProblemPool() = default;
    GlpProblemPool(const GlpProblemPool&) = delete;
    GlpProblemPool& operator=(const GlpProblemPool&) = delete;
    ~GlpProblemPool() {
        for (glp_prob* problem : kept_) glp_delete_prob(problem);
    }

    // A kept problem of `columns` columns (the latest kept), or null.
    glp_prob* take(int columns) {
        for (auto it = kept_.rbegin(); it != kept_.rend(); ++it) {
            if (glp_get_num_cols(*it) != columns) continue;
            glp_prob* problem = *it;
            kept_.erase(std::next(it).base());
            return problem;
        }
        return nullptr;
    }

    void give(glp_prob* problem) {
        // GLPK keeps the memory of a problem's deleted elements for its next ones: a problem
        // of many is freed instead. At 5 000 arm rows, keeping every problem raised the peak
        // memory from 39 to 51 MiB, and those of up to 20 000 elements to 43 MiB; this bound
        // keeps 39 MiB, and arm-2016's learning as few instructions as with no bound.
        if (glp_get_num_nz(problem) > kKeptElements) {
            glp_delete_prob(problem);
            return;
        }
        const int rows = glp_get_num_rows(problem);
        if (rows > 0) {
            std::vector<int> numbers(static_cast<std::size_t>(rows) + 1);
            std::iota(numbers.begin() + 1, numbers.end(), 1);
            glp_del_rows(problem, rows, numbers.data());
        }
        glp_unscale_prob(problem);
        glp_std_basis(problem);
        if (kept_.size() == kKept) {
            glp_delete_prob(kept_.front());
            kept_.erase(kept_.begin());
        }
        kept_.push_back(problem);
    }

  private:
    // A decision's fits and a set's stored fits alternate between a few term counts. Each kept
    // problem holds memory that the next ones would otherwise reuse: on arm-2016, four kept
    // took 1 % fewer instructions than two but 40 more page faults (513 against 473 a run; 416
    // on main) and, at 2 400 dev rows, 0.7 MiB more peak memory.
    static constexpr std::size_t kKept = 2;
    static constexpr int kKeptElements = 5000;
    std::vector<glp_prob*> kept_;  // the oldest first
};

// The thread's pool, made after (so destroyed before) the thread's environment.
GlpProblemPool& problem_pool() {
    thread_local GlpEnvironmentOwner environment;
    thread_local GlpProblemPool pool;
    return pool;
}

struct GlpProblemDeleter {
    void operator()(glp_prob* problem) const { problem_pool().give(problem); }
};
using GlpProblem = std::unique_ptr<glp_prob, GlpProblemDeleter>;

class GlpkChebyshevProblem final : public ChebyshevProblem {
  public:
    explicit GlpkChebyshevProblem(std::size_t coefficient_count)
        : problem_(problem_pool().take(static_cast<int>(coefficient_count) + 1)),
          coefficients_(static_cast<int>(coefficient_count)) {
        if (problem_) return;
        problem_.reset(glp_create_prob());
        glp_set_obj_dir(problem_.get(), GLP_MIN);
        glp_add_cols(problem_.get(), coefficients_ + 1);
        for (int j = 1; j <= coefficients_; ++j) glp_set_col_bnds(problem_.get(), j, GLP_FR, 0, 0);
        glp_set_col_bnds(problem_.get(), error_column(), GLP_LO, 0.0, 0.0);
        glp_set_obj_coef(problem_.get(), error_column(), 1.0);
    }

    void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                  const Eigen::VectorXd& weights) override {
        add_rows(basis, targets, weights,
                 std::vector<Side>(static_cast<std::size_t>(basis.rows()), Side::both));
    }

    void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                  const Eigen::VectorXd& weights, const std::vector<Side>& sides) override {
        const int count = static_cast<int>(basis.rows());
        int row_count = 0;
        for (int i = 0; i < count; ++i) row_count += sides[i] == Side::both ? 2 : 1;
        if (row_count == 0) return;
        int row = glp_add_rows(problem_.get(), row_count);
        std::vector<int> index(static_cast<std::size_t>(coefficients_) + 2);
        std::vector<double> value(static_cast<std::size_t>(coefficients_) + 2);
        for (int j = 1; j <= coefficients_ + 1; ++j) index[j] = j;
        const auto has = [](Side side, Side part) {
            return (static_cast<unsigned>(side) & static_cast<unsigned>(part)) != 0;
        };
        for (int i = 0; i < count; ++i) {
            for (int j = 0; j < coefficients_; ++j) value[j + 1] = basis(i, j);
            if (has(sides[i], Side::above)) {
                // B a - w s <= r
                value[coefficients_ + 1] = -weights[i];
                glp_set_mat_row(problem_.get(), row, coefficients_ + 1, index.data(), value.data());
                glp_set_row_bnds(problem_.get(), row++, GLP_UP, 0.0, targets[i]);
            }
            if (has(sides[i], Side::below)) {
                // B a + w s >= r
                value[coefficients_ + 1] = weights[i];
                glp_set_mat_row(problem_.get(), row, coefficients_ + 1, index.data(), value.data());
                glp_set_row_bnds(problem_.get(), row++, GLP_LO, targets[i], 0.0);
            }
        }
    }

    Solution solve() override { return solve_until(kNoBound); }

    Solution solve_or_refuse(double bound) override { return solve_until(bound); }

  private:
    static constexpr double kNoBound = std::numeric_limits<double>::infinity();

    // `bound` finite: the dual simplex may stop once its objective passes it (GLPK's obj_ul).
    Solution solve_until(double bound) {
        // Each attempt starts where the previous one gave up; the first that passes the KKT
        // check wins. GLPK's own scaling is only a retry: as a first choice it returned
        // "optimal" answers that violated constraints.
        struct Attempt {
            const char* name;
            int method;
            bool fresh_basis;
            bool scaled;
            bool stall_limited;  // gives way after kStallIterationsPerRowOrColumn
        };
        static constexpr Attempt kAttempts[] = {
            {"dual simplex", GLP_DUALP, false, false, true},
            {"dual simplex from a fresh basis", GLP_DUALP, true, false, true},
            {"primal simplex from a fresh basis", GLP_PRIMAL, true, false, false},
            {"dual simplex on GLPK-scaled rows", GLP_DUALP, true, true, false},
        };
        const int stall_limit =
            std::max(kStallIterationFloor,
                     kStallIterationsPerRowOrColumn *
                         (glp_get_num_rows(problem_.get()) + glp_get_num_cols(problem_.get())));
        // A problem never solved is in the standard basis already: the second attempt would
        // repeat the first step for step.
        const bool basis_is_fresh = !solved_before_;
        solved_before_ = true;
        // GLPK's iteration count adds up over the problem's life: the difference is this solve's.
        const int iterations_before = glp_get_it_cnt(problem_.get());
        const auto finished = [&](Solution solution, const char* attempt) {
            solution.iterations =
                static_cast<std::uint64_t>(glp_get_it_cnt(problem_.get()) - iterations_before);
            solution.attempt = attempt;
            return solution;
        };
        std::string failures;
        for (const Attempt& attempt : kAttempts) {
            if (attempt.fresh_basis && !attempt.scaled && attempt.method == GLP_DUALP &&
                basis_is_fresh) {
                continue;
            }
            bool stopped_above = false;
            const std::string failure = run_simplex(
                attempt.method, attempt.fresh_basis, attempt.scaled,
                attempt.stall_limited ? stall_limit : kIterationLimit, bound, stopped_above);
            if (failure.empty()) {
                // A profile tells a solve cut short at the bound from one to the optimum.
                if (stopped_above) return finished(solution_above(), "dual simplex to the bound");
                return finished(optimal_solution(), attempt.name);
            }
            failures += std::string(failures.empty() ? "" : "; ") + attempt.name + ": " + failure;
        }
        const std::string exact = run_exact();
        if (exact.empty()) return finished(optimal_solution(), "exact arithmetic");
        Solution solution;
        solution.failure = failures + "; exact arithmetic: " + exact;
        return finished(std::move(solution), "");
    }

    int error_column() const { return coefficients_ + 1; }

    Solution optimal_solution() const {
        Solution solution;
        solution.optimal = true;
        solution.objective = glp_get_obj_val(problem_.get());
        solution.coefficients.resize(coefficients_);
        for (int j = 0; j < coefficients_; ++j) {
            solution.coefficients[j] = glp_get_col_prim(problem_.get(), j + 1);
        }
        return solution;
    }

    // The dual simplex stopped on its objective limit: a dual feasible basis whose objective is
    // a lower bound of the optimum, checked to be above `bound`.
    Solution solution_above() const {
        Solution solution = optimal_solution();
        solution.optimal = false;
        solution.exceeds_bound = true;
        return solution;
    }

    // Empty on success, else why the answer cannot be trusted. Success is the optimum, or, with
    // a finite `bound` and the dual simplex, a proof that the optimum is above it
    // (`stopped_above`).
    std::string run_simplex(int method, bool fresh_basis, bool scaled, int iteration_limit,
                            double bound, bool& stopped_above) {
        if (scaled) {
            glp_scale_prob(problem_.get(), GLP_SF_GM | GLP_SF_EQ);
        } else {
            glp_unscale_prob(problem_.get());
        }
        if (fresh_basis) glp_std_basis(problem_.get());
        glp_smcp parameters;
        glp_init_smcp(&parameters);
        parameters.msg_lev = GLP_MSG_OFF;
        parameters.meth = method;
        parameters.presolve = GLP_OFF;
        parameters.it_lim = iteration_limit;
        parameters.tm_lim = kSimplexTimeLimitMs;
        // GLPK stops its dual simplex (phase 2, a dual feasible basis) once the objective
        // reaches obj_ul; the slack keeps "reached" strictly above the bound, far beyond the
        // rounding between that iterate's objective and the optimum's, so the optimum is above
        // the bound whenever it stops.
        const bool limited = std::isfinite(bound) && method == GLP_DUALP;
        if (limited) parameters.obj_ul = bound + kBoundSlack * std::max(1.0, std::abs(bound));
        const int code = glp_simplex(problem_.get(), &parameters);
        if (code == GLP_EOBJUL && limited) {
            if (glp_get_dual_stat(problem_.get()) != GLP_FEAS)
                return "objective limit without a dual feasible basis";
            if (!(glp_get_obj_val(problem_.get()) > bound))
                return "objective limit below the bound";
            const std::string dual = check_kkt(GLP_SOL, GLP_KKT_DE);
            if (!dual.empty()) return dual;
            stopped_above = true;
            return {};
        }
        if (code != 0) return "glp_simplex returned code " + std::to_string(code);
        const int status = glp_get_status(problem_.get());
        if (status != GLP_OPT) return "status " + status_name(status);
        return check_kkt(GLP_SOL);
    }

    static std::string status_name(int status) {
        switch (status) {
            case GLP_UNDEF:
                return "undefined";
            case GLP_FEAS:
                return "feasible, not optimal";
            case GLP_INFEAS:
                return "infeasible basis";
            case GLP_NOFEAS:
                return "no feasible solution";
            case GLP_UNBND:
                return "unbounded (numerical trouble: s >= 0 bounds it)";
            default:
                return std::to_string(status);
        }
    }

    std::string run_exact() {
        glp_smcp parameters;
        glp_init_smcp(&parameters);
        parameters.msg_lev = GLP_MSG_OFF;
        parameters.it_lim = kIterationLimit;
        parameters.tm_lim = kExactTimeLimitMs;
        const int code = glp_exact(problem_.get(), &parameters);
        if (code != 0) return "glp_exact returned code " + std::to_string(code);
        if (glp_get_status(problem_.get()) != GLP_OPT) return "not optimal";
        return {};
    }

    std::string check_kkt(int solution) {
        for (int condition : {GLP_KKT_PE, GLP_KKT_DE}) {
            std::string failure = check_kkt(solution, condition);
            if (!failure.empty()) return failure;
        }
        return {};
    }

    std::string check_kkt(int solution, int condition) {
        double absolute = 0, relative = 0;
        int absolute_index = 0, relative_index = 0;
        glp_check_kkt(problem_.get(), solution, condition, &absolute, &absolute_index, &relative,
                      &relative_index);
        if (relative > kKktRelativeLimit) {
            return std::string(condition == GLP_KKT_PE ? "primal" : "dual") + " KKT error " +
                   std::to_string(relative);
        }
        return {};
    }

    GlpProblem problem_;
    int coefficients_;
    bool solved_before_ = false;
};

class GlpkBackend final : public LpBackend {
  public:
    std::unique_ptr<ChebyshevProblem> create(std::size_t coefficient_count) override {
        return std::make_unique<GlpkChebyshevProblem>(coefficient_count);
    }
};

// The form's input map: each family dimension's box over the set, centred on [-1, 1].
Form prepare_form(const Dataset& data, const std::vector<PointIndex>& points, Family family) {
    Form form;
    if (family.is_constant()) family = Family{};
    form.family = family;
    for (int dim : family.inputs) {
        double low = std::numeric_limits<double>::infinity();
        double high = -low;
        for (PointIndex p : points) {
            low = std::min(low, data.inputs(p, dim));
            high = std::max(high, data.inputs(p, dim));
        }
        const double half = (high - low) / 2.0;
        form.center.push_back((high + low) / 2.0);
        form.half_range.push_back(half > 0.0 ? half : 1.0);
    }
    form.exponents = exponent_tuples(family.degree, family.inputs.size());
    return form;
}

// Positions of the initial active set: the seeds that belong to the set, plus m + 1 points
// spread over the set so that the first LP is already determined.
std::vector<std::size_t> initial_active(const std::vector<PointIndex>& points,
                                        const std::vector<PointIndex>& seed, std::size_t m) {
    std::vector<std::size_t> active;
    for (PointIndex p : seed) {
        auto it = std::lower_bound(points.begin(), points.end(), p);
        if (it != points.end() && *it == p)
            active.push_back(static_cast<std::size_t>(it - points.begin()));
    }
    const std::size_t n = points.size();
    const std::size_t spread = std::min(n, m + 1);
    for (std::size_t k = 0; k < spread; ++k) {
        active.push_back(spread == 1 ? 0 : k * (n - 1) / (spread - 1));
    }
    std::sort(active.begin(), active.end());
    active.erase(std::unique(active.begin(), active.end()), active.end());
    return active;
}

// The LP's columns: the terms of `basis` that are numerically independent (pivoted QR), and the
// values the LP sees for them.
struct LpColumns {
    std::vector<Eigen::Index>
        terms;               // kept terms, increasing (raw) or in pivot order (orthonormal)
    Eigen::MatrixXd values;  // one row per point, one column per LP coefficient
    // Orthonormal only: LP coefficients c give the kept terms' coefficients R^-1 c.
    Eigen::MatrixXd triangular;
    bool orthonormal = false;

    // The coefficient of every kept term, from the LP's solution.
    Eigen::VectorXd term_coefficients(const Eigen::VectorXd& solution) const {
        if (!orthonormal) return solution;
        return triangular.triangularView<Eigen::Upper>().solve(solution);
    }
};

// `orthonormal`: the LP works on an orthonormal basis of the kept terms' span (scaled to unit
// mean square) instead of the terms themselves. The same LP up to a change of variables, so the
// same optimum, but far better conditioned on many near-collinear terms: GLPK's dual simplex
// stalled for 9 700 iterations on a degree-8 fit in 3 of the arm's inputs on the raw terms.
// Its optimal vertex can differ where the optimum is not unique, so only fits whose answer is
// the decision (FitGoal::decide) use it; the coefficients a set stores come from the raw terms.
LpColumns lp_columns_of(const Eigen::MatrixXd& basis, bool orthonormal) {
    LpColumns lp;
    if (basis.cols() <= 1) {
        for (Eigen::Index j = 0; j < basis.cols(); ++j) lp.terms.push_back(j);
        lp.values = basis;
        return lp;
    }
    // The factorisation (a copy of the whole basis) is gone before the LP's values are made:
    // on 3 700 points and 165 terms both are megabytes.
    {
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(basis);
        qr.setThreshold(kIndependenceThreshold);
        const Eigen::Index rank = qr.rank();
        for (Eigen::Index k = 0; k < rank; ++k) {
            lp.terms.push_back(qr.colsPermutation().indices()[k]);
        }
        if (orthonormal) {
            lp.triangular = qr.matrixR().topLeftCorner(rank, rank).triangularView<Eigen::Upper>();
        }
    }
    if (!orthonormal) {
        std::sort(lp.terms.begin(), lp.terms.end());
        lp.values = basis(Eigen::all, lp.terms);
        return lp;
    }
    // basis(:, terms) = Q1 R11 with terms in pivot order; the LP's columns are sqrt(n) Q1,
    // computed as basis(:, terms) R11^-1 (a triangular solve: cheaper than forming Q from the
    // reflectors, and orthonormal to about cond(R11) * 1e-16, well under 1e-7 by the threshold).
    const double root_n = std::sqrt(static_cast<double>(basis.rows()));
    lp.orthonormal = true;
    lp.triangular /= root_n;
    lp.values = basis(Eigen::all, lp.terms);
    lp.triangular.triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(lp.values);
    return lp;
}

// The points within rounding of the worst error (the LP's own rows first, then by error), at
// most `limit` of them, in point order.
std::vector<PointIndex> binding_points(const std::vector<PointIndex>& points,
                                       const Eigen::VectorXd& errors, double worst,
                                       const std::vector<char>& in_lp, std::size_t limit) {
    std::vector<std::size_t> binding;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (errors[i] >= worst - kBindingTolerance) binding.push_back(i);
    }
    std::stable_sort(binding.begin(), binding.end(), [&](std::size_t a, std::size_t b) {
        if (in_lp[a] != in_lp[b]) return in_lp[a] > in_lp[b];
        return errors[a] > errors[b];
    });
    if (binding.size() > limit) binding.resize(limit);
    std::vector<PointIndex> out;
    for (std::size_t i : binding) out.push_back(points[i]);
    std::sort(out.begin(), out.end());
    return out;
}

// A subset whose optimum is above this refuses the family (explained.hpp's margin).
constexpr double kRefusalBound = 1.0 + kRejectMargin;

// A decide fit on a set at least this many times its probe's size asks the probe first (see
// fit_family): below it, the probe's LP would cost about what the whole set's factorisation
// saves.
constexpr std::size_t kProbeSetFactor = 4;

// The points of a refused subset at the edge of its objective, at most `limit` of them, sorted:
// the few that make the refusal. A solve stopped early (`stopped_at_bound`) leaves points beyond
// its objective too, which the optimum would bring down to it: the edge is then the points at
// the objective.
std::vector<PointIndex> refusing_core_of(const std::vector<PointIndex>& subset,
                                         const Eigen::VectorXd& errors, double objective,
                                         bool stopped_at_bound, std::size_t limit) {
    std::vector<std::pair<double, PointIndex>> edge;
    for (std::size_t k = 0; k < subset.size(); ++k) {
        const double error = errors[static_cast<Eigen::Index>(k)];
        if (error >= objective - kBindingTolerance &&
            !(stopped_at_bound && error > objective + kBindingTolerance))
            edge.emplace_back(-error, subset[k]);
    }
    std::sort(edge.begin(), edge.end());
    if (edge.size() > limit) edge.resize(limit);
    std::vector<PointIndex> core;
    for (const auto& point : edge) core.push_back(point.second);
    std::sort(core.begin(), core.end());
    return core;
}

}  // namespace

std::shared_ptr<LpBackend> make_glpk_backend() {
    return std::make_shared<GlpkBackend>();
}

FitResult fit_family(const Dataset& data, std::size_t output, const std::vector<PointIndex>& points,
                     const Family& family, const std::vector<PointIndex>& seed, FitGoal goal,
                     const FitContext& context) {
    if (context.cancel_requested && context.cancel_requested()) throw LearnCancelled();
    FitResult result;
    const std::uint64_t fit_number = context.counters ? ++context.counters->fits : 0;
    Form form = prepare_form(data, points, family);
    const std::size_t n = points.size();
    const std::size_t m = form.exponents.size();

    // Outputs centred and scaled to about [-1, 1]; precisions scaled alike, so the LP's
    // objective is still the max normalised error.
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    double widest_precision = 0.0;
    for (PointIndex p : points) {
        low = std::min(low, data.outputs(p, output));
        high = std::max(high, data.outputs(p, output));
        widest_precision = std::max(widest_precision, data.precisions(p, output));
    }
    const double offset = (high + low) / 2.0;
    double scale = (high - low) / 2.0;
    if (!(scale > 0.0)) scale = widest_precision;
    Eigen::VectorXd targets(n), weights(n);
    for (std::size_t i = 0; i < n; ++i) {
        targets[i] = (data.outputs(points[i], output) - offset) / scale;
        weights[i] = data.precisions(points[i], output) / scale;
    }
    // Told to the sink for every solve of this fit, with what the fit did next.
    std::size_t rounds = 0;
    const auto report = [&](LpSolveRecord& record, const ChebyshevProblem::Solution& solution,
                            std::size_t rows, std::size_t columns, LpOutcome outcome) {
        if (!context.lp_sink) return;
        record.fit = fit_number;
        record.round = ++rounds;
        record.phase = context.phase;
        record.goal = goal;
        record.points = n;
        record.family = form.family;
        record.monomials = m;
        record.lp_rows = rows;
        record.lp_columns = columns;
        record.iterations = solution.iterations;
        record.attempt = solution.attempt;
        record.outcome = outcome;
        context.lp_sink->lp_solved(record);
    };
    const auto timed_solve = [&](ChebyshevProblem& problem, LpSolveRecord& record) {
        record.sequence = context.counters ? ++context.counters->lp_solves : 0;
        const auto solve_start = std::chrono::steady_clock::now();
        // A subset that already fails decides "cannot"; the best fit goes on to the optimum.
        auto solution =
            goal != FitGoal::best ? problem.solve_or_refuse(kRefusalBound) : problem.solve();
        record.microseconds = std::chrono::duration<double, std::micro>(
                                  std::chrono::steady_clock::now() - solve_start)
                                  .count();
        return solution;
    };

    // The probe: a decide fit on a large set first solves the LP of a subset alone (the seeds
    // and spread points), on that subset's own independent terms. A refusal there proves the
    // family cannot explain the set without the set's pivoted QR, which on thousands of points
    // and a hundred terms costs more than the LP (issue 13: most refusals on the arm's large
    // unions come in the first round). The subset's terms span what the set's kept terms can do
    // on the subset, up to directions below kIndependenceThreshold there (fitting them takes
    // coefficients 1e7 times the others'), so its optimum is at most the set's LP optimum on
    // the subset: the probe refuses only what the whole fit would. Otherwise the probe is the
    // fit's first round: the points its answer misses most join the subset in the whole fit's
    // first LP, and when it misses none, its answer is the fit's.
    struct Probe {
        std::vector<std::size_t> positions;
        LpSolveRecord record;
        ChebyshevProblem::Solution solution;
        std::size_t columns = 0;  // its LP's, the error's included
        std::vector<Eigen::Index> terms;
        Eigen::VectorXd term_coefficients;  // on `terms`, when the solution is optimal
    };
    std::optional<Probe> probe;
    if (goal == FitGoal::decide && !context.reference && m > 1) {
        std::vector<std::size_t> positions = initial_active(points, seed, m);
        if (n >= kProbeSetFactor * positions.size()) {
            std::vector<PointIndex> subset;
            for (std::size_t k : positions) subset.push_back(points[k]);
            const LpColumns probe_columns =
                lp_columns_of(basis_matrix(form, data.inputs, subset), true);
            const auto count = static_cast<Eigen::Index>(subset.size());
            Eigen::VectorXd subset_targets(count), subset_weights(count);
            for (Eigen::Index k = 0; k < count; ++k) {
                subset_targets[k] = targets[static_cast<Eigen::Index>(positions[k])];
                subset_weights[k] = weights[static_cast<Eigen::Index>(positions[k])];
            }
            auto problem = context.backend->create(probe_columns.terms.size());
            problem->add_rows(probe_columns.values, subset_targets, subset_weights);
            LpSolveRecord record;
            const auto solution = timed_solve(*problem, record);
            const std::size_t columns = probe_columns.terms.size() + 1;
            if ((solution.optimal || solution.exceeds_bound) &&
                solution.objective > kRefusalBound) {
                report(record, solution, 2 * subset.size(), columns, LpOutcome::refused);
                const Eigen::VectorXd fitted = probe_columns.values * solution.coefficients;
                Eigen::VectorXd subset_errors(count);
                for (Eigen::Index k = 0; k < count; ++k) {
                    subset_errors[k] =
                        normalised_error(fitted[k], subset_targets[k], subset_weights[k]);
                }
                result.status = FitResult::Status::cannot_explain;
                result.max_error = solution.objective;
                result.refusing_core = refusing_core_of(subset, subset_errors, solution.objective,
                                                        solution.exceeds_bound, columns);
                result.active = std::move(subset);
                return result;
            }
            probe = Probe{std::move(positions), record,           solution, columns,
                          probe_columns.terms,  Eigen::VectorXd()};
            if (solution.optimal) {
                probe->term_coefficients = probe_columns.term_coefficients(solution.coefficients);
            }
        }
    }

    const Eigen::MatrixXd full_basis = basis_matrix(form, data.inputs, points);
    // A decide fit adds to its LP only the violated constraint of a point its last answer
    // misses (the fit above the target, or below it): the LP of part of a set's constraints is
    // a relaxation, so a refusal on it is a refusal, and a point whose other side is violated
    // later gets that row then. The LP then has one row per point instead of two, and the dual
    // simplex's basis, the size of the rows, half the size (issue 13: the big refusals' rounds).
    // The fits whose optimum a set stores keep both rows of every point, as they always had.
    using Side = ChebyshevProblem::Side;
    const bool one_sided = goal == FitGoal::decide && !context.reference;
    const auto violated_side = [](double fitted, double target) {
        return fitted > target ? Side::above : Side::below;
    };
    std::vector<Side> side_to_add(n, Side::both);
    std::vector<std::size_t> probe_missed;  // positions, the most missed first
    if (probe && probe->solution.optimal) {
        const Eigen::VectorXd fitted =
            full_basis(Eigen::all, probe->terms) * probe->term_coefficients;
        Eigen::VectorXd probe_errors(n);
        std::vector<char> in_probe(n, 0);
        for (std::size_t k : probe->positions) in_probe[k] = 1;
        std::vector<std::pair<double, std::size_t>> missed;
        for (std::size_t i = 0; i < n; ++i) {
            const auto row = static_cast<Eigen::Index>(i);
            probe_errors[row] = normalised_error(fitted[row], targets[row], weights[row]);
            if (!in_probe[i] && probe_errors[row] > 1.0 + kExplainTolerance) {
                missed.emplace_back(-probe_errors[row], i);
                if (one_sided) side_to_add[i] = violated_side(fitted[row], targets[row]);
            }
        }
        if (missed.empty()) {
            // Every other point is within the precision: the probe's answer is the whole
            // fit's (a bound above 1 on its subset, or a form that explains every point).
            const double worst = probe_errors.maxCoeff();
            const bool explained = explains(worst);
            report(probe->record, probe->solution, 2 * probe->positions.size(), probe->columns,
                   explained ? LpOutcome::explains : LpOutcome::cannot_explain);
            result.status =
                explained ? FitResult::Status::explains : FitResult::Status::cannot_explain;
            result.max_error = worst;
            if (explained) {
                form.coefficients.assign(m, 0.0);
                for (std::size_t k = 0; k < probe->terms.size(); ++k) {
                    form.coefficients[probe->terms[k]] = probe->term_coefficients[k] * scale;
                }
                form.coefficients[0] += offset;  // the first tuple is the constant term
                result.form = std::move(form);
            }
            result.active = binding_points(points, probe_errors, worst, in_probe, probe->columns);
            return result;
        }
        // The most missed first; ties by position keep the run deterministic.
        std::sort(missed.begin(), missed.end());
        for (const auto& point : missed) probe_missed.push_back(point.second);
    }
    // Not refused (or not solved: the whole fit answers then): the whole set's LP follows.
    if (probe) {
        report(probe->record, probe->solution, 2 * probe->positions.size(), probe->columns,
               LpOutcome::added_rows);
    }

    const LpColumns columns = lp_columns_of(full_basis, goal == FitGoal::decide);
    const Eigen::MatrixXd& basis = columns.values;
    const std::size_t lp_columns = columns.terms.size();

    auto problem = context.backend->create(lp_columns);
    std::vector<char> in_active(n, 0);
    std::vector<unsigned char> sides_in(n, 0);  // Side bits of the point's rows in the LP
    std::size_t lp_rows = 0;
    std::vector<std::size_t> pending;
    const std::size_t batch = std::max<std::size_t>(lp_columns + 1, 8);
    if (context.reference) {
        pending.resize(n);
        std::iota(pending.begin(), pending.end(), 0);
    } else if (!probe_missed.empty()) {
        // The probe's points and those it misses most, as a second round would add them.
        pending = probe->positions;
        if (probe_missed.size() > batch) probe_missed.resize(batch);
        pending.insert(pending.end(), probe_missed.begin(), probe_missed.end());
    } else {
        pending = initial_active(points, seed, lp_columns);
    }
    std::vector<std::size_t> active;
    Eigen::VectorXd errors(n);

    while (true) {
        Eigen::MatrixXd rows(static_cast<Eigen::Index>(pending.size()),
                             static_cast<Eigen::Index>(lp_columns));
        Eigen::VectorXd row_targets(pending.size()), row_weights(pending.size());
        std::vector<Side> row_sides(pending.size());
        for (std::size_t k = 0; k < pending.size(); ++k) {
            rows.row(k) = basis.row(pending[k]);
            row_targets[k] = targets[pending[k]];
            row_weights[k] = weights[pending[k]];
            row_sides[k] = side_to_add[pending[k]];
            sides_in[pending[k]] |= static_cast<unsigned char>(row_sides[k]);
            lp_rows += row_sides[k] == Side::both ? 2 : 1;
            if (!in_active[pending[k]]) {
                in_active[pending[k]] = 1;
                active.push_back(pending[k]);
            }
        }
        if (one_sided) {
            problem->add_rows(rows, row_targets, row_weights, row_sides);
        } else {
            problem->add_rows(rows, row_targets, row_weights);
        }
        LpSolveRecord record;
        const auto solution = timed_solve(*problem, record);
        const bool stop_at_refusal = goal != FitGoal::best;
        const auto report_round = [&](LpOutcome outcome) {
            report(record, solution, lp_rows, lp_columns + 1, outcome);
        };
        if (!solution.optimal && !solution.exceeds_bound) {
            report_round(LpOutcome::failed);
            if (context.counters) ++context.counters->failures;
            result.status = FitResult::Status::failed;
            result.failure = solution.failure;
            return result;
        }
        // The optimum on the subset, or a lower bound of it above kRefusalBound.
        const double subset_optimum = solution.objective;
        if (subset_optimum > kRefusalBound && stop_at_refusal) {
            report_round(LpOutcome::refused);
            result.status = FitResult::Status::cannot_explain;
            result.max_error = subset_optimum;
            for (std::size_t k : active) result.active.push_back(points[k]);
            std::sort(result.active.begin(), result.active.end());
            std::vector<PointIndex> subset;
            Eigen::VectorXd subset_errors(static_cast<Eigen::Index>(active.size()));
            for (std::size_t k : active) {
                subset_errors[static_cast<Eigen::Index>(subset.size())] = normalised_error(
                    basis.row(k).dot(solution.coefficients), targets[k], weights[k]);
                subset.push_back(points[k]);
            }
            result.refusing_core = refusing_core_of(subset, subset_errors, subset_optimum,
                                                    solution.exceeds_bound, lp_columns + 1);
            return result;
        }
        const Eigen::VectorXd fitted = basis * solution.coefficients;
        for (std::size_t i = 0; i < n; ++i) {
            errors[i] = normalised_error(fitted[i], targets[i], weights[i]);
        }
        const double worst = errors.maxCoeff();
        const bool explained = explains(worst);
        // Seeking the optimum, points beyond the subset's optimum join the LP, not only the
        // unexplained ones; with the same tolerance, so a point on the edge never joins.
        const double threshold =
            (goal == FitGoal::decide ? 1.0 : subset_optimum) + kExplainTolerance;
        pending.clear();
        if (!(goal == FitGoal::decide && explained)) {
            for (std::size_t i = 0; i < n; ++i) {
                if (errors[i] <= threshold) continue;
                const Side side = one_sided ? violated_side(fitted[i], targets[i]) : Side::both;
                if ((sides_in[i] & static_cast<unsigned char>(side)) != 0) continue;
                side_to_add[i] = side;
                pending.push_back(i);
            }
        }
        if (pending.empty()) {
            report_round(explained ? LpOutcome::explains : LpOutcome::cannot_explain);
            result.status =
                explained ? FitResult::Status::explains : FitResult::Status::cannot_explain;
            result.max_error = worst;
            if (explained || goal == FitGoal::best) {
                form.coefficients.assign(m, 0.0);
                const Eigen::VectorXd terms = columns.term_coefficients(solution.coefficients);
                for (std::size_t k = 0; k < lp_columns; ++k) {
                    form.coefficients[columns.terms[k]] = terms[k] * scale;
                }
                form.coefficients[0] += offset;  // the first tuple is the constant term
                result.form = std::move(form);
            }
            result.active = binding_points(points, errors, worst, in_active, lp_columns + 1);
            return result;
        }
        report_round(LpOutcome::added_rows);
        // The most violated points first; ties by position keep the run deterministic.
        std::stable_sort(pending.begin(), pending.end(),
                         [&](std::size_t a, std::size_t b) { return errors[a] > errors[b]; });
        if (pending.size() > batch) pending.resize(batch);
    }
}

}  // namespace cocotte
