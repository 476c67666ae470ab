// The precision boundary: a family explains a set when its best max normalised error is <= 1,
// accepted up to 1 + 1e-9 (README, "Tolerance"); sets exactly at, one ulp around and just past it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rule_helpers.hpp"

namespace cocotte {
namespace {

using rules::columns;

const std::vector<PointIndex> kTwo{0, 1};
const std::vector<PointIndex> kThree{0, 1, 2};
const Family kConstant{};
const Family kLine{1, {0}};

// Two points 0 and `high`: the best constant, high / 2, is off by high / 2 at both.
Dataset two_values(double high, double precision = 1.0) {
    return columns({{0.0, 1.0}}, {{0.0, high}}, precision);
}

// Three points 0, `peak`, 0 at x = 0, 1, 2: the best line is the constant peak / 2, off by
// peak / 2 at all three.
Dataset tent(double peak, double precision = 1.0) {
    return columns({{0.0, 1.0, 2.0}}, {{0.0, peak, 0.0}}, precision);
}

TEST(RulePrecisionBoundary, ConstantOfZeroAndTwoWithPrecisionOneExplainsAtErrorExactlyOne) {
    const Dataset data = two_values(2.0);
    const FitResult fit = rules::optimum(data, kTwo, kConstant);
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_EQ(fit.max_error, 1.0);
    EXPECT_EQ(fit.form.evaluate(data.inputs.row(0).data()), 1.0);
    EXPECT_TRUE(rules::explains(data, kTwo, kConstant));
}

TEST(RulePrecisionBoundary, ErrorExactlyOneWithAnotherPrecision) {
    // 0 and 0.5 with precision 0.25: the constant 0.25 is off by exactly the precision.
    const Dataset data = two_values(0.5, 0.25);
    const FitResult fit = rules::optimum(data, kTwo, kConstant);
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_EQ(fit.max_error, 1.0);
}

TEST(RulePrecisionBoundary, OneUlpBelowAndAboveOneAreExplained) {
    const Dataset below = two_values(std::nextafter(2.0, 0.0));
    const FitResult fit_below = rules::optimum(below, kTwo, kConstant);
    ASSERT_EQ(fit_below.status, FitResult::Status::explains);
    EXPECT_LT(fit_below.max_error, 1.0);
    EXPECT_TRUE(rules::explains(below, kTwo, kConstant));

    const Dataset above = two_values(std::nextafter(2.0, 3.0));
    const FitResult fit_above = rules::optimum(above, kTwo, kConstant);
    ASSERT_EQ(fit_above.status, FitResult::Status::explains);
    EXPECT_GT(fit_above.max_error, 1.0);
    EXPECT_LE(fit_above.max_error, 1.0 + 1e-15);
    EXPECT_TRUE(rules::explains(above, kTwo, kConstant));
}

TEST(RulePrecisionBoundary, ConstantWithinTheToleranceExplainsAndBeyondItDoesNot) {
    const Dataset inside = two_values(2.0 * (1.0 + 1e-10));
    const FitResult fit = rules::optimum(inside, kTwo, kConstant);
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_NEAR(fit.max_error, 1.0 + 1e-10, 1e-14);
    EXPECT_TRUE(rules::explains(inside, kTwo, kConstant));

    const Dataset beyond = two_values(2.0 * (1.0 + 1e-8));
    for (const FitResult& refused :
         {rules::optimum(beyond, kTwo, kConstant), rules::decide(beyond, kTwo, kConstant)}) {
        EXPECT_EQ(refused.status, FitResult::Status::cannot_explain);
        EXPECT_NEAR(refused.max_error, 1.0 + 1e-8, 1e-12);
    }
}

TEST(RulePrecisionBoundary, LineAtErrorExactlyOneExplains) {
    const Dataset data = tent(2.0);
    const FitResult fit = rules::optimum(data, kThree, kLine);
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_EQ(fit.max_error, 1.0);
    EXPECT_TRUE(rules::explains(data, kThree, kLine));
}

TEST(RulePrecisionBoundary, LineOneUlpAroundOneIsExplained) {
    for (const double peak : {std::nextafter(2.0, 0.0), std::nextafter(2.0, 3.0)}) {
        const Dataset data = tent(peak);
        const FitResult fit = rules::optimum(data, kThree, kLine);
        ASSERT_EQ(fit.status, FitResult::Status::explains) << peak;
        EXPECT_NEAR(fit.max_error, 1.0, 1e-15);
        EXPECT_TRUE(rules::explains(data, kThree, kLine)) << peak;
    }
}

TEST(RulePrecisionBoundary, LineWithinTheToleranceExplainsAndBeyondItDoesNot) {
    const Dataset inside = tent(2.0 * (1.0 + 1e-10));
    const FitResult fit = rules::optimum(inside, kThree, kLine);
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_NEAR(fit.max_error, 1.0 + 1e-10, 1e-14);
    EXPECT_TRUE(rules::explains(inside, kThree, kLine));

    const Dataset beyond = tent(2.0 * (1.0 + 1e-8));
    EXPECT_EQ(rules::optimum(beyond, kThree, kLine).status, FitResult::Status::cannot_explain);
    EXPECT_EQ(rules::decide(beyond, kThree, kLine).status, FitResult::Status::cannot_explain);
}

TEST(RulePrecisionBoundary, ReferenceFitDrawsTheSameBoundary) {
    const auto reference = [](const Dataset& data) {
        return fit_family(data, 0, kThree, kLine, {}, FitGoal::decide,
                          FitContext{make_glpk_backend(), true, nullptr})
            .status;
    };
    EXPECT_EQ(reference(tent(2.0)), FitResult::Status::explains);
    EXPECT_EQ(reference(tent(2.0 * (1.0 + 1e-10))), FitResult::Status::explains);
    EXPECT_EQ(reference(tent(2.0 * (1.0 + 1e-8))), FitResult::Status::cannot_explain);
}

// A part's own function that explains the union within the tolerance is kept, without an LP
// (README, "Complexity search"); past the tolerance the union is fitted afresh.
struct PartFunctionCase {
    double second;  // the second point's value; the first is 1, precision 1
    bool part_function_kept;
};

class RulePartFunctionBoundary : public ::testing::TestWithParam<PartFunctionCase> {};

TEST_P(RulePartFunctionBoundary, KeptExactlyUpToTheTolerance) {
    const Dataset data = columns({{0.0, 1.0}}, {{1.0, GetParam().second}}, 1.0);
    const rules::TestSet a{{0}, singleton_models(data, data.groups[0], 0)};
    const rules::TestSet b{{1}, singleton_models(data, data.groups[0], 1)};
    FitCounters counters;
    const UnionOutcome outcome = rules::merge(data, a, b, rules::glpk(&counters));
    ASSERT_TRUE(outcome.mergeable);
    ASSERT_EQ(rules::recorded(outcome), std::vector<int>{1});
    const double value = outcome.models[0].form.evaluate(data.inputs.row(0).data());
    if (GetParam().part_function_kept) {
        EXPECT_EQ(counters.fits.load(), 0u);
        EXPECT_EQ(value, 1.0);  // A's own constant
        EXPECT_NEAR(outcome.models[0].max_error, GetParam().second - 1.0, 1e-15);
    } else {
        EXPECT_GT(counters.fits.load(), 0u);
        EXPECT_NEAR(value, (1.0 + GetParam().second) / 2.0, 1e-12);
        EXPECT_NEAR(outcome.models[0].max_error, (GetParam().second - 1.0) / 2.0, 1e-9);
    }
}

INSTANTIATE_TEST_SUITE_P(AtAndAroundOne, RulePartFunctionBoundary,
                         ::testing::Values(PartFunctionCase{2.0, true}, PartFunctionCase{1.5, true},
                                           PartFunctionCase{2.0 + 1e-10, true},
                                           PartFunctionCase{2.0 + 1e-8, false},
                                           PartFunctionCase{2.5, false}));

}  // namespace
}  // namespace cocotte
