// Large inputs: a million rows are read and then refused cleanly for learning (the pair queue's
// limit), or learned from their first rows; nothing is silently truncated.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

TEST(CliLimits, AMillionRowsAreReadThenRefusedOrLearnedFromTheFirstRows) {
    ScratchDir scratch("limits-million");
    const std::string data = scratch / "big.csv";
    {
        std::FILE* file = std::fopen(data.c_str(), "w");
        ASSERT_NE(file, nullptr);
        std::fputs("x, y, y_prec\n", file);
        for (int i = 0; i < 1000000; ++i) {
            const double x = (i % 100000) / 100000.0;
            std::fprintf(file, "%.5f, %.5f, 0.05\n", x, x < 0.5 ? 0.2 : 1.0);
        }
        std::fclose(file);
    }
    const std::string structure = test_support::step_structure_file();
    const std::string model = scratch / "model.json";
    const auto refused = run_cli(
        "learn --data " + quote(data) + " --structure " + quote(structure) + " -o " + quote(model),
        scratch);
    EXPECT_EQ(refused.exit_code, 1) << refused.err;
    EXPECT_NE(refused.err.find("1000000 given"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("--points"), std::string::npos) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(model));

    const auto learned = run_cli("learn --data " + quote(data) + " --structure " +
                                     quote(structure) + " --points 400 -o " + quote(model),
                                 scratch);
    EXPECT_EQ(learned.exit_code, 0) << learned.err;
    EXPECT_NE(learned.out.find("from 400 points"), std::string::npos) << learned.out;
}

}  // namespace
}  // namespace cocotte::testing
