// PNG output through stb_image_write (libstb ships the implementation; libimgui.a does not).
#include "screenshot.hpp"

#include <stb_image_write.h>

#include <stdexcept>

namespace cocotte::studio {

void write_png(const std::filesystem::path& path, const Pixels& pixels) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    const int ok = stbi_write_png(path.c_str(), pixels.width, pixels.height, 4, pixels.rgba.data(),
                                  pixels.width * 4);
    if (ok == 0) throw std::runtime_error("cannot write the screenshot " + path.string());
}

}  // namespace cocotte::studio
