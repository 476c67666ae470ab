// The studio's keyboard: Space, arrows, Home/End, R, [ and ], Tab.
#pragma once

#include "session.hpp"
#include "settings.hpp"

namespace cocotte::studio {

// Acts on the keys pressed this frame, unless a text field has the keyboard.
void handle_keys(Session& session, StudioSettings& settings);

// For the help panel: one "key: action" line per binding.
const char* key_help();

}  // namespace cocotte::studio
