// Frame sizes "WIDTHxHEIGHT" as the renderer's options take them. No GL here: the `cocotte`
// program checks a sweep's --curves-size with it before the renderer program is started.
#pragma once

#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace cocotte::render {

// Room for three outputs' columns with readable ticks; the text scale follows the size as in
// `cocotte render` (views::default_ui_scale).
inline constexpr const char* kDefaultCurvesSize = "1600x900";

// A frame size "WIDTHxHEIGHT", each from 64 to 8192, into width and height; throws
// std::invalid_argument naming `option` otherwise.
void parse_frame_size(std::string_view option, const std::string& text, int& width, int& height);

// Refuses, at parse time, a size parse_frame_size would refuse: a sweep must not learn for
// minutes and then fail to draw.
CLI::Validator frame_size_validator();

}  // namespace cocotte::render
