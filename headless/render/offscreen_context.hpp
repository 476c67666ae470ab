// A GL context without a window whose pixels can be read back: OSMesa today, EGL tomorrow.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace cocotte::render {

// An RGBA image, 8 bits per channel, rows top to bottom.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

class OffscreenContext {
  public:
    virtual ~OffscreenContext() = default;
    OffscreenContext() = default;
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    // The finished frame, top row first (the GL convention is bottom-up), into `image`, whose
    // buffer is reused from frame to frame.
    virtual void read_pixels(Image& image) const = 0;

  protected:
    int width_ = 0;
    int height_ = 0;
};

// A current compatibility-profile context (the ImGui opengl2 backend needs fixed function) of
// this size. Throws std::runtime_error when none can be made.
std::unique_ptr<OffscreenContext> make_offscreen_context(int width, int height);

}  // namespace cocotte::render
