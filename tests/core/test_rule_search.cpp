// The paper's search rules for a union's complexity: at most one input dimension beyond the
// parts', the budget comp A + comp B, and the tie order (least complexity, fewer dimensions,
// smaller max error, then the first dimension set); each checked where only that rule decides.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rule_helpers.hpp"

namespace cocotte {
namespace {

using rules::columns;
using rules::fitted_set;
using rules::merge;

constexpr double kPrecision = 0.1;

// Six points, y = x1 + x2; on A = {0, 1, 2} and on B = {3, 4, 5} y is a line in x0 (two
// different lines), and x1, x2 are otherwise unrelated to x0.
Dataset two_new_dimensions() {
    const std::vector<double> x0{0, 1, 2, 3, 4, 5};
    const std::vector<double> y{0, 1, 2, 7, 6, 5};
    const std::vector<double> x1{0.3, -1.2, 2.5, 0.7, 4.1, -0.6};
    std::vector<double> x2;
    for (std::size_t i = 0; i < y.size(); ++i) x2.push_back(y[i] - x1[i]);
    return columns({x0, x1, x2}, {y}, kPrecision);
}

TEST(RuleOneNewDimension, AUnionOnlyTwoNewDimensionsExplainIsRefused) {
    const Dataset data = two_new_dimensions();
    const auto all = rules::range(0, 6);
    // The premise: (1, {x1, x2}) explains the union within the budget 2 + 2, and no family
    // that keeps to x0 plus one other input does.
    ASSERT_TRUE(rules::explains(data, all, Family{1, {1, 2}}));
    for (const Family& family :
         {Family{3, {0}}, Family{3, {1}}, Family{3, {2}}, Family{1, {0, 1}}, Family{1, {0, 2}}}) {
        ASSERT_FALSE(rules::explains(data, all, family)) << family.describe(data.input_names);
    }
    const auto a = fitted_set(data, {0, 1, 2}, {Family{1, {0}}});
    const auto b = fitted_set(data, {3, 4, 5}, {Family{1, {0}}});
    const UnionOutcome outcome = merge(data, a, b);
    EXPECT_FALSE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, std::vector<int>{4});
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{0});
}

TEST(RuleOneNewDimension, AUnionOneNewDimensionExplainsIsAccepted) {
    // The same layout with y = 2 x1 + 1: x1 is the one new dimension.
    const std::vector<double> x0{0, 1, 2, 3, 4, 5};
    const std::vector<double> y{0, 1, 2, 7, 6, 5};
    std::vector<double> x1;
    for (double v : y) x1.push_back((v - 1.0) / 2.0);
    const std::vector<double> x2{0.3, -1.2, 2.5, 0.7, 4.1, -0.6};
    const Dataset data = columns({x0, x1, x2}, {y}, kPrecision);
    const auto a = fitted_set(data, {0, 1, 2}, {Family{1, {0}}});
    const auto b = fitted_set(data, {3, 4, 5}, {Family{1, {0}}});
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{2});
    EXPECT_EQ(outcome.models[0].form.family, (Family{1, {1}}));
    EXPECT_NEAR(outcome.models[0].max_error, 0.0, 1e-9);
}

// One input x; y on a parabola or a cubic, precision 0.01.
Dataset curve(const std::vector<double>& x, const std::vector<double>& y) {
    return columns({x}, {y}, 0.01);
}

TEST(RuleBudget, AUnionThatNeedsExactlyTheBudgetIsAccepted) {
    // A = a line through (0, 0) and (1, 1), B = the single point (2, 4): the union is the
    // parabola y = x^2, complexity 3 = 2 + 1.
    const Dataset data = curve({0, 1, 2}, {0, 1, 4});
    const auto a = fitted_set(data, {0, 1}, {Family{1, {0}}});
    const rules::TestSet b{{2}, singleton_models(data, data.groups[0], 2)};
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, std::vector<int>{3});
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{3});
    EXPECT_EQ(outcome.models[0].form.family, (Family{2, {0}}));
}

TEST(RuleBudget, AUnionThatNeedsOneMoreThanTheBudgetIsRefused) {
    // A = three points on y = x (complexity 2), B = (3, 10): only a cubic (4 > 2 + 1) explains
    // the union.
    const Dataset data = curve({0, 1, 2, 3}, {0, 1, 2, 10});
    ASSERT_FALSE(rules::explains(data, rules::range(0, 4), Family{2, {0}}));
    ASSERT_TRUE(rules::explains(data, rules::range(0, 4), Family{3, {0}}));
    const auto a = fitted_set(data, {0, 1, 2}, {Family{1, {0}}});
    const rules::TestSet b{{3}, singleton_models(data, data.groups[0], 3)};
    const UnionOutcome outcome = merge(data, a, b);
    EXPECT_FALSE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, std::vector<int>{3});
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{0});
}

TEST(RuleBudget, TheBudgetOfEveryOutputIsItsOwnSum) {
    // y0 is a line in both parts, y1 a constant in A and a line in B: budgets 4 and 3.
    const Dataset data =
        columns({{0, 1, 2, 3, 4, 5}}, {{0, 1, 2, 3, 4, 5}, {1, 1, 1, 2, 4, 6}}, kPrecision);
    const auto a = fitted_set(data, {0, 1, 2}, {Family{1, {0}}, Family{}});
    const auto b = fitted_set(data, {3, 4, 5}, {Family{1, {0}}, Family{1, {0}}});
    const UnionOutcome outcome = merge(data, a, b);
    EXPECT_EQ(outcome.budgets, (std::vector<int>{4, 3}));
    // y1 on the union is 1, 1, 1, 2, 4, 6: no quadratic explains it within 0.1.
    ASSERT_FALSE(rules::explains(data, rules::range(0, 6), Family{2, {0}}, 1));
    EXPECT_FALSE(outcome.mergeable);
    EXPECT_EQ(rules::recorded(outcome), (std::vector<int>{2, 0}));
}

TEST(RuleBudget, TheBinarySearchFindsTheLeastLevel) {
    // A and B are quadratics (complexity 3 each, budget 6); the union, y = x^4 on six points,
    // needs degree 4 exactly: complexity 5, not the budget's 6.
    std::vector<double> x{-2, -1, 0, 1, 2, 3}, y;
    for (double v : x) y.push_back(v * v * v * v);
    const Dataset data = curve(x, y);
    ASSERT_FALSE(rules::explains(data, rules::range(0, 6), Family{3, {0}}));
    const auto a = fitted_set(data, {0, 1, 2}, {Family{2, {0}}});
    const auto b = fitted_set(data, {3, 4, 5}, {Family{2, {0}}});
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, std::vector<int>{6});
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{5});
    EXPECT_EQ(outcome.models[0].form.family, (Family{4, {0}}));
}

TEST(RuleBudget, TheSearchStartsFromTheLargerPartsComplexity) {
    // A: four points on y = x0, modelled (validly, not minimally) by the cubic in x1 through
    // them: complexity 4. B: a fifth point on y = x0, off A's cubic. Searching from
    // max(4, 1), the levels are 4 and up: at level 4 the plane (1, {x0, x1}) is the least
    // complexity that explains, 3. The line in x0 (complexity 2) sits at a level never searched.
    const Dataset data =
        columns({{0, 1, 2, 3, 4}, {0.3, 1.7, -0.8, 2.2, 5.0}}, {{0, 1, 2, 3, 4}}, kPrecision);
    const auto a = fitted_set(data, {0, 1, 2, 3}, {Family{3, {1}}});
    const double at_b[] = {4.0, 5.0};
    ASSERT_GT(std::abs(a.models[0].form.evaluate(at_b) - 4.0), kPrecision);
    const rules::TestSet b{{4}, singleton_models(data, data.groups[0], 4)};
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, std::vector<int>{5});
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{3});
    EXPECT_EQ(outcome.models[0].form.family, (Family{1, {0, 1}}));
}

TEST(RuleCandidates, AnInputConstantOnTheUnionChangesNothingNotEvenTheWork) {
    // The same union with and without an extra input that is constant on it: the same model,
    // found with the same number of fits (the constant input is never a candidate).
    const std::vector<double> x{0, 1, 2, 3, 4, 5};
    const std::vector<double> y{0, 1, 8, 27, 64, 125};
    const Dataset plain = columns({x}, {y}, kPrecision);
    const Dataset padded = columns({std::vector<double>(6, 7.0), x}, {y}, kPrecision);
    const auto search = [](const Dataset& data, int dim, FitCounters& counters) {
        const auto a = fitted_set(data, {0, 1, 2}, {Family{2, {dim}}});
        const auto b = fitted_set(data, {3, 4, 5}, {Family{2, {dim}}});
        return merge(data, a, b, rules::glpk(&counters));
    };
    FitCounters plain_fits, padded_fits;
    const UnionOutcome without = search(plain, 0, plain_fits);
    const UnionOutcome with = search(padded, 1, padded_fits);
    ASSERT_TRUE(without.mergeable);
    ASSERT_TRUE(with.mergeable);
    EXPECT_EQ(with.complexities, without.complexities);
    EXPECT_EQ(with.models[0].form.family, (Family{3, {1}}));
    EXPECT_EQ(padded_fits.fits.load(), plain_fits.fits.load());
}

// Four points at x0 = -2, -1, 2, 3; A = {0, 1} is a line in x0, B = {2, 3} a line in x1, so the
// union's candidates are subsets of {x0, x1}. Level 2 fails; at level 3, (2, {x0}), (2, {x1})
// and (1, {x0, x1}) compete.
const std::vector<double> kX0{-2, -1, 2, 3};
const std::vector<double> kAlternate{1, -1, 1, -1};

UnionOutcome merge_lines(const Dataset& data) {
    const auto a = fitted_set(data, {0, 1}, {Family{1, {0}}});
    const auto b = fitted_set(data, {2, 3}, {Family{1, {1}}});
    return merge(data, a, b);
}

double optimum_error(const Dataset& data, const Family& family) {
    const FitResult fit = rules::optimum(data, rules::range(0, 4), family);
    EXPECT_EQ(fit.status, FitResult::Status::explains) << family.describe(data.input_names);
    return fit.max_error;
}

TEST(RuleTies, FewerDimensionsWinOverASmallerError) {
    // x1 = x0^2 + t and y = x0 + x1, t alternating +-0.05: (1, {x0, x1}) is exact, (2, {x0})
    // is off by t (error 0.5), both of complexity 3: the single dimension wins.
    std::vector<double> x1, y;
    for (std::size_t i = 0; i < kX0.size(); ++i) {
        x1.push_back(kX0[i] * kX0[i] + 0.05 * kAlternate[i]);
        y.push_back(kX0[i] + x1.back());
    }
    const Dataset data = columns({kX0, x1}, {y}, kPrecision);
    EXPECT_NEAR(optimum_error(data, Family{2, {0}}), 0.5, 1e-6);
    EXPECT_NEAR(optimum_error(data, Family{1, {0, 1}}), 0.0, 1e-9);
    ASSERT_FALSE(rules::explains(data, rules::range(0, 4), Family{2, {1}}));
    const UnionOutcome outcome = merge_lines(data);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{3});
    EXPECT_EQ(outcome.models[0].form.family, (Family{2, {0}}));
    EXPECT_NEAR(outcome.models[0].max_error, 0.5, 1e-6);
}

// y = x0^2 + d0 t and x1 = 10 + sign(x0) sqrt(y - d1 t), so that y = (x1 - 10)^2 + d1 t: the
// quadratic in x0 is off by d0, the one in x1 by d1 (t alternates along both inputs).
Dataset two_quadratics(double d0, double d1) {
    std::vector<double> x1, y;
    for (std::size_t i = 0; i < kX0.size(); ++i) {
        y.push_back(kX0[i] * kX0[i] + d0 * kAlternate[i]);
        const double root = std::sqrt(y.back() - d1 * kAlternate[i]);
        x1.push_back(10.0 + (kX0[i] < 0 ? -root : root));
    }
    return columns({kX0, x1}, {y}, kPrecision);
}

TEST(RuleTies, TheSmallerMaxErrorWinsAmongEqualComplexityAndDimensions) {
    const Dataset data = two_quadratics(0.08, 0.03);
    EXPECT_NEAR(optimum_error(data, Family{2, {0}}), 0.8, 1e-6);
    EXPECT_NEAR(optimum_error(data, Family{2, {1}}), 0.3, 1e-6);
    const UnionOutcome outcome = merge_lines(data);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{3});
    EXPECT_EQ(outcome.models[0].form.family, (Family{2, {1}}));
    EXPECT_NEAR(outcome.models[0].max_error, 0.3, 1e-6);
}

TEST(RuleTies, ErrorsWithinOneBillionthTieAndTheFirstDimensionSetWins) {
    // (2, {x0}) is off by 1e-10 (normalised), (2, {x1}) is exact: a tie, so x0 (first) wins.
    const Dataset data = two_quadratics(1e-11, 0.0);
    const double e0 = optimum_error(data, Family{2, {0}});
    const double e1 = optimum_error(data, Family{2, {1}});
    // The premise: different errors, less than 1e-9 apart (the LP's own rounding adds a little).
    EXPECT_GT(e0, 5e-11);
    EXPECT_LT(e0, 5e-10);
    EXPECT_LT(e1, e0);
    const UnionOutcome outcome = merge_lines(data);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.models[0].form.family, (Family{2, {0}}));
}

TEST(RuleTies, TheLeastComplexityWinsOverFewerDimensions) {
    // x1 = x0^3 and y = x0 + x1: the cubic in x0 (complexity 4) and the plane (1, {x0, x1})
    // (complexity 3) both explain the union. A is modelled by a cubic, more than its three
    // points need, so the search starts at level 4, where both compete: the plane wins.
    const std::vector<double> x0{-2, -1, 0, 1, 2};
    std::vector<double> x1, y;
    for (double v : x0) {
        x1.push_back(v * v * v);
        y.push_back(v + x1.back());
    }
    const Dataset data = columns({x0, x1}, {y}, kPrecision);
    ASSERT_TRUE(rules::explains(data, rules::range(0, 5), Family{3, {0}}));
    ASSERT_FALSE(rules::explains(data, rules::range(0, 5), Family{2, {0}}));
    ASSERT_FALSE(rules::explains(data, rules::range(0, 5), Family{2, {1}}));
    const auto a = fitted_set(data, {0, 1, 2}, {Family{3, {0}}});
    const auto b = fitted_set(data, {3, 4}, {Family{1, {1}}});
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, std::vector<int>{6});
    EXPECT_EQ(rules::recorded(outcome), std::vector<int>{3});
    EXPECT_EQ(outcome.models[0].form.family, (Family{1, {0, 1}}));
}

TEST(RuleEveryOutput, TheLastOutputCanRefuseAndTheFirstOneToo) {
    // Two points at the same input: y0 equal (a constant merges), y1 different (nothing can).
    const Dataset same_first = columns({{0.0, 0.0}}, {{1.0, 1.0}, {0.0, 5.0}}, kPrecision);
    const Dataset same_last = columns({{0.0, 0.0}}, {{0.0, 5.0}, {1.0, 1.0}}, kPrecision);
    const auto singles = [](const Dataset& data) {
        return std::pair{rules::TestSet{{0}, singleton_models(data, data.groups[0], 0)},
                         rules::TestSet{{1}, singleton_models(data, data.groups[0], 1)}};
    };
    const auto [a1, b1] = singles(same_first);
    const UnionOutcome last_refuses = merge(same_first, a1, b1);
    EXPECT_FALSE(last_refuses.mergeable);
    EXPECT_EQ(last_refuses.complexities,
              (std::vector{UnionComplexity::explained_at(1), UnionComplexity::unexplained()}));
    const auto [a2, b2] = singles(same_last);
    const UnionOutcome first_refuses = merge(same_last, a2, b2);
    EXPECT_FALSE(first_refuses.mergeable);
    EXPECT_EQ(first_refuses.complexities[0], UnionComplexity::unexplained());
    EXPECT_EQ(first_refuses.complexities[1].outcome, UnionComplexity::Outcome::not_searched);
}

}  // namespace
}  // namespace cocotte
