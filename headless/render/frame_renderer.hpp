// Draws view frames with Dear ImGui into an offscreen context and hands back their pixels.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <imgui.h>

#include "frame_size.hpp"
#include "offscreen_context.hpp"

namespace cocotte::render {

class FrameRenderer {
  public:
    // Makes the context, an ImGui context with the theme font from `fonts_dir` at `ui_scale`
    // (views::default_ui_scale says which scale a size gets) and the opengl2 backend. Throws
    // std::runtime_error when the context cannot be made.
    FrameRenderer(int width, int height, const std::string& fonts_dir, float ui_scale = 1.0f);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    int width() const { return context_->width(); }
    int height() const { return context_->height(); }
    // One frame into `image`: `draw` adds to a draw list covering the whole image.
    void render(const std::function<void(ImDrawList*)>& draw, Image& image);

  private:
    std::unique_ptr<OffscreenContext> context_;
    ImGuiContext* imgui_ = nullptr;
};

// PNG bytes of images (stb_image_write, deterministic for the same pixels), reusing its
// buffers from one image to the next. One encoder per thread.
class PngEncoder {
  public:
    PngEncoder();
    const std::string& encode(const Image& image);

  private:
    std::vector<std::uint8_t> rgb_;
    std::string bytes_;
};

}  // namespace cocotte::render
