// The scene view: the selected experiment's bodies (Box2D poses), animated over its replay,
// above a ruler that marks the experiment's inputs and its result.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {
namespace {

using scenes::BodyPose;

// Pixels a label keeps from the bodies and the other labels: touching text reads as one word.
constexpr float kLabelGap = 3.0f;
// The ruler's ticks hang this far below its line; a mark's tick also rises as far above it.
constexpr float kTickLength = 5.0f;

// The line under the bodies that tells the replay's time and result.
float caption_strip() {
    return detail::font_size(theme().label_scale) * 1.5f;
}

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

void include(Bounds& b, const std::vector<BodyPose>& bodies) {
    for (const auto& body : bodies)
        for (const auto& v : body.polygon) {
            b.x_min = std::min(b.x_min, v[0]);
            b.x_max = std::max(b.x_max, v[0]);
            b.y_min = std::min(b.y_min, v[1]);
            b.y_max = std::max(b.y_max, v[1]);
        }
}

// The target pose too: a pose the bodies never reach (a stalled arm) must still be in view.
Bounds replay_bounds(const scenes::Replay& replay) {
    Bounds b;
    for (const auto& f : replay.frames) include(b, f.bodies);
    include(b, replay.target_pose);
    return b;
}

bool overlaps(const Rect& a, const Rect& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

bool inside(const Rect& inner, const Rect& outer) {
    return inner.min.x >= outer.min.x && inner.max.x <= outer.max.x && inner.min.y >= outer.min.y &&
           inner.max.y <= outer.max.y;
}

// A gap of kLabelGap to the side, of a pixel above and below: rows of labels kLabelGap apart
// (less a pixel of rounding to whole pixels) still count as clear of each other.
bool clear_of(const Rect& box, const std::vector<Rect>& taken) {
    const Rect padded{ImVec2(box.min.x - kLabelGap, box.min.y - 1),
                      ImVec2(box.max.x + kLabelGap, box.max.y + 1)};
    return std::none_of(taken.begin(), taken.end(),
                        [&](const Rect& other) { return overlaps(padded, other); });
}

// Whole pixels, as draw_text puts the glyphs: the recorded box is where the text is.
Rect text_box(float left, float top, ImVec2 size) {
    const ImVec2 at(std::round(left), std::round(top));
    return Rect{at, ImVec2(at.x + size.x, at.y + size.y)};
}

struct MarkLabel {
    std::string text;
    float x = 0;  // the mark's pixel on the ruler
    bool result = false;
    Rect box;
};

// Where everything of the view goes for a replay: the bodies' mapping, the ruler's line and
// its mark labels in rows under the tick numbers.
struct SceneGeometry {
    SceneMapping mapping;
    Rect content;                 // the panel's content area
    bool ruler = false;           // false in a panel too low for one: the bodies alone are shown
    double x_min = 0, x_max = 0;  // the world the bodies cover, which the ruler measures
    float ruler_y = 0;
    float numbers_top = 0;
    std::vector<MarkLabel> marks;
};

std::optional<SceneGeometry> scene_geometry(const Frame& frame, Rect area) {
    if (frame.replay == nullptr || frame.replay->frames.empty()) return std::nullopt;
    const scenes::Replay& replay = *frame.replay;
    Bounds b = replay_bounds(replay);
    if (!(b.x_max > b.x_min)) return std::nullopt;
    const Theme& t = theme();
    // Room left and right of the bodies; none under the floor, where the ruler lies (or the
    // caption, without one). Above them the room is in pixels, for a line of their names.
    SceneGeometry g;
    g.x_min = b.x_min;
    g.x_max = b.x_max;
    const double margin = 0.06 * (b.x_max - b.x_min);
    b.x_min -= margin;
    b.x_max += margin;
    const float headroom = detail::font_size(t.tick_scale) + kLabelGap * 4;
    const float caption = caption_strip();
    const float row = detail::font_size(t.tick_scale) + kLabelGap;
    g.content = area;
    const auto place = [&](int rows, bool ruler) {
        // The ruler, its numbers, and `rows` rows of mark labels under the bodies.
        const float strip =
            ruler ? kLabelGap + kTickLength + row * static_cast<float>(1 + rows) : 0;
        SceneMapping& m = g.mapping;
        m.view = Rect{area.min, ImVec2(area.max.x, area.max.y - caption - strip)};
        // One scale for both axes: a cube must look square.
        m.scale = std::max(1e-6, std::min(m.view.width() / (b.x_max - b.x_min),
                                          (m.view.height() - headroom) / (b.y_max - b.y_min)));
        m.centre_x = (b.x_min + b.x_max) * 0.5;
        // The floor on the view's bottom edge, right above the ruler; spare height goes to the
        // sky, where the bodies' names go.
        m.centre_y = b.y_min + m.view.height() * 0.5 / m.scale;
        g.ruler = ruler;
        g.ruler_y = m.view.max.y + kLabelGap;
        g.numbers_top = g.ruler_y + kTickLength;
        g.marks.clear();
        if (!ruler) return 0;
        // Outside in: the outer labels reach away from the others (the leftmost to the left,
        // the rightmost to the right), which leaves the middle free for the inner ones. Each
        // takes the first row where it and its leader (the line from the ruler down to it)
        // keep clear of the labels and leaders placed; close marks stack into rows.
        std::vector<const scenes::ReplayMark*> by_x;
        for (const auto& mark : replay.marks) by_x.push_back(&mark);
        std::stable_sort(by_x.begin(), by_x.end(),
                         [](const auto* a, const auto* c) { return a->x < c->x; });
        std::vector<std::size_t> order;
        for (std::size_t lo = 0, hi = by_x.size(); lo < hi;) {
            order.push_back(lo++);
            if (lo < hi) order.push_back(--hi);
        }
        std::vector<Rect> taken;
        int rows_used = 0;
        for (const std::size_t rank : order) {
            const scenes::ReplayMark* mark = by_x[rank];
            MarkLabel label;
            label.text = mark->name + " " + detail::format_3_digits(mark->x);
            // The scenes list the inputs first and the result last.
            label.result = mark == &replay.marks.back();
            label.x = m.to_screen(mark->x, 0).x;
            const ImVec2 size = detail::text_size(label.text, t.tick_scale);
            const float reach_left = label.x + 1 - size.x, centred = label.x - size.x * 0.5f,
                        reach_right = label.x - 1;
            const bool left_half = rank * 2 + 1 < by_x.size();
            const float lefts[] = {left_half ? reach_left : reach_right, centred,
                                   left_half ? reach_right : reach_left};
            const auto candidate = [&](int r, float left) {
                const float clamped =
                    std::clamp(left, area.min.x, std::max(area.min.x, area.max.x - size.x));
                return text_box(clamped, g.numbers_top + row * static_cast<float>(r + 1), size);
            };
            // With the leaders first; a row below every other always takes the label itself.
            std::optional<Rect> found;
            for (int r = 0; r <= rows_used && !found; ++r) {
                for (const float left : lefts) {
                    const Rect box = candidate(r, left);
                    const Rect leader{ImVec2(label.x - 1, g.numbers_top),
                                      ImVec2(label.x + 1, box.min.y)};
                    if (clear_of(box, taken) && clear_of(leader, taken)) {
                        found = box;
                        break;
                    }
                }
            }
            if (!found) found = candidate(rows_used, lefts[0]);
            label.box = *found;
            const int r =
                static_cast<int>(std::lround((label.box.min.y - g.numbers_top) / row)) - 1;
            rows_used = std::max(rows_used, r + 1);
            taken.push_back(label.box);
            taken.push_back(
                Rect{ImVec2(label.x - 1, g.numbers_top), ImVec2(label.x + 1, label.box.min.y)});
            g.marks.push_back(std::move(label));
        }
        return rows_used;
    };
    // More rows shrink the view and can bring the marks closer: grow until the rows suffice.
    // Each mark alone in its row always does, so this ends.
    int rows = replay.marks.empty() ? 0 : 1;
    int needed = place(rows, true);
    for (; needed > rows; needed = place(rows, true)) rows = needed;
    // Rows grown for a smaller scale than the final one can be more than it needs.
    if (needed < rows && place(needed, true) > needed) place(rows, true);
    // A ruler that would leave the bodies less than two fifths of the panel's height hides
    // what it measures: a panel that low shows the bodies alone.
    if (g.mapping.view.height() < (area.height() - caption) * 0.4f) place(0, false);
    return g;
}

Rect screen_bounds(const SceneMapping& m, const BodyPose& body) {
    Rect r{ImVec2(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()),
           ImVec2(-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max())};
    for (const auto& v : body.polygon) {
        const ImVec2 p = m.to_screen(v[0], v[1]);
        r.min = ImVec2(std::min(r.min.x, p.x), std::min(r.min.y, p.y));
        r.max = ImVec2(std::max(r.max.x, p.x), std::max(r.max.y, p.y));
    }
    return r;
}

// Where a moving body's name goes: above it, then higher or beside it, the first place clear of
// every body and every label already placed. None: the name is left out rather than written
// over a body.
std::optional<Rect> place_body_label(const Rect& body, ImVec2 size, const Rect& view,
                                     const std::vector<Rect>& taken) {
    const float middle = (body.min.x + body.max.x) * 0.5f;
    const float lefts[] = {middle - size.x * 0.5f, body.max.x + kLabelGap,
                           body.min.x - kLabelGap - size.x};
    for (int level = 0; level < 8; ++level) {
        const float top = body.min.y - kLabelGap * 2 - size.y -
                          static_cast<float>(level) * (size.y + kLabelGap * 2);
        for (float left : lefts) {
            const Rect box = text_box(left, top, size);
            if (inside(box, view) && clear_of(box, taken)) return box;
        }
    }
    const float middle_y = (body.min.y + body.max.y) * 0.5f - size.y * 0.5f;
    for (float left : {lefts[1], lefts[2]}) {
        const Rect box = text_box(left, middle_y, size);
        if (inside(box, view) && clear_of(box, taken)) return box;
    }
    return std::nullopt;
}

void draw_ruler(ImDrawList* draw, const Frame& frame, const SceneGeometry& g) {
    const Theme& t = theme();
    const SceneMapping& m = g.mapping;
    const Rect& view = m.view;
    // Under the bodies only, in metres, at about one number per two and a half labels' width.
    const float left = m.to_screen(g.x_min, 0).x, right = m.to_screen(g.x_max, 0).x;
    draw->AddLine(ImVec2(left, g.ruler_y), ImVec2(right, g.ruler_y), t.axis, 1.0f);
    const float sample = detail::text_size("-10.5", t.tick_scale).x;
    const int target = std::max(2, static_cast<int>((right - left) / (sample * 2.5f)));
    const std::vector<double> ticks = detail::nice_ticks(g.x_min, g.x_max, target);
    const double spacing = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    // A number yields to the marks' leaders, which cross its row down to their labels.
    std::vector<Rect> taken;
    for (const MarkLabel& mark : g.marks) {
        taken.push_back(
            Rect{ImVec2(mark.x - 1, g.numbers_top), ImVec2(mark.x + 1, mark.box.min.y)});
    }
    // Right to left, so the unit goes on the rightmost number that finds room.
    bool unit_shown = false;
    for (auto tick = ticks.rbegin(); tick != ticks.rend(); ++tick) {
        const float x = m.to_screen(*tick, 0).x;
        if (x < left - 0.5f || x > right + 0.5f) continue;
        draw->AddLine(ImVec2(x, g.ruler_y), ImVec2(x, g.ruler_y + kTickLength), t.axis, 1.0f);
        const std::string number = detail::format_tick(*tick, spacing);
        const std::string with_unit = number + " m";
        const std::string& text = unit_shown ? number : with_unit;
        const ImVec2 size = detail::text_size(text, t.tick_scale);
        const Rect box = text_box(x - size.x * 0.5f, g.numbers_top, size);
        if (!inside(box, g.content) || !clear_of(box, taken)) continue;
        detail::draw_text(draw, box.min, t.text_dim, t.tick_scale, text);
        detail::record_box(frame, "scene.ruler_tick", "scene", box);
        taken.push_back(box);
        unit_shown = true;
    }
    for (const MarkLabel& mark : g.marks) {
        const ImU32 colour = mark.result ? t.dynamic_body : t.text;
        // A faint line up through the scene shows what the mark measures (the edge, the cube).
        draw->AddLine(ImVec2(mark.x, view.min.y), ImVec2(mark.x, g.ruler_y),
                      with_alpha(colour, 0.3f), 1.0f);
        draw->AddLine(ImVec2(mark.x, g.ruler_y - kTickLength), ImVec2(mark.x, mark.box.min.y),
                      colour, mark.result ? 2.0f : 1.5f);
        detail::draw_text(draw, mark.box.min, colour, t.tick_scale, mark.text);
        detail::record_box(frame, "scene.mark", "scene", mark.box);
    }
}

}  // namespace

const scenes::ReplayFrame* replay_pose_at(const scenes::Replay& replay, double time) {
    if (replay.frames.empty()) return nullptr;
    const double duration = replay.frames.back().time;
    const double t = std::fmod(std::max(time, 0.0), duration + kReplayHoldSeconds);
    if (t >= duration) return &replay.frames.back();
    const auto current =
        std::lower_bound(replay.frames.begin(), replay.frames.end(), t,
                         [](const scenes::ReplayFrame& f, double v) { return f.time < v; });
    return &*current;
}

const std::vector<double>& replay_speeds() {
    static const std::vector<double> speeds = {0.25, 0.5, 1.0, 2.0};
    return speeds;
}

bool is_replay_speed(double speed) {
    const auto& speeds = replay_speeds();
    return std::find(speeds.begin(), speeds.end(), speed) != speeds.end();
}

std::string replay_speed_name(double speed) {
    char text[32];
    std::snprintf(text, sizeof text, "%gx", speed);
    return text;
}

std::string replay_speed_list() {
    std::string list;
    for (double speed : replay_speeds())
        list += (list.empty() ? "" : ", ") + replay_speed_name(speed);
    return list;
}

std::optional<double> parse_replay_speed(std::string_view text) {
    if (text.ends_with('x')) text.remove_suffix(1);
    double speed = 0;
    const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), speed);
    if (text.empty() || error != std::errc() || stop != text.data() + text.size() ||
        !is_replay_speed(speed))
        return std::nullopt;
    return speed;
}

ImVec2 SceneMapping::to_screen(double x, double y) const {
    return ImVec2(static_cast<float>((view.min.x + view.max.x) * 0.5 + (x - centre_x) * scale),
                  static_cast<float>((view.min.y + view.max.y) * 0.5 - (y - centre_y) * scale));
}

std::optional<SceneMapping> scene_view_mapping(const Frame& frame, Rect rect) {
    // The panel's title takes the same room whatever it says.
    const Rect area = detail::panel_content(rect, true);
    const auto g = scene_geometry(frame, area);
    if (!g) return std::nullopt;
    return g->mapping;
}

void draw_scene_view(ImDrawList* draw, const Frame& frame, Rect rect) {
    const Theme& t = theme();
    std::string title = "Scene";
    if (frame.selected) title += ": experiment #" + std::to_string(*frame.selected);
    const Rect area = detail::draw_panel(draw, rect, title, &frame, "scene");
    const auto geometry = scene_geometry(frame, area);
    if (!geometry) {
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
    const scenes::ReplayFrame& shown = *replay_pose_at(replay, frame.replay_time);
    const SceneMapping& m = geometry->mapping;
    const Rect& view = m.view;
    if (geometry->ruler) draw_ruler(draw, frame, *geometry);
    draw->PushClipRect(view.min, view.max, true);
    const float ground = m.to_screen(0, 0).y;
    draw->AddLine(ImVec2(view.min.x, ground), ImVec2(view.max.x, ground), t.ground, 2.0f);
    std::vector<ImVec2> points;
    std::vector<Rect> taken;
    // The target pose, faint and unnamed under the bodies: where the motors are taking them.
    // The bodies' names keep off it too, or a name over the faint links reads as theirs.
    for (const BodyPose& body : replay.target_pose) {
        points.clear();
        for (const auto& v : body.polygon) points.push_back(m.to_screen(v[0], v[1]));
        if (points.size() < 3) continue;
        const ImU32 colour = body_colour(body.kind);
        draw->AddConvexPolyFilled(points.data(), static_cast<int>(points.size()),
                                  with_alpha(colour, 0.18f));
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), with_alpha(t.axis, 0.35f),
                          ImDrawFlags_Closed, 1.0f);
        detail::record_box(frame, "scene.target", "scene", screen_bounds(m, body));
        taken.push_back(screen_bounds(m, body));
    }
    for (const BodyPose& body : shown.bodies) {
        points.clear();
        for (const auto& v : body.polygon) points.push_back(m.to_screen(v[0], v[1]));
        if (points.size() < 3) continue;
        const ImU32 colour = body_colour(body.kind);
        draw->AddConvexPolyFilled(points.data(), static_cast<int>(points.size()),
                                  with_alpha(colour, 0.85f));
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), t.axis,
                          ImDrawFlags_Closed, 1.5f);
        taken.push_back(screen_bounds(m, body));
    }
    // Only moving bodies are named: the fixed ones are scenery and their names would crowd.
    for (const BodyPose& body : shown.bodies) {
        if (body.label.empty() || body.kind == BodyPose::Kind::static_body) continue;
        if (body.polygon.size() < 3) continue;
        const ImVec2 size = detail::text_size(body.label, t.tick_scale);
        const auto box = place_body_label(screen_bounds(m, body), size, view, taken);
        if (!box) continue;
        detail::draw_text(draw, box->min, t.text, t.tick_scale, body.label);
        detail::record_box(frame, "scene.label", "scene", *box);
        taken.push_back(*box);
    }
    draw->PopClipRect();
    std::string words = "t = " + detail::format_tick(shown.time, 0.01) + " s   result " +
                        detail::format_3_digits(replay.result);
    if (frame.replay_speed != kDefaultReplaySpeed)
        words += "   replay " + replay_speed_name(frame.replay_speed);
    detail::draw_fitted_text(draw, frame, ImVec2(area.min.x, area.max.y - caption_strip() + 4),
                             t.text_dim, t.label_scale, words, area.width(), "scene.caption",
                             "scene");
}

}  // namespace cocotte::views
