// The look of Cocotte Studio: a light theme that survives projectors, and the set palette.
#include <cocotte/views/theme.hpp>

#include <algorithm>
#include <array>

namespace cocotte::views {
namespace {

constexpr ImU32 rgb(int r, int g, int b) {
    return IM_COL32(r, g, b, 255);
}

// Paul Tol's "muted" qualitative scheme, designed to stay distinct under the common kinds of
// colour blindness; none of its nine colours is black or grey (grey means "alone" here), and no
// two are closer than 22 in CIELAB (CIE76 delta E; at least 21 from either grey).
constexpr std::array<ImU32, 9> kPalette = {
    rgb(0xCC, 0x66, 0x77), rgb(0x33, 0x22, 0x88), rgb(0xDD, 0xCC, 0x77),
    rgb(0x11, 0x77, 0x33), rgb(0x88, 0xCC, 0xEE), rgb(0x88, 0x22, 0x55),
    rgb(0x44, 0xAA, 0x99), rgb(0x99, 0x99, 0x33), rgb(0xAA, 0x44, 0x99),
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
        .uncoloured_set = rgb(96, 96, 96),
        .accepted = rgb(0, 150, 60),
        .refused = rgb(215, 25, 28),
        .artifact = rgb(120, 60, 160),
        .classifier = rgb(40, 90, 200),
        .cursor = rgb(33, 33, 38),
        .ground = rgb(110, 90, 70),
        .static_body = rgb(150, 130, 110),
        .kinematic_body = rgb(0, 114, 178),
        .dynamic_body = rgb(230, 159, 0),
        .steal = rgb(230, 110, 0),
        .batch = rgb(70, 70, 80),
        .rollback = rgb(190, 30, 120),
        .outlier = rgb(120, 80, 20),
        .pass = rgb(0, 135, 150),
        .title_scale = 1.25f,
        .caption_scale = 1.25f,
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
