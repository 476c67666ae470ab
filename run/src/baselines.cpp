// The sweep's baselines: nearest neighbour on range-scaled inputs, one global polynomial found
// by core's own family search, and a random-forest regressor.
#include <cocotte/run/sweep.hpp>

#include <algorithm>
#include <cocotte/classifier.hpp>
#include <cocotte/fit.hpp>
#include <cocotte/learn_options.hpp>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace cocotte::run {
namespace {

// Every stored point is its own constant piece: the prediction is the nearest training row's
// outputs, by Euclidean distance on inputs each divided by its training range (an input
// constant on the training rows is left unscaled: it moves every distance alike). Ties go to
// the earlier training row.
BaselineFit nearest_neighbour(const Dataset& training, const Eigen::MatrixXd& test_inputs) {
    const Eigen::RowVectorXd low = training.inputs.colwise().minCoeff();
    const Eigen::RowVectorXd range = training.inputs.colwise().maxCoeff() - low;
    Eigen::RowVectorXd scale = range;
    for (Eigen::Index j = 0; j < scale.size(); ++j) {
        if (!(scale[j] > 0.0)) scale[j] = 1.0;
    }
    const Eigen::MatrixXd stored = training.inputs.array().rowwise() / scale.array();
    BaselineFit fit;
    fit.models = training.size();
    fit.complexity.assign(training.output_names.size(), static_cast<std::int64_t>(training.size()));
    fit.predictions.resize(test_inputs.rows(), training.outputs.cols());
    for (Eigen::Index i = 0; i < test_inputs.rows(); ++i) {
        const Eigen::RowVectorXd query = test_inputs.row(i).array() / scale.array();
        Eigen::Index nearest = 0;
        (stored.rowwise() - query).rowwise().squaredNorm().minCoeff(&nearest);
        fit.predictions.row(i) = training.outputs.row(nearest);
    }
    return fit;
}

// Per output, the least degree whose polynomials in every input that varies on the training
// points explain them all (core's fit, the learner's rule), up to kGlobalPolynomialDegreeCap and
// below as many coefficients as points; when none does, the best L-infinity fit of the last
// degree tried.
//
// The last degree is fitted once, with FitGoal::best: it decides "explains" as FitGoal::optimum
// does (the same LPs up to where the optimum one stops at a subset that already fails, whose
// optimum bounds the best fit's from below) and keeps the fit when it does not explain, so it is
// the fallback itself; seeking the optimum first and then the best fit solved that degree's
// first LPs twice.
BaselineFit global_polynomial(const Dataset& training, const Eigen::MatrixXd& test_inputs) {
    std::vector<PointIndex> points(training.size());
    std::iota(points.begin(), points.end(), PointIndex{0});
    std::vector<int> varying;
    for (Eigen::Index j = 0; j < training.inputs.cols(); ++j) {
        if (training.inputs.col(j).maxCoeff() > training.inputs.col(j).minCoeff()) {
            varying.push_back(static_cast<int>(j));
        }
    }
    // As many coefficients as points interpolate them: no longer a global model (and such LPs
    // send GLPK to its slow exact retries). With no input varying every degree is the constant.
    int last_degree = 0;
    if (!varying.empty()) {
        while (last_degree < kGlobalPolynomialDegreeCap &&
               Family{last_degree + 1, varying}.coefficient_count() < points.size()) {
            ++last_degree;
        }
    }
    FitCounters counters;
    const FitContext context{make_glpk_backend(), false, &counters};
    BaselineFit fit;
    fit.models = 1;
    fit.predictions.resize(test_inputs.rows(), training.outputs.cols());
    for (std::size_t output = 0; output < training.output_names.size(); ++output) {
        for (int degree = 0; degree <= last_degree; ++degree) {
            const Family family{degree, degree == 0 ? std::vector<int>{} : varying};
            const FitGoal goal = degree == last_degree ? FitGoal::best : FitGoal::optimum;
            const FitResult result =
                fit_family(training, output, points, family, {}, goal, context);
            if (result.status == FitResult::Status::explains || degree == last_degree) {
                if (result.status == FitResult::Status::failed) {
                    throw std::runtime_error("global-polynomial: the solver failed on output '" +
                                             training.output_names[output] +
                                             "': " + result.failure);
                }
                fit.complexity.push_back(family.complexity());
                fit.predictions.col(static_cast<Eigen::Index>(output)) =
                    result.form.evaluate(test_inputs);
                break;
            }
        }
    }
    fit.lp_solves = counters.lp_solves;
    return fit;
}

// One OpenCV regression forest per output, with the classifier's settings and its default seed
// and tree count: complexity is the leaves of all its trees.
BaselineFit forest_regression(const Dataset& training, const Eigen::MatrixXd& test_inputs) {
    const LearnOptions defaults;
    ForestOptions options;
    options.trees = defaults.trees;
    options.seed = defaults.forest_seed;
    BaselineFit fit;
    fit.models = 1;
    fit.predictions.resize(test_inputs.rows(), training.outputs.cols());
    for (Eigen::Index output = 0; output < training.outputs.cols(); ++output) {
        const RegressionForest forest =
            RegressionForest::train(training.inputs, training.outputs.col(output), options);
        fit.complexity.push_back(static_cast<std::int64_t>(forest.leaves()));
        fit.predictions.col(output) = forest.predict(test_inputs);
    }
    return fit;
}

}  // namespace

BaselineFit fit_baseline(Baseline baseline, const Dataset& training,
                         const Eigen::MatrixXd& test_inputs) {
    if (training.size() == 0) throw std::invalid_argument("a baseline needs training points");
    switch (baseline) {
        case Baseline::nearest_neighbour:
            return nearest_neighbour(training, test_inputs);
        case Baseline::global_polynomial:
            return global_polynomial(training, test_inputs);
        case Baseline::forest_regression:
            break;
    }
    return forest_regression(training, test_inputs);
}

}  // namespace cocotte::run
