// The named layouts: where each view goes in a window, the same for the studio and `cocotte
// render`.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <cocotte/views/fonts.hpp>
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {
namespace {

Rect rect(float x0, float y0, float x1, float y1) {
    return Rect{ImVec2(std::round(x0), std::round(y0)), ImVec2(std::round(x1), std::round(y1))};
}

}  // namespace

float default_ui_scale(int width, int height) {
    const float by_size =
        std::min(static_cast<float>(width) / 1280.0f, static_cast<float>(height) / 720.0f);
    if (by_size <= 1.0f) return 1.0f;
    return std::min(std::floor(by_size * 4.0f) / 4.0f, kMaxUiScale);
}

float caption_font_size(float ui_scale) {
    return kThemeFontSize * ui_scale * theme().caption_scale;
}

const std::vector<std::string>& layout_names() {
    static const std::vector<std::string> names = {"studio", "data", "presentation"};
    return names;
}

bool is_layout(std::string_view name) {
    const auto& names = layout_names();
    return std::find(names.begin(), names.end(), name) != names.end();
}

Layout compute_layout(std::string_view name, Rect w, bool captions, bool replays) {
    if (!is_layout(name)) throw std::invalid_argument("unknown layout '" + std::string(name) + "'");
    const float gap = theme().padding;
    const float line = detail::font_size(theme().title_scale);
    const float caption = detail::font_size(theme().caption_scale);
    const float header_h = line + gap * 2;
    const float explain_h = caption + gap * 2.5f;
    const float timeline_h = detail::font_size(theme().tick_scale) * 1.3f + gap * 2 + 28;
    Layout l;
    l.caption_font_size = caption;
    const float x0 = w.min.x + gap, x1 = w.max.x - gap;
    float top = w.min.y + gap;
    float bottom = w.max.y - gap;
    if (captions) {
        l.explanation = rect(x0, bottom - explain_h, x1, bottom);
        bottom -= explain_h + gap;
    }
    if (name == "data") {
        l.data = rect(x0, top, x1, bottom);
        return l;
    }
    l.header = rect(x0, top, x1, top + header_h);
    top += header_h + gap;
    l.timeline = rect(x0, bottom - timeline_h, x1, bottom);
    bottom -= timeline_h + gap;
    if (name == "presentation") {
        const float split = x0 + (x1 - x0) * 0.34f;
        l.data = rect(split + gap * 0.5f, top, x1, bottom);
        // The scene above, the skills table below: the table answers what the frames show
        // (the formulas and where each applies); without a replay it takes the whole column.
        if (!replays) {
            l.skills = rect(x0, top, split - gap * 0.5f, bottom);
            return l;
        }
        const float scene_bottom = top + (bottom - top) * 0.42f;
        l.scene = rect(x0, top, split - gap * 0.5f, scene_bottom - gap * 0.5f);
        l.skills = rect(x0, scene_bottom + gap * 0.5f, split - gap * 0.5f, bottom);
        return l;
    }
    // studio: the data view large on the left, a column of scene, complexity and inspector.
    // The column is at least 22 lines of text wide and the complexity plot at least 8 lines
    // tall (the inspector keeps at least 6), so a large UI scale shrinks the data view and the
    // scene rather than leaving a panel empty; at 100 % in a 1280 window neither applies.
    const float font = detail::font_size(1.0f);
    const float split =
        x0 + std::max((x1 - x0) * 0.5f, std::min((x1 - x0) * 0.62f, x1 - x0 - font * 22.0f));
    l.data = rect(x0, top, split - gap * 0.5f, bottom);
    const float column = bottom - top;
    // A column too short for those minimums (a thumbnail-sized frame) keeps the proportions.
    const bool roomy = column >= font * 10.0f;
    const float complexity_h = roomy ? std::max(column * 0.30f, font * 8.0f) : column * 0.30f;
    const float b = roomy ? std::min(top + column * 0.36f + complexity_h, bottom - font * 6.0f)
                          : top + column * 0.66f;
    const float a = roomy ? std::max(top + column * 0.2f, b - complexity_h) : top + column * 0.36f;
    // Nothing to replay: the skills table says more in the scene's room than "no physics".
    (replays ? l.scene : l.skills) = rect(split + gap * 0.5f, top, x1, a - gap * 0.5f);
    l.complexity = rect(split + gap * 0.5f, a + gap * 0.5f, x1, b - gap * 0.5f);
    l.inspector = rect(split + gap * 0.5f, b + gap * 0.5f, x1, bottom);
    return l;
}

void draw_layout(ImDrawList* draw, const Frame& frame, const ViewSettings& settings,
                 std::string_view name, Rect window) {
    const Theme& t = theme();
    draw->AddRectFilled(window.min, window.max, t.background);
    const Layout l = compute_layout(name, window, settings.captions, frame.can_replay);
    for (const auto& [box, part] : {std::pair{l.header, "header"},
                                    {l.scene, "scene"},
                                    {l.skills, "skills"},
                                    {l.data, "data"},
                                    {l.complexity, "complexity"},
                                    {l.inspector, "inspector"},
                                    {l.timeline, "timeline"},
                                    {l.explanation, "explanation"}}) {
        if (box) detail::record_box(frame, part, "", *box);
    }
    if (l.header) {
        const std::string title =
            "Cocotte Studio" + (frame.title.empty() ? std::string() : "  \u00b7  " + frame.title);
        const ImVec2 at(l.header->min.x + 2, l.header->min.y + t.padding);
        // The count on the right, the title shortened to the room it leaves.
        float title_end = l.header->max.x - 2;
        if (frame.data) {
            const std::string info = std::to_string(frame.data->size()) + " experiments";
            title_end =
                detail::draw_fitted_text(draw, frame, ImVec2(l.header->max.x - 2, at.y), t.text_dim,
                                         t.title_scale, info, l.header->width() * 0.5f,
                                         "header.count", "header", detail::Align::right)
                    .min.x -
                t.padding * 2;
        }
        detail::draw_fitted_text(draw, frame, at, t.text, t.title_scale, title, title_end - at.x,
                                 "header.title", "header");
    }
    if (l.data) draw_data_view(draw, frame, settings.data, *l.data);
    if (l.scene) draw_scene_view(draw, frame, *l.scene);
    if (l.skills) draw_skills_table(draw, frame, *l.skills);
    if (l.complexity) draw_complexity_view(draw, frame, *l.complexity);
    if (l.inspector) draw_inspector(draw, frame, settings, *l.inspector);
    if (l.timeline) draw_timeline(draw, frame, *l.timeline);
    if (l.explanation) draw_explanation(draw, frame, settings, *l.explanation);
}

}  // namespace cocotte::views
