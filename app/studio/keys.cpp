// Key bindings. ImGui 1.86's GLFW backend stores keys by GLFW key code in io.KeysDown.
#include "keys.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace cocotte::studio {

KeyPresses read_keys() {
    KeyPresses keys;
    if (ImGui::GetIO().WantTextInput) return keys;
    const auto pressed = [](int key, bool repeat = false) {
        return ImGui::IsKeyPressed(key, repeat);
    };
    keys.play_pause = pressed(GLFW_KEY_SPACE);
    keys.step_forward = pressed(GLFW_KEY_RIGHT, true);
    keys.step_back = pressed(GLFW_KEY_LEFT, true);
    keys.first = pressed(GLFW_KEY_HOME);
    keys.last = pressed(GLFW_KEY_END);
    keys.restart = pressed(GLFW_KEY_R);
    keys.previous_scene = pressed(GLFW_KEY_LEFT_BRACKET);
    keys.next_scene = pressed(GLFW_KEY_RIGHT_BRACKET);
    keys.toggle_panels = pressed(GLFW_KEY_TAB);
    keys.unpin = pressed(GLFW_KEY_ESCAPE);
    return keys;
}

void handle_keys(Session& session, StudioSettings& settings) {
    apply_keys(read_keys(), session, settings);
}

std::optional<int> glfw_key(std::string_view name) {
    static constexpr struct {
        const char* name;
        int key;
    } kKeys[] = {{"Space", GLFW_KEY_SPACE},    {"Left", GLFW_KEY_LEFT},
                 {"Right", GLFW_KEY_RIGHT},    {"Home", GLFW_KEY_HOME},
                 {"End", GLFW_KEY_END},        {"R", GLFW_KEY_R},
                 {"[", GLFW_KEY_LEFT_BRACKET}, {"]", GLFW_KEY_RIGHT_BRACKET},
                 {"Tab", GLFW_KEY_TAB},        {"Escape", GLFW_KEY_ESCAPE}};
    for (const auto& k : kKeys) {
        if (name == k.name) return k.key;
    }
    return std::nullopt;
}

const char* key_help() {
    return "Space   play / pause\n"
           "Left / Right   step back / forward\n"
           "Home / End   first / last step\n"
           "R   restart and play\n"
           "[ / ]   previous / next scene\n"
           "Tab   hide / show the panels\n"
           "Mouse: hover a point to read it,\n"
           "click it to replay the experiment\n"
           "and pin its set in the inspector;\n"
           "Esc or a click on empty space unpins;\n"
           "click or drag the timeline to seek.";
}

}  // namespace cocotte::studio
