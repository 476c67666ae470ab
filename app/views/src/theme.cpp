// The look of Cocotte Studio: a light theme that survives projectors, and the set palette.
#include <cocotte/views/theme.hpp>

#include <algorithm>
#include <array>

namespace cocotte::views {
namespace {

constexpr ImU32 rgb(int r, int g, int b) {
    return IM_COL32(r, g, b, 255);
}

// Tableau's ten hues without its grey (grey means "alone" here), then three dark ones; the
// first colours are handed out first, so the usual handful of sets gets the most distinct.
constexpr std::array<ImU32, 12> kPalette = {
    rgb(31, 119, 180), rgb(255, 127, 14), rgb(44, 160, 44), rgb(148, 103, 189),
    rgb(214, 39, 40),  rgb(23, 190, 207), rgb(140, 86, 75), rgb(227, 119, 194),
    rgb(188, 189, 34), rgb(31, 47, 110),  rgb(120, 20, 80), rgb(40, 40, 40),
};

}  // namespace

const Theme& theme() {
    static const Theme value{
        .background = rgb(246, 245, 241),
        .panel = rgb(255, 255, 255),
        .panel_border = rgb(205, 203, 196),
        .text = rgb(33, 33, 38),
        .text_dim = rgb(105, 105, 112),
        .axis = rgb(60, 60, 66),
        .grid = rgb(232, 231, 226),
        .singleton = rgb(150, 150, 150),
        .accepted = rgb(0, 150, 60),
        .refused = rgb(215, 25, 28),
        .artifact = rgb(120, 60, 160),
        .classifier = rgb(40, 90, 200),
        .cursor = rgb(33, 33, 38),
        .ground = rgb(110, 90, 70),
        .static_body = rgb(150, 130, 110),
        .kinematic_body = rgb(0, 114, 178),
        .dynamic_body = rgb(230, 159, 0),
        .title_scale = 1.25f,
        .label_scale = 1.0f,
        .tick_scale = 0.9f,
        .point_radius = 5.0f,
        .padding = 8.0f,
        .domain_alpha = 0.16f,
    };
    return value;
}

std::size_t palette_size() {
    return kPalette.size();
}

ImU32 palette_colour(int index, float alpha) {
    const auto n = static_cast<int>(kPalette.size());
    return with_alpha(kPalette[static_cast<std::size_t>(((index % n) + n) % n)], alpha);
}

ImU32 with_alpha(ImU32 colour, float alpha) {
    const auto a = static_cast<ImU32>(std::clamp(alpha, 0.0f, 1.0f) * 255.0f + 0.5f);
    return (colour & ~IM_COL32_A_MASK) | (a << IM_COL32_A_SHIFT);
}

ImU32 lighten(ImU32 colour, float amount) {
    const auto mix = [&](int shift) {
        const float c = static_cast<float>((colour >> shift) & 0xFF);
        return static_cast<ImU32>(c + (255.0f - c) * std::clamp(amount, 0.0f, 1.0f) + 0.5f)
               << shift;
    };
    return mix(IM_COL32_R_SHIFT) | mix(IM_COL32_G_SHIFT) | mix(IM_COL32_B_SHIFT) |
           (colour & IM_COL32_A_MASK);
}

}  // namespace cocotte::views
