// The studio's command line, so a test or a person can script it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <cocotte/run/options.hpp>

namespace cocotte::studio {

struct StudioOptions {
    std::string scene;  // empty: the last session's, else the default scene
    std::string data;   // an import instead of a scene (with `structure`)
    std::string structure;
    // The options schema's learner and scene options (cocotte/run/options.hpp).
    run::SharedOptions shared{run::OptionGroups{.learner = true, .scene = true}};
    std::string output;      // the output plotted, by name; empty: the first
    std::string save_model;  // written when the first learning run ends
    bool play = false;
    std::string screenshot;      // written after the last frame when set
    int quit_after_frames = -1;  // frames after the first learning ends; -1: run until closed
    int max_frames = -1;         // quit after N frames in all, learned or not; -1: no cap
    bool frame_stats = false;
    std::string script;   // a file of timed key presses, pointer moves, clicks and screenshots
    std::string layout;   // empty: the remembered one
    std::string explain;  // the captions' words, "class" or "detail"; empty: the remembered one
    std::optional<int> width;
    std::optional<int> height;
    std::optional<int> ui_scale_percent;  // replaces the remembered UI scale (100: 1x)
    std::string replay_speed;             // e.g. "0.5" or "0.5x"; empty: the remembered one
    // Opens the Analysis panel with this sweep (apply_analysis_spec) and runs it at once.
    std::string analysis;
    // Opens Explore mode with this exploration (apply_explore_spec) and starts it once the
    // first learning run ends.
    std::string explore;
    // Two NAME=LEARN OPTIONS: once the first learning run ends, learn both and show them side
    // by side (compare mode); scripts count their frames from the compare's end.
    std::vector<std::string> compare;
};

struct ParsedOptions {
    StudioOptions options;
    std::optional<int> exit_code;  // set when the program should stop (help, bad arguments)
};

ParsedOptions parse_options(int argc, char** argv);

}  // namespace cocotte::studio
