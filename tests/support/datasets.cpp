// Dataset paths from the folders CMake names (COCOTTE_ASSETS_DIR, COCOTTE_SHARED_DIR).
#include "datasets.hpp"

#include <algorithm>
#include <filesystem>
#include <random>

namespace cocotte::test_support {

std::string asset(const std::string& relative) {
    return std::string(COCOTTE_ASSETS_DIR) + "/" + relative;
}

std::string step_data_file() {
    return asset("examples/step/data.csv");
}
std::string step_structure_file() {
    return asset("examples/step/structure.txt");
}
Dataset step_dataset() {
    return read_dataset(step_data_file(), step_structure_file());
}

std::string arm_file(const std::string& name) {
    return std::string(COCOTTE_SHARED_DIR) + "/datasets/arm-2016/" + name;
}

bool arm_data_present() {
    return std::filesystem::exists(arm_file("training.csv")) &&
           std::filesystem::exists(arm_file("structure.txt"));
}

Dataset arm_dataset(std::optional<std::size_t> rows) {
    return read_dataset(arm_file("training.csv"), arm_file("structure.txt"), rows);
}

std::string arm_data_missing_message() {
    return "arm-2016 data not found at " + arm_file("") + " (COCOTTE_SHARED_DIR=\"" +
           COCOTTE_SHARED_DIR + "\", the shared folder beside the repository)";
}

PiecewiseWithOutliers piecewise_with_outliers() {
    constexpr Eigen::Index kPoints = 300;
    constexpr double kPrecision = 0.02;
    // Raw mt19937 words: the same numbers on every standard library.
    std::mt19937 words(11);
    const auto uniform = [&] { return static_cast<double>(words()) / 4294967296.0; };
    PiecewiseWithOutliers result;
    Dataset& data = result.data;
    data.input_names = {"x0", "x1"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(kPoints, 2);
    data.outputs.resize(kPoints, 1);
    data.precisions = Eigen::MatrixXd::Constant(kPoints, 1, kPrecision);
    // Far apart in x0 and on both sides of the frontier; 6 is far from both planes' values.
    result.outliers = {17, 88, 150, 263};
    for (Eigen::Index i = 0; i < kPoints; ++i) {
        const double x0 = uniform();
        const double x1 = uniform();
        const double noise = 0.5 * kPrecision * (uniform() - 0.5);
        double y = x0 < 0.5 ? 1.0 + x0 + 2.0 * x1 : 5.0 - 2.0 * x0 + 0.5 * x1;
        const auto injected =
            std::find(result.outliers.begin(), result.outliers.end(), static_cast<PointIndex>(i));
        if (injected != result.outliers.end()) {
            y += (injected - result.outliers.begin()) % 2 == 0 ? 6.0 : -6.0;
        }
        data.inputs(i, 0) = x0;
        data.inputs(i, 1) = x1;
        data.outputs(i, 0) = y + noise;
    }
    data.validate();
    return result;
}

}  // namespace cocotte::test_support
