// Colours, sizes and text scales of every view: the one place to retune how frames look.
#pragma once

#include <imgui.h>

#include <cstddef>

namespace cocotte::views {

struct Theme {
    ImU32 background;
    ImU32 panel;
    ImU32 panel_border;
    ImU32 text;
    ImU32 text_dim;
    ImU32 axis;
    ImU32 grid;
    ImU32 singleton;       // points still alone
    ImU32 uncoloured_set;  // sets formed while every palette colour was taken
    ImU32 accepted;
    ImU32 refused;
    ImU32 artifact;
    ImU32 classifier;
    ImU32 cursor;
    ImU32 ground;
    ImU32 static_body;
    ImU32 kinematic_body;
    ImU32 dynamic_body;
    ImU32 steal;     // COCOTTE+: a submodel changed models
    ImU32 batch;     // a batch of rows joined
    ImU32 rollback;  // an old merge opened, replayed or rolled back
    ImU32 outlier;
    ImU32 pass;           // COCOTTE+: a pass over every pair begun or ended
    float title_scale;    // panel titles, relative to the font's size
    float caption_scale;  // the explanation line (why this value: views::caption_font_size)
    float label_scale;    // axis labels and legend
    float tick_scale;     // tick numbers
    float point_radius;   // pixels
    float padding;        // pixels around a panel's content
    float domain_alpha;   // 0..1, the classifier's background
};

const Theme& theme();

// Paul Tol's muted palette (colour-blind safe), readable on the light background; no visible
// set shares an entry with another (compute_set_colours).
std::size_t palette_size();
ImU32 palette_colour(int index, float alpha = 1.0f);

// `colour` with its alpha replaced (0..1).
ImU32 with_alpha(ImU32 colour, float alpha);
// `colour` mixed towards white by `amount` (0..1).
ImU32 lighten(ImU32 colour, float amount);

}  // namespace cocotte::views
