// The settings file: round trip, defaults, and a damaged file kept aside as .bad.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/scratch.hpp"
#include "settings.hpp"

#include <cocotte/run/options.hpp>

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

// The learner's modes of the panel (issue 15): every one a user can set is saved and read back.
TEST_F(SettingsFile, TheLearnersModesRoundTrip) {
    StudioSettings s;
    LearnOptions& o = s.learner;
    o.mode = LearnMode::cocotte_plus;
    o.plus_passes = PlusPasses::until_stable;
    o.forest_depth = 7;
    o.precision_scale = 0.5;
    o.batches.every = 25;
    o.neighbours = 9;
    o.neighbour_margin = 0.25;
    o.drop_outliers = true;
    o.outlier_max_points = 3;
    save_settings(file(), s);
    LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty()) << loaded.notice;
    const LearnOptions& back = loaded.settings.learner;
    EXPECT_EQ(back.mode, LearnMode::cocotte_plus);
    EXPECT_EQ(back.plus_passes, PlusPasses::until_stable);
    EXPECT_EQ(back.forest_depth, 7);
    EXPECT_DOUBLE_EQ(back.precision_scale, 0.5);
    EXPECT_EQ(back.batches.count, 1u);
    EXPECT_EQ(back.batches.every, 25u);
    EXPECT_EQ(back.neighbours, 9u);
    EXPECT_DOUBLE_EQ(back.neighbour_margin, 0.25);
    EXPECT_TRUE(back.drop_outliers);
    EXPECT_EQ(back.outlier_max_points, 3u);
    // K batches, the other way to say batches.
    o.batches = BatchOptions{};
    o.batches.count = 4;
    save_settings(file(), s);
    loaded = load_settings(file());
    EXPECT_EQ(loaded.settings.learner.batches.count, 4u);
    EXPECT_EQ(loaded.settings.learner.batches.every, 0u);
    EXPECT_EQ(settings_to_json(loaded.settings), settings_to_json(s));
}

// A file from before the modes (the learner section as it was) loads with LearnOptions' own
// defaults for them: whatever those are, they flow through.
TEST_F(SettingsFile, AFileFromBeforeTheModesLoadsWithTheirDefaults) {
    write(R"({"format": "cocotte-studio-settings", "version": 1,
              "learner": {"metric": "euclidean", "distance_outputs": true, "trees": 20,
                          "artifact_filter": false, "reference_fit": false, "forest_seed": 4}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty()) << loaded.notice;
    const LearnOptions& o = loaded.settings.learner;
    const LearnOptions defaults;
    EXPECT_EQ(o.distance.metric, Metric::euclidean);
    EXPECT_EQ(o.trees, 20);
    EXPECT_FALSE(o.artifact_filter);
    EXPECT_EQ(o.forest_seed, 4u);
    EXPECT_EQ(o.mode, defaults.mode);
    EXPECT_EQ(o.plus_passes, defaults.plus_passes);
    EXPECT_EQ(o.forest_depth, defaults.forest_depth);
    EXPECT_DOUBLE_EQ(o.precision_scale, defaults.precision_scale);
    EXPECT_EQ(o.batches.count, defaults.batches.count);
    EXPECT_EQ(o.batches.every, defaults.batches.every);
    EXPECT_EQ(o.neighbours, defaults.neighbours);
    EXPECT_DOUBLE_EQ(o.neighbour_margin, defaults.neighbour_margin);
    EXPECT_EQ(o.drop_outliers, defaults.drop_outliers);
    EXPECT_EQ(o.outlier_max_points, defaults.outlier_max_points);
}

// Hand-edited values: an unknown mode is damage (as an unknown metric), numbers beyond the
// command line's ranges are clamped into them, a negative count does not wrap around.
TEST_F(SettingsFile, TheModesAreCheckedAndClampedToTheCommandLinesRanges) {
    write(R"({"format": "cocotte-studio-settings", "learner": {"mode": "cocotte-pro"}})");
    EXPECT_NE(load_settings(file()).notice.find("cocotte-pro"), std::string::npos);
    write(R"({"format": "cocotte-studio-settings", "learner": {"plus_passes": "twice"}})");
    EXPECT_NE(load_settings(file()).notice.find("twice"), std::string::npos);
    write(R"({"format": "cocotte-studio-settings", "learner": {"forest_depth": 500,
              "precision_scale": 0, "neighbours": -3, "neighbour_margin": 2,
              "outlier_max_points": 0, "batches": {"count": 0, "every": -1}}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty()) << loaded.notice;
    const LearnOptions& o = loaded.settings.learner;
    EXPECT_EQ(o.forest_depth, kMaxForestDepth);
    EXPECT_DOUBLE_EQ(o.precision_scale, kMinPrecisionScale);
    EXPECT_EQ(o.neighbours, 0u);
    EXPECT_DOUBLE_EQ(o.neighbour_margin, run::kMaxNeighbourMargin);
    EXPECT_EQ(o.outlier_max_points, 1u);
    EXPECT_EQ(o.batches.count, 1u);
    EXPECT_EQ(o.batches.every, 0u);
    write(R"({"format": "cocotte-studio-settings", "learner": {"batches": 3}})");
    EXPECT_NE(load_settings(file()).notice.find("batches"), std::string::npos);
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

// Found by fuzz_settings (tests/fuzz/regressions/settings/): a width of 1e300 was converted to
// an int (undefined behaviour), a seed of -1 wrapped round to 2^64 - 1, and the notice of a wrong
// type or a number beyond a double named neither the field nor the line.
TEST_F(SettingsFile, DamageNamesTheFieldOrTheLine) {
    const auto notice_of = [&](const std::string& text) {
        write(text);
        const LoadedSettings loaded = load_settings(file());
        EXPECT_EQ(loaded.settings.window_width, StudioSettings{}.window_width);
        EXPECT_EQ(loaded.settings.learner.forest_seed, StudioSettings{}.learner.forest_seed);
        return loaded.notice;
    };
    const std::string format = R"({"format": "cocotte-studio-settings", )";
    std::string notice = notice_of(format + R"("window": {"width": 1e300}})");
    EXPECT_NE(notice.find(file().string()), std::string::npos) << notice;
    EXPECT_NE(notice.find("window.width: the number 1e+300 is out of range"), std::string::npos)
        << notice;
    notice = notice_of(format + R"("learner": {"forest_seed": -1}})");
    EXPECT_NE(notice.find("learner.forest_seed: the number -1 is out of range"), std::string::npos)
        << notice;
    notice = notice_of(format + R"("window": {"width": "wide"}})");
    EXPECT_NE(notice.find("window.width: [json.exception.type_error"), std::string::npos) << notice;
    notice = notice_of(format + R"("learner": {"batches": {"count": true}}})");
    EXPECT_NE(notice.find("learner.batches.count: "), std::string::npos) << notice;
    notice = notice_of(format + "\n\"playback\": {\"speed\": 1e400}}");
    EXPECT_NE(notice.find("line 2: a number beyond the range of a double (1e400)"),
              std::string::npos)
        << notice;
    notice = notice_of(R"({"format": 3})");
    EXPECT_NE(notice.find("format: not a cocotte-studio settings file"), std::string::npos)
        << notice;
    // Within the type, beyond the studio's range: clamped, not damage.
    write(format +
          R"("window": {"width": 2147483647}, "learner": {"forest_seed": 18446744073709551615}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty()) << loaded.notice;
    EXPECT_EQ(loaded.settings.window_width, 16384);
    EXPECT_EQ(loaded.settings.learner.forest_seed, 18446744073709551615ull);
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
