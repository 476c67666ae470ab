// The studio's session when things go wrong: a dataset that cannot be read and a learner that
// fails must show a message and leave the learned session on screen as it was.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <cocotte/linkage.hpp>

#include "../support/scratch.hpp"
#include "session.hpp"

namespace cocotte::studio {
namespace {

namespace fs = std::filesystem;

// Polls like the main loop until the running job has been taken.
void finish_job(Session& session) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    while (session.job() != nullptr && std::chrono::steady_clock::now() < deadline) {
        session.poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(session.job(), nullptr) << "the job did not finish";
}

class SessionErrors : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(session_.open_scene("step"));
        session_.set_parameter("points", 40);
        session_.learn();
        finish_job(session_);
        ASSERT_TRUE(session_.error.empty()) << session_.error;
        ASSERT_NE(session_.shown(), nullptr);
        ASSERT_TRUE(session_.shown()->run.model.has_value());
        steps_ = session_.shown()->run.timeline->steps();
        ASSERT_GT(steps_, 0u);
        session_.playback().seek(steps_ / 2);
    }

    // The learned step session, unchanged.
    void expect_learned_session_kept() const {
        ASSERT_NE(session_.shown(), nullptr);
        EXPECT_TRUE(session_.shown()->run.model.has_value());
        EXPECT_EQ(session_.shown()->run.data.size(), 40u);
        EXPECT_EQ(session_.shown()->run.timeline->steps(), steps_);
        EXPECT_EQ(session_.playback().step(), steps_ / 2);
    }

    test_support::ScratchDir scratch_;
    fs::path folder_ = scratch_.path();
    StudioSettings settings_;
    Session session_{settings_};
    std::size_t steps_ = 0;
};

TEST_F(SessionErrors, ADatasetThatCannotBeReadIsAMessage) {
    const fs::path csv = folder_ / "broken.csv";
    const fs::path structure = folder_ / "structure.txt";
    std::ofstream(structure) << "x\ny y_prec\n\ny\n";
    std::ofstream(csv) << "x,y,y_prec\n0.1,0.2,0.01\n0.2,abc,0.01\n";
    EXPECT_FALSE(session_.import_dataset(csv.string(), structure.string()));
    EXPECT_NE(session_.error.find("broken.csv:3"), std::string::npos) << session_.error;
    EXPECT_NE(session_.error.find("'y'"), std::string::npos) << session_.error;
    EXPECT_EQ(session_.source_name(), "step");
    expect_learned_session_kept();

    session_.error.clear();
    EXPECT_FALSE(session_.import_dataset((folder_ / "missing.csv").string(), structure.string()));
    EXPECT_NE(session_.error.find("missing.csv"), std::string::npos) << session_.error;
    expect_learned_session_kept();
}

TEST_F(SessionErrors, ALearnerErrorIsAMessageAndTheLastSessionStays) {
    // A valid file with one point more than the learner takes: reading works, learning fails.
    const fs::path csv = folder_ / "too-many.csv";
    const fs::path structure = folder_ / "structure.txt";
    std::ofstream(structure) << "x\ny y_prec\n\ny\n";
    {
        std::ofstream out(csv);
        out << "x,y,y_prec\n";
        for (std::size_t i = 0; i <= kMaxLinkagePoints; ++i) out << i << ",1,0.5\n";
    }
    ASSERT_TRUE(session_.import_dataset(csv.string(), structure.string())) << session_.error;
    session_.learn();
    finish_job(session_);
    EXPECT_NE(session_.error.find("Learning failed"), std::string::npos) << session_.error;
    EXPECT_NE(session_.error.find(std::to_string(kMaxLinkagePoints)), std::string::npos)
        << session_.error;
    expect_learned_session_kept();
}

}  // namespace
}  // namespace cocotte::studio
