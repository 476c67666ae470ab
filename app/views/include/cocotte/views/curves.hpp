// Learning curves (the paper's Fig. 7): total complexity and error rate on the test file against
// the number of training points, the mean of a sweep's runs with a band of one standard
// deviation either side, one line per variant and baseline, one column of plots per output.
// `cocotte sweep` draws them into curves.png through the headless renderer.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <cocotte/run/sweep.hpp>
#include <cocotte/views/views.hpp>

namespace cocotte::views {

// The mean and sample standard deviation of one quantity over the runs of one (variant, n).
struct CurveStat {
    double mean = 0.0;
    double sd = 0.0;
};

struct CurveSample {
    std::size_t n = 0;
    std::size_t runs = 0;
    std::vector<CurveStat> complexity;  // per output
    std::vector<CurveStat> error_rate;  // per output, in [0, 1]
};

struct CurveSeries {
    std::string name;                  // the runs file's variant column
    bool baseline = false;             // one of run::baseline_names()
    std::vector<CurveSample> samples;  // by n, smallest first
};

struct CurvesData {
    std::string x_label = "training points n";  // what the x axis counts
    std::vector<std::string> outputs;
    std::vector<CurveSeries> series;  // in the order the variants first appear in the runs
};

// The summary of `runs` per variant and n: the same groups, means and sample standard
// deviations (n - 1 in the denominator, 0 for one run) as run::format_summary writes.
CurvesData make_curves_data(const run::RunsTable& runs);

enum class CurveMetric { complexity, error_rate };

// One line as drawn: its series' colour, the mean's vertices and the band's edges at each n.
struct CurveLine {
    std::size_t series = 0;
    std::size_t output = 0;
    CurveMetric metric = CurveMetric::complexity;
    ImU32 colour = 0;
    std::vector<ImVec2> mean;
    std::vector<ImVec2> band_high;  // mean + sd
    std::vector<ImVec2> band_low;   // mean - sd (on the log axis, at its bottom when below it)
};

struct CurvePlot {
    std::size_t output = 0;
    CurveMetric metric = CurveMetric::complexity;
    Rect panel;
    // Complexity: logarithmic (a nearest neighbour stores n points and a forest has thousands of
    // leaves, where COCOTTE needs about ten). Error rate: linear, in percent, from 0.
    PlotMapping mapping;
};

struct CurveLegendEntry {
    std::string name;
    ImU32 colour = 0;
    bool baseline = false;
    Rect rect;  // the swatch and the name
};

// Where everything of draw_learning_curves goes in `rect`: a legend strip on top, then a grid
// with one column per output, complexity in the first row and error rate in the second. Needs
// the ImGui font (text sizes).
struct CurvesGeometry {
    Rect legend;
    std::vector<CurveLegendEntry> legend_entries;  // one per series, in its order
    Rect note;                                     // "lines: mean of 10 runs, bands: ±1 sd"
    std::vector<CurvePlot> plots;
    std::vector<CurveLine> lines;
};
CurvesGeometry learning_curves_geometry(const CurvesData& data, Rect rect);

// The colour of series `index`: the theme's palette, one entry each while there are enough.
ImU32 curve_colour(std::size_t index);

// A mean marker of the learning curves: series `series` at its sample `sample` (size n) in the
// plot of `output` and `metric`, drawn at `at`.
struct CurvePointHit {
    std::size_t series = 0;
    std::size_t sample = 0;  // index into the series' samples
    std::size_t n = 0;
    std::size_t output = 0;
    CurveMetric metric = CurveMetric::complexity;
    ImVec2 at{0, 0};
};

// How far from a marker's centre a pointer still picks it: a little more than the marker's own
// radius, so a click need not land on its exact pixels.
inline constexpr float kCurvePointPickRadius = 8.0f;

// The marker under `pointer`: the nearest mean marker within `radius` pixels, in the plot the
// pointer is in (a marker clipped off its plot is not there to pick); none elsewhere.
std::optional<CurvePointHit> curve_point_at(const CurvesData& data, const CurvesGeometry& geometry,
                                            ImVec2 pointer, float radius = kCurvePointPickRadius);

// Fills `rect` with the background and draws the legend and every plot of the geometry.
void draw_learning_curves(ImDrawList* draw, const CurvesData& data, Rect rect);

}  // namespace cocotte::views
