// The data the suites learn from: the step example in assets/ and the paper's arm-2016 data
// beside the repository (../shared), with a skip that says where it was looked for.
#pragma once

#include <cocotte/io.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cocotte::test_support {

// `relative` inside the repository's assets/ folder, e.g. "examples/step/data.csv".
std::string asset(const std::string& relative);

// The step example (Fig. 4 of the paper): 40 rows, one input x, one output y with precision.
std::string step_data_file();
std::string step_structure_file();
Dataset step_dataset();

// `name` in ../shared/datasets/arm-2016 (training.csv, structure.txt, ...).
std::string arm_file(const std::string& name);
bool arm_data_present();
// The arm data's first `rows` rows (all by default); check arm_data_present() first.
Dataset arm_dataset(std::optional<std::size_t> rows = std::nullopt);
// Why a test that needs the arm data is skipped: where it was looked for.
std::string arm_data_missing_message();

// Two planes over two inputs x0, x1 in [0, 1) (y = 1 + x0 + 2 x1 for x0 < 0.5, else
// y = 5 - 2 x0 + 0.5 x1), 300 points from a fixed generator with noise within a quarter of the
// precision 0.02, and four gross outliers: points whose y is moved 6 away from its plane.
struct PiecewiseWithOutliers {
    Dataset data;
    std::vector<PointIndex> outliers;  // the injected points, sorted
};
PiecewiseWithOutliers piecewise_with_outliers();

}  // namespace cocotte::test_support

// Skips the running test, with the place looked in, when the arm-2016 data is absent.
#define COCOTTE_SKIP_WITHOUT_ARM_DATA()                                          \
    do {                                                                         \
        if (!::cocotte::test_support::arm_data_present())                        \
            GTEST_SKIP() << ::cocotte::test_support::arm_data_missing_message(); \
    } while (false)
