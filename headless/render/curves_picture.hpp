// curves.png of a sweep folder: the learning curves view drawn offscreen by the frame renderer.
#pragma once

#include <filesystem>
#include <string>

#include <cocotte/views/curves.hpp>

#include "../commands.hpp"

#include "frame_size.hpp"

namespace cocotte::render {

// Draws views::draw_learning_curves over the whole picture of `size` ("WIDTHxHEIGHT") and
// writes it to `file` atomically. Throws std::runtime_error when no offscreen context can be
// made, std::invalid_argument for a bad size, InputError when the file cannot be written.
void write_curves_png(const std::filesystem::path& file, const views::CurvesData& data,
                      const std::string& size);

// `curves --runs RUNS.csv --size WIDTHxHEIGHT --out PNG`: the learning curves of a sweep's
// runs file, as the sweep draws curves.png.
cli::Command add_curves_command(CLI::App& app);

}  // namespace cocotte::render
