// Tests of the one rule for "explained within precision": the normalised error and its edge.
#include <cocotte/explained.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <cocotte/fit.hpp>

namespace cocotte {
namespace {

TEST(Explained, NormalisedErrorIsTheDistanceInUnitsOfThePrecision) {
    EXPECT_EQ(normalised_error(1.0, 0.0, 1.0), 1.0);
    EXPECT_EQ(normalised_error(0.0, 1.0, 1.0), 1.0);
    EXPECT_EQ(normalised_error(3.0, 2.0, 0.5), 2.0);
    EXPECT_EQ(normalised_error(-1.5, -1.5, 0.1), 0.0);
}

TEST(Explained, TheEdgeAndAHairBeyondAreExplainedButNotMore) {
    EXPECT_TRUE(explains(0.0));
    EXPECT_TRUE(explains(1.0));
    EXPECT_TRUE(explains(std::nextafter(1.0, 2.0)));
    EXPECT_TRUE(explains(1.0 + 1e-10));
    EXPECT_FALSE(explains(1.0 + 1e-8));
    EXPECT_FALSE(explains(2.0));
}

// The minimax constant of {0, 2} with precision 1 is 1, exactly on the edge of both points.
TEST(Explained, AChebyshevFitsWorstPointsAreExplained) {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs = Eigen::MatrixXd(2, 1);
    data.inputs << 0.0, 1.0;
    data.outputs = Eigen::MatrixXd(2, 1);
    data.outputs << 0.0, 2.0;
    data.precisions = Eigen::MatrixXd::Constant(2, 1, 1.0);
    data.validate();
    const FitContext context{make_glpk_backend(), false, nullptr};
    const FitResult fit = fit_family(data, 0, {0, 1}, Family{}, {}, FitGoal::optimum, context);
    ASSERT_EQ(fit.status, FitResult::Status::explains);
    EXPECT_EQ(fit.max_error, 1.0);
    for (PointIndex p : {0u, 1u}) {
        const double error = normalised_error(fit.form.evaluate(data.input_row(p).data()),
                                              data.outputs(p, 0), data.precisions(p, 0));
        EXPECT_EQ(error, 1.0) << "point " << p;
        EXPECT_TRUE(explains(error)) << "point " << p;
    }
}

}  // namespace
}  // namespace cocotte
