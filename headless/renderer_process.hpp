// The renderer program, `cocotte-render`, installed beside `cocotte`: it alone links OSMesa (and
// through it LLVM), whose loading took most of a `cocotte learn` process's start-up time and
// memory. `cocotte render` is handed to it whole; a sweep starts it to draw curves.png.
#pragma once

#include <filesystem>
#include <string>

namespace cocotte::cli {

inline constexpr const char* kRendererProgram = "cocotte-render";

// The renderer beside the running program; throws std::runtime_error naming the path tried
// when it is not there or not executable.
std::filesystem::path renderer_program();

// Replaces this process by the renderer with the same arguments (`render ...`), so its output,
// exit code and Ctrl-C are the command's own. Returns only by throwing std::runtime_error.
[[noreturn]] void exec_renderer(int argc, char** argv);

// Draws the learning curves of the runs file `runs_file` into `png` at `size` (WIDTHxHEIGHT)
// with the renderer, and waits for it. The renderer prints its own error; this throws
// std::runtime_error naming `png` when the renderer could not start or did not succeed.
// `x_label` names the x axis when set (else the views' default, the training points n).
void draw_curves_png(const std::filesystem::path& runs_file, const std::filesystem::path& png,
                     const std::string& size, const std::string& x_label = {});

}  // namespace cocotte::cli
