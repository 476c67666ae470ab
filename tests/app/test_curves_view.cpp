// The learning curves are true to the sweep's summary: every mean vertex and band edge sits where
// summary.csv's numbers map to, the band holds the mean, the legend names each series once in its
// own colour, and `cocotte sweep` writes curves.png of the size asked for, its markers in the
// series' colours where the geometry puts them.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <cocotte/io.hpp>
#include <cocotte/run/sweep.hpp>
#include <cocotte/views/curves.hpp>
#include <cocotte/views/theme.hpp>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../../app/views/src/plot.hpp"
#include "../headless/cli_runner.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::testing {
namespace {

namespace fs = std::filesystem;
using views::CurveMetric;

bool overlap(const views::Rect& a, const views::Rect& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

bool inside(const views::Rect& inner, const views::Rect& outer) {
    return inner.min.x >= outer.min.x - 0.5f && inner.max.x <= outer.max.x + 0.5f &&
           inner.min.y >= outer.min.y - 0.5f && inner.max.y <= outer.max.y + 0.5f;
}

// summary.csv as (variant, n) -> column -> value.
using Summary = std::map<std::pair<std::string, std::size_t>, std::map<std::string, double>>;

Summary parse_summary(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    {
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) header.push_back(field);
    }
    Summary summary;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::vector<std::string> values;
        for (std::string field; std::getline(fields, field, ',');) values.push_back(field);
        EXPECT_EQ(values.size(), header.size()) << line;
        auto& row = summary[{values.at(0), std::stoul(values.at(1))}];
        for (std::size_t c = 2; c < values.size(); ++c) row[header[c]] = std::stod(values[c]);
    }
    return summary;
}

// Three series (one a baseline), three sizes, three repeats, two outputs: spread values, a
// baseline whose complexity is n (nearest neighbour) and an error rate with no spread.
run::RunsTable sample_runs() {
    run::RunsTable runs{{"x", "y"}, {}};
    for (const std::string variant : {"default", "euclidean", "nearest-neighbour"}) {
        for (std::size_t n : {10u, 20u, 40u}) {
            for (std::size_t r = 1; r <= 3; ++r) {
                run::RunRow row;
                row.variant = variant;
                row.n = n;
                row.repeat = r;
                row.seed = r;
                const bool neighbour = variant == "nearest-neighbour";
                const auto spread = static_cast<std::int64_t>(r * (variant == "default" ? 1 : 2));
                row.complexity = {neighbour ? static_cast<std::int64_t>(n) : 2 + spread,
                                  neighbour ? static_cast<std::int64_t>(n) : 5 + spread};
                row.error_rate = {0.3 / static_cast<double>(n) * static_cast<double>(r),
                                  neighbour ? 0.25 : 0.1 + 0.01 * static_cast<double>(r)};
                row.models = neighbour ? n : 2;
                runs.rows.push_back(row);
            }
        }
    }
    return runs;
}

std::string metric_column(const std::string& output, CurveMetric metric) {
    return output + (metric == CurveMetric::complexity ? "_complexity" : "_error_rate");
}

class CurvesView : public test_support::ImGuiFixture {};

TEST_F(CurvesView, EveryMeanVertexAndBandEdgeMapsBackToTheSummary) {
    const run::RunsTable runs = sample_runs();
    const Summary summary = parse_summary(run::format_summary(runs));
    const views::CurvesData data = views::make_curves_data(runs);
    ASSERT_EQ(data.series.size(), 3u);
    EXPECT_FALSE(data.series[0].baseline);
    EXPECT_TRUE(data.series[2].baseline);
    const views::CurvesGeometry g =
        views::learning_curves_geometry(data, views::Rect{ImVec2(0, 0), ImVec2(1280, 720)});
    ASSERT_EQ(g.plots.size(), 4u);  // two outputs, two rows
    ASSERT_EQ(g.lines.size(), 12u);
    std::size_t vertices = 0;
    for (const views::CurveLine& line : g.lines) {
        const views::CurvePlot* plot = nullptr;
        for (const views::CurvePlot& p : g.plots)
            if (p.output == line.output && p.metric == line.metric) plot = &p;
        ASSERT_NE(plot, nullptr);
        // Complexity spans n (nearest neighbour) and a handful (COCOTTE): a log axis.
        EXPECT_EQ(plot->mapping.log_y, line.metric == CurveMetric::complexity);
        const views::CurveSeries& series = data.series[line.series];
        ASSERT_EQ(line.mean.size(), series.samples.size());
        const std::string column = metric_column(data.outputs[line.output], line.metric);
        const double unit = line.metric == CurveMetric::error_rate ? 100.0 : 1.0;
        for (std::size_t i = 0; i < line.mean.size(); ++i) {
            const std::size_t n = series.samples[i].n;
            const auto& row = summary.at({series.name, n});
            const double mean = row.at(column + "_mean") * unit;
            const double sd = row.at(column + "_sd") * unit;
            const std::string where = series.name + " n " + std::to_string(n) + " " + column;
            const ImVec2 expected = plot->mapping.to_screen(static_cast<double>(n), mean);
            EXPECT_NEAR(line.mean[i].x, expected.x, 0.01) << where;
            EXPECT_NEAR(line.mean[i].y, expected.y, 0.01) << where;
            EXPECT_NEAR(line.band_high[i].y,
                        plot->mapping.to_screen(static_cast<double>(n), mean + sd).y, 0.01)
                << where;
            EXPECT_NEAR(line.band_low[i].y,
                        plot->mapping.to_screen(static_cast<double>(n), mean - sd).y, 0.01)
                << where;
            // Screen y grows downwards: the band's top is above the mean, its bottom below.
            EXPECT_LE(line.band_high[i].y, line.mean[i].y) << where;
            EXPECT_GE(line.band_low[i].y, line.mean[i].y) << where;
            if (sd > 0) {
                EXPECT_LT(line.band_high[i].y, line.mean[i].y) << where;
            }
            // Every mean is on the plot, not clipped away.
            EXPECT_TRUE(plot->mapping.plot.contains(line.mean[i])) << where;
            ++vertices;
        }
    }
    EXPECT_EQ(vertices, 36u);
}

TEST_F(CurvesView, TheSmallestComplexityStandsClearOfTheLogAxisBottom) {
    run::RunsTable runs{{"x"}, {}};
    for (std::size_t n : {10u, 20u}) {
        for (const std::string variant : {"global-polynomial", "forest-regression"}) {
            run::RunRow row{variant, n, 1,  1, 1, {variant == "forest-regression" ? 4000 : 1},
                            {0.5},   0, 0.0};
            runs.rows.push_back(row);
        }
    }
    const views::CurvesGeometry g = views::learning_curves_geometry(
        views::make_curves_data(runs), views::Rect{ImVec2(0, 0), ImVec2(800, 600)});
    for (const views::CurveLine& line : g.lines) {
        if (line.metric != CurveMetric::complexity) continue;
        const views::CurvePlot& plot = g.plots[0];
        ASSERT_EQ(plot.metric, CurveMetric::complexity);
        for (const ImVec2& at : line.mean) {
            // A constant polynomial (complexity 1) a readable distance above the axis.
            EXPECT_LT(at.y, plot.mapping.plot.max.y - 8.0f);
            EXPECT_GT(at.y, plot.mapping.plot.min.y + 8.0f);
        }
    }
}

TEST_F(CurvesView, OneLegendEntryPerSeriesInItsOwnColourClearOfThePlots) {
    run::RunsTable runs = sample_runs();
    // Enough long-named variants to wrap the legend on a narrow picture.
    for (int k = 0; k < 5; ++k) {
        for (run::RunRow row : sample_runs().rows) {
            if (row.variant != "default") continue;
            row.variant = "variant-with-a-long-name-" + std::to_string(k);
            runs.rows.push_back(row);
        }
    }
    const views::CurvesData data = views::make_curves_data(runs);
    ASSERT_EQ(data.series.size(), 8u);
    for (const ImVec2 size : {ImVec2(1600, 900), ImVec2(640, 480)}) {
        const views::Rect rect{ImVec2(0, 0), size};
        const views::CurvesGeometry g = views::learning_curves_geometry(data, rect);
        const std::string where = std::to_string(static_cast<int>(size.x));
        ASSERT_EQ(g.legend_entries.size(), data.series.size()) << where;
        std::set<ImU32> colours;
        for (std::size_t k = 0; k < g.legend_entries.size(); ++k) {
            const views::CurveLegendEntry& entry = g.legend_entries[k];
            EXPECT_EQ(entry.name, data.series[k].name) << where;
            EXPECT_EQ(entry.baseline, data.series[k].baseline) << where;
            colours.insert(entry.colour);
            EXPECT_TRUE(inside(entry.rect, g.legend)) << where << " " << entry.name;
            for (std::size_t j = 0; j < k; ++j)
                EXPECT_FALSE(overlap(entry.rect, g.legend_entries[j].rect)) << where;
            EXPECT_FALSE(overlap(entry.rect, g.note)) << where << " " << entry.name;
            for (const views::CurveLine& line : g.lines)
                if (line.series == k) {
                    EXPECT_EQ(line.colour, entry.colour) << where;
                }
        }
        EXPECT_EQ(colours.size(), data.series.size()) << where;
        EXPECT_TRUE(inside(g.note, g.legend)) << where;
        for (const views::CurvePlot& plot : g.plots) {
            EXPECT_FALSE(overlap(plot.panel, g.legend)) << where;
            EXPECT_TRUE(inside(plot.panel, rect)) << where;
            for (const views::CurvePlot& other : g.plots)
                if (&other != &plot) {
                    EXPECT_FALSE(overlap(plot.panel, other.panel)) << where;
                }
        }
    }
}

TEST_F(CurvesView, LogTicksReadAsWholeNumbersWhateverTheAxisStartsAt) {
    // An axis from half the smallest complexity (3.7 / 2 here) names its decades "10", "100",
    // never "10.0": the labels' widths are those of the whole numbers.
    for (const double low : {1.0, 1.85, 3.7}) {
        views::PlotMapping m = views::detail::plot_mapping(
            views::Rect{ImVec2(0, 0), ImVec2(400, 600)}, 0, 1, low, 20000, 0.0f);
        m.log_y = true;
        views::DrawRecord record;
        views::Frame frame;
        frame.record = &record;
        views::detail::draw_axes(ImGui::GetBackgroundDrawList(), m, "", "", &frame, "p");
        std::vector<float> widths;
        for (const views::DrawnBox& box : record.boxes)
            if (box.name == "p.y_tick") widths.push_back(box.rect.width());
        ASSERT_FALSE(widths.empty());
        float widest_whole = 0.0f;
        for (const char* text : {"1", "2", "5", "10", "20", "50", "100", "200", "500", "1000",
                                 "2000", "5000", "10000", "20000"})
            widest_whole =
                std::max(widest_whole, views::detail::text_size(text, views::theme().tick_scale).x);
        for (float width : widths) EXPECT_LE(width, widest_whole + 0.01f) << "from " << low;
    }
}

struct Pixels {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

Pixels decode(const fs::path& png) {
    const std::string bytes = read_text(png);
    Pixels image;
    int channels = 0;
    unsigned char* data = stbi_load_from_memory(
        reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()),
        &image.width, &image.height, &channels, 3);
    if (data == nullptr) return image;
    image.rgb.assign(data, data + static_cast<std::size_t>(image.width) * image.height * 3);
    stbi_image_free(data);
    return image;
}

int colour_distance(const Pixels& image, ImVec2 at, ImU32 colour) {
    const int x = static_cast<int>(std::floor(at.x));
    const int y = static_cast<int>(std::floor(at.y));
    const unsigned char* p = &image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
    return std::abs(p[0] - static_cast<int>((colour >> IM_COL32_R_SHIFT) & 0xFF)) +
           std::abs(p[1] - static_cast<int>((colour >> IM_COL32_G_SHIFT) & 0xFF)) +
           std::abs(p[2] - static_cast<int>((colour >> IM_COL32_B_SHIFT) & 0xFF));
}

TEST(CurvesPicture, SweepWritesCurvesOfTheAskedSizeWithMarkersWhereTheSummaryPutsThem) {
    const ScratchDir scratch;
    const std::string step_data = test_support::step_data_file();
    const std::string step_structure = test_support::step_structure_file();
    const std::string base = "sweep --data " + quote(step_data) + " --structure " +
                             quote(step_structure) + " --test " + quote(step_data) +
                             " --test-structure " + quote(step_structure) +
                             " --points 10,20 --repeats 2 --seed 3 --baseline nearest-neighbour";
    const fs::path dir = scratch / "sweep";
    const CliResult bad = run_cli(base + " --curves-size 640by360 -o " + quote(dir), scratch);
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_NE(bad.err.find("--curves-size"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "runs.csv"));  // refused before any run

    const CliResult swept = run_cli(base + " --curves-size 640x360 -o " + quote(dir), scratch);
    ASSERT_EQ(swept.exit_code, 0) << swept.err;
    const Pixels image = decode(dir / "curves.png");
    ASSERT_EQ(image.width, 640);
    ASSERT_EQ(image.height, 360);

    // The geometry of the same data at the renderer's text size for this picture.
    const run::RunsTable runs =
        run::parse_runs_file(read_text(dir / "runs.csv"), (dir / "runs.csv").string());
    const views::CurvesData data = views::make_curves_data(runs);
    ASSERT_EQ(data.series.size(), 2u);  // default and the baseline
    const test_support::ImGuiFrame imgui(ImVec2(640, 360), views::default_ui_scale(640, 360));
    ASSERT_TRUE(imgui.theme_font_loaded());
    const views::CurvesGeometry g =
        views::learning_curves_geometry(data, views::Rect{ImVec2(0, 0), ImVec2(640, 360)});
    // The last series is drawn over the others: each of its markers shows its colour.
    std::size_t checked = 0;
    for (const views::CurveLine& line : g.lines) {
        if (line.series + 1 != data.series.size()) continue;
        for (const ImVec2& at : line.mean) {
            EXPECT_LE(colour_distance(image, at, line.colour), 30)
                << "marker at " << at.x << ", " << at.y;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 2u * 2u * data.outputs.size());
    // And the legend's swatch of every series, at its line's middle.
    for (const views::CurveLegendEntry& entry : g.legend_entries) {
        const float mid =
            entry.rect.min.y + views::theme().label_scale * ImGui::GetFontSize() * 0.5f;
        const ImVec2 swatch(entry.rect.min.x + 3.0f, mid);
        EXPECT_LE(colour_distance(image, swatch, entry.colour), 60) << entry.name;
    }
}

}  // namespace
}  // namespace cocotte::testing
