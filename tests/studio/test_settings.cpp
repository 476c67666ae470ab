// The settings file: round trip, defaults, and a damaged file kept aside as .bad.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/scratch.hpp"
#include "settings.hpp"

namespace cocotte::studio {
namespace {

namespace fs = std::filesystem;

class SettingsFile : public ::testing::Test {
  protected:
    fs::path file() const { return dir_ / "cocotte-studio" / "settings.json"; }
    void write(const std::string& text) const {
        fs::create_directories(file().parent_path());
        std::ofstream(file()) << text;
    }
    test_support::ScratchDir scratch_;
    fs::path dir_ = scratch_.path();
};

TEST_F(SettingsFile, SavedSettingsLoadBackEqual) {
    StudioSettings s;
    s.window_width = 1280;
    s.window_height = 720;
    s.layout = "presentation";
    s.panels_visible = false;
    s.ui_scale = 1.5f;
    s.speed = 20.0;
    s.scene = "step";
    s.parameters = {{"points", 120.0}, {"noise", 0.02}};
    s.learner.forest_seed = 7;
    s.learner.distance.metric = Metric::euclidean;
    s.learner.distance.use_outputs = false;
    s.learner.trees = 12;
    s.learner.artifact_filter = false;
    s.learner.reference_fit = true;
    s.two_inputs = true;
    save_settings(file(), s);  // creates the folder
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty());
    EXPECT_EQ(loaded.settings.window_width, 1280);
    EXPECT_EQ(loaded.settings.window_height, 720);
    EXPECT_EQ(loaded.settings.layout, "presentation");
    EXPECT_FALSE(loaded.settings.panels_visible);
    EXPECT_FLOAT_EQ(loaded.settings.ui_scale, 1.5f);
    EXPECT_DOUBLE_EQ(loaded.settings.speed, 20.0);
    EXPECT_EQ(loaded.settings.scene, "step");
    EXPECT_EQ(loaded.settings.parameters, s.parameters);
    const LearnOptions& learner = loaded.settings.learner;
    EXPECT_EQ(learner.forest_seed, 7u);
    EXPECT_EQ(learner.distance.metric, Metric::euclidean);
    EXPECT_FALSE(learner.distance.use_outputs);
    EXPECT_EQ(learner.trees, 12);
    EXPECT_FALSE(learner.artifact_filter);
    EXPECT_TRUE(learner.reference_fit);
    EXPECT_TRUE(loaded.settings.two_inputs);
}

// A file written before the learner section: its session seed was the forest's.
TEST_F(SettingsFile, AnOldFileKeepsItsSeedAsTheForestSeed) {
    write(R"({"format": "cocotte-studio-settings", "version": 1,
              "session": {"scene": "step", "seed": 9}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty()) << loaded.notice;
    EXPECT_EQ(loaded.settings.learner.forest_seed, 9u);
    EXPECT_EQ(loaded.settings.learner.trees, LearnOptions{}.trees);
    EXPECT_EQ(loaded.settings.learner.distance.metric, LearnOptions{}.distance.metric);
}

TEST_F(SettingsFile, AnUnknownMetricIsDamage) {
    write(R"({"format": "cocotte-studio-settings", "learner": {"metric": "chebyshev"}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_NE(loaded.notice.find("chebyshev"), std::string::npos) << loaded.notice;
}

TEST_F(SettingsFile, MissingFileGivesDefaultsSilently) {
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty());
    EXPECT_EQ(loaded.settings.scene, "pusher-table");
    EXPECT_TRUE(loaded.writable);
}

TEST_F(SettingsFile, DamagedFileFallsBackAndIsKeptAside) {
    const std::string damaged = "{\"format\": \"cocotte-studio-settings\", \"window\": {";
    write(damaged);
    const LoadedSettings loaded = load_settings(file());
    EXPECT_NE(loaded.notice.find("damaged"), std::string::npos) << loaded.notice;
    EXPECT_NE(loaded.notice.find(".bad"), std::string::npos) << loaded.notice;
    EXPECT_EQ(loaded.settings.window_width, StudioSettings{}.window_width);
    EXPECT_TRUE(loaded.writable);
    EXPECT_FALSE(fs::exists(file()));
    fs::path aside = file();
    aside += ".bad";
    EXPECT_EQ(test_support::read_text(aside), damaged);
}

TEST_F(SettingsFile, WrongTypeCountsAsDamage) {
    write(R"({"format": "cocotte-studio-settings", "window": {"width": "wide"}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_FALSE(loaded.notice.empty());
    EXPECT_EQ(loaded.settings.window_width, StudioSettings{}.window_width);
}

TEST_F(SettingsFile, ForeignJsonCountsAsDamage) {
    write(R"({"something": "else"})");
    EXPECT_FALSE(load_settings(file()).notice.empty());
}

TEST_F(SettingsFile, OutOfRangeValuesAreClampedNotDamage) {
    write(R"({"format": "cocotte-studio-settings", "window": {"width": 5, "height": 100000},
              "layout": {"ui_scale": 40}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty()) << loaded.notice;
    EXPECT_EQ(loaded.settings.window_width, 320);
    EXPECT_EQ(loaded.settings.window_height, 16384);
    EXPECT_FLOAT_EQ(loaded.settings.ui_scale, 3.0f);
}

TEST_F(SettingsFile, TheReplaySpeedRoundTripsAndAnUnofferedOneFallsBackToTheDefault) {
    StudioSettings s;
    EXPECT_EQ(s.replay_speed, views::kDefaultReplaySpeed);
    s.replay_speed = 0.25;
    save_settings(file(), s);
    EXPECT_DOUBLE_EQ(load_settings(file()).settings.replay_speed, 0.25);
    // A hand-edited speed the combo does not offer would be selected in none of its entries.
    write(R"({"format": "cocotte-studio-settings", "playback": {"replay_speed": 3}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty()) << loaded.notice;
    EXPECT_DOUBLE_EQ(loaded.settings.replay_speed, views::kDefaultReplaySpeed);
}

TEST_F(SettingsFile, MissingFieldsKeepDefaults) {
    write(R"({"format": "cocotte-studio-settings", "session": {"scene": "step"}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty());
    EXPECT_EQ(loaded.settings.scene, "step");
    EXPECT_EQ(loaded.settings.window_width, StudioSettings{}.window_width);
}

TEST_F(SettingsFile, SkillNamesAndTheExplanationRoundTrip) {
    StudioSettings s;
    s.explanation = views::Explanation::detail;
    s.skill_names = {{"pusher-table", 596, "0123456789abcdef", "pushed"},
                     {"pusher-table", 582, "fedcba9876543210", "untouched"},
                     {"training.csv", 590, "00000000000000ff", "reach up, q1_4"}};
    save_settings(file(), s);
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty()) << loaded.notice;
    EXPECT_EQ(loaded.settings.skill_names, s.skill_names);
    EXPECT_EQ(loaded.settings.explanation, views::Explanation::detail);
    // The default is the views' own.
    EXPECT_EQ(StudioSettings{}.explanation, views::ViewSettings{}.explanation);
    EXPECT_TRUE(StudioSettings{}.skill_names.empty());
}

TEST_F(SettingsFile, ABadSkillNameIsLeftOutWithAMessageAndTheRestKept) {
    write(R"({"format": "cocotte-studio-settings", "session": {"scene": "step"},
              "skill_names": [
                {"source": "step", "skill": 76, "digest": "00000000000000aa", "name": "low"},
                {"source": "step", "skill": "seventy-seven", "digest": "b", "name": "high"},
                {"source": "step", "skill": -3, "digest": "c", "name": "negative"},
                {"source": "step", "skill": 78, "name": "no digest"},
                "just a string",
                {"source": "step", "skill": 79, "digest": "d", "name": "fine too"}]})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_EQ(loaded.settings.scene, "step") << "the rest of the file counts";
    ASSERT_EQ(loaded.settings.skill_names.size(), 2u);
    EXPECT_EQ(loaded.settings.skill_names[0].name, "low");
    EXPECT_EQ(loaded.settings.skill_names[1].name, "fine too");
    EXPECT_NE(loaded.notice.find("4 skill names were left out"), std::string::npos)
        << loaded.notice;
    EXPECT_NE(loaded.notice.find("entry 2: \"skill\" must be a set id"), std::string::npos)
        << loaded.notice;
    EXPECT_NE(loaded.notice.find("entry 5: not an object"), std::string::npos) << loaded.notice;
    EXPECT_NE(loaded.notice.find(file().string()), std::string::npos) << loaded.notice;
    EXPECT_TRUE(fs::exists(file())) << "not damage: the file is not set aside";
    EXPECT_TRUE(loaded.writable);
}

TEST_F(SettingsFile, SkillNamesThatAreNoListAndUnknownExplanationsAreDamage) {
    write(R"({"format": "cocotte-studio-settings", "skill_names": {"596": "pushed"}})");
    EXPECT_NE(load_settings(file()).notice.find("skill_names is not a list"), std::string::npos);
    write(R"({"format": "cocotte-studio-settings", "layout": {"explanation": "poetry"}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_NE(loaded.notice.find("unknown explanation 'poetry'"), std::string::npos)
        << loaded.notice;
    EXPECT_EQ(loaded.settings.explanation, views::ViewSettings{}.explanation);
}

TEST(SettingsPath, FollowsXdgConfigHome) {
    const char* old = std::getenv("XDG_CONFIG_HOME");
    const std::string saved = old ? old : "";
    ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(default_settings_path(), fs::path("/tmp/xdg-test/cocotte-studio/settings.json"));
    if (old) {
        ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
    } else {
        ::unsetenv("XDG_CONFIG_HOME");
    }
}

}  // namespace
}  // namespace cocotte::studio
