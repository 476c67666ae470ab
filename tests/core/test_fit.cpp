// Tests of the weighted Chebyshev fit: decisions, optima, reference vs active set, faults.
#include <cocotte/fit.hpp>

#include <gtest/gtest.h>

#include "../support/datasets.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace cocotte {
namespace {

// One input "x", one output "y" in one group, one precision per point.
Dataset one_input(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<double>& precision) {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    const auto n = static_cast<Eigen::Index>(x.size());
    data.inputs.resize(n, 1);
    data.outputs.resize(n, 1);
    data.precisions.resize(n, 1);
    for (Eigen::Index i = 0; i < n; ++i) {
        data.inputs(i, 0) = x[i];
        data.outputs(i, 0) = y[i];
        data.precisions(i, 0) = precision[i];
    }
    data.validate();
    return data;
}

std::vector<PointIndex> all_points(const Dataset& data) {
    std::vector<PointIndex> points(data.size());
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = static_cast<PointIndex>(i);
    return points;
}

FitContext glpk_context(FitCounters* counters = nullptr, bool reference = false) {
    return FitContext{make_glpk_backend(), reference, counters};
}

// The max normalised error of `form` over `points`, recomputed here.
double max_error_of(const Form& form, const Dataset& data, std::size_t output,
                    const std::vector<PointIndex>& points) {
    double worst = 0.0;
    for (PointIndex p : points) {
        worst =
            std::max(worst, normalised_error(form.evaluate(data.input_row(p).data()),
                                             data.outputs(p, output), data.precisions(p, output)));
    }
    return worst;
}

void expect_subset(const std::vector<PointIndex>& active, const std::vector<PointIndex>& points) {
    EXPECT_FALSE(active.empty());
    EXPECT_TRUE(std::is_sorted(active.begin(), active.end()));
    for (PointIndex p : active) {
        EXPECT_TRUE(std::binary_search(points.begin(), points.end(), p)) << "point " << p;
    }
}

// y = 2 - x + 0.5 x^2 + 1.5 x^3 on [-1, 2] with noise below half the precision.
Dataset noisy_cubic() {
    std::mt19937 random(2016);
    std::uniform_real_distribution<double> noise(-0.025, 0.025);
    std::vector<double> x, y, precision;
    for (int i = 0; i < 30; ++i) {
        const double v = -1.0 + 3.0 * i / 29.0;
        x.push_back(v);
        y.push_back(2.0 - v + 0.5 * v * v + 1.5 * v * v * v + noise(random));
        precision.push_back(0.05);
    }
    return one_input(x, y, precision);
}

TEST(FitFamilyTest, CubicIsExplainedByDegreeThreeOnly) {
    const Dataset data = noisy_cubic();
    const auto points = all_points(data);
    for (FitGoal goal : {FitGoal::decide, FitGoal::optimum}) {
        const FitContext context = glpk_context();
        for (int degree = 1; degree <= 2; ++degree) {
            const FitResult fit =
                fit_family(data, 0, points, Family{degree, {0}}, {}, goal, context);
            EXPECT_EQ(fit.status, FitResult::Status::cannot_explain) << "degree " << degree;
            EXPECT_GT(fit.max_error, 1.0) << "degree " << degree;
            expect_subset(fit.active, points);
        }
        const FitResult cubic = fit_family(data, 0, points, Family{3, {0}}, {}, goal, context);
        ASSERT_EQ(cubic.status, FitResult::Status::explains);
        EXPECT_LE(cubic.max_error, 1.0 + kExplainTolerance);
        EXPECT_EQ(cubic.form.family, (Family{3, {0}}));
        EXPECT_EQ(cubic.form.coefficients.size(), 4u);
        EXPECT_NEAR(max_error_of(cubic.form, data, 0, points), cubic.max_error, 1e-9);
        EXPECT_LE(max_error_of(cubic.form, data, 0, points), 1.0 + kExplainTolerance);
    }
    // The noise is below half the precision, so the optimum is below 0.5.
    const FitResult optimum =
        fit_family(data, 0, points, Family{3, {0}}, {}, FitGoal::optimum, glpk_context());
    EXPECT_LT(optimum.max_error, 0.5);
    // Degree 4 contains degree 3: it explains too, at least as well.
    const FitResult quartic =
        fit_family(data, 0, points, Family{4, {0}}, {}, FitGoal::optimum, glpk_context());
    ASSERT_EQ(quartic.status, FitResult::Status::explains);
    EXPECT_LE(quartic.max_error, optimum.max_error + 1e-9);
}

TEST(FitFamilyTest, ConstantOnTwoValuesHasErrorOneHalf) {
    const Dataset data = one_input({0.0, 1.0}, {0.0, 1.0}, {1.0, 1.0});
    const FitResult fit =
        fit_family(data, 0, {0, 1}, Family{}, {}, FitGoal::optimum, glpk_context());
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_NEAR(fit.max_error, 0.5, 1e-9);
    EXPECT_TRUE(fit.form.family.is_constant());
    const double x[] = {123.0};
    EXPECT_NEAR(fit.form.evaluate(x), 0.5, 1e-9);
    EXPECT_EQ(fit.active, (std::vector<PointIndex>{0, 1}));  // both points bind
}

TEST(FitFamilyTest, ConstantWithTightPrecisionCannotExplain) {
    // Precision 0.25: the best constant is 0.5 away from both values, error 2.
    const Dataset data = one_input({0.0, 1.0}, {0.0, 1.0}, {0.25, 0.25});
    const FitResult fit =
        fit_family(data, 0, {0, 1}, Family{}, {}, FitGoal::optimum, glpk_context());
    EXPECT_EQ(fit.status, FitResult::Status::cannot_explain);
    EXPECT_NEAR(fit.max_error, 2.0, 1e-9);
}

TEST(FitFamilyTest, PrecisionsWeightTheErrors) {
    // min max(|c| / 1, |1 - c| / 3): c = 0.25, error 0.25.
    const Dataset data = one_input({0.0, 1.0}, {0.0, 1.0}, {1.0, 3.0});
    const FitResult fit =
        fit_family(data, 0, {0, 1}, Family{}, {}, FitGoal::optimum, glpk_context());
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_NEAR(fit.max_error, 0.25, 1e-9);
    const double x[] = {0.0};
    EXPECT_NEAR(fit.form.evaluate(x), 0.25, 1e-9);
}

TEST(FitFamilyTest, LineThroughThreePointsEquioscillates) {
    // Points (0, 0), (1, 0), (2, 1): the minimax line is -0.25 + 0.5 x, error 0.25 at all three.
    const Dataset data = one_input({0.0, 1.0, 2.0}, {0.0, 0.0, 1.0}, {1.0, 1.0, 1.0});
    const FitResult fit =
        fit_family(data, 0, {0, 1, 2}, Family{1, {0}}, {}, FitGoal::optimum, glpk_context());
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_NEAR(fit.max_error, 0.25, 1e-9);
    for (double x : {0.0, 1.0, 2.0, 4.0, -3.0}) {
        const double input[] = {x};
        EXPECT_NEAR(fit.form.evaluate(input), -0.25 + 0.5 * x, 1e-9) << x;
    }
    EXPECT_EQ(fit.active, (std::vector<PointIndex>{0, 1, 2}));
    // With precision 0.2 the same line misses by 1.25 precisions: no line explains the points.
    const Dataset tight = one_input({0.0, 1.0, 2.0}, {0.0, 0.0, 1.0}, {0.2, 0.2, 0.2});
    const FitResult refused =
        fit_family(tight, 0, {0, 1, 2}, Family{1, {0}}, {}, FitGoal::decide, glpk_context());
    EXPECT_EQ(refused.status, FitResult::Status::cannot_explain);
    EXPECT_NEAR(refused.max_error, 1.25, 1e-9);
}

TEST(FitFamilyTest, FitsOnlyTheGivenPoints) {
    // Points 0..9 on y = x, points 10..19 far off: a line explains the first half alone.
    std::vector<double> x, y, precision;
    for (int i = 0; i < 20; ++i) {
        x.push_back(i);
        y.push_back(i < 10 ? i : 100.0 + i * i);
        precision.push_back(0.01);
    }
    const Dataset data = one_input(x, y, precision);
    std::vector<PointIndex> first_half;
    for (PointIndex p = 0; p < 10; ++p) first_half.push_back(p);
    for (FitGoal goal : {FitGoal::decide, FitGoal::optimum}) {
        const FitResult fit =
            fit_family(data, 0, first_half, Family{1, {0}}, {}, goal, glpk_context());
        ASSERT_EQ(fit.status, FitResult::Status::explains);
        const double at[] = {15.0};
        EXPECT_NEAR(fit.form.evaluate(at), 15.0, 1e-6);
    }
    EXPECT_EQ(
        fit_family(data, 0, all_points(data), Family{1, {0}}, {}, FitGoal::decide, glpk_context())
            .status,
        FitResult::Status::cannot_explain);
}

TEST(FitFamilyTest, ActiveSetIsANonEmptySubsetOfThePoints) {
    const Dataset data = noisy_cubic();
    std::vector<PointIndex> points;
    for (PointIndex p = 1; p < data.size(); p += 2) points.push_back(p);
    // Seeds outside the set must be ignored.
    const std::vector<PointIndex> seed = {0, 2, 3, 29};
    for (FitGoal goal : {FitGoal::decide, FitGoal::optimum}) {
        for (int degree = 0; degree <= 4; ++degree) {
            const FitResult fit =
                fit_family(data, 0, points, Family{degree, {0}}, seed, goal, glpk_context());
            ASSERT_NE(fit.status, FitResult::Status::failed) << fit.failure;
            expect_subset(fit.active, points);
            if (goal == FitGoal::optimum && fit.status == FitResult::Status::explains) {
                // A Chebyshev fit with m coefficients is determined by at most m + 1 points.
                EXPECT_LE(fit.active.size(), static_cast<std::size_t>(degree) + 2);
                EXPECT_GE(fit.active.size(), 1u);
            }
        }
    }
}

TEST(FitFamilyTest, DecideReportsTheBindingPointsEvenOutsideTheLp) {
    // Constant family: the first LP holds the two end points (both 0), which already decide
    // "explains"; the worst point is the middle one (0.9), which the LP never saw.
    const Dataset data = one_input({0.0, 1.0, 2.0}, {0.0, 0.9, 0.0}, {1.0, 1.0, 1.0});
    const FitResult fit =
        fit_family(data, 0, {0, 1, 2}, Family{}, {}, FitGoal::decide, glpk_context());
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_NEAR(fit.max_error, 0.9, 1e-9);
    ASSERT_FALSE(fit.active.empty());
    expect_subset(fit.active, {0, 1, 2});
}

TEST(FitFamilyTest, SeedsDoNotChangeTheOptimum) {
    const Dataset data = noisy_cubic();
    const auto points = all_points(data);
    const FitResult plain =
        fit_family(data, 0, points, Family{3, {0}}, {}, FitGoal::optimum, glpk_context());
    const FitResult seeded = fit_family(data, 0, points, Family{3, {0}}, {5, 11, 17, 23, 29},
                                        FitGoal::optimum, glpk_context());
    ASSERT_EQ(plain.status, FitResult::Status::explains);
    ASSERT_EQ(seeded.status, FitResult::Status::explains);
    EXPECT_NEAR(plain.max_error, seeded.max_error, 1e-9);
}

// Random polynomial data in two inputs: y = p(x0, x1) + noise, with a random noise level.
Dataset random_dataset(std::mt19937& random) {
    std::uniform_int_distribution<int> count(15, 60);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> level(0.1, 1.2);
    const int n = count(random);
    double c[6];
    for (double& value : c) value = 3.0 * unit(random);
    const double noise = level(random);
    Dataset data;
    data.input_names = {"a", "b"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(n, 2);
    data.outputs.resize(n, 1);
    data.precisions.resize(n, 1);
    for (int i = 0; i < n; ++i) {
        const double a = 5.0 * unit(random) + 2.0;
        const double b = 0.1 * unit(random);
        data.inputs(i, 0) = a;
        data.inputs(i, 1) = b;
        data.outputs(i, 0) = c[0] + c[1] * a + c[2] * b + c[3] * a * a + c[4] * a * b +
                             c[5] * b * b * 100.0 + noise * 0.1 * unit(random);
        data.precisions(i, 0) = 0.1 * (1.0 + std::abs(unit(random)));
    }
    return data;
}

TEST(FitFamilyTest, ReferenceAndActiveSetAgree) {
    std::mt19937 random(20160919);
    const std::vector<Family> families = {Family{},          Family{1, {0}},    Family{2, {0}},
                                          Family{1, {0, 1}}, Family{2, {0, 1}}, Family{3, {0, 1}},
                                          Family{3, {1}}};
    int explained = 0, refused = 0;
    for (int trial = 0; trial < 12; ++trial) {
        const Dataset data = random_dataset(random);
        const auto points = all_points(data);
        for (const Family& family : families) {
            for (FitGoal goal : {FitGoal::decide, FitGoal::optimum}) {
                FitCounters active_counters, reference_counters;
                const FitResult active = fit_family(data, 0, points, family, {}, goal,
                                                    glpk_context(&active_counters, false));
                const FitResult reference = fit_family(data, 0, points, family, {}, goal,
                                                       glpk_context(&reference_counters, true));
                ASSERT_NE(active.status, FitResult::Status::failed) << active.failure;
                ASSERT_NE(reference.status, FitResult::Status::failed) << reference.failure;
                EXPECT_EQ(active.status, reference.status)
                    << "trial " << trial << ", " << family.describe(data.input_names);
                // The reference solves one LP on all points.
                EXPECT_EQ(reference_counters.lp_solves.load(), 1u);
                EXPECT_GE(active_counters.lp_solves.load(), 1u);
                if (goal == FitGoal::optimum && active.status == FitResult::Status::explains &&
                    reference.status == FitResult::Status::explains) {
                    EXPECT_NEAR(active.max_error, reference.max_error, 1e-9)
                        << "trial " << trial << ", " << family.describe(data.input_names);
                }
                if (goal == FitGoal::optimum) {
                    (reference.status == FitResult::Status::explains ? explained : refused)++;
                }
            }
        }
    }
    // The datasets must exercise both answers.
    EXPECT_GT(explained, 10) << refused;
    EXPECT_GT(refused, 10);
}

TEST(FitFamilyTest, CountersCountFitsAndSolves) {
    const Dataset data = noisy_cubic();
    FitCounters counters;
    const FitContext context = glpk_context(&counters);
    fit_family(data, 0, all_points(data), Family{3, {0}}, {}, FitGoal::optimum, context);
    fit_family(data, 0, all_points(data), Family{1, {0}}, {}, FitGoal::decide, context);
    EXPECT_EQ(counters.fits.load(), 2u);
    EXPECT_GE(counters.lp_solves.load(), 2u);
    EXPECT_EQ(counters.failures.load(), 0u);
}

// Three inputs, the second and third within 1e-4 of the first (joints that move together),
// and y a smooth function of the first with noise: high-degree families on them have many
// near-collinear terms, the case decide fits solve on an orthonormal basis.
Dataset near_collinear_inputs(int n) {
    std::mt19937 random(13);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Dataset data;
    data.input_names = {"a", "b", "c"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(n, 3);
    data.outputs.resize(n, 1);
    data.precisions.resize(n, 1);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double a = unit(random);
        data.inputs(i, 0) = a;
        data.inputs(i, 1) = a + 1e-4 * unit(random);
        data.inputs(i, 2) = a * a + 1e-4 * unit(random);
        data.outputs(i, 0) = std::sin(3.0 * a) + 0.02 * unit(random);
        data.precisions(i, 0) = 0.01;
    }
    data.validate();
    return data;
}

TEST(FitFamilyTest, DecideOnNearCollinearTermsAgreesWithTheOptimum) {
    const Dataset data = near_collinear_inputs(400);
    const auto points = all_points(data);
    for (int degree = 1; degree <= 8; ++degree) {
        const Family family{degree, {0, 1, 2}};
        const FitContext context = glpk_context();
        const FitResult decided = fit_family(data, 0, points, family, {}, FitGoal::decide, context);
        const FitResult optimum =
            fit_family(data, 0, points, family, {}, FitGoal::optimum, context);
        ASSERT_NE(decided.status, FitResult::Status::failed) << decided.failure;
        ASSERT_NE(optimum.status, FitResult::Status::failed) << optimum.failure;
        EXPECT_EQ(decided.status, optimum.status) << "degree " << degree;
        if (decided.status == FitResult::Status::explains) {
            // The orthonormal LP's coefficients, mapped back to the terms, explain every point.
            EXPECT_TRUE(explains(max_error_of(decided.form, data, 0, points)))
                << "degree " << degree;
        } else {
            // A lower bound on the optimum over all points, as the contract says (the optimum
            // fit's own refusal is a bound from another subset: either can be the larger).
            const FitResult best = fit_family(data, 0, points, family, {}, FitGoal::best, context);
            ASSERT_NE(best.status, FitResult::Status::failed) << best.failure;
            EXPECT_LE(decided.max_error, best.max_error + 1e-6) << "degree " << degree;
        }
    }
}

TEST(FitFamilyTest, RefusingCoreRefusesOnItsOwn) {
    const Dataset data = near_collinear_inputs(400);
    const auto points = all_points(data);
    const FitContext context = glpk_context();
    int refusals = 0;
    for (int degree = 1; degree <= 4; ++degree) {
        const Family family{degree, {0}};
        const FitResult decided = fit_family(data, 0, points, family, {}, FitGoal::decide, context);
        if (decided.status != FitResult::Status::cannot_explain ||
            decided.max_error <= 1.0 + kRejectMargin) {
            continue;
        }
        ++refusals;
        ASSERT_FALSE(decided.refusing_core.empty());
        EXPECT_LE(decided.refusing_core.size(),
                  exponent_tuples(family.degree, family.inputs.size()).size() + 1);
        expect_subset(decided.refusing_core, decided.active);
        // Its points alone bind the subset's optimum: the family fails on them already.
        const FitResult core =
            fit_family(data, 0, decided.refusing_core, family, {}, FitGoal::best, context);
        EXPECT_GT(core.max_error, 1.0 + kRejectMargin) << "degree " << degree;
        EXPECT_NEAR(core.max_error, decided.max_error, 1e-6) << "degree " << degree;
    }
    EXPECT_GT(refusals, 0);
}

// Keeps every LP solve a fit reports.
// Counts the rows the fits give GLPK, by how many sides of their point they bound.
class SideCountingBackend final : public LpBackend {
  public:
    std::unique_ptr<ChebyshevProblem> create(std::size_t coefficient_count) override {
        return std::make_unique<Problem>(*this, glpk_->create(coefficient_count));
    }
    std::size_t two_sided = 0;
    std::size_t one_sided = 0;

  private:
    class Problem final : public ChebyshevProblem {
      public:
        Problem(SideCountingBackend& owner, std::unique_ptr<ChebyshevProblem> inner)
            : owner_(owner), inner_(std::move(inner)) {}
        void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                      const Eigen::VectorXd& weights) override {
            owner_.two_sided += static_cast<std::size_t>(basis.rows());
            inner_->add_rows(basis, targets, weights);
        }
        void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                      const Eigen::VectorXd& weights, const std::vector<Side>& sides) override {
            for (Side side : sides) ++(side == Side::both ? owner_.two_sided : owner_.one_sided);
            inner_->add_rows(basis, targets, weights, sides);
        }
        Solution solve() override { return inner_->solve(); }
        Solution solve_or_refuse(double bound) override { return inner_->solve_or_refuse(bound); }

      private:
        SideCountingBackend& owner_;
        std::unique_ptr<ChebyshevProblem> inner_;
    };
    std::shared_ptr<LpBackend> glpk_ = make_glpk_backend();
};

// A decide fit's later rounds add a missed point's violated side alone; its answer is the
// reference's (both sides of every point), and a refusal's subset refuses with both sides of
// its points. Fits whose optimum a set stores add both sides of every point, as before.
TEST(FitFamilyTest, DecideAddsOnlyTheViolatedSideOfAMissedPoint) {
    std::mt19937 random(20261222);
    const std::vector<Family> families = {Family{1, {0}}, Family{2, {0}}, Family{1, {0, 1}},
                                          Family{2, {0, 1}}, Family{3, {0, 1}}};
    std::size_t one_sided_rows = 0;
    int refusals = 0, explained = 0;
    for (int trial = 0; trial < 12; ++trial) {
        const Dataset data = random_dataset(random);
        const auto points = all_points(data);
        for (const Family& family : families) {
            const std::string name =
                "trial " + std::to_string(trial) + ", " + family.describe(data.input_names);
            auto counting = std::make_shared<SideCountingBackend>();
            const FitContext context{counting, false, nullptr};
            const FitResult decided =
                fit_family(data, 0, points, family, {}, FitGoal::decide, context);
            const FitResult reference = fit_family(data, 0, points, family, {}, FitGoal::decide,
                                                   glpk_context(nullptr, true));
            ASSERT_NE(decided.status, FitResult::Status::failed) << decided.failure;
            EXPECT_EQ(decided.status, reference.status) << name;
            one_sided_rows += counting->one_sided;
            if (decided.status == FitResult::Status::explains) {
                ++explained;
                EXPECT_TRUE(explains(max_error_of(decided.form, data, 0, points))) << name;
            } else if (decided.max_error > 1.0 + kRejectMargin) {
                ++refusals;
                const FitResult subset = fit_family(data, 0, decided.active, family, {},
                                                    FitGoal::best, glpk_context(nullptr, true));
                EXPECT_GT(subset.max_error, 1.0 + kRejectMargin) << name;
                EXPECT_GE(subset.max_error, decided.max_error * (1.0 - 1e-6)) << name;
            }
            const std::size_t before = counting->one_sided;
            fit_family(data, 0, points, family, {}, FitGoal::optimum, context);
            fit_family(data, 0, points, family, {}, FitGoal::best, context);
            EXPECT_EQ(counting->one_sided, before) << name << ": optimum and best fits";
        }
    }
    EXPECT_GT(one_sided_rows, 0u);
    EXPECT_GT(refusals, 5);
    EXPECT_GT(explained, 5);
}

class RecordingSink final : public LpSolveSink {
  public:
    void lp_solved(const LpSolveRecord& record) override { records.push_back(record); }
    std::vector<LpSolveRecord> records;
};

// A decide fit on a set many times its first LP's size asks a probe first, the LP of the seeds
// and the spread points alone: a refusal there is the whole fit's answer after one solve, on a
// subset that refuses the family on its own; a probe whose answer misses no other point is the
// fit's answer; otherwise the whole fit's first LP has the probe's points and those it missed.
// Every way, the answer is the reference fit's, which solves on all points without a probe.
TEST(FitProbeTest, ProbeAnswersOnlyAsTheWholeFitWould) {
    std::map<LpOutcome, int> first_outcomes;
    const auto check = [&](const Dataset& data, const Family& family) {
        const auto points = all_points(data);
        const std::string name = family.describe(data.input_names);
        RecordingSink sink;
        FitContext context = glpk_context();
        context.lp_sink = &sink;
        const FitResult decided = fit_family(data, 0, points, family, {}, FitGoal::decide, context);
        const FitResult reference =
            fit_family(data, 0, points, family, {}, FitGoal::decide, glpk_context(nullptr, true));
        ASSERT_NE(decided.status, FitResult::Status::failed) << decided.failure;
        ASSERT_NE(reference.status, FitResult::Status::failed) << reference.failure;
        EXPECT_EQ(decided.status, reference.status) << name;
        ASSERT_FALSE(sink.records.empty());
        const LpSolveRecord& first = sink.records.front();
        const std::size_t probe_size =
            exponent_tuples(family.degree, family.inputs.size()).size() + 1;
        EXPECT_EQ(first.lp_rows, 2 * probe_size) << name;
        ++first_outcomes[first.outcome];
        switch (first.outcome) {
            case LpOutcome::refused: {
                EXPECT_EQ(sink.records.size(), 1u) << name;
                EXPECT_EQ(decided.active.size(), probe_size) << name;
                expect_subset(decided.refusing_core, decided.active);
                // The probe's subset refuses the family on its own, as the bound says.
                const FitResult subset =
                    fit_family(data, 0, decided.active, family, {}, FitGoal::best, glpk_context());
                EXPECT_GT(subset.max_error, 1.0 + kRejectMargin) << name;
                EXPECT_GE(subset.max_error, decided.max_error * (1.0 - 1e-6)) << name;
                break;
            }
            case LpOutcome::explains:
                EXPECT_EQ(sink.records.size(), 1u) << name;
                EXPECT_TRUE(explains(max_error_of(decided.form, data, 0, points))) << name;
                EXPECT_NEAR(max_error_of(decided.form, data, 0, points), decided.max_error, 1e-9);
                break;
            case LpOutcome::added_rows:
                // The whole fit's first LP: the probe's points and those its answer missed.
                ASSERT_GE(sink.records.size(), 2u) << name;
                EXPECT_GT(sink.records[1].lp_rows, first.lp_rows) << name;
                break;
            default:
                ADD_FAILURE() << name << ": outcome " << static_cast<int>(first.outcome);
        }
    };
    const Dataset near_collinear = near_collinear_inputs(2000);
    for (const Family& family :
         {Family{1, {0}}, Family{3, {0}}, Family{5, {0}}, Family{9, {0}}, Family{12, {0}},
          Family{2, {0, 1}}, Family{4, {0, 1}}, Family{3, {0, 1, 2}}}) {
        check(near_collinear, family);
    }
    // An exact cubic: the probe's few points already pin it down.
    std::vector<double> x, y, precision;
    for (int i = 0; i < 400; ++i) {
        const double v = -1.0 + 2.0 * i / 399.0;
        x.push_back(v);
        y.push_back(0.3 - v + 2.0 * v * v * v);
        precision.push_back(0.01);
    }
    const Dataset cubic = one_input(x, y, precision);
    for (const Family& family : {Family{3, {0}}, Family{5, {0}}, Family{2, {0}}}) {
        check(cubic, family);
    }
    EXPECT_GT(first_outcomes[LpOutcome::refused], 0);
    EXPECT_GT(first_outcomes[LpOutcome::explains], 0);
    EXPECT_GT(first_outcomes[LpOutcome::added_rows], 0);
}

// ---- Fault injection ----

class FailingProblem final : public ChebyshevProblem {
  public:
    explicit FailingProblem(std::string message) : message_(std::move(message)) {}
    void add_rows(const Eigen::MatrixXd&, const Eigen::VectorXd&, const Eigen::VectorXd&) override {
    }
    Solution solve() override {
        Solution solution;
        solution.optimal = false;
        solution.failure = message_;
        return solution;
    }

  private:
    std::string message_;
};

class FailingBackend final : public LpBackend {
  public:
    std::unique_ptr<ChebyshevProblem> create(std::size_t) override {
        ++created;
        return std::make_unique<FailingProblem>("injected: solver gave up");
    }
    int created = 0;
};

// Delegates to GLPK, but the first `failures` solves (over all problems) fail.
class FlakyBackend final : public LpBackend {
  public:
    explicit FlakyBackend(int failures) : remaining_(failures), glpk_(make_glpk_backend()) {}

    std::unique_ptr<ChebyshevProblem> create(std::size_t coefficient_count) override {
        return std::make_unique<Problem>(*this, glpk_->create(coefficient_count));
    }
    int solves = 0;

  private:
    class Problem final : public ChebyshevProblem {
      public:
        Problem(FlakyBackend& owner, std::unique_ptr<ChebyshevProblem> inner)
            : owner_(owner), inner_(std::move(inner)) {}
        void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                      const Eigen::VectorXd& weights) override {
            inner_->add_rows(basis, targets, weights);
        }
        Solution solve() override {
            ++owner_.solves;
            if (owner_.remaining_ > 0) {
                --owner_.remaining_;
                Solution solution;
                solution.failure = "flaky failure " + std::to_string(owner_.solves);
                return solution;
            }
            return inner_->solve();
        }

      private:
        FlakyBackend& owner_;
        std::unique_ptr<ChebyshevProblem> inner_;
    };

    int remaining_;
    std::shared_ptr<LpBackend> glpk_;
};

TEST(FitFaultTest, FailedSolveIsReportedNotThrown) {
    const Dataset data = noisy_cubic();
    auto backend = std::make_shared<FailingBackend>();
    FitCounters counters;
    const FitContext context{backend, false, &counters};
    for (FitGoal goal : {FitGoal::decide, FitGoal::optimum}) {
        const FitResult fit =
            fit_family(data, 0, all_points(data), Family{2, {0}}, {}, goal, context);
        EXPECT_EQ(fit.status, FitResult::Status::failed);
        EXPECT_EQ(fit.failure, "injected: solver gave up");
        EXPECT_TRUE(fit.form.coefficients.empty());
    }
    // The decide fit's probe (30 points, 4 of them in its LP) fails too and leaves the answer
    // to the whole fit, whose own failure is the one reported.
    EXPECT_EQ(backend->created, 3);
    EXPECT_EQ(counters.fits.load(), 2u);
    EXPECT_EQ(counters.lp_solves.load(), 3u);
    EXPECT_EQ(counters.failures.load(), 2u);
}

TEST(FitFaultTest, FailureWithoutCountersIsStillReported) {
    const Dataset data = one_input({0.0, 1.0}, {0.0, 1.0}, {1.0, 1.0});
    const FitContext context{std::make_shared<FailingBackend>(), true, nullptr};
    const FitResult fit = fit_family(data, 0, {0, 1}, Family{}, {}, FitGoal::optimum, context);
    EXPECT_EQ(fit.status, FitResult::Status::failed);
    EXPECT_EQ(fit.failure, "injected: solver gave up");
}

TEST(FitFaultTest, OnlyTheFirstSolvesFail) {
    const Dataset data = noisy_cubic();
    const auto points = all_points(data);
    auto backend = std::make_shared<FlakyBackend>(2);
    FitCounters counters;
    const FitContext context{backend, false, &counters};
    const FitResult first =
        fit_family(data, 0, points, Family{3, {0}}, {}, FitGoal::optimum, context);
    EXPECT_EQ(first.status, FitResult::Status::failed);
    EXPECT_EQ(first.failure, "flaky failure 1");
    const FitResult second =
        fit_family(data, 0, points, Family{3, {0}}, {}, FitGoal::optimum, context);
    EXPECT_EQ(second.status, FitResult::Status::failed);
    EXPECT_EQ(second.failure, "flaky failure 2");
    EXPECT_EQ(counters.failures.load(), 2u);
    EXPECT_EQ(counters.lp_solves.load(), 2u);  // a failed solve ends its fit

    const FitResult third =
        fit_family(data, 0, points, Family{3, {0}}, {}, FitGoal::optimum, context);
    ASSERT_EQ(third.status, FitResult::Status::explains) << third.failure;
    EXPECT_TRUE(third.failure.empty());
    const FitResult healthy =
        fit_family(data, 0, points, Family{3, {0}}, {}, FitGoal::optimum, glpk_context());
    EXPECT_NEAR(third.max_error, healthy.max_error, 1e-12);
    EXPECT_EQ(counters.fits.load(), 3u);
    EXPECT_EQ(counters.failures.load(), 2u);
    EXPECT_EQ(counters.lp_solves.load(), static_cast<std::uint64_t>(backend->solves));
    EXPECT_GT(backend->solves, 2);
}

// ---- The GLPK backend directly ----

TEST(GlpkBackendTest, SolvesAConstantLpAndAddsRows) {
    auto backend = make_glpk_backend();
    auto problem = backend->create(1);
    Eigen::MatrixXd basis(2, 1);
    basis << 1, 1;
    Eigen::VectorXd targets(2), weights(2);
    targets << 0, 1;
    weights << 1, 1;
    problem->add_rows(basis, targets, weights);
    auto solution = problem->solve();
    ASSERT_TRUE(solution.optimal) << solution.failure;
    EXPECT_NEAR(solution.objective, 0.5, 1e-9);
    ASSERT_EQ(solution.coefficients.size(), 1);
    EXPECT_NEAR(solution.coefficients[0], 0.5, 1e-9);

    // One more row, target 3: the best constant is now 1.5, error 1.5.
    Eigen::MatrixXd more(1, 1);
    more << 1;
    Eigen::VectorXd more_targets(1), more_weights(1);
    more_targets << 3;
    more_weights << 1;
    problem->add_rows(more, more_targets, more_weights);
    solution = problem->solve();
    ASSERT_TRUE(solution.optimal) << solution.failure;
    EXPECT_NEAR(solution.objective, 1.5, 1e-9);
    EXPECT_NEAR(solution.coefficients[0], 1.5, 1e-9);
}

TEST(GlpkBackendTest, OneSidedRowsBoundOnlyTheirSide) {
    // A constant a and targets -1 and +1 (weights 1). Both sides of both: a = 0, s = 1. The
    // fit kept from above -1 (a - s <= -1) and from below +1 (a + s >= 1): still s = 1. The
    // other two sides alone (a + s >= -1, a - s <= 1) leave s = 0: a relaxation, never more.
    using Side = ChebyshevProblem::Side;
    Eigen::MatrixXd basis(2, 1);
    basis << 1, 1;
    Eigen::VectorXd targets(2), weights(2);
    targets << -1, 1;
    weights << 1, 1;
    const auto solve = [&](const std::vector<Side>& sides) {
        auto problem = make_glpk_backend()->create(1);
        problem->add_rows(basis, targets, weights, sides);
        return problem->solve();
    };
    const auto binding = solve({Side::above, Side::below});
    ASSERT_TRUE(binding.optimal) << binding.failure;
    EXPECT_NEAR(binding.objective, 1.0, 1e-9);
    const auto slack = solve({Side::below, Side::above});
    ASSERT_TRUE(slack.optimal) << slack.failure;
    EXPECT_NEAR(slack.objective, 0.0, 1e-9);
    const auto both = solve({Side::both, Side::both});
    ASSERT_TRUE(both.optimal) << both.failure;
    EXPECT_NEAR(both.objective, 1.0, 1e-9);
    EXPECT_NEAR(both.coefficients[0], 0.0, 1e-9);
}

TEST(GlpkBackendTest, SolvesALineLp) {
    auto problem = make_glpk_backend()->create(2);
    Eigen::MatrixXd basis(3, 2);
    basis << 1, 0, 1, 1, 1, 2;
    Eigen::VectorXd targets(3), weights(3);
    targets << 0, 0, 1;
    weights << 1, 1, 1;
    problem->add_rows(basis, targets, weights);
    const auto solution = problem->solve();
    ASSERT_TRUE(solution.optimal) << solution.failure;
    EXPECT_TRUE(solution.failure.empty());
    EXPECT_NEAR(solution.objective, 0.25, 1e-9);
    ASSERT_EQ(solution.coefficients.size(), 2);
    EXPECT_NEAR(solution.coefficients[0], -0.25, 1e-9);
    EXPECT_NEAR(solution.coefficients[1], 0.5, 1e-9);
}

TEST(GlpkBackendTest, WeightsScaleTheObjective) {
    // |a - 0| <= 2 s and |a - 1| <= 2 s: a = 0.5, s = 0.25.
    auto problem = make_glpk_backend()->create(1);
    Eigen::MatrixXd basis(2, 1);
    basis << 1, 1;
    Eigen::VectorXd targets(2), weights(2);
    targets << 0, 1;
    weights << 2, 2;
    problem->add_rows(basis, targets, weights);
    const auto solution = problem->solve();
    ASSERT_TRUE(solution.optimal) << solution.failure;
    EXPECT_NEAR(solution.objective, 0.25, 1e-9);
    EXPECT_NEAR(solution.coefficients[0], 0.5, 1e-9);
}

TEST(GlpkBackendTest, ExactFitHasZeroObjective) {
    auto problem = make_glpk_backend()->create(2);
    Eigen::MatrixXd basis(4, 2);
    basis << 1, -1, 1, 0, 1, 1, 1, 2;
    Eigen::VectorXd targets(4), weights(4);
    targets << -1, 1, 3, 5;  // 1 + 2 z
    weights << 1, 1, 1, 1;
    problem->add_rows(basis, targets, weights);
    const auto solution = problem->solve();
    ASSERT_TRUE(solution.optimal) << solution.failure;
    EXPECT_NEAR(solution.objective, 0.0, 1e-9);
    EXPECT_NEAR(solution.coefficients[0], 1.0, 1e-9);
    EXPECT_NEAR(solution.coefficients[1], 2.0, 1e-9);
}

// ---- Refusal by the objective limit (solve_or_refuse) ----

// The arm's LPs as fit_family builds them for a family on the first `count` points, on the raw
// Chebyshev terms: targets and precisions of output `output` scaled to about [-1, 1].
struct ArmLp {
    Eigen::MatrixXd basis;
    Eigen::VectorXd targets, weights;
};

ArmLp arm_lp(const Dataset& data, std::size_t output, std::size_t count, const Family& family) {
    std::vector<PointIndex> points(count);
    for (std::size_t i = 0; i < count; ++i) points[i] = static_cast<PointIndex>(i);
    Form form;
    form.family = family;
    for (int dim : family.inputs) {
        const auto column = data.inputs.col(dim).head(static_cast<Eigen::Index>(count));
        form.center.push_back((column.maxCoeff() + column.minCoeff()) / 2.0);
        form.half_range.push_back((column.maxCoeff() - column.minCoeff()) / 2.0);
    }
    form.exponents = exponent_tuples(family.degree, family.inputs.size());
    ArmLp lp;
    lp.basis = basis_matrix(form, data.inputs, points);
    const auto outputs =
        data.outputs.col(static_cast<Eigen::Index>(output)).head(static_cast<Eigen::Index>(count));
    const double offset = (outputs.maxCoeff() + outputs.minCoeff()) / 2.0;
    const double scale = (outputs.maxCoeff() - outputs.minCoeff()) / 2.0;
    lp.targets = (outputs.array() - offset) / scale;
    lp.weights = data.precisions.col(static_cast<Eigen::Index>(output))
                     .head(static_cast<Eigen::Index>(count))
                     .array() /
                 scale;
    return lp;
}

// The question a refusal asks, "is the subset's optimum above the bound?", answered by a solve
// that may stop at GLPK's objective limit and by one to the optimum, on the same LPs growing by
// blocks of rows (warm starts, as a fit's rounds): the same answer every time, and a stopped
// solve's objective is a lower bound of the optimum.
TEST(FitRefusalBoundTest, StoppedSolveAnswersAsTheOptimum) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = test_support::arm_dataset();
    const double bound = 1.0 + kRejectMargin;
    const auto backend = make_glpk_backend();
    int stopped = 0, refused = 0, compared = 0;
    const std::vector<Family> families = {{1, {0, 7}},    {2, {0, 7}},       {3, {1, 8}},
                                          {2, {2, 3, 4}}, {1, {0, 1, 7, 8}}, {4, {0, 8}}};
    for (std::size_t output = 0; output < data.output_names.size(); ++output) {
        for (const Family& family : families) {
            const ArmLp lp = arm_lp(data, output, data.size(), family);
            const auto columns = static_cast<std::size_t>(lp.basis.cols());
            auto limited = backend->create(columns);
            auto full = backend->create(columns);
            const Eigen::Index block = 25;
            for (Eigen::Index first = 0; first < lp.basis.rows(); first += block) {
                const Eigen::Index rows = std::min(block, lp.basis.rows() - first);
                for (auto* problem : {limited.get(), full.get()}) {
                    problem->add_rows(lp.basis.middleRows(first, rows),
                                      lp.targets.segment(first, rows),
                                      lp.weights.segment(first, rows));
                }
                const auto answer = limited->solve_or_refuse(bound);
                const auto optimum = full->solve();
                ASSERT_TRUE(optimum.optimal) << optimum.failure;
                ASSERT_TRUE(answer.optimal || answer.exceeds_bound) << answer.failure;
                ++compared;
                const bool above = optimum.objective > bound;
                EXPECT_EQ(answer.objective > bound, above)
                    << family.describe(data.input_names) << " output " << output << " rows "
                    << first + rows;
                if (answer.exceeds_bound) {
                    ++stopped;
                    EXPECT_EQ(answer.attempt, "dual simplex to the bound");
                    EXPECT_GT(answer.objective, bound);
                    EXPECT_LE(answer.objective, optimum.objective * (1.0 + 1e-9));
                } else {
                    EXPECT_NEAR(answer.objective, optimum.objective,
                                1e-9 * std::max(1.0, optimum.objective));
                }
                if (above) ++refused;
            }
        }
    }
    // Most of these LPs end above the bound, and the limit cuts many of them short: a test
    // of the stop, not of solves that never use it.
    EXPECT_GT(refused, compared / 2);
    EXPECT_GT(stopped, refused / 4);
}

// A problem is kept for reuse when its fit ends (fit.cpp's pool): the next problem of as many
// columns on that thread is the kept one, emptied. It must solve exactly as a new problem does,
// after a use that left it a factorized basis, scaling-free or not, and rows to delete: the same
// objectives, coefficients and iteration counts, bit for bit, round after round.
TEST(GlpkBackendTest, AReusedProblemSolvesAsANewOne) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = test_support::arm_dataset();
    const double bound = 1.0 + kRejectMargin;
    const std::vector<Family> families = {{2, {0, 7}}, {3, {1, 8}}, {2, {2, 3, 4}}};
    int reused_solves = 0;
    // A thread of its own: its pool starts empty, so the first problem made there is new.
    std::thread([&] {
        const auto backend = make_glpk_backend();
        for (std::size_t output = 0; output < data.output_names.size(); ++output) {
            for (const Family& family : families) {
                const ArmLp lp = arm_lp(data, output, data.size(), family);
                const auto columns = static_cast<std::size_t>(lp.basis.cols());
                const ArmLp other =
                    arm_lp(data, (output + 1) % data.output_names.size(), data.size() / 2, family);
                auto fresh = backend->create(columns);
                {
                    // A use before: other rows, solved both ways, then handed back.
                    auto used = backend->create(columns);
                    used->add_rows(other.basis, other.targets, other.weights);
                    ASSERT_TRUE(used->solve_or_refuse(bound).failure.empty());
                    ASSERT_TRUE(used->solve().optimal);
                }
                auto reused = backend->create(columns);
                const Eigen::Index block = 40;
                for (Eigen::Index first = 0; first < lp.basis.rows(); first += block) {
                    const Eigen::Index rows = std::min(block, lp.basis.rows() - first);
                    for (auto* problem : {fresh.get(), reused.get()}) {
                        problem->add_rows(lp.basis.middleRows(first, rows),
                                          lp.targets.segment(first, rows),
                                          lp.weights.segment(first, rows));
                    }
                    const bool refuse = (first / block) % 2 == 0;
                    const auto expected = refuse ? fresh->solve_or_refuse(bound) : fresh->solve();
                    const auto actual = refuse ? reused->solve_or_refuse(bound) : reused->solve();
                    const std::string where = family.describe(data.input_names) + " output " +
                                              std::to_string(output) + " rows " +
                                              std::to_string(first + rows);
                    ASSERT_TRUE(expected.failure.empty()) << where << ": " << expected.failure;
                    EXPECT_EQ(actual.optimal, expected.optimal) << where;
                    EXPECT_EQ(actual.exceeds_bound, expected.exceeds_bound) << where;
                    EXPECT_EQ(actual.objective, expected.objective) << where;
                    EXPECT_EQ(actual.iterations, expected.iterations) << where;
                    EXPECT_EQ(actual.attempt, expected.attempt) << where;
                    ASSERT_EQ(actual.coefficients.size(), expected.coefficients.size()) << where;
                    for (Eigen::Index k = 0; k < expected.coefficients.size(); ++k) {
                        EXPECT_EQ(actual.coefficients[k], expected.coefficients[k])
                            << where << " coefficient " << k;
                    }
                    ++reused_solves;
                }
            }
        }
    }).join();
    EXPECT_GT(reused_solves, 50);
}

// Solves every LP to the optimum: the answers a fit gave before the objective limit.
class OptimumOnlyBackend final : public LpBackend {
  public:
    std::unique_ptr<ChebyshevProblem> create(std::size_t coefficient_count) override {
        return std::make_unique<Problem>(glpk_->create(coefficient_count));
    }

  private:
    class Problem final : public ChebyshevProblem {
      public:
        explicit Problem(std::unique_ptr<ChebyshevProblem> inner) : inner_(std::move(inner)) {}
        void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                      const Eigen::VectorXd& weights) override {
            inner_->add_rows(basis, targets, weights);
        }
        // The same rows as GLPK's own problem gets (a decide fit's one-sided ones too): only
        // the stop at the bound differs.
        void add_rows(const Eigen::MatrixXd& basis, const Eigen::VectorXd& targets,
                      const Eigen::VectorXd& weights, const std::vector<Side>& sides) override {
            inner_->add_rows(basis, targets, weights, sides);
        }
        Solution solve() override { return inner_->solve(); }

      private:
        std::unique_ptr<ChebyshevProblem> inner_;
    };
    std::shared_ptr<LpBackend> glpk_ = make_glpk_backend();
};

// Whole fits on arm subsets: decide and optimum fits answer as they do when every LP is solved
// to its optimum, and an optimum fit that explains gives the same form.
TEST(FitRefusalBoundTest, FitsAnswerAsWithOptimalSolves) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = test_support::arm_dataset();
    const FitContext limited{make_glpk_backend()};
    const FitContext optimal{std::make_shared<OptimumOnlyBackend>()};
    int refusals = 0, explained = 0;
    for (std::size_t count : {30, 90, 300}) {
        std::vector<PointIndex> points(count);
        for (std::size_t i = 0; i < count; ++i) points[i] = static_cast<PointIndex>(i);
        for (const Family& family : {Family{1, {0, 7}}, Family{2, {0, 1, 7}}, Family{3, {1, 8}},
                                     Family{2, {0, 7, 8}}, Family{5, {0, 7}}}) {
            for (std::size_t output = 0; output < data.output_names.size(); ++output) {
                for (FitGoal goal : {FitGoal::decide, FitGoal::optimum}) {
                    const FitResult a = fit_family(data, output, points, family, {}, goal, limited);
                    const FitResult b = fit_family(data, output, points, family, {}, goal, optimal);
                    ASSERT_EQ(a.status, b.status) << family.describe(data.input_names);
                    ASSERT_NE(a.status, FitResult::Status::failed) << a.failure;
                    if (a.status == FitResult::Status::explains) {
                        ++explained;
                        if (goal == FitGoal::optimum) {
                            EXPECT_EQ(a.form.coefficients, b.form.coefficients);
                            EXPECT_EQ(a.max_error, b.max_error);
                        }
                    } else {
                        ++refusals;
                        EXPECT_EQ(a.active, b.active);  // the same rounds up to the refusal
                    }
                }
            }
        }
    }
    EXPECT_GT(refusals, 10);
    EXPECT_GT(explained, 10);
}

}  // namespace
}  // namespace cocotte
