// Skill names in the studio's session: given to the shown model's skills, remembered in the
// settings for that source and that very set of points, and back when the same data is learned.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "session.hpp"

namespace cocotte::studio {
namespace {

class SkillNames : public ::testing::Test {
  protected:
    void learn(int points) {
        session_.set_parameter("points", points);
        const std::size_t runs = session_.finished_runs();
        session_.learn();
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while (session_.finished_runs() == runs && std::chrono::steady_clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            session_.poll();
        }
        ASSERT_GT(session_.finished_runs(), runs) << "learning did not finish";
        ASSERT_TRUE(session_.shown()->run.model.has_value()) << session_.error;
    }
    StudioSettings settings_;
    Session session_{settings_};
};

TEST_F(SkillNames, ANameSticksToItsSkillAndComesBackWithTheSameData) {
    ASSERT_TRUE(session_.open_scene("step"));
    learn(40);
    ASSERT_EQ(session_.skills().skills.size(), 2u);
    const run::SkillDescription low = session_.skills().skills[0];
    EXPECT_TRUE(low.name.empty());

    session_.rename_skill(low.id, "low");
    ASSERT_EQ(settings_.skill_names.size(), 1u);
    EXPECT_EQ(settings_.skill_names[0], (SkillNameEntry{"step", low.id, low.digest, "low"}));
    EXPECT_EQ(session_.skills().skills[0].name, "low");
    EXPECT_EQ(session_.skill_names().at(low.id), "low");
    // The views see it through the frame.
    const views::Frame frame = session_.frame(0.0, 0.0);
    ASSERT_NE(frame.skill_names, nullptr);
    EXPECT_EQ(frame.skill_names->at(low.id), "low");

    // Renaming replaces, it does not add.
    session_.rename_skill(low.id, "the low step");
    ASSERT_EQ(settings_.skill_names.size(), 1u);
    EXPECT_EQ(settings_.skill_names[0].name, "the low step");

    // Other data (fewer points): the id or the points differ, the name stays with its data.
    learn(30);
    for (const run::SkillDescription& skill : session_.skills().skills)
        EXPECT_TRUE(skill.name.empty()) << skill.id;
    EXPECT_TRUE(session_.skill_names().empty());
    EXPECT_EQ(settings_.skill_names.size(), 1u) << "kept for when that data comes back";

    // The same data again: the same skill, the same name.
    learn(40);
    EXPECT_EQ(session_.skill_names().at(low.id), "the low step");

    // An empty name forgets it; an id the model does not have changes nothing.
    session_.rename_skill(low.id, "");
    EXPECT_TRUE(settings_.skill_names.empty());
    EXPECT_TRUE(session_.skill_names().empty());
    session_.rename_skill(999999, "nothing");
    EXPECT_TRUE(settings_.skill_names.empty());
}

}  // namespace
}  // namespace cocotte::studio
