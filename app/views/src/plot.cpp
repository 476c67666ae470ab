// Panels, text and axes on an ImDrawList: the small plotting kit every view draws with.
#include "plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cocotte/views/theme.hpp>

namespace cocotte::views::detail {

float font_size(float scale) {
    return ImGui::GetFontSize() * scale;
}

ImVec2 text_size(std::string_view text, float scale) {
    return ImGui::GetFont()->CalcTextSizeA(font_size(scale), 1e9f, 0.0f, text.data(),
                                           text.data() + text.size());
}

void draw_text(ImDrawList* draw, ImVec2 pos, ImU32 colour, float scale, std::string_view text,
               Align align) {
    const ImVec2 size = text_size(text, scale);
    if (align == Align::centre) pos.x -= size.x * 0.5f;
    if (align == Align::right) pos.x -= size.x;
    // Whole pixels keep glyphs crisp and frames identical wherever they are drawn.
    pos = ImVec2(std::round(pos.x), std::round(pos.y));
    draw->AddText(ImGui::GetFont(), font_size(scale), pos, colour, text.data(),
                  text.data() + text.size());
}

std::string fit_text(std::string_view text, float scale, float width) {
    if (text_size(text, scale).x <= width) return std::string(text);
    std::string shortened(text);
    while (!shortened.empty() && text_size(shortened + "...", scale).x > width) {
        shortened.pop_back();
        // Never cut a UTF-8 sequence in half.
        while (!shortened.empty() && (static_cast<unsigned char>(shortened.back()) & 0xC0) == 0x80)
            shortened.pop_back();
        if (!shortened.empty() && (static_cast<unsigned char>(shortened.back()) & 0xC0) == 0xC0)
            shortened.pop_back();
    }
    return shortened + "...";
}

std::vector<std::string> wrap_words(const std::string& text, float scale, float width,
                                    std::size_t most) {
    std::vector<std::string> lines;
    std::string current;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t space = text.find(' ', at);
        const std::string word = text.substr(at, space == std::string::npos ? space : space - at);
        at = space == std::string::npos ? text.size() : space + 1;
        const std::string longer = current.empty() ? word : current + " " + word;
        if (current.empty() || detail::text_size(longer, scale).x <= width ||
            lines.size() + 1 == most) {
            current = longer;
        } else {
            lines.push_back(current);
            current = word;
        }
    }
    if (!current.empty() || lines.empty()) lines.push_back(current);
    return lines;
}

void record_box(const Frame& frame, std::string name, std::string parent, Rect rect) {
    if (frame.record == nullptr) return;
    frame.record->boxes.push_back(DrawnBox{std::move(name), std::move(parent), rect});
}

Rect draw_fitted_text(ImDrawList* draw, const Frame& frame, ImVec2 pos, ImU32 colour, float scale,
                      std::string_view text, float width, std::string_view name,
                      std::string_view parent, Align align) {
    const std::string fitted = fit_text(text, scale, width);
    draw_text(draw, pos, colour, scale, fitted, align);
    const ImVec2 size = text_size(fitted, scale);
    if (align == Align::centre) pos.x -= size.x * 0.5f;
    if (align == Align::right) pos.x -= size.x;
    const Rect box{pos, ImVec2(pos.x + size.x, pos.y + size.y)};
    if (frame.record != nullptr) {
        if (!name.empty()) record_box(frame, std::string(name), std::string(parent), box);
        if (fitted.size() != text.size())
            frame.record->shortened.push_back(ShortenedText{box, std::string(text)});
    }
    return box;
}

Rect panel_content(Rect rect, bool titled) {
    const Theme& t = theme();
    const float pad = t.padding;
    Rect content{ImVec2(rect.min.x + pad, rect.min.y + pad),
                 ImVec2(rect.max.x - pad, rect.max.y - pad)};
    if (titled) content.min.y += font_size(t.title_scale) + pad * 0.5f;
    return content;
}

Rect draw_panel(ImDrawList* draw, Rect rect, std::string_view title, const Frame* frame,
                std::string_view name) {
    const Theme& t = theme();
    draw->AddRectFilled(rect.min, rect.max, t.panel, 4.0f);
    draw->AddRect(rect.min, rect.max, t.panel_border, 4.0f);
    const Rect content = panel_content(rect, !title.empty());
    if (!title.empty()) {
        if (frame != nullptr) {
            draw_fitted_text(draw, *frame, ImVec2(content.min.x, rect.min.y + t.padding), t.text,
                             t.title_scale, title, content.width(), std::string(name) + ".title",
                             name);
        } else {
            draw_text(draw, ImVec2(content.min.x, rect.min.y + t.padding), t.text, t.title_scale,
                      title);
        }
    }
    return content;
}

std::vector<double> nice_ticks(double low, double high, int target) {
    std::vector<double> ticks;
    if (!(high > low) || target < 1) return ticks;
    const double raw = (high - low) / target;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    // The round spacings, finest first; the first at least `raw` is the one wanted.
    constexpr double kFactors[] = {0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 2.5, 5.0, 10.0};
    int chosen = 4;
    while (chosen < 8 && kFactors[chosen] * magnitude < raw) ++chosen;
    // One tick names no scale: a range that holds only one multiple of the spacing gets the
    // next finer spacing until it holds two.
    for (int f = chosen; f >= 0; --f) {
        const double step = kFactors[f] * magnitude;
        ticks.clear();
        for (double v = std::ceil(low / step) * step; v <= high + step * 1e-9; v += step) {
            ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
        }
        if (ticks.size() >= 2) break;
    }
    return ticks;
}

std::vector<double> log_ticks(double low, double high, int target) {
    std::vector<double> ticks;
    if (!(low > 0) || !(high > low) || target < 1) return ticks;
    // 1-2-5 in each decade while they fit, then 1-10 only, then every other decade.
    const double decades = std::log10(high / low);
    const std::vector<double> mantissas = decades * 3 <= target   ? std::vector<double>{1, 2, 5}
                                          : decades * 2 <= target ? std::vector<double>{1, 3}
                                                                  : std::vector<double>{1};
    const int every = decades <= target + 1.5 ? 1 : 2;
    for (int e = static_cast<int>(std::floor(std::log10(low))); e <= std::ceil(std::log10(high));
         e += every) {
        for (double m : mantissas) {
            const double v = m * std::pow(10.0, e);
            if (v >= low * (1 - 1e-9) && v <= high * (1 + 1e-9)) ticks.push_back(v);
        }
    }
    return ticks;
}

std::string format_tick(double value, double spacing) {
    int decimals = 0;
    if (spacing > 0 && spacing < 1)
        decimals = static_cast<int>(std::ceil(-std::log10(spacing) - 1e-9));
    if (spacing > 0 && std::abs(spacing * std::pow(10.0, decimals) -
                                std::round(spacing * std::pow(10.0, decimals))) > 1e-6)
        ++decimals;  // 0.25-style spacings
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", std::min(decimals, 6), value);
    return text;
}

std::string format_3_digits(double value) {
    return run::format_3_digits(value);  // one owner: the skills table's words
}

void pad_range(double& low, double& high, double fraction) {
    if (!(high > low)) {
        const double half = std::max(std::abs(low) * 0.1, 0.5);
        low -= half;
        high += half;
    }
    const double pad = (high - low) * fraction;
    low -= pad;
    high += pad;
}

PlotMapping plot_mapping(Rect area, double x_min, double x_max, double y_min, double y_max,
                         float right_margin) {
    const Theme& t = theme();
    const float tick = font_size(t.tick_scale);
    const float label = font_size(t.label_scale);
    PlotMapping mapping;
    mapping.plot =
        Rect{ImVec2(std::round(area.min.x + tick * 3.8f), std::round(area.min.y + label * 1.5f)),
             ImVec2(std::round(area.max.x - right_margin - tick * 0.8f),
                    std::round(area.max.y - tick * 1.5f - label * 1.5f))};
    mapping.x_min = x_min;
    mapping.x_max = x_max;
    mapping.y_min = y_min;
    mapping.y_max = y_max;
    return mapping;
}

void draw_axes(ImDrawList* draw, const PlotMapping& m, std::string_view x_label,
               std::string_view y_label, const Frame* frame, std::string_view name) {
    const Theme& t = theme();
    const Rect& p = m.plot;
    const float tick_h = font_size(t.tick_scale);
    const int x_target = std::max(2, static_cast<int>(p.width() / (tick_h * 6.0f)));
    const int y_target = std::max(2, static_cast<int>(p.height() / (tick_h * 3.0f)));
    const auto x_ticks = nice_ticks(m.x_min, m.x_max, x_target);
    const auto y_ticks =
        m.log_y ? log_ticks(m.y_min, m.y_max, y_target) : nice_ticks(m.y_min, m.y_max, y_target);
    const double x_spacing = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
    // Logarithmic ticks are 1-2-5 multiples of powers of ten: whole numbers from 1 up, and as
    // many decimals as the smallest tick needs below 1 (an axis from 3.7 still reads "10").
    const double y_spacing = m.log_y ? std::min(1.0, y_ticks.empty() ? 1.0 : y_ticks.front())
                             : y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0]
                                                  : 1.0;
    for (double v : x_ticks) {
        const float x = std::round(m.to_screen(v, m.y_min).x) + 0.5f;
        draw->AddLine(ImVec2(x, p.min.y), ImVec2(x, p.max.y), t.grid);
        draw->AddLine(ImVec2(x, p.max.y), ImVec2(x, p.max.y + 4), t.axis);
        const std::string text = format_tick(v, x_spacing);
        draw_text(draw, ImVec2(x, p.max.y + 5), t.text_dim, t.tick_scale, text, Align::centre);
        if (frame != nullptr) {
            const ImVec2 size = text_size(text, t.tick_scale);
            record_box(*frame, std::string(name) + ".x_tick", std::string(name),
                       Rect{ImVec2(x - size.x * 0.5f, p.max.y + 5),
                            ImVec2(x + size.x * 0.5f, p.max.y + 5 + size.y)});
        }
    }
    float free_below = 1e30f;  // labels go bottom up; a label reaching into the last is left out
    for (double v : y_ticks) {
        const float y = std::round(m.to_screen(m.x_min, v).y) + 0.5f;
        draw->AddLine(ImVec2(p.min.x, y), ImVec2(p.max.x, y), t.grid);
        draw->AddLine(ImVec2(p.min.x - 4, y), ImVec2(p.min.x, y), t.axis);
        const std::string text = format_tick(v, y_spacing);
        const ImVec2 size = text_size(text, t.tick_scale);
        // Not below the x axis, where the x ticks' labels are (a tick at the corner: "0", "0").
        const float top = std::min(y - tick_h * 0.5f, p.max.y - size.y);
        if (top + size.y > free_below) continue;
        free_below = top;
        draw_text(draw, ImVec2(p.min.x - 6, top), t.text_dim, t.tick_scale, text, Align::right);
        if (frame != nullptr) {
            record_box(*frame, std::string(name) + ".y_tick", std::string(name),
                       Rect{ImVec2(p.min.x - 6 - size.x, top), ImVec2(p.min.x - 6, top + size.y)});
        }
    }
    if (frame != nullptr) record_box(*frame, std::string(name) + ".plot", std::string(name), p);
    draw->AddRect(ImVec2(p.min.x, p.min.y), ImVec2(p.max.x + 1, p.max.y + 1), t.axis);
    const float label_h = font_size(t.label_scale);
    const ImVec2 x_at((p.min.x + p.max.x) * 0.5f, p.max.y + tick_h * 1.4f + 2);
    // ImGui draws no rotated text: the y label sits above the axis, where it reads naturally.
    const ImVec2 y_at(p.min.x - tick_h * 2.0f, p.min.y - label_h * 1.35f);
    if (frame == nullptr) {
        draw_text(draw, x_at, t.text, t.label_scale, x_label, Align::centre);
        draw_text(draw, y_at, t.text, t.label_scale, y_label);
        return;
    }
    const Rect area{ImVec2(p.min.x - tick_h * 3.8f, p.min.y), p.max};
    if (!x_label.empty())
        draw_fitted_text(draw, *frame, x_at, t.text, t.label_scale, x_label, p.width(),
                         std::string(name) + ".x_label", name, Align::centre);
    if (!y_label.empty())
        draw_fitted_text(draw, *frame, y_at, t.text, t.label_scale, y_label, area.max.x - y_at.x,
                         std::string(name) + ".y_label", name);
}

}  // namespace cocotte::views::detail
