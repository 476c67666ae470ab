// The scene view: the selected experiment's bodies (Box2D poses), animated over its replay.
#include <algorithm>
#include <cmath>
#include <limits>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {
namespace {

using scenes::BodyPose;

ImU32 body_colour(BodyPose::Kind kind) {
    const Theme& t = theme();
    switch (kind) {
        case BodyPose::Kind::static_body:
            return t.static_body;
        case BodyPose::Kind::kinematic:
            return t.kinematic_body;
        case BodyPose::Kind::dynamic:
            return t.dynamic_body;
    }
    return t.static_body;
}

// The bounds over every frame, so the camera stays still while the bodies move.
struct Bounds {
    double x_min = std::numeric_limits<double>::max(), x_max = -std::numeric_limits<double>::max();
    double y_min = std::numeric_limits<double>::max(), y_max = -std::numeric_limits<double>::max();
};

Bounds replay_bounds(const scenes::Replay& replay) {
    Bounds b;
    for (const auto& f : replay.frames)
        for (const auto& body : f.bodies)
            for (const auto& v : body.polygon) {
                b.x_min = std::min(b.x_min, v[0]);
                b.x_max = std::max(b.x_max, v[0]);
                b.y_min = std::min(b.y_min, v[1]);
                b.y_max = std::max(b.y_max, v[1]);
            }
    return b;
}

}  // namespace

void draw_scene_view(ImDrawList* draw, const Frame& frame, Rect rect) {
    const Theme& t = theme();
    std::string title = "Scene";
    if (frame.selected) title += ": experiment #" + std::to_string(*frame.selected);
    const Rect area = detail::draw_panel(draw, rect, title, &frame, "scene");
    if (frame.replay == nullptr || frame.replay->frames.empty()) {
        const char* text = !frame.can_replay
                               ? "no physics to replay: this scene is a formula or a file"
                           : frame.selected ? "no replay for this experiment"
                                            : "click a point to replay its experiment";
        detail::draw_fitted_text(
            draw, frame, ImVec2((area.min.x + area.max.x) * 0.5f, (area.min.y + area.max.y) * 0.5f),
            t.text_dim, t.label_scale, text, area.width(), "scene.note", "scene",
            detail::Align::centre);
        return;
    }
    const scenes::Replay& replay = *frame.replay;
    const double duration = replay.frames.back().time;
    const double time = duration > 0 ? std::fmod(std::max(frame.replay_time, 0.0), duration) : 0.0;
    const auto current =
        std::lower_bound(replay.frames.begin(), replay.frames.end(), time,
                         [](const scenes::ReplayFrame& f, double v) { return f.time < v; });
    const scenes::ReplayFrame& shown =
        current == replay.frames.end() ? replay.frames.back() : *current;
    Bounds b = replay_bounds(replay);
    if (!(b.x_max > b.x_min)) return;
    const float caption = detail::font_size(t.label_scale) * 1.5f;
    const Rect view{area.min, ImVec2(area.max.x, area.max.y - caption)};
    const double margin = 0.06 * std::max(b.x_max - b.x_min, b.y_max - b.y_min);
    b.x_min -= margin;
    b.x_max += margin;
    b.y_min -= margin;
    b.y_max += margin;
    // One scale for both axes: a cube must look square.
    const double scale =
        std::min(view.width() / (b.x_max - b.x_min), view.height() / (b.y_max - b.y_min));
    const double cx = (b.x_min + b.x_max) * 0.5;
    const double cy = (b.y_min + b.y_max) * 0.5;
    const auto to_screen = [&](double x, double y) {
        return ImVec2(static_cast<float>((view.min.x + view.max.x) * 0.5 + (x - cx) * scale),
                      static_cast<float>((view.min.y + view.max.y) * 0.5 - (y - cy) * scale));
    };
    draw->PushClipRect(view.min, view.max, true);
    const float ground = to_screen(0, 0).y;
    draw->AddLine(ImVec2(view.min.x, ground), ImVec2(view.max.x, ground), t.ground, 2.0f);
    std::vector<ImVec2> points;
    for (const BodyPose& body : shown.bodies) {
        points.clear();
        double sx = 0, sy = 0;
        for (const auto& v : body.polygon) {
            points.push_back(to_screen(v[0], v[1]));
            sx += v[0];
            sy += v[1];
        }
        if (points.size() < 3) continue;
        const ImU32 colour = body_colour(body.kind);
        draw->AddConvexPolyFilled(points.data(), static_cast<int>(points.size()),
                                  with_alpha(colour, 0.85f));
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), t.axis,
                          ImDrawFlags_Closed, 1.5f);
        // Only moving bodies are named: the fixed ones are scenery and their names would crowd.
        if (!body.label.empty() && body.kind != BodyPose::Kind::static_body) {
            const auto n = static_cast<double>(body.polygon.size());
            double top = -std::numeric_limits<double>::max();
            for (const auto& v : body.polygon) top = std::max(top, v[1]);
            const ImVec2 at = to_screen(sx / n, top);
            detail::draw_text(draw, ImVec2(at.x, at.y - detail::font_size(t.tick_scale) - 3),
                              t.text, t.tick_scale, body.label, detail::Align::centre);
        }
    }
    draw->PopClipRect();
    const std::string words = "t = " + detail::format_tick(shown.time, 0.01) + " s   result " +
                              detail::format_3_digits(replay.result);
    detail::draw_fitted_text(draw, frame, ImVec2(area.min.x, area.max.y - caption + 4), t.text_dim,
                             t.label_scale, words, area.width(), "scene.caption", "scene");
}

}  // namespace cocotte::views
