// Key bindings. ImGui 1.86's GLFW backend stores keys by GLFW key code in io.KeysDown.
#include "keys.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace cocotte::studio {

void handle_keys(Session& session, StudioSettings& settings) {
    if (ImGui::GetIO().WantTextInput) return;
    Playback& playback = session.playback();
    const auto pressed = [](int key, bool repeat = false) {
        return ImGui::IsKeyPressed(key, repeat);
    };
    if (pressed(GLFW_KEY_SPACE)) playback.toggle();
    if (pressed(GLFW_KEY_RIGHT, true)) playback.step_forward();
    if (pressed(GLFW_KEY_LEFT, true)) playback.step_back();
    if (pressed(GLFW_KEY_HOME)) playback.first();
    if (pressed(GLFW_KEY_END)) playback.last();
    if (pressed(GLFW_KEY_R)) playback.restart();
    if (pressed(GLFW_KEY_LEFT_BRACKET)) session.open_neighbour_scene(-1);
    if (pressed(GLFW_KEY_RIGHT_BRACKET)) session.open_neighbour_scene(+1);
    if (pressed(GLFW_KEY_TAB)) settings.panels_visible = !settings.panels_visible;
}

const char* key_help() {
    return "Space   play / pause\n"
           "Left / Right   step back / forward\n"
           "Home / End   first / last step\n"
           "R   restart and play\n"
           "[ / ]   previous / next scene\n"
           "Tab   hide / show the panels\n"
           "Mouse: hover a point to read it,\n"
           "click it to replay the experiment,\n"
           "click or drag the timeline to seek.";
}

}  // namespace cocotte::studio
