// The data view: points coloured by set, each set's model as a curve, the step's highlights,
// the classifier's domains behind, and a legend of the sets.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"
#include "sets.hpp"

namespace cocotte::views {
namespace {

using detail::Align;

std::size_t group_dimension(const Dataset& data, std::size_t group, const DataViewSettings& s) {
    if (group >= data.groups.size() || data.groups[group].outputs.empty()) return 0;
    return std::min(s.output, data.groups[group].outputs.size() - 1);
}

void draw_domains(ImDrawList* draw, const Frame& frame, const TimelineGroupState& state,
                  const PlotMapping& m) {
    const DomainMap& d = *frame.domains;
    const float alpha = theme().domain_alpha;
    for (int row = 0; row < d.rows; ++row) {
        const double y0 = d.rows == 1 ? m.y_min : d.y_min + (d.y_max - d.y_min) * row / d.rows;
        const double y1 =
            d.rows == 1 ? m.y_max : d.y_min + (d.y_max - d.y_min) * (row + 1) / d.rows;
        int start = 0;
        // Runs of equal cells become one rectangle: fewer vertices, no seams between cells.
        for (int column = 1; column <= d.columns; ++column) {
            const SetId id = d.cells[static_cast<std::size_t>(row * d.columns + start)];
            if (column < d.columns &&
                d.cells[static_cast<std::size_t>(row * d.columns + column)] == id)
                continue;
            const double x0 = d.x_min + (d.x_max - d.x_min) * start / d.columns;
            const double x1 = d.x_min + (d.x_max - d.x_min) * column / d.columns;
            const auto it = state.sets.find(id);
            const std::size_t size = it == state.sets.end() ? 2 : it->second.points.size();
            const ImVec2 a = m.to_screen(x0, y1);
            const ImVec2 b = m.to_screen(x1, y0);
            draw->AddRectFilled(ImVec2(std::round(a.x), std::round(a.y)),
                                ImVec2(std::round(b.x), std::round(b.y)),
                                with_alpha(detail::set_colour(frame, id, size), alpha));
            start = column;
        }
    }
}

bool crowded(const Frame& frame) {
    return frame.data->size() > kCrowdedPoints;
}

// A polyline ordered in x, reduced to at most four vertices per pixel column (the first, the
// lowest, the highest and the last): the same pixels for a curve of thousands of points.
std::vector<ImVec2> envelope_per_column(const std::vector<ImVec2>& line) {
    std::vector<ImVec2> reduced;
    std::size_t start = 0;
    while (start < line.size()) {
        const float column = std::floor(line[start].x);
        std::size_t end = start;
        std::size_t low = start, high = start;
        while (end < line.size() && std::floor(line[end].x) == column) {
            if (line[end].y > line[low].y) low = end;  // screen y grows downwards
            if (line[end].y < line[high].y) high = end;
            ++end;
        }
        std::size_t picks[] = {start, std::min(low, high), std::max(low, high), end - 1};
        for (std::size_t k = 0; k < 4; ++k)
            if (k == 0 || picks[k] != picks[k - 1]) reduced.push_back(line[picks[k]]);
        start = end;
    }
    return reduced;
}

// A model of x alone as its curve; any other as a tick at each point (the model at the point's
// own inputs) with a thin stem to the point, its residual: no line runs between points that
// differ in inputs the axis does not show.
void draw_models(ImDrawList* draw, const Frame& frame, const TimelineGroupState& state,
                 const DataViewSettings& s, const PlotMapping& m) {
    // Wider than the domain ring, so a tick shows on a ringed point.
    const float half = theme().point_radius + 6.0f;
    std::vector<ImVec2> line;
    std::vector<ImVec2> tick_at;
    std::vector<ImVec2> point_at;
    for (const ModelCurve& curve : model_curves(frame, s)) {
        const ImU32 colour = with_alpha(detail::set_colour(frame, state.sets.at(curve.set)), 0.9f);
        line.clear();
        for (const ModelCurveVertex& v : curve.vertices) line.push_back(m.to_screen(v.x, v.y));
        if (line.size() > 4 * static_cast<std::size_t>(std::max(1.0f, m.plot.width())))
            line = envelope_per_column(line);
        if (!line.empty())
            draw->AddPolyline(line.data(), static_cast<int>(line.size()), colour, 0, 2.5f);
        tick_at.clear();
        point_at.clear();
        for (const ModelTick& tick : curve.ticks) {
            tick_at.push_back(m.to_screen(tick.x, tick.model));
            point_at.push_back(m.to_screen(tick.x, tick.value));
        }
        // Thousands of ticks: one per cell of the points' size, the last drawn, as the points.
        std::vector<std::size_t> shown;
        if (crowded(frame)) {
            shown = topmost_in_cells(tick_at, m.plot, std::max(2.0f, theme().point_radius));
        } else {
            shown.resize(tick_at.size());
            for (std::size_t i = 0; i < shown.size(); ++i) shown[i] = i;
        }
        for (std::size_t i : shown) {
            const ImVec2 at(std::round(tick_at[i].x), std::round(tick_at[i].y));
            if (std::abs(point_at[i].y - at.y) > 1.0f)
                draw->AddLine(at, ImVec2(at.x, std::round(point_at[i].y)),
                              with_alpha(colour, 0.55f), 1.0f);
            draw->AddLine(ImVec2(at.x - half, at.y), ImVec2(at.x + half, at.y), colour, 2.5f);
        }
    }
}

// Each training point ringed in the colour of the skill the classifier picks for it: the
// domains as they are at the data, whatever inputs the axes leave out.
ImU32 domain_colour(const Frame& frame, const TimelineGroupState& state, SetId set) {
    const auto it = state.sets.find(set);
    const std::size_t size = it == state.sets.end() ? 2 : it->second.points.size();
    return detail::set_colour(frame, set, size);
}

void draw_domain_marks(ImDrawList* draw, const Frame& frame, const TimelineGroupState& state,
                       const DataViewSettings& s, Rect rect) {
    const float r = theme().point_radius + 2.5f;
    for (const DomainMark& mark : domain_marks(frame, s, rect))
        draw->AddCircle(mark.at, r, domain_colour(frame, state, mark.set), 16, 2.0f);
}

// In the two-inputs projection the result is shown as lightness: light for low values, the
// set's full colour for high.
struct LightnessScale {
    bool active = false;
    Eigen::Index column = 0;
    double low = 0, high = 1;
    ImU32 fill(const Dataset& data, ImU32 colour, PointIndex p) const {
        if (!active) return colour;
        const double t = (data.outputs(static_cast<Eigen::Index>(p), column) - low) / (high - low);
        return lighten(colour, static_cast<float>(0.6 * (1.0 - t)));
    }
};

LightnessScale lightness_scale(const Frame& frame, const DataViewSettings& s) {
    const Dataset& data = *frame.data;
    LightnessScale scale;
    scale.column = static_cast<Eigen::Index>(detail::output_column(data, frame.group, s));
    if (s.projection == Projection::two_inputs && data.outputs.cols() > 0) {
        scale.active = true;
        scale.low = data.outputs.col(scale.column).minCoeff();
        scale.high = std::max(data.outputs.col(scale.column).maxCoeff(), scale.low + 1e-12);
    }
    return scale;
}

// The crowded picture: each visible point a square of the point's size in its set's colour.
// Where domains are shown, a point's own colour already is its domain's wherever the classifier
// agrees with its set; the points where it does not get their ring, as a square outline on top.
// Squares take 4 vertices where an anti-aliased disc and ring take about 90.
void draw_crowded_points(ImDrawList* draw, const Frame& frame, const TimelineGroupState& state,
                         const DataViewSettings& s, const PlotMapping& m, bool domains) {
    const Dataset& data = *frame.data;
    const float r = theme().point_radius;
    const float cell = std::max(2.0f, r);
    const bool rings = domains && frame.domains->point_sets.size() == data.size();
    std::vector<ImVec2> at;
    std::vector<ImU32> fill;
    std::vector<ImVec2> ring_at;
    std::vector<SetId> ring_set;
    at.reserve(data.size());
    fill.reserve(data.size());
    const LightnessScale lightness = lightness_scale(frame, s);
    const auto add = [&](SetId id, PointIndex p, ImU32 colour) {
        at.push_back(detail::point_at(data, m, frame.group, s, p));
        fill.push_back(lightness.fill(data, colour, p));
        if (rings && frame.domains->point_sets[p] != id) {
            ring_at.push_back(at.back());
            ring_set.push_back(frame.domains->point_sets[p]);
        }
    };
    // In the sets' id order, as draw_points: the points alone first (a singleton's id is its
    // point, below every union's), then the unions; walking only the unions keeps this cheap
    // while tens of thousands of points are still alone.
    std::vector<bool> in_union(data.size(), false);
    for (SetId id : state.grouped)
        for (PointIndex p : state.sets.at(id).points) in_union[p] = true;
    // Rows of later batches are not data yet: not drawn.
    for (PointIndex p = 0; p < data.size(); ++p)
        if (!in_union[p] && state.added(p)) add(p, p, theme().singleton);
    for (SetId id : state.grouped) {
        const TimelineSet& set = state.sets.at(id);
        const ImU32 colour = detail::set_colour(frame, set);
        for (PointIndex p : set.points) add(id, p, colour);
    }
    for (std::size_t i : topmost_in_cells(at, m.plot, cell)) {
        const ImVec2 c(std::round(at[i].x), std::round(at[i].y));
        draw->AddRectFilled(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), fill[i]);
    }
    const float ring = r + 2.0f;
    for (std::size_t i : topmost_in_cells(ring_at, m.plot, cell)) {
        const ImVec2 c(std::round(ring_at[i].x), std::round(ring_at[i].y));
        draw->AddRect(ImVec2(c.x - ring, c.y - ring), ImVec2(c.x + ring, c.y + ring),
                      domain_colour(frame, state, ring_set[i]), 0.0f, 0, 2.0f);
    }
}

void draw_points(ImDrawList* draw, const Frame& frame, const TimelineGroupState& state,
                 const DataViewSettings& s, const PlotMapping& m) {
    const Dataset& data = *frame.data;
    const float r = theme().point_radius;
    const LightnessScale lightness = lightness_scale(frame, s);
    for (const auto& [id, set] : state.sets) {
        // A row of a later batch is alone and not data yet: not drawn.
        if (set.points.size() == 1 && !state.added(set.points[0])) continue;
        const ImU32 colour = detail::set_colour(frame, set);
        for (PointIndex p : set.points) {
            const ImVec2 at = detail::point_at(data, m, frame.group, s, p);
            draw->AddCircleFilled(at, r, lightness.fill(data, colour, p), 12);
            draw->AddCircle(at, r, IM_COL32(255, 255, 255, 200), 12, 1.0f);
        }
    }
}

void ring_points(ImDrawList* draw, const Frame& frame, const DataViewSettings& s,
                 const PlotMapping& m, const std::vector<PointIndex>& points, ImU32 colour,
                 float thickness) {
    const float r = theme().point_radius + 3.0f;
    if (points.size() > kCrowdedPoints) {
        // Rings on thousands of points: one per visible cell, as a square outline.
        std::vector<ImVec2> at;
        for (PointIndex p : points)
            at.push_back(detail::point_at(*frame.data, m, frame.group, s, p));
        for (std::size_t i : topmost_in_cells(at, m.plot, std::max(2.0f, theme().point_radius))) {
            const ImVec2 c(std::round(at[i].x), std::round(at[i].y));
            draw->AddRect(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), colour, 0.0f, 0,
                          thickness);
        }
        return;
    }
    for (PointIndex p : points) {
        draw->AddCircle(detail::point_at(*frame.data, m, frame.group, s, p), r, colour, 16,
                        thickness);
    }
}

// The step just taken: the pair tested (green when merged, flashing red when refused), or the
// artifact's points (purple), and a badge in the title row that names it.
struct Badge {
    std::string text;
    ImU32 colour = 0;
};

Badge step_badge(const Frame& frame) {
    const TraceStep* step = frame.timeline->last_step();
    if (step == nullptr || step->group() != frame.group) return {};
    const Theme& t = theme();
    switch (step->kind) {
        case TraceStep::Kind::merge:
            return step->merge.accepted ? Badge{"merged", t.accepted} : Badge{"refused", t.refused};
        case TraceStep::Kind::artifact:
            return {step->artifact.dissolved ? "artifact dissolved" : "artifact kept", t.artifact};
        case TraceStep::Kind::classifier:
            return {"classifier trained", t.classifier};
        case TraceStep::Kind::pair:
            switch (step->pair.outcome) {
                case PlusPairStep::Outcome::refused:
                    return Badge{"refused", t.refused};
                case PlusPairStep::Outcome::merge:
                    return Badge{"merged", t.accepted};
                case PlusPairStep::Outcome::steal:
                    return Badge{"stolen", t.steal};
            }
            return {};
        case TraceStep::Kind::batch:
            return {"batch " + std::to_string(step->batch.batch) + " of " +
                        std::to_string(step->batch.batches),
                    t.batch};
        case TraceStep::Kind::rollback:
            switch (step->rollback.kind) {
                case RollbackStep::Kind::opened:
                    return {"merge opened", t.rollback};
                case RollbackStep::Kind::kept:
                    return {"set kept closed", with_alpha(t.rollback, 0.6f)};
                case RollbackStep::Kind::validated:
                    return {"merge replayed", t.rollback};
                case RollbackStep::Kind::rolled_back:
                    return {"merge rolled back", t.rollback};
            }
            return {};
        case TraceStep::Kind::outliers:
            return {step->outliers.dropped ? "outliers dropped" : "outliers found", t.outlier};
        case TraceStep::Kind::steal:
            return {step->steal.verdict == StealTry::Verdict::cheaper ? "steal tried: cheaper"
                                                                      : "steal tried",
                    with_alpha(t.steal, 0.7f)};
        case TraceStep::Kind::pass:
            return {step->pass.kind == PlusPass::Kind::started
                        ? "pass " + std::to_string(step->pass.pass)
                        : "passes ended after " + std::to_string(step->pass.pass),
                    t.pass};
    }
    return {};
}

void draw_step_highlight(ImDrawList* draw, const Frame& frame, const TimelineGroupState& state,
                         const DataViewSettings& s, const PlotMapping& m) {
    const TraceStep* step = frame.timeline->last_step();
    if (step == nullptr || step->group() != frame.group) return;
    const Theme& t = theme();
    const auto points_of = [&](SetId id) {
        const auto it = state.sets.find(id);
        return it == state.sets.end() ? std::vector<PointIndex>{} : it->second.points;
    };
    if (step->kind == TraceStep::Kind::merge) {
        if (step->merge.accepted) {
            ring_points(draw, frame, s, m, points_of(step->merge.merged), t.accepted, 2.0f);
        } else {
            const double pulse = 0.5 + 0.5 * std::cos(frame.phase * 2.0 * std::numbers::pi * 1.5);
            const ImU32 red = with_alpha(t.refused, static_cast<float>(0.35 + 0.65 * pulse));
            ring_points(draw, frame, s, m, points_of(step->merge.candidate.a), red, 2.5f);
            ring_points(draw, frame, s, m, points_of(step->merge.candidate.b), red, 2.5f);
        }
    } else if (step->kind == TraceStep::Kind::artifact) {
        std::vector<PointIndex> points;
        if (step->artifact.dissolved) {
            for (const auto& [p, target] : step->artifact.moves) points.push_back(p);
        } else {
            points = points_of(step->artifact.set);
        }
        ring_points(draw, frame, s, m, points, t.artifact, 2.5f);
    } else if (step->kind == TraceStep::Kind::pair) {
        const PlusPairStep& pair = step->pair;
        if (pair.outcome == PlusPairStep::Outcome::refused) {
            const double pulse = 0.5 + 0.5 * std::cos(frame.phase * 2.0 * std::numbers::pi * 1.5);
            const ImU32 red = with_alpha(t.refused, static_cast<float>(0.35 + 0.65 * pulse));
            for (SetId id : pair.removed) ring_points(draw, frame, s, m, points_of(id), red, 2.5f);
        } else if (!pair.added.empty()) {
            ring_points(draw, frame, s, m, points_of(pair.added.front()), t.accepted, 2.0f);
        }
        // A steal: the stolen submodel's points, thick, in the steal colour.
        if (pair.outcome == PlusPairStep::Outcome::steal) {
            ring_points(draw, frame, s, m, pair.stolen_points, t.steal, 3.5f);
        }
    } else if (step->kind == TraceStep::Kind::batch) {
        std::vector<PointIndex> rows;
        for (std::size_t p = step->batch.first_row; p < step->batch.end_row; ++p) {
            rows.push_back(static_cast<PointIndex>(p));
        }
        ring_points(draw, frame, s, m, rows, t.batch, 1.5f);
    } else if (step->kind == TraceStep::Kind::rollback) {
        const RollbackStep& r = step->rollback;
        // The old merge's points as it was made: gone from the sets once opened or rolled back.
        const TimelineSet* node = frame.timeline->node(frame.group, r.node);
        const std::vector<PointIndex> points = node ? node->points : points_of(r.node);
        if (r.kind == RollbackStep::Kind::rolled_back) {
            const double pulse = 0.5 + 0.5 * std::cos(frame.phase * 2.0 * std::numbers::pi * 1.5);
            ring_points(draw, frame, s, m, points,
                        with_alpha(t.rollback, static_cast<float>(0.35 + 0.65 * pulse)), 3.0f);
            ring_points(draw, frame, s, m, points_of(r.consumer), t.accepted, 1.5f);
        } else {
            ring_points(
                draw, frame, s, m, points,
                r.kind == RollbackStep::Kind::kept ? with_alpha(t.rollback, 0.5f) : t.rollback,
                2.5f);
        }
    } else if (step->kind == TraceStep::Kind::outliers) {
        std::vector<PointIndex> points;
        for (const Outlier& outlier : step->outliers.outliers) points.push_back(outlier.point);
        ring_points(draw, frame, s, m, points, t.outlier, 3.0f);
    } else if (step->kind == TraceStep::Kind::steal) {
        // The submodel S tried, thick in the steal colour (faint when it could not win), and
        // the thief it would join.
        const StealTry& tried = step->steal;
        const TimelineSet* stolen = frame.timeline->node(frame.group, tried.stolen);
        const bool cheaper = tried.verdict == StealTry::Verdict::cheaper;
        ring_points(draw, frame, s, m, points_of(tried.thief), with_alpha(t.accepted, 0.6f), 1.5f);
        if (stolen != nullptr) {
            ring_points(draw, frame, s, m, stolen->points,
                        cheaper ? t.steal : with_alpha(t.steal, 0.55f), cheaper ? 3.5f : 2.5f);
        }
    }
}

// The badge's box at the right end of the title row, where it never hides a point.
Rect badge_rect(const Badge& badge, Rect rect) {
    const Theme& t = theme();
    const ImVec2 size = detail::text_size(badge.text, t.label_scale);
    const ImVec2 at(rect.max.x - t.padding - size.x - 6, rect.min.y + t.padding + 2);
    return Rect{ImVec2(at.x - 6, at.y - 3), ImVec2(at.x + size.x + 6, at.y + size.y + 3)};
}

void draw_badge(ImDrawList* draw, const Frame& frame, const Badge& badge, Rect box) {
    if (badge.text.empty()) return;
    draw->AddRectFilled(box.min, box.max, badge.colour, 4.0f);
    detail::draw_text(draw, ImVec2(box.min.x + 6, box.min.y + 3), IM_COL32_WHITE,
                      theme().label_scale, badge.text);
    detail::record_box(frame, "data.badge", "data", box);
}

void draw_point_marks(ImDrawList* draw, const Frame& frame, const DataViewSettings& s,
                      const PlotMapping& m) {
    const Theme& t = theme();
    const Dataset& data = *frame.data;
    if (frame.selected && *frame.selected < data.size()) {
        ring_points(draw, frame, s, m, {*frame.selected}, t.cursor, 3.0f);
    }
    if (!frame.hovered || *frame.hovered >= data.size()) return;
    // The ring only: the studio's tooltip reads the point, beside the legend, never over it.
    ring_points(draw, frame, s, m, {*frame.hovered}, t.cursor, 1.5f);
}

// What a set's model depends on besides the x axis, when it does ("depends on q1_4"): it is
// drawn as ticks. Empty for a model of x alone or a constant, drawn as a curve.
std::string off_axis_note(const Frame& frame, const TimelineSet& set, const DataViewSettings& s) {
    const Dataset& data = *frame.data;
    const std::size_t dimension = group_dimension(data, frame.group, s);
    if (!set.models || dimension >= set.models->size()) return {};
    const std::vector<int> off_axis = inputs_off_axis((*set.models)[dimension].form.family,
                                                      std::min(s.input_x, data.input_count() - 1));
    return off_axis.empty() ? std::string() : model_ticks_note(data.input_names, off_axis);
}

void draw_legend(ImDrawList* draw, const Frame& frame, const TimelineGroupState& state,
                 const DataViewSettings& settings, const PlotMapping& m, Rect rect) {
    const Theme& t = theme();
    std::vector<const TimelineSet*> sets;
    for (SetId id : state.grouped) sets.push_back(&state.sets.at(id));
    // Rows of later batches are alone but not counted as sets: they are not data yet.
    const std::size_t later = state.rows_to_come(frame.data->size());
    const std::size_t alone = state.sets.size() - sets.size() - later;
    // Largest first: the sets a viewer is watching grow; ties by id keep the order stable.
    std::stable_sort(sets.begin(), sets.end(), [](const TimelineSet* a, const TimelineSet* b) {
        return a->points.size() > b->points.size();
    });
    const float line = detail::font_size(t.label_scale) * 1.35f;
    const float x = m.plot.max.x + 14;
    float y = m.plot.min.y;
    const float width = rect.max.x - x - 20;
    detail::draw_fitted_text(draw, frame, ImVec2(x, y), t.text, t.label_scale,
                             std::to_string(state.sets.size() - later) +
                                 (state.sets.size() - later == 1 ? " set" : " sets"),
                             width + 16, "data.legend_entry", "data.legend");
    y += line * 1.2f;
    const auto entry = [&](ImU32 colour, const std::string& text) {
        draw->AddCircleFilled(ImVec2(x + 6, y + line * 0.4f), 5.5f, colour, 12);
        detail::draw_fitted_text(draw, frame, ImVec2(x + 16, y), t.text, t.label_scale, text, width,
                                 "data.legend_entry", "data.legend");
        y += line;
    };
    const float note_line = detail::font_size(t.tick_scale) * 1.25f;
    const bool models = settings.show_models && settings.projection == Projection::result_vs_input;
    // Where any set's model is drawn as ticks, listed or not, the legend says once what they are.
    const bool ticks = models && std::any_of(sets.begin(), sets.end(), [&](const TimelineSet* set) {
                           return !off_axis_note(frame, *set, settings).empty();
                       });
    const std::vector<std::string> ticks_legend =
        ticks ? detail::wrap_words(std::string(kModelTicksLegend), t.tick_scale, width + 16, 2)
              : std::vector<std::string>{};
    const float kept = static_cast<float>(ticks_legend.size()) * note_line / line + 0.5f;
    // Room is kept below for that line, and the "+N smaller sets" and singleton lines.
    const auto fits = [&](float lines) {
        return y + line * (lines + 2 + (ticks ? kept : 0.0f)) < m.plot.max.y;
    };
    std::size_t shown = 0;
    for (const TimelineSet* set : sets) {
        const std::string note = models ? off_axis_note(frame, *set, settings) : std::string();
        const std::vector<std::string> note_lines =
            note.empty() ? std::vector<std::string>{}
                         : detail::wrap_words(note, t.tick_scale, width, 2);
        if (!fits(1.0f + static_cast<float>(note_lines.size()) * note_line / line)) break;
        const std::string name = run::skill_name(frame.skill_names, set->id);
        // A name says more than an id in the legend's narrow column; the table has both.
        entry(detail::set_colour(frame, *set),
              (name.empty() ? "set " + std::to_string(set->id) : name) + ": " +
                  std::to_string(set->points.size()));
        for (const std::string& text : note_lines) {
            detail::draw_fitted_text(draw, frame, ImVec2(x + 16, y), t.text_dim, t.tick_scale, text,
                                     width, "data.legend_entry", "data.legend");
            y += note_line;
        }
        ++shown;
    }
    if (ticks) {
        y += note_line * 0.25f;
        for (const std::string& text : ticks_legend) {
            detail::draw_fitted_text(draw, frame, ImVec2(x, y), t.text_dim, t.tick_scale, text,
                                     width + 16, "data.legend_entry", "data.legend");
            y += note_line;
        }
        y += note_line * 0.25f;
    }
    if (shown < sets.size()) {
        const std::size_t rest = sets.size() - shown;
        // Appending (not "+" + string) sidesteps a GCC 12 -Wrestrict false positive.
        std::string text = "+";
        text += std::to_string(rest);
        text += rest == 1 ? " smaller set" : " smaller sets";
        detail::draw_fitted_text(draw, frame, ImVec2(x + 16, y), t.text_dim, t.label_scale, text,
                                 width, "data.legend_entry", "data.legend");
        y += line;
    }
    if (alone > 0)
        entry(t.singleton, std::to_string(alone) + (alone == 1 ? " singleton" : " singletons"));
    if (later > 0) {
        // No dot: they are not drawn.
        detail::draw_fitted_text(draw, frame, ImVec2(x + 16, y), t.text_dim, t.tick_scale,
                                 std::to_string(later) + " rows to come", width,
                                 "data.legend_entry", "data.legend");
        y += line;
    }
    detail::record_box(frame, "data.legend", "data", data_view_legend_rect(frame, settings, rect));
}

// Names the values the shading holds the hidden inputs at.
void draw_slice_note(ImDrawList* draw, const Dataset& data, const DataViewSettings& s,
                     const PlotMapping& m) {
    const Theme& t = theme();
    const std::size_t hidden = data.input_count() - 2;
    std::string names;
    for (std::size_t k = 0; k < data.input_count(); ++k) {
        if (k == s.input_x || k == s.input_y) continue;
        names += (names.empty() ? "" : ", ") + data.input_names[k];
    }
    const std::string note =
        "shading: the classifier with " +
        (hidden <= 2 ? names + (hidden == 1 ? " at its median" : " at their medians")
                     : "the " + std::to_string(hidden) + " other inputs at their medians") +
        "; rings: its answer at each point";
    const ImVec2 at(m.plot.min.x + 6, m.plot.min.y + 4);
    detail::draw_text(draw, at, t.text_dim, t.tick_scale,
                      detail::fit_text(note, t.tick_scale, m.plot.width() - 12));
}

}  // namespace

std::vector<std::size_t> topmost_in_cells(const std::vector<ImVec2>& at, Rect plot, float cell) {
    const int columns = std::max(1, static_cast<int>(std::ceil(plot.width() / cell)) + 1);
    const int rows = std::max(1, static_cast<int>(std::ceil(plot.height() / cell)) + 1);
    const auto cell_of = [&](ImVec2 p) {
        const int c =
            std::clamp(static_cast<int>(std::floor((p.x - plot.min.x) / cell)), 0, columns - 1);
        const int r =
            std::clamp(static_cast<int>(std::floor((p.y - plot.min.y) / cell)), 0, rows - 1);
        return static_cast<std::size_t>(r) * static_cast<std::size_t>(columns) +
               static_cast<std::size_t>(c);
    };
    std::vector<std::size_t> top(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows),
                                 at.size());
    for (std::size_t i = 0; i < at.size(); ++i) top[cell_of(at[i])] = i;
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < at.size(); ++i)
        if (top[cell_of(at[i])] == i) kept.push_back(i);
    return kept;
}

void draw_data_view(ImDrawList* draw, const Frame& frame, const DataViewSettings& settings,
                    Rect rect) {
    if (frame.data == nullptr || frame.data->input_count() == 0) return;
    const Dataset& data = *frame.data;
    const std::size_t x = std::min(settings.input_x, data.input_count() - 1);
    const std::string y_name =
        settings.projection == Projection::two_inputs
            ? data.input_names[std::min(settings.input_y, data.input_count() - 1)]
        : data.output_names.empty()
            ? std::string("?")
            : data.output_names[detail::output_column(data, frame.group, settings)];
    const std::string title =
        settings.projection == Projection::two_inputs
            ? "Data: " + y_name + " against " + data.input_names[x] + " (shade: " +
                  data.output_names[detail::output_column(data, frame.group, settings)] + ")"
            : "Data: " + y_name + " against " + data.input_names[x];
    // The title takes the row up to the step's badge, shortened (with its full text recorded)
    // when the badge or a large UI scale leaves it too little room.
    detail::draw_panel(draw, rect, "");
    const Badge badge = frame.timeline != nullptr ? step_badge(frame) : Badge{};
    const Rect badge_box = badge_rect(badge, rect);
    const Theme& t = theme();
    const float title_end =
        badge.text.empty() ? rect.max.x - t.padding : badge_box.min.x - t.padding;
    detail::draw_fitted_text(draw, frame, ImVec2(rect.min.x + t.padding, rect.min.y + t.padding),
                             t.text, t.title_scale, title, title_end - rect.min.x - t.padding,
                             "data.title", "data");
    const PlotMapping m = data_view_mapping(frame, settings, rect);
    const TimelineGroupState* state = detail::group_state(frame);
    const bool domains = state && state->classified && settings.show_domains && frame.domains &&
                         frame.domains->projection == settings.projection &&
                         frame.domains->input_x == x && !frame.domains->cells.empty();
    const bool slice = domain_map_is_slice(data, settings);
    // A one-input slice says nothing true about the points (the hidden inputs vary): the rings
    // show the domains there. Two inputs keep the shading, named as the slice it is.
    const bool shading = domains && (!slice || settings.projection == Projection::two_inputs);
    draw->PushClipRect(m.plot.min, m.plot.max, true);
    if (shading) draw_domains(draw, frame, *state, m);
    draw->PopClipRect();
    detail::draw_axes(draw, m, data.input_names[x], y_name, &frame, "data");
    if (state == nullptr) return;
    draw->PushClipRect(m.plot.min, ImVec2(m.plot.max.x + 1, m.plot.max.y + 1), true);
    if (crowded(frame)) {
        draw_crowded_points(draw, frame, *state, settings, m, domains);
    } else {
        draw_points(draw, frame, *state, settings, m);
        if (domains) draw_domain_marks(draw, frame, *state, settings, rect);
    }
    if (shading && slice) draw_slice_note(draw, data, settings, m);
    if (settings.show_models && settings.projection == Projection::result_vs_input)
        draw_models(draw, frame, *state, settings, m);
    draw_step_highlight(draw, frame, *state, settings, m);
    draw_point_marks(draw, frame, settings, m);
    draw->PopClipRect();
    draw_badge(draw, frame, badge, badge_box);
    if (settings.show_legend) draw_legend(draw, frame, *state, settings, m, rect);
}

}  // namespace cocotte::views
