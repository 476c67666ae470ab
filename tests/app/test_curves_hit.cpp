// Which curve point is under the pointer (views::curve_point_at): every drawn marker picks its
// own series, size, output and metric; a pointer a little off still picks it, one far off or
// outside the plots picks nothing, and overlapping markers go to the nearest.
#include <gtest/gtest.h>

#include <cocotte/run/sweep.hpp>
#include <cocotte/views/curves.hpp>
#include <string>
#include <vector>

#include "../support/imgui_frame.hpp"

namespace cocotte::testing {
namespace {

using views::CurveMetric;

// Two variants and a baseline at three sizes, two repeats, two outputs, values apart.
run::RunsTable spread_runs() {
    run::RunsTable runs{{"x", "y"}, {}};
    std::int64_t step = 0;
    for (const std::string variant : {"default", "euclidean", "nearest-neighbour"}) {
        ++step;
        for (std::size_t n : {10u, 20u, 40u}) {
            for (std::size_t r = 1; r <= 2; ++r) {
                run::RunRow row;
                row.variant = variant;
                row.n = n;
                row.repeat = r;
                row.complexity = {step * 3 + static_cast<std::int64_t>(r),
                                  step * 7 + static_cast<std::int64_t>(n)};
                row.error_rate = {0.05 * static_cast<double>(step), 0.3 / static_cast<double>(n)};
                runs.rows.push_back(row);
            }
        }
    }
    return runs;
}

class CurvesHit : public test_support::ImGuiFixture {};

TEST_F(CurvesHit, EveryMarkerPicksItsOwnPoint) {
    const views::CurvesData data = views::make_curves_data(spread_runs());
    const views::CurvesGeometry g =
        views::learning_curves_geometry(data, views::Rect{ImVec2(0, 0), ImVec2(1280, 720)});
    ASSERT_EQ(g.lines.size(), 3u * 2u * 2u);
    std::size_t picked = 0;
    for (const views::CurveLine& line : g.lines) {
        for (std::size_t k = 0; k < line.mean.size(); ++k) {
            const auto hit = views::curve_point_at(data, g, line.mean[k]);
            ASSERT_TRUE(hit) << "series " << line.series << " sample " << k;
            // Markers of two series may coincide (equal means): the pick is one of them, at the
            // same place, size, output and metric.
            EXPECT_EQ(hit->n, data.series[line.series].samples[k].n);
            EXPECT_EQ(hit->sample, k);
            EXPECT_EQ(hit->output, line.output);
            EXPECT_EQ(hit->metric, line.metric);
            EXPECT_FLOAT_EQ(hit->at.x, line.mean[k].x);
            EXPECT_FLOAT_EQ(hit->at.y, line.mean[k].y);
            if (hit->series == line.series) ++picked;
        }
    }
    // The spread values keep most markers apart: each of those picks its own series.
    EXPECT_GE(picked, g.lines.size() * 3 * 3 / 4);
}

TEST_F(CurvesHit, APointerNearAMarkerPicksItAndOneFarOffPicksNothing) {
    const views::CurvesData data = views::make_curves_data(spread_runs());
    const views::CurvesGeometry g =
        views::learning_curves_geometry(data, views::Rect{ImVec2(0, 0), ImVec2(1280, 720)});
    // y's complexity (7 step + n) of the baseline at n = 20: apart from the others.
    const views::CurveLine* line = nullptr;
    for (const views::CurveLine& l : g.lines) {
        if (l.series == 2 && l.output == 1 && l.metric == CurveMetric::complexity) line = &l;
    }
    ASSERT_NE(line, nullptr);
    const ImVec2 at = line->mean[1];
    const auto near = views::curve_point_at(data, g, ImVec2(at.x + 4.0f, at.y - 4.0f));
    ASSERT_TRUE(near);
    EXPECT_EQ(near->series, 2u);
    EXPECT_EQ(near->n, 20u);
    EXPECT_EQ(near->output, 1u);
    EXPECT_EQ(near->metric, CurveMetric::complexity);
    // Beyond the pick radius: nothing, even though the marker is the nearest one.
    EXPECT_FALSE(views::curve_point_at(
        data, g, ImVec2(at.x + views::kCurvePointPickRadius + 3.0f, at.y), 8.0f));
    // The legend and the space between the plots hold no point.
    EXPECT_FALSE(views::curve_point_at(data, g, g.legend_entries[0].rect.min, 1000.0f));
    const views::Rect& first = g.plots[0].panel;
    EXPECT_FALSE(
        views::curve_point_at(data, g, ImVec2(first.max.x + 2.0f, first.min.y + 40.0f), 1000.0f));
}

TEST_F(CurvesHit, OfTwoNearMarkersTheNearerWins) {
    const views::CurvesData data = views::make_curves_data(spread_runs());
    const views::CurvesGeometry g =
        views::learning_curves_geometry(data, views::Rect{ImVec2(0, 0), ImVec2(1280, 720)});
    // Two markers of one line (the error rate of x at n = 10 and 20) and the pointer between
    // them, a third of the way from the first: the first wins with a radius reaching both.
    const views::CurveLine* line = nullptr;
    for (const views::CurveLine& l : g.lines) {
        if (l.series == 0 && l.output == 0 && l.metric == CurveMetric::error_rate) line = &l;
    }
    ASSERT_NE(line, nullptr);
    const ImVec2 a = line->mean[0];
    const ImVec2 b = line->mean[1];
    const ImVec2 pointer(a.x + (b.x - a.x) / 3.0f, a.y + (b.y - a.y) / 3.0f);
    const auto hit = views::curve_point_at(data, g, pointer, 10000.0f);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->n, 10u);
    EXPECT_EQ(hit->metric, CurveMetric::error_rate);
    EXPECT_EQ(hit->output, 0u);
}

}  // namespace
}  // namespace cocotte::testing
