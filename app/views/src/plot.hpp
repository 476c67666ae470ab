// Drawing helpers the views share: panels, text, axes with readable ticks (no ImPlot on Debian).
#pragma once

#include <cocotte/views/views.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace cocotte::views::detail {

enum class Align { left, centre, right };

float font_size(float scale);
ImVec2 text_size(std::string_view text, float scale);
// Draws `text` with its top at pos.y, aligned horizontally around pos.x.
void draw_text(ImDrawList* draw, ImVec2 pos, ImU32 colour, float scale, std::string_view text,
               Align align = Align::left);
// Shortens `text` with "..." until it fits in `width` pixels.
std::string fit_text(std::string_view text, float scale, float width);
// `text` in lines no wider than `width`, broken between words; at most `most` lines, the last
// holding the words left (shorten it with fit_text where it must fit).
std::vector<std::string> wrap_words(const std::string& text, float scale, float width,
                                    std::size_t most);

// Adds a box to the frame's record, when it keeps one.
void record_box(const Frame& frame, std::string name, std::string parent, Rect rect);
// Draws `text` shortened to `width` (fit_text); the box it takes is recorded as `name` in
// `parent`, and the full text too when it had to be shortened. Returns the box.
Rect draw_fitted_text(ImDrawList* draw, const Frame& frame, ImVec2 pos, ImU32 colour, float scale,
                      std::string_view text, float width, std::string_view name,
                      std::string_view parent, Align align = Align::left);

// The area draw_panel leaves for the content of a panel over `rect`, with a title or without.
Rect panel_content(Rect rect, bool titled);
// A white panel with a border and a title; returns the area left for the content. With a
// frame, the title is shortened to the panel's width and recorded as "<name>.title".
Rect draw_panel(ImDrawList* draw, Rect rect, std::string_view title, const Frame* frame = nullptr,
                std::string_view name = {});

// Round tick values covering [low, high], about `target` of them.
std::vector<double> nice_ticks(double low, double high, int target);
// Ticks for a logarithmic axis over [low, high] (low > 0): 1-2-5 multiples of powers of ten,
// fewer per decade when more than about `target` would not fit.
std::vector<double> log_ticks(double low, double high, int target);
// A tick value with as many decimals as the tick spacing needs ("0.25", "1200", "-3").
std::string format_tick(double value, double spacing);
// A value for prose: 3 significant digits ("0.031", "12.5", "1.2e+04"), as run::format_3_digits.
std::string format_3_digits(double value);

// Grows [low, high] by `fraction` on each side (and gives an empty range some width).
void pad_range(double& low, double& high, double fraction);

// The margins a plot leaves around its axes for ticks and labels.
PlotMapping plot_mapping(Rect area, double x_min, double x_max, double y_min, double y_max,
                         float right_margin);
// With a frame, the plot and every tick label are recorded in panel `name` ("<name>.plot",
// "<name>.x_tick", "<name>.y_tick").
void draw_axes(ImDrawList* draw, const PlotMapping& mapping, std::string_view x_label,
               std::string_view y_label, const Frame* frame = nullptr, std::string_view name = {});

}  // namespace cocotte::views::detail
