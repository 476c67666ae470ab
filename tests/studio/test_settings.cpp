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
    s.seed = 7;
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
    EXPECT_EQ(loaded.settings.seed, 7u);
    EXPECT_TRUE(loaded.settings.two_inputs);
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

TEST_F(SettingsFile, MissingFieldsKeepDefaults) {
    write(R"({"format": "cocotte-studio-settings", "session": {"scene": "step"}})");
    const LoadedSettings loaded = load_settings(file());
    EXPECT_TRUE(loaded.notice.empty());
    EXPECT_EQ(loaded.settings.scene, "step");
    EXPECT_EQ(loaded.settings.window_width, StudioSettings{}.window_width);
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
