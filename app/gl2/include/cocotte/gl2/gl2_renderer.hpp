// Renders ImGui draw data with OpenGL 2 like libimgui's opengl2 backend, but honouring
// ImDrawCmd::VtxOffset, so one draw list may hold more than 65 536 vertices (2400 points do).
#pragma once

#include <imgui.h>

namespace cocotte::gl2 {

// Call once after ImGui_ImplOpenGL2_Init: tells ImGui it may split big lists by vertex offset.
void enable_large_meshes();

// Replaces ImGui_ImplOpenGL2_RenderDrawData (whose GL calls it repeats for every command,
// offsetting the vertex pointers): same pixels, no 16-bit index limit.
void render_draw_data(const ImDrawData* draw_data);

}  // namespace cocotte::gl2
