// An ImGui context with the theme font and a frame begun, which the views need to measure and
// draw text; and the GoogleTest fixture that gives each test one.
#pragma once

#include <gtest/gtest.h>
#include <imgui.h>

#include <optional>

namespace cocotte::test_support {

// Created current, with no ini or log file, the display `size`, the theme font from assets/fonts
// at `ui_scale` (ImGui's own font when it is missing) and NewFrame() called; ended and destroyed
// on the way out.
class ImGuiFrame {
  public:
    explicit ImGuiFrame(ImVec2 size = ImVec2(1280, 720), float ui_scale = 1.0f);
    ~ImGuiFrame();
    ImGuiFrame(const ImGuiFrame&) = delete;
    ImGuiFrame& operator=(const ImGuiFrame&) = delete;

    bool theme_font_loaded() const { return theme_font_loaded_; }

  private:
    ImGuiContext* context_;
    bool theme_font_loaded_;
};

// A 1280x720 ImGuiFrame for every test, which fails when the theme font is missing (text
// measures would then differ from the renderer's).
class ImGuiFixture : public ::testing::Test {
  protected:
    void SetUp() override {
        frame_.emplace();
        ASSERT_TRUE(frame_->theme_font_loaded());
    }
    void TearDown() override { frame_.reset(); }

  private:
    std::optional<ImGuiFrame> frame_;
};

}  // namespace cocotte::test_support
