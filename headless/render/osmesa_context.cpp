// The offscreen context on Mesa's software OSMesa: no display, no GPU, same pixels everywhere.
#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "offscreen_context.hpp"

namespace cocotte::render {
namespace {

class OsmesaContext final : public OffscreenContext {
  public:
    OsmesaContext(int width, int height) {
        width_ = width;
        height_ = height;
        // No depth or stencil: ImGui draws 2-D triangles in order.
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
        if (context_ == nullptr) throw std::runtime_error("OSMesa could not create a GL context");
        buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
            OSMesaDestroyContext(context_);
            throw std::runtime_error("OSMesa could not make a " + std::to_string(width) + "x" +
                                     std::to_string(height) + " context current");
        }
    }
    ~OsmesaContext() override { OSMesaDestroyContext(context_); }

    void read_pixels(Image& image) const override {
        glFinish();
        image.width = width_;
        image.height = height_;
        image.rgba.resize(buffer_.size());
        const std::size_t row = static_cast<std::size_t>(width_) * 4;
        for (int y = 0; y < height_; ++y) {
            std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row,
                        buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
        }
    }

  private:
    OSMesaContext context_ = nullptr;
    std::vector<std::uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<OffscreenContext> make_offscreen_context(int width, int height) {
    return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace cocotte::render
