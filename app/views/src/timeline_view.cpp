// The timeline bar: a marker per step by kind, the current step, and click-to-step for scrubbing.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {
namespace {

// The track inside the panel, shared by drawing and hit-testing so a click lands on its marker.
Rect track(Rect rect) {
    const Theme& t = theme();
    const float label = detail::font_size(t.tick_scale);
    return Rect{ImVec2(rect.min.x + t.padding * 2, rect.min.y + t.padding + label * 1.3f),
                ImVec2(rect.max.x - t.padding * 2, rect.max.y - t.padding)};
}

// The kinds of marker: accepted merge, refusal, artifact, classifier, steal, batch, an old merge
// opened or kept, replayed, rolled back, outliers, a steal tried, a COCOTTE+ pass begun or ended.
constexpr std::size_t kMarkerKinds = 12;
constexpr std::size_t kStealTried = 10;
constexpr std::size_t kPass = 11;

std::size_t marker_kind(const TraceStep& s) {
    switch (s.kind) {
        case TraceStep::Kind::merge:
            return s.merge.accepted ? 0 : 1;
        case TraceStep::Kind::artifact:
            return 2;
        case TraceStep::Kind::classifier:
            return 3;
        case TraceStep::Kind::pair:
            return s.pair.outcome == PlusPairStep::Outcome::steal   ? 4
                   : s.pair.outcome == PlusPairStep::Outcome::merge ? 0
                                                                    : 1;
        case TraceStep::Kind::batch:
            return 5;
        case TraceStep::Kind::rollback:
            switch (s.rollback.kind) {
                case RollbackStep::Kind::opened:
                case RollbackStep::Kind::kept:
                    return 6;
                case RollbackStep::Kind::validated:
                    return 7;
                case RollbackStep::Kind::rolled_back:
                    return 8;
            }
            return 6;
        case TraceStep::Kind::outliers:
            return 9;
        case TraceStep::Kind::steal:
            return kStealTried;
        case TraceStep::Kind::pass:
            return kPass;
    }
    return 0;
}

// Drawn first and short, under the rarer changes: a refusal or a steal tried.
bool is_background(const TraceStep& s) {
    return s.kind == TraceStep::Kind::steal ||
           (s.kind == TraceStep::Kind::merge && !s.merge.accepted) ||
           (s.kind == TraceStep::Kind::pair && s.pair.outcome == PlusPairStep::Outcome::refused);
}

// A refused pair: a merge or a COCOTTE+ pair that changed nothing.
bool is_refusal(const TraceStep& s) {
    return (s.kind == TraceStep::Kind::merge && !s.merge.accepted) ||
           (s.kind == TraceStep::Kind::pair && s.pair.outcome == PlusPairStep::Outcome::refused);
}

// Which kinds a trace holds: the key names only those (a COCOTTE run's key is today's).
std::vector<bool> kinds_present(const std::vector<TraceStep>& steps) {
    std::vector<bool> present(kMarkerKinds, false);
    for (const TraceStep& s : steps) present[marker_kind(s)] = true;
    return present;
}

float step_x(Rect bar, std::size_t step, std::size_t steps) {
    const float f = steps == 0 ? 0.0f : static_cast<float>(step) / static_cast<float>(steps);
    return std::round(bar.min.x + f * bar.width());
}

}  // namespace

std::size_t timeline_step_at(const Frame& frame, Rect rect, float x) {
    if (frame.timeline == nullptr || frame.timeline->steps() == 0) return 0;
    const Rect bar = track(rect);
    const double f = std::clamp((x - bar.min.x) / std::max(bar.width(), 1.0f), 0.0f, 1.0f);
    return static_cast<std::size_t>(std::lround(f * static_cast<double>(frame.timeline->steps())));
}

void draw_timeline(ImDrawList* draw, const Frame& frame, Rect rect) {
    if (frame.timeline == nullptr) return;
    const Theme& t = theme();
    draw->AddRectFilled(rect.min, rect.max, t.panel, 4.0f);
    draw->AddRect(rect.min, rect.max, t.panel_border, 4.0f);
    const Rect bar = track(rect);
    const std::size_t steps = frame.timeline->steps();
    const float mid = std::round((bar.min.y + bar.max.y) * 0.5f);
    draw->AddRectFilled(ImVec2(bar.min.x, mid - 1), ImVec2(bar.max.x, mid + 1), t.grid);
    const auto& trace = frame.timeline->trace().steps;
    // Refusals first and short, so the rarer accepted merges and artifacts stay visible on top.
    // One marker per pixel column and kind: tens of thousands of steps draw as the same bar.
    const auto columns = static_cast<std::size_t>(std::max(1.0f, bar.width() + 2.0f));
    std::vector<std::uint8_t> drawn(columns * kMarkerKinds, 0);
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t i = 0; i < trace.size(); ++i) {
            const TraceStep& s = trace[i];
            const bool refused = is_refusal(s);
            if ((pass == 0) != is_background(s)) continue;
            const float x = step_x(bar, i + 1, steps) + 0.5f;
            const auto column = std::min(
                columns - 1, static_cast<std::size_t>(std::max(0.0f, std::floor(x - bar.min.x))));
            const std::size_t kind = marker_kind(s);
            std::uint8_t& seen = drawn[column * kMarkerKinds + kind];
            if (seen) continue;
            seen = 1;
            ImU32 colour = t.accepted;
            float top = bar.min.y + bar.height() * 0.2f;
            float bottom = mid;
            if (refused) {
                colour = with_alpha(t.refused, 0.55f);
                top = mid;
                bottom = bar.max.y - bar.height() * 0.2f;
            } else if (kind == kStealTried) {  // above the track, shorter than a steal
                colour = with_alpha(t.steal,
                                    s.steal.verdict == StealTry::Verdict::cheaper ? 0.9f : 0.45f);
                top = bar.min.y + bar.height() * 0.3f;
                bottom = mid;
            } else if (kind == 4) {  // a steal: above the track, as tall as an artifact
                colour = t.steal;
                top = bar.min.y;
                bottom = mid;
            } else if (kind == kPass) {
                // A pass begun: a boundary across the track and beyond, as a batch; its end
                // (no further pass) only above the track.
                const bool started = s.pass.kind == PlusPass::Kind::started;
                colour = started ? t.pass : with_alpha(t.pass, 0.6f);
                top = bar.min.y - 4;
                bottom = started ? bar.max.y + 4 : mid;
            } else if (kind == 5) {  // a batch: the whole track and beyond, a boundary
                colour = t.batch;
                top = bar.min.y - 4;
                bottom = bar.max.y + 4;
            } else if (kind >= 6 && kind <= 8) {  // rollback steps: below the track
                colour = kind == 6 ? with_alpha(t.rollback, 0.45f) : t.rollback;
                top = mid;
                bottom = kind == 8 ? bar.max.y : bar.max.y - bar.height() * 0.35f;
            } else if (kind == 9) {
                colour = t.outlier;
                top = bar.min.y;
                bottom = bar.max.y;
            } else if (s.kind == TraceStep::Kind::artifact) {
                colour = t.artifact;
                top = bar.min.y;
                bottom = bar.max.y;
            } else if (s.kind == TraceStep::Kind::classifier) {
                colour = t.classifier;
                top = bar.min.y - 2;
                bottom = bar.max.y + 2;
            }
            const bool wide =
                s.kind == TraceStep::Kind::classifier || kind == 5 || kind == 9 || kind == kPass;
            draw->AddLine(ImVec2(x, top), ImVec2(x, bottom), colour, wide ? 3.0f : 1.0f);
        }
    }
    const std::size_t current = frame.timeline->state().step;
    const float cx = step_x(bar, current, steps);
    draw->AddTriangleFilled(ImVec2(cx - 6, bar.min.y - 7), ImVec2(cx + 6, bar.min.y - 7),
                            ImVec2(cx, bar.min.y), t.cursor);
    draw->AddLine(ImVec2(cx, bar.min.y), ImVec2(cx, bar.max.y), t.cursor, 2.0f);
    // The key to the markers, on the line above the track, left of the step counter; a key
    // with no room left (a narrow window, a large UI scale) is left out rather than overlapped.
    float x = rect.min.x + t.padding * 2;
    const float y = rect.min.y + t.padding * 0.6f;
    const float h = detail::font_size(t.tick_scale);
    const std::string where = "step " + std::to_string(current) + " / " + std::to_string(steps);
    const Rect counter = detail::draw_fitted_text(
        draw, frame, ImVec2(rect.max.x - t.padding * 2, y), t.text, t.tick_scale, where,
        rect.width() - t.padding * 4, "timeline.step", "timeline", detail::Align::right);
    bool room = true;
    const auto key = [&](ImU32 colour, const char* text) {
        const float width = detail::text_size(text, t.tick_scale).x;
        room = room && x + 8 + width + t.padding <= counter.min.x;
        if (!room) return;
        draw->AddRectFilled(ImVec2(x, y + h * 0.2f), ImVec2(x + 4, y + h * 0.9f), colour);
        detail::draw_text(draw, ImVec2(x + 8, y), t.text_dim, t.tick_scale, text);
        detail::record_box(frame, "timeline.key", "timeline",
                           Rect{ImVec2(x, y), ImVec2(x + 8 + width, y + h)});
        x += width + 22;
    };
    const std::vector<bool> present = kinds_present(trace);
    key(t.accepted, "merged");
    key(t.refused, "refused");
    if (present[4]) key(t.steal, "steal");
    if (present[kStealTried]) key(with_alpha(t.steal, 0.45f), "steal tried");
    // COCOTTE+ has no artifact step; COCOTTE's key names artifacts even before any is tried.
    const bool plus = std::any_of(trace.begin(), trace.end(), [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::pair;
    });
    if (present[2] || !plus) key(t.artifact, "artifact");
    if (present[5]) key(t.batch, "batch");
    if (present[kPass]) key(t.pass, "pass");
    if (present[6] || present[7] || present[8]) key(t.rollback, "rollback");
    if (present[9]) key(t.outlier, "outliers");
    key(t.classifier, "classifier");
}

}  // namespace cocotte::views
