// Loading the theme's font into ImGui: the studio and `cocotte render` call it once at start.
#pragma once

#include <imgui.h>

#include <filesystem>
#include <string>
#include <vector>

namespace cocotte::views {

inline constexpr const char* kThemeFontFile = "DejaVuSans.ttf";  // in assets/fonts
inline constexpr float kThemeFontSize = 15.0f;                   // pixels, at UI scale 1

// Where the theme font may be, in the order tried: beside an installed binary
// (`<exe folder>/../share/cocotte-studio/fonts`, the exe found through /proc/self/exe), then
// the source tree's assets/fonts, for a binary run from its build tree.
std::vector<std::filesystem::path> theme_font_dirs();

// The first of `dirs` that holds kThemeFontFile; throws std::runtime_error naming every folder
// tried when none does.
std::filesystem::path find_theme_fonts_dir(const std::vector<std::filesystem::path>& dirs);

const ImWchar* glyph_ranges();
// Adds the theme font from `fonts_dir` (e.g. assets/fonts) at kThemeFontSize * `ui_scale`
// pixels, or ImGui's default font (13 px at scale 1) when the file is missing; returns whether
// the theme font was found. Call before building the atlas.
bool add_theme_font(ImGuiIO& io, const std::string& fonts_dir, float ui_scale = 1.0f);

}  // namespace cocotte::views
