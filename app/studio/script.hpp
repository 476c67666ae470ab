// Scripted input for `cocotte-studio --script FILE`: key presses, pointer moves and clicks,
// screenshots and state reports at given frames, so a test drives the studio as a user would
// and gets the same frames every run.
#pragma once

#include <imgui.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <cocotte/learn_options.hpp>

namespace cocotte::studio {

// One line of a script. Frames count from the first frame drawn with a learned result (1), the
// way --quit-after-frames does: learning takes a different time on every run, frames after it
// do not.
struct ScriptEvent {
    enum class Kind {
        key,
        move,
        click,
        screenshot,
        state,
        boxes,
        drop,
        explore,
        learner,
        learn,
        wait,
        quit
    };
    int frame = 1;
    Kind kind = Kind::state;
    std::string text;                // the key's name, the screenshot's file or explore's action
    std::vector<std::string> files;  // drop: the files dropped on the window, as given
    // learner: the learner flags set in the panel, as `cocotte learn` spells them
    std::vector<std::string> flags;
    ImVec2 at{0, 0};  // move and click: window pixels
    int line = 0;     // in the script file, for messages
};

struct Script {
    std::vector<ScriptEvent> events;  // in frame order, lines of one frame in file order
    // The events of `frame`.
    std::vector<const ScriptEvent*> at(int frame) const;
};

// The key names a script may press: Space, Left, Right, Home, End, R, [, ], Tab, Escape.
const std::vector<std::string>& script_key_names();

// Lines `FRAME key NAME`, `FRAME move X Y`, `FRAME click X Y` (move there and press the left
// button for that frame), `FRAME screenshot FILE`, `FRAME state` (one line on stdout),
// `FRAME boxes` (a `box` line on stdout per box on screen: the panel, the views' boxes),
// `FRAME drop FILE...` (the files dropped on the window, as a desktop would), `FRAME explore
// start|pause|resume|cancel` (Explore mode's buttons), `FRAME learner FLAGS...` (sets the
// "Parameters and learning" panel's learner options, as the same flags of `cocotte learn` would,
// over what the panel holds: `--mode cocotte-plus --batches 2`), `FRAME learn` (its Learn
// button), `FRAME wait` (the frames after it count
// only once no learning job, Analysis sweep or unpaused exploration is running: those take a
// different time on every run) and `FRAME quit`; blank lines and `#` comments are skipped.
// A key is down for its frame only, so the same key on two consecutive frames counts once: leave a
// frame between presses. Throws std::invalid_argument naming `name`, the line and what is wrong.
Script parse_script(std::string_view text, const std::string& name);
// The learner options `flags` (a `learner` line's) set over the panel's: `cocotte learn`'s own
// schema and ranges. Throws as run::parse_option_words does, naming the flag.
LearnOptions learner_flags(const std::vector<std::string>& flags, const LearnOptions& panel);

// Reads and parses the file; throws std::invalid_argument when it cannot be read.
Script load_script(const std::filesystem::path& path);

}  // namespace cocotte::studio
