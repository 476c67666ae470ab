// The data the suites learn from: the step example in assets/ and the paper's arm-2016 data
// beside the repository (../shared), with a skip that says where it was looked for.
#pragma once

#include <cocotte/io.hpp>
#include <cstddef>
#include <optional>
#include <string>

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

}  // namespace cocotte::test_support

// Skips the running test, with the place looked in, when the arm-2016 data is absent.
#define COCOTTE_SKIP_WITHOUT_ARM_DATA()                                          \
    do {                                                                         \
        if (!::cocotte::test_support::arm_data_present())                        \
            GTEST_SKIP() << ::cocotte::test_support::arm_data_missing_message(); \
    } while (false)
