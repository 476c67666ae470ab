// curves.png of a sweep folder: the learning curves view drawn offscreen by the frame renderer.
#pragma once

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>
#include <cocotte/views/curves.hpp>

namespace cocotte::render {

// Room for three outputs' columns with readable ticks; the text scale follows the size as in
// `cocotte render` (views::default_ui_scale).
inline constexpr const char* kDefaultCurvesSize = "1600x900";

// Refuses, at parse time, a size parse_frame_size would refuse: a sweep must not learn for
// minutes and then fail to draw.
CLI::Validator frame_size_validator();

// Draws views::draw_learning_curves over the whole picture of `size` ("WIDTHxHEIGHT") and
// writes it to `file` atomically. Throws std::runtime_error when no offscreen context can be
// made, std::invalid_argument for a bad size, InputError when the file cannot be written.
void write_curves_png(const std::filesystem::path& file, const views::CurvesData& data,
                      const std::string& size);

}  // namespace cocotte::render
