// Writing a read-back framebuffer as a PNG file.
#pragma once

#include <filesystem>

#include "window.hpp"

namespace cocotte::studio {

// Throws std::runtime_error naming the file when it cannot be written.
void write_png(const std::filesystem::path& path, const Pixels& pixels);

}  // namespace cocotte::studio
