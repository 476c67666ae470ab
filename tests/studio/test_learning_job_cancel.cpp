// Cancelling a long learning: the arm's 5 000 held-out rows take over a minute to learn on this
// kind of machine, and the studio must let the user stop it at any moment. A single LP cannot be
// interrupted, so the bound is on the slowest step the learner takes between two cancel checks.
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

TEST(LearningJobCancel, FiveThousandArmRowsStopWithinASecondAtAnyMoment) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    // Early in the merging (small sets, many cheap LPs) and later (large sets, the slow LPs).
    for (const double seconds : {0.5, 3.0, 8.0}) {
        LearningJob job(dev_rows(5000));
        ASSERT_TRUE(merging_for(job, seconds)) << "finished before " << seconds << " s of merging";
        const auto asked = Clock::now();
        job.cancel();
        while (!job.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const double latency = std::chrono::duration<double>(Clock::now() - asked).count();
        EXPECT_TRUE(job.was_cancelled()) << "after " << seconds << " s";
        EXPECT_EQ(job.take_result(), nullptr);
        EXPECT_LT(latency, 1.0) << "cancel after " << seconds << " s of merging took " << latency
                                << " s";
        std::cout << "cancel after " << seconds << " s of merging: stopped in " << latency * 1000
                  << " ms\n";
    }
}

}  // namespace
}  // namespace cocotte::studio
