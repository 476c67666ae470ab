// The learning curves of a sweep: a legend strip over a grid of plots, one column per output,
// total complexity (log axis) above error rate (percent), each variant a mean line in a ±1 sd band.
#include <cocotte/views/curves.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <cocotte/views/theme.hpp>

#include "plot.hpp"

namespace cocotte::views {
namespace {

CurveStat mean_and_sd(const std::vector<double>& values) {
    const auto [mean, sd] = run::mean_and_sd(values);  // one owner: summary.csv's numbers
    return {mean, sd};
}

const CurveStat& stat_of(const CurveSample& sample, std::size_t output, CurveMetric metric) {
    return metric == CurveMetric::complexity ? sample.complexity[output]
                                             : sample.error_rate[output];
}

// Error rates are drawn in percent, the unit the paper and the evaluate command speak in.
double shown(double value, CurveMetric metric) {
    return metric == CurveMetric::error_rate ? value * 100.0 : value;
}

struct YRange {
    double low = 0.0;
    double high = 1.0;
};

YRange y_range(const CurvesData& data, std::size_t output, CurveMetric metric) {
    double lowest = 0.0;  // the smallest positive value a log axis must show; 0: none yet
    double highest = 0.0;
    for (const CurveSeries& series : data.series) {
        for (const CurveSample& sample : series.samples) {
            const CurveStat& s = stat_of(sample, output, metric);
            const double mean = shown(s.mean, metric);
            const double high = shown(s.mean + s.sd, metric);
            const double low = shown(s.mean - s.sd, metric);
            highest = std::max(highest, high);
            for (double v : {low, mean})
                if (v > 0 && (lowest == 0.0 || v < lowest)) lowest = v;
        }
    }
    if (metric == CurveMetric::error_rate) return {0.0, std::max(1.0, highest * 1.1)};
    // Half the lowest value at the bottom, so a line at 1 (a constant polynomial) stands clear of
    // the axis; not below 0.5, where the log ticks would read "0". Twice the highest at the top:
    // the same share of the height as the bottom's margin, keeping the top marker off the edge.
    const double low = std::max(0.5, lowest / 2.0);
    return {low, std::max(low * 10.0, highest * 2.0)};
}

std::string plot_title(const std::string& output, CurveMetric metric) {
    return output + (metric == CurveMetric::complexity ? ": total complexity"
                                                       : ": error rate on the test data");
}

std::string y_label(CurveMetric metric) {
    return metric == CurveMetric::complexity ? "total complexity (log scale)" : "error rate (%)";
}

// "lines: mean of 10 runs, bands: ±1 sd", or "of the runs" when the counts differ; "one run
// per point" when every point is a single run (no mean, no band to speak of).
std::string legend_note(const CurvesData& data) {
    std::size_t runs = 0;
    bool same = true;
    for (const CurveSeries& series : data.series) {
        for (const CurveSample& sample : series.samples) {
            if (runs == 0) runs = sample.runs;
            same = same && sample.runs == runs;
        }
    }
    if (same && runs == 1) return "one run per point";
    const std::string of =
        same && runs > 0 ? std::to_string(runs) + " runs" : std::string("the runs");
    return "lines: mean of " + of +
           ", bands: \xC2\xB1"
           "1 sd";
}

float swatch_width() {
    return detail::font_size(theme().label_scale) * 2.0f;
}

void draw_marker(ImDrawList* draw, ImVec2 at, ImU32 colour, bool baseline) {
    // Baselines get squares, COCOTTE's variants discs: the two kinds part even in grey.
    if (baseline) {
        draw->AddRectFilled(ImVec2(at.x - 3.5f, at.y - 3.5f), ImVec2(at.x + 3.5f, at.y + 3.5f),
                            colour);
    } else {
        draw->AddCircleFilled(at, 4.0f, colour, 12);
    }
}

}  // namespace

CurvesData make_curves_data(const run::RunsTable& runs) {
    CurvesData data;
    data.outputs = runs.outputs;
    std::vector<std::string> order;
    std::map<std::string, std::map<std::size_t, std::vector<const run::RunRow*>>> groups;
    for (const run::RunRow& row : runs.rows) {
        auto found = groups.find(row.variant);
        if (found == groups.end()) order.push_back(row.variant);
        groups[row.variant][row.n].push_back(&row);
    }
    for (const std::string& name : order) {
        CurveSeries series{name, run::parse_baseline(name).has_value(), {}};
        for (const auto& [n, members] : groups[name]) {  // a std::map: n ascending
            CurveSample sample{n, members.size(), {}, {}};
            for (std::size_t t = 0; t < runs.outputs.size(); ++t) {
                std::vector<double> complexity;
                std::vector<double> error;
                for (const run::RunRow* row : members) {
                    complexity.push_back(static_cast<double>(row->complexity.at(t)));
                    error.push_back(row->error_rate.at(t));
                }
                sample.complexity.push_back(mean_and_sd(complexity));
                sample.error_rate.push_back(mean_and_sd(error));
            }
            series.samples.push_back(std::move(sample));
        }
        data.series.push_back(std::move(series));
    }
    return data;
}

ImU32 curve_colour(std::size_t index) {
    return palette_colour(static_cast<int>(index % palette_size()));
}

CurvesGeometry learning_curves_geometry(const CurvesData& data, Rect rect) {
    const Theme& t = theme();
    CurvesGeometry g;
    const float pad = t.padding;
    const float label_h = detail::font_size(t.label_scale);
    const float row_h = label_h * 1.6f;
    const float entry_gap = label_h * 1.5f;
    const float inner_left = rect.min.x + pad;
    const float inner_right = rect.max.x - pad;

    // The legend: entries left to right, wrapping; the note after the last.
    float x = inner_left;
    float y = rect.min.y + pad;
    for (std::size_t k = 0; k < data.series.size(); ++k) {
        const CurveSeries& series = data.series[k];
        const float width =
            swatch_width() + label_h * 0.4f + detail::text_size(series.name, t.label_scale).x;
        if (x > inner_left && x + width > inner_right) {
            x = inner_left;
            y += row_h;
        }
        g.legend_entries.push_back(
            CurveLegendEntry{series.name, curve_colour(k), series.baseline,
                             Rect{ImVec2(x, y), ImVec2(x + width, y + label_h)}});
        x += width + entry_gap;
    }
    // The note right-aligned on the last row when it fits there, or on a row of its own below.
    const float note_w = detail::text_size(legend_note(data), t.label_scale).x;
    if (x > inner_left && x + note_w > inner_right) y += row_h;
    g.note = Rect{ImVec2(inner_right - note_w, y), ImVec2(inner_right, y + label_h)};
    g.legend = Rect{ImVec2(inner_left, rect.min.y + pad), ImVec2(inner_right, y + row_h)};

    const std::size_t columns = std::max<std::size_t>(1, data.outputs.size());
    const float grid_top = g.legend.max.y + pad * 0.5f;
    const float cell_w = (inner_right - inner_left - pad * static_cast<float>(columns - 1)) /
                         static_cast<float>(columns);
    const float cell_h = (rect.max.y - pad - grid_top - pad) / 2.0f;

    double n_low = 0.0, n_high = 1.0;
    bool any = false;
    for (const CurveSeries& series : data.series) {
        for (const CurveSample& sample : series.samples) {
            const auto n = static_cast<double>(sample.n);
            n_low = any ? std::min(n_low, n) : n;
            n_high = any ? std::max(n_high, n) : n;
            any = true;
        }
    }
    detail::pad_range(n_low, n_high, 0.05);

    for (std::size_t output = 0; output < data.outputs.size(); ++output) {
        for (const CurveMetric metric : {CurveMetric::complexity, CurveMetric::error_rate}) {
            const float left = std::round(inner_left + static_cast<float>(output) * (cell_w + pad));
            const float top =
                std::round(grid_top + (metric == CurveMetric::complexity ? 0.0f : cell_h + pad));
            CurvePlot plot;
            plot.output = output;
            plot.metric = metric;
            plot.panel = Rect{ImVec2(left, top),
                              ImVec2(std::round(left + cell_w), std::round(top + cell_h))};
            const YRange range = y_range(data, output, metric);
            plot.mapping = detail::plot_mapping(detail::panel_content(plot.panel, true), n_low,
                                                n_high, range.low, range.high, 0.0f);
            plot.mapping.log_y = metric == CurveMetric::complexity;
            for (std::size_t k = 0; k < data.series.size(); ++k) {
                CurveLine line;
                line.series = k;
                line.output = output;
                line.metric = metric;
                line.colour = curve_colour(k);
                for (const CurveSample& sample : data.series[k].samples) {
                    const CurveStat& s = stat_of(sample, output, metric);
                    const auto n = static_cast<double>(sample.n);
                    line.mean.push_back(plot.mapping.to_screen(n, shown(s.mean, metric)));
                    line.band_high.push_back(
                        plot.mapping.to_screen(n, shown(s.mean + s.sd, metric)));
                    line.band_low.push_back(
                        plot.mapping.to_screen(n, shown(s.mean - s.sd, metric)));
                }
                g.lines.push_back(std::move(line));
            }
            g.plots.push_back(plot);
        }
    }
    return g;
}

std::optional<CurvePointHit> curve_point_at(const CurvesData& data, const CurvesGeometry& geometry,
                                            ImVec2 pointer, float radius) {
    const auto inside = [](const Rect& r, ImVec2 p) {
        return p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y;
    };
    std::optional<CurvePointHit> best;
    float best_distance = radius;
    for (const CurvePlot& plot : geometry.plots) {
        if (!inside(plot.mapping.plot, pointer)) continue;
        for (const CurveLine& line : geometry.lines) {
            if (line.output != plot.output || line.metric != plot.metric) continue;
            for (std::size_t k = 0; k < line.mean.size(); ++k) {
                const ImVec2 at = line.mean[k];
                if (!inside(plot.mapping.plot, at)) continue;  // clipped: not drawn
                const float distance = std::hypot(at.x - pointer.x, at.y - pointer.y);
                // Strictly nearer: of two markers at the same place, the first series wins.
                if (distance > best_distance || (best && distance == best_distance)) continue;
                best_distance = distance;
                best =
                    CurvePointHit{line.series, k,           data.series[line.series].samples[k].n,
                                  line.output, line.metric, at};
            }
        }
    }
    return best;
}

void draw_learning_curves(ImDrawList* draw, const CurvesData& data, Rect rect) {
    const Theme& t = theme();
    const CurvesGeometry g = learning_curves_geometry(data, rect);
    draw->AddRectFilled(rect.min, rect.max, t.background);

    const float label_h = detail::font_size(t.label_scale);
    for (const CurveLegendEntry& entry : g.legend_entries) {
        const float mid = entry.rect.min.y + label_h * 0.5f;
        const ImVec2 from(entry.rect.min.x, mid);
        const ImVec2 to(entry.rect.min.x + swatch_width(), mid);
        draw->AddLine(from, to, entry.colour, 2.0f);
        draw_marker(draw, ImVec2((from.x + to.x) * 0.5f, mid), entry.colour, entry.baseline);
        detail::draw_text(draw, ImVec2(to.x + label_h * 0.4f, entry.rect.min.y), t.text,
                          t.label_scale, entry.name);
    }
    detail::draw_text(draw, g.note.min, t.text_dim, t.label_scale, legend_note(data));

    for (const CurvePlot& plot : g.plots) {
        detail::draw_panel(draw, plot.panel, plot_title(data.outputs[plot.output], plot.metric));
        const PlotMapping& m = plot.mapping;
        if (m.plot.height() < 16 || m.plot.width() < 32) continue;  // too small to read
        detail::draw_axes(draw, m, data.x_label, y_label(plot.metric));
        draw->PushClipRect(m.plot.min, ImVec2(m.plot.max.x + 1, m.plot.max.y + 1), true);
        // Bands under every line, so no band hides another series' mean.
        for (const CurveLine& line : g.lines) {
            if (line.output != plot.output || line.metric != plot.metric) continue;
            const ImU32 fill = with_alpha(line.colour, 0.16f);
            for (std::size_t i = 0; i + 1 < line.mean.size(); ++i) {
                // Each stretch between two sizes is a trapezoid with vertical sides: convex.
                const ImVec2 quad[4] = {line.band_high[i], line.band_high[i + 1],
                                        line.band_low[i + 1], line.band_low[i]};
                draw->AddConvexPolyFilled(quad, 4, fill);
            }
            if (line.mean.size() == 1) {
                draw->AddLine(line.band_low[0], line.band_high[0], with_alpha(line.colour, 0.5f),
                              6.0f);
            }
        }
        for (const CurveLine& line : g.lines) {
            if (line.output != plot.output || line.metric != plot.metric) continue;
            draw->AddPolyline(line.mean.data(), static_cast<int>(line.mean.size()), line.colour, 0,
                              2.0f);
            for (const ImVec2& at : line.mean)
                draw_marker(draw, at, line.colour, data.series[line.series].baseline);
        }
        draw->PopClipRect();
    }
}

}  // namespace cocotte::views
