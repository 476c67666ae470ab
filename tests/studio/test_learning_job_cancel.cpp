// Cancelling a long learning: the arm's 5 000 held-out rows take several seconds to learn, and the
// studio must let the user stop it at any moment. The learner checks before every fit; a single
// LP cannot be interrupted, and the slowest here (degree 8 in 3 inputs, BENCHMARKS.md) took up to
// 2.2 s on a loaded machine: that, with room for the load, is the bound.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "../support/datasets.hpp"
#include "learning_job.hpp"

namespace cocotte::studio {
namespace {

using Clock = std::chrono::steady_clock;

LearnRequest dev_rows(std::size_t rows) {
    LearnRequest request;
    request.title = "arm dev";
    request.source = run::FileSource{
        test_support::arm_file("dev.csv"), test_support::arm_file("dev-structure.txt"), rows, {}};
    return request;
}

// Waits until `job` has merged for `seconds`; false when it finished first.
bool merging_for(const LearningJob& job, double seconds) {
    const auto deadline = Clock::now() + std::chrono::seconds(300);
    Clock::time_point merging_since{};
    while (!job.finished() && Clock::now() < deadline) {
        if (job.phase() == "merging") {
            if (merging_since == Clock::time_point{}) merging_since = Clock::now();
            if (std::chrono::duration<double>(Clock::now() - merging_since).count() >= seconds) {
                return true;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
}

TEST(LearningJobCancel, FiveThousandArmRowsStopWithinTheSlowestLpAtAnyMoment) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    constexpr double kSlowestLpSeconds = 5.0;
    // Early in the merging (small sets, many cheap LPs) and later (large sets, the slow LPs).
    for (const double seconds : {0.5, 2.0, 4.0}) {
        LearningJob job(dev_rows(5000));
        if (!merging_for(job, seconds)) {
            // A fast machine may finish first: nothing is left to cancel then, but the first
            // moment is always within the merging.
            ASSERT_GT(seconds, 0.5) << "finished before " << seconds << " s of merging";
            std::cout << "finished before " << seconds << " s of merging\n";
            continue;
        }
        const auto asked = Clock::now();
        job.cancel();
        while (!job.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const double latency = std::chrono::duration<double>(Clock::now() - asked).count();
        EXPECT_TRUE(job.was_cancelled()) << "after " << seconds << " s";
        EXPECT_EQ(job.take_result(), nullptr);
        EXPECT_LT(latency, kSlowestLpSeconds)
            << "cancel after " << seconds << " s of merging took " << latency << " s";
        std::cout << "cancel after " << seconds << " s of merging: stopped in " << latency * 1000
                  << " ms\n";
    }
}

}  // namespace
}  // namespace cocotte::studio
