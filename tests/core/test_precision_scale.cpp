// `--precision-scale`: the learner explains a point within the scale times its precision, as if
// the data's precisions were scaled; the option is recorded, and the default is the paper's rule.
#include <gtest/gtest.h>

#include <stdexcept>

#include <cocotte/learner.hpp>

namespace cocotte {
namespace {

// y = 0.01 x over x = 0..9 at precision 0.05: one constant (0.045) explains every point within
// 0.045, inside the precision but outside half of it, where only the line does.
Dataset gentle_slope(double precision = 0.05) {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(10, 1);
    data.outputs.resize(10, 1);
    data.precisions = Eigen::MatrixXd::Constant(10, 1, precision);
    for (int i = 0; i < 10; ++i) {
        data.inputs(i, 0) = i;
        data.outputs(i, 0) = 0.01 * i;
    }
    return data;
}

LearnOptions few_trees() {
    LearnOptions options;
    options.trees = 5;
    return options;
}

TEST(PrecisionScale, TheDefaultIsTheDataPrecision) {
    const Model model = learn(gentle_slope(), few_trees());
    ASSERT_EQ(model.groups.at(0).skills.size(), 1u);
    EXPECT_EQ(model.groups.at(0).total_complexity(0), 1);
    EXPECT_EQ(model.options.find("precision_scale"), std::string::npos) << model.options;
}

TEST(PrecisionScale, HalfTheScaleNeedsTheLineAndLearnsAsHalfThePrecision) {
    LearnOptions options = few_trees();
    options.precision_scale = 0.5;
    const Model scaled = learn(gentle_slope(), options);
    EXPECT_EQ(scaled.groups.at(0).total_complexity(0), 2);
    EXPECT_NE(scaled.options.find(" precision_scale=0.5"), std::string::npos) << scaled.options;

    const Model halved = learn(gentle_slope(0.025), few_trees());
    const auto& a = scaled.groups.at(0).skills;
    const auto& b = halved.groups.at(0).skills;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t s = 0; s < a.size(); ++s) {
        EXPECT_EQ(a[s].id, b[s].id);
        EXPECT_EQ(a[s].points, b[s].points);
        EXPECT_EQ(a[s].models.at(0).form.family, b[s].models.at(0).form.family);
        EXPECT_EQ(a[s].models.at(0).form.coefficients, b[s].models.at(0).form.coefficients);
        EXPECT_EQ(a[s].models.at(0).max_error, b[s].models.at(0).max_error);
    }
}

TEST(PrecisionScale, AScaleOutOfRangeIsRefused) {
    LearnOptions options = few_trees();
    for (double scale : {0.0, -1.0, 10.5}) {
        options.precision_scale = scale;
        EXPECT_THROW(learn(gentle_slope(), options), std::invalid_argument) << scale;
    }
}

}  // namespace
}  // namespace cocotte
