// The ImGui context the views' tests draw into, built the way `cocotte render` builds its own.
#include "imgui_frame.hpp"

#include <cocotte/views/fonts.hpp>

#include "datasets.hpp"

namespace cocotte::test_support {

ImGuiFrame::ImGuiFrame(ImVec2 size, float ui_scale) : context_(ImGui::CreateContext()) {
    ImGui::SetCurrentContext(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    io.DisplaySize = size;
    theme_font_loaded_ = views::add_theme_font(io, asset("fonts"), ui_scale);
    io.Fonts->Build();
    ImGui::NewFrame();
}

ImGuiFrame::~ImGuiFrame() {
    ImGui::SetCurrentContext(context_);
    ImGui::EndFrame();
    ImGui::DestroyContext(context_);
}

}  // namespace cocotte::test_support
