// Loading the theme's font into ImGui: the studio and `cocotte render` call it once at start.
#pragma once

#include <imgui.h>

#include <string>

namespace cocotte::views {

inline constexpr const char* kThemeFontFile = "DejaVuSans.ttf";  // in assets/fonts
inline constexpr float kThemeFontSize = 15.0f;                   // pixels, at UI scale 1

const ImWchar* glyph_ranges();
// Adds the theme font from `fonts_dir` (e.g. assets/fonts), or ImGui's default font when the
// file is missing; returns whether the theme font was found. Call before building the atlas.
bool add_theme_font(ImGuiIO& io, const std::string& fonts_dir);

}  // namespace cocotte::views
