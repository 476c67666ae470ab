// The side panel's "Compare" section: a second option set, learning both, leaving the compare.
#pragma once

#include "session.hpp"
#include "settings.hpp"

namespace cocotte::studio {

void compare_panel(Session& session, StudioSettings& settings);

}  // namespace cocotte::studio
