// Parsing studio scripts: whitespace-separated words, one event per line.
#include "script.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <cocotte/run/option_set.hpp>

namespace cocotte::studio {
namespace {

std::vector<std::string> words_of(std::string_view line) {
    std::vector<std::string> words;
    std::istringstream in{std::string(line)};
    for (std::string word; in >> word;) words.push_back(word);
    return words;
}

template <typename Number>
bool parse_number(const std::string& text, Number& value) {
    const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && stop == text.data() + text.size();
}

std::string joined_keys() {
    std::string list;
    for (const auto& name : script_key_names()) list += (list.empty() ? "" : ", ") + name;
    return list;
}

}  // namespace

const std::vector<std::string>& script_key_names() {
    static const std::vector<std::string> names = {"Space", "Left", "Right", "Home", "End",
                                                   "R",     "[",    "]",     "Tab",  "Escape"};
    return names;
}

std::vector<const ScriptEvent*> Script::at(int frame) const {
    std::vector<const ScriptEvent*> list;
    for (const ScriptEvent& event : events) {
        if (event.frame == frame) list.push_back(&event);
    }
    return list;
}

Script parse_script(std::string_view text, const std::string& name) {
    Script script;
    int number = 0;
    for (std::size_t start = 0; start <= text.size();) {
        std::size_t stop = text.find('\n', start);
        if (stop == std::string_view::npos) stop = text.size();
        std::string_view line = text.substr(start, stop - start);
        start = stop + 1;
        ++number;
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
            line = line.substr(0, hash);
        }
        const std::vector<std::string> words = words_of(line);
        if (words.empty()) continue;
        const auto fail = [&](const std::string& what) {
            throw std::invalid_argument(name + " line " + std::to_string(number) + ": " + what);
        };
        ScriptEvent event;
        event.line = number;
        if (!parse_number(words[0], event.frame) || event.frame < 1) {
            fail("a line starts with a frame number from 1, got '" + words[0] + "'");
        }
        if (words.size() < 2) fail("a frame number needs a command after it");
        const std::string& command = words[1];
        const auto expect_words = [&](std::size_t count, const char* usage) {
            if (words.size() != count) fail(std::string("expected '") + usage + "'");
        };
        if (command == "key") {
            expect_words(3, "FRAME key NAME");
            const auto& keys = script_key_names();
            if (std::find(keys.begin(), keys.end(), words[2]) == keys.end()) {
                fail("unknown key '" + words[2] + "' (keys: " + joined_keys() + ")");
            }
            event.kind = ScriptEvent::Kind::key;
            event.text = words[2];
        } else if (command == "move" || command == "click") {
            expect_words(4, command == "move" ? "FRAME move X Y" : "FRAME click X Y");
            int x = 0;
            int y = 0;
            if (!parse_number(words[2], x) || !parse_number(words[3], y) || x < 0 || y < 0) {
                fail("X and Y are whole pixels from 0, got '" + words[2] + " " + words[3] + "'");
            }
            event.kind = command == "move" ? ScriptEvent::Kind::move : ScriptEvent::Kind::click;
            event.at = ImVec2(static_cast<float>(x), static_cast<float>(y));
        } else if (command == "screenshot") {
            expect_words(3, "FRAME screenshot FILE");
            event.kind = ScriptEvent::Kind::screenshot;
            event.text = words[2];
        } else if (command == "boxes") {
            expect_words(2, "FRAME boxes");
            event.kind = ScriptEvent::Kind::boxes;
        } else if (command == "drop") {
            if (words.size() < 3) fail("expected 'FRAME drop FILE...'");
            event.kind = ScriptEvent::Kind::drop;
            event.files.assign(words.begin() + 2, words.end());
        } else if (command == "explore") {
            const std::vector<std::string> actions = {"start", "pause", "resume", "cancel"};
            if (words.size() != 3 ||
                std::find(actions.begin(), actions.end(), words[2]) == actions.end()) {
                fail("expected 'FRAME explore start|pause|resume|cancel'");
            }
            event.kind = ScriptEvent::Kind::explore;
            event.text = words[2];
        } else if (command == "learner") {
            if (words.size() < 3) fail("expected 'FRAME learner FLAGS...'");
            event.kind = ScriptEvent::Kind::learner;
            event.flags.assign(words.begin() + 2, words.end());
            try {
                learner_flags(event.flags, LearnOptions{});
            } catch (const std::exception& error) {
                fail(error.what());
            }
        } else if (command == "learn") {
            expect_words(2, "FRAME learn");
            event.kind = ScriptEvent::Kind::learn;
        } else if (command == "wait") {
            expect_words(2, "FRAME wait");
            event.kind = ScriptEvent::Kind::wait;
        } else if (command == "state" || command == "quit") {
            expect_words(2, command == "state" ? "FRAME state" : "FRAME quit");
            event.kind = command == "state" ? ScriptEvent::Kind::state : ScriptEvent::Kind::quit;
        } else {
            fail("unknown command '" + command +
                 "' (key, move, click, screenshot, state, boxes, drop, explore, learner, learn, "
                 "wait, quit)");
        }
        script.events.push_back(std::move(event));
    }
    std::stable_sort(script.events.begin(), script.events.end(),
                     [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
    return script;
}

LearnOptions learner_flags(const std::vector<std::string>& flags, const LearnOptions& panel) {
    return run::parse_option_words("learner", flags, panel,
                                   "the scene's or the import's, not the learner's");
}

Script load_script(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument("cannot read the script " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return parse_script(text.str(), path.string());
}

}  // namespace cocotte::studio
