// The worker thread: a preview, then the learned session; errors and cancels as values.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "learning_job.hpp"

namespace cocotte::studio {
namespace {

LearnRequest step_request(int points) {
    LearnRequest request;
    request.title = "step";
    request.source = run::SceneSource{"step", {{"points", points}}};
    return request;
}

void wait_for(const LearningJob& job) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!job.finished() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(job.finished());
}

TEST(LearningJob, LearnsOnItsThreadAndHandsOverTheSession) {
    ASSERT_NE(scenes::find_scene("step"), nullptr);
    LearningJob job(step_request(60));
    wait_for(job);
    EXPECT_TRUE(job.error().empty()) << job.error();
    std::unique_ptr<LearnedSession> preview = job.take_preview();
    ASSERT_NE(preview, nullptr);
    EXPECT_EQ(preview->run.timeline->steps(), 0u);
    EXPECT_FALSE(preview->run.model.has_value());
    std::unique_ptr<LearnedSession> result = job.take_result();
    ASSERT_NE(result, nullptr);
    EXPECT_EQ(result->run.data.size(), 60u);
    EXPECT_GT(result->run.timeline->steps(), 0u);
    ASSERT_TRUE(result->run.model.has_value());
    EXPECT_EQ(result->views.complexity.totals.size(), result->run.timeline->steps() + 1);
    EXPECT_TRUE(result->views.domains.has_value());
    EXPECT_EQ(job.take_result(), nullptr);  // taken once
}

TEST(LearningJob, AGenerationErrorIsAMessage) {
    LearnRequest request = step_request(60);
    request.source = run::FileSource{
        "missing.csv", std::string(COCOTTE_ASSETS_DIR) + "/examples/step/structure.txt", {}, {}};
    LearningJob job(std::move(request));
    wait_for(job);
    EXPECT_EQ(job.take_result(), nullptr);
    EXPECT_NE(job.error().find("missing.csv"), std::string::npos);
    EXPECT_FALSE(job.was_cancelled());
}

TEST(LearningJob, CancelStopsTheLearner) {
    LearningJob job(step_request(3000));
    job.cancel();
    wait_for(job);
    EXPECT_EQ(job.take_result(), nullptr);
    EXPECT_TRUE(job.was_cancelled());
    EXPECT_TRUE(job.error().empty());
}

TEST(LearningJob, DestroyingARunningJobJoinsIt) {
    const auto start = std::chrono::steady_clock::now();
    { LearningJob job(step_request(3000)); }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
}

}  // namespace
}  // namespace cocotte::studio
