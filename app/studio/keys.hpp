// The studio's keyboard: Space, arrows, Home/End, R, [ and ], Tab.
#pragma once

#include <optional>
#include <string_view>

#include "interaction.hpp"
#include "session.hpp"
#include "settings.hpp"

namespace cocotte::studio {

// The bound keys ImGui saw pressed this frame; none while a text field has the keyboard.
KeyPresses read_keys();
void handle_keys(Session& session, StudioSettings& settings);

// The GLFW key code of a bound key by its script name ("Space", "Left", "Right", "Home", "End",
// "R", "[", "]", "Tab"), for scripted runs that press keys through ImGui's io.
std::optional<int> glfw_key(std::string_view name);

// For the help panel: one "key: action" line per binding.
const char* key_help();

}  // namespace cocotte::studio
