// What the studio remembers between runs (window, layout, last session) and its JSON file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <cocotte/ids.hpp>
#include <cocotte/learn_options.hpp>
#include <cocotte/views/views.hpp>

namespace cocotte::studio {

// A name the user gave a skill. It belongs to the data it was given for: the source (the scene's
// name or the imported file's) and the skill's id and points (run::points_digest), so another
// seed, option or file that reuses the id for another set does not inherit it.
struct SkillNameEntry {
    std::string source;
    SetId skill = 0;
    std::string digest;
    std::string name;
    bool operator==(const SkillNameEntry&) const = default;
};

struct StudioSettings {
    int window_width = 1600;
    int window_height = 900;
    std::string layout = "studio";  // a cocotte::views layout name
    bool panels_visible = true;
    float ui_scale = 1.0f;
    float panel_width = 300.0f;  // pixels at scale 1: leaves the views most of a 1280 screen
    double speed = 8.0;          // steps per second
    double replay_speed = views::kDefaultReplaySpeed;  // the scene view's (views::replay_speeds)

    // The last session: a registered scene, or an imported dataset when `imported`.
    std::string scene = "pusher-table";
    std::map<std::string, double> parameters;  // that scene's, by name (its seed among them)
    LearnOptions learner;                      // the forest seed among them
    bool imported = false;
    std::string import_csv = "../shared/datasets/arm-2016/training.csv";
    std::string import_structure = "../shared/datasets/arm-2016/structure.txt";

    // The data view.
    bool two_inputs = false;
    int input_x = 0;
    int input_y = 1;

    // The captions' words; the views' default.
    views::Explanation explanation = views::ViewSettings{}.explanation;
    std::vector<SkillNameEntry> skill_names;  // in the order given
};

struct LoadedSettings {
    StudioSettings settings;
    // Empty when the file was fine or absent; else what happened, for the UI to show.
    std::string notice;
    // False when a damaged file could not be moved aside: then it must not be overwritten.
    bool writable = true;
};

// $XDG_CONFIG_HOME/cocotte-studio/settings.json, else ~/.config/cocotte-studio/settings.json,
// else settings.json in the working folder when neither variable is set.
std::filesystem::path default_settings_path();

// A missing file gives the defaults silently. A file that cannot be read or parsed, or holds
// a value of the wrong type, gives the defaults and a notice, and is renamed to `<file>.bad`
// (replacing an older .bad) so the user's file is never silently lost. The notice names the
// file and the field ("learner.trees: ...") or, for text that is not JSON, the line and column.
// Out-of-range numbers are clamped: a window larger than the screen is not damage; a number the
// field cannot hold at all (a width beyond an int, a negative seed) is.
LoadedSettings load_settings(const std::filesystem::path& path);

// Creates the folder if needed and writes through a temporary file (never a partial file).
// Throws std::runtime_error (or cocotte::InputError) when the file cannot be written.
void save_settings(const std::filesystem::path& path, const StudioSettings& settings);

std::string settings_to_json(const StudioSettings& settings);
// Throws on malformed text or a wrong type, the message starting with the field's name
// ("window.width: ..."); missing fields keep their defaults.
// A skill name entry that is not an object with a string "source", "digest" and "name" and a
// whole "skill" id is left out (it would be dropped at the next save) and described in
// `skipped`, when given: one bad name does not cost the rest of the settings.
StudioSettings settings_from_json(const std::string& text, std::string* skipped = nullptr);

}  // namespace cocotte::studio
