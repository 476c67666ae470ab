// libFuzzer target: parse_script (the studio's `--script FILE`, app/studio/script.cpp) on
// arbitrary bytes. Bad input must end in std::invalid_argument whose message starts with the
// script's name and a line of the text; a script that is read holds only events the studio can
// play: frames from 1 in order, known keys and actions, pixels from 0, learner flags it accepts.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.hpp"
#include "script.hpp"

namespace {

using cocotte::studio::ScriptEvent;

std::size_t line_count(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
}

// "fuzz.script line N: what", N a line of the text.
bool names_the_line(const std::string& message, std::size_t lines) {
    const std::string prefix = "fuzz.script line ";
    if (message.rfind(prefix, 0) != 0) return false;
    std::size_t at = prefix.size();
    std::size_t line = 0;
    while (at < message.size() && message[at] >= '0' && message[at] <= '9' && line <= lines) {
        line = line * 10 + static_cast<std::size_t>(message[at++] - '0');
    }
    return line >= 1 && line <= lines && message.compare(at, 2, ": ") == 0 &&
           message.size() > at + 2;
}

void check_event(const ScriptEvent& event, std::size_t lines) {
    FUZZ_CHECK(event.frame >= 1);
    FUZZ_CHECK(event.line >= 1 && static_cast<std::size_t>(event.line) <= lines);
    switch (event.kind) {
        case ScriptEvent::Kind::key: {
            const auto& keys = cocotte::studio::script_key_names();
            FUZZ_CHECK(std::find(keys.begin(), keys.end(), event.text) != keys.end());
            break;
        }
        case ScriptEvent::Kind::move:
        case ScriptEvent::Kind::click:
            FUZZ_CHECK(event.at.x >= 0 && event.at.y >= 0);
            break;
        case ScriptEvent::Kind::screenshot:
            FUZZ_CHECK(!event.text.empty());
            break;
        case ScriptEvent::Kind::drop:
            FUZZ_CHECK(!event.files.empty());
            break;
        case ScriptEvent::Kind::explore:
            FUZZ_CHECK(event.text == "start" || event.text == "pause" || event.text == "resume" ||
                       event.text == "cancel");
            break;
        case ScriptEvent::Kind::learner:
            // The studio applies these over the panel's options when the frame comes.
            FUZZ_CHECK(!event.flags.empty());
            (void)cocotte::studio::learner_flags(event.flags, cocotte::LearnOptions{});
            break;
        default:
            break;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = cocotte::fuzz::as_text(data, size);
    const std::size_t lines = line_count(text);
    cocotte::studio::Script script;
    try {
        script = cocotte::studio::parse_script(text, "fuzz.script");
    } catch (const std::invalid_argument& error) {
        FUZZ_CHECK(names_the_line(error.what(), lines));
        return 0;
    }
    for (std::size_t i = 0; i < script.events.size(); ++i) {
        check_event(script.events[i], lines);
        if (i > 0) {
            const ScriptEvent& before = script.events[i - 1];
            const ScriptEvent& event = script.events[i];
            // Frame order, and file order within a frame.
            FUZZ_CHECK(before.frame < event.frame ||
                       (before.frame == event.frame && before.line <= event.line));
        }
    }
    if (!script.events.empty()) {
        const int first = script.events.front().frame;
        FUZZ_CHECK(script.at(first).size() >= 1 && script.at(first).front() == &script.events[0]);
    }
    return 0;
}
