// Tens of thousands of points: the data view draws the points a viewer can see, as squares, and
// leaves out only points that lie under another one.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <random>

#include <cocotte/learner.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/views.hpp>

#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

TEST(CrowdedPoints, APointLeftOutSharesItsCellWithOneDrawnOverIt) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> x(10.0f, 310.0f), y(20.0f, 220.0f);
    std::vector<ImVec2> at;
    for (int i = 0; i < 20000; ++i) at.emplace_back(x(random), y(random));
    const Rect plot{ImVec2(10, 20), ImVec2(310, 220)};
    const float cell = 3.0f;
    const std::vector<std::size_t> kept = topmost_in_cells(at, plot, cell);
    ASSERT_FALSE(kept.empty());
    EXPECT_LT(kept.size(), at.size());
    for (std::size_t k = 1; k < kept.size(); ++k) ASSERT_LT(kept[k - 1], kept[k]);
    const auto cell_of = [&](ImVec2 p) {
        return std::make_pair(std::floor((p.x - plot.min.x) / cell),
                              std::floor((p.y - plot.min.y) / cell));
    };
    std::vector<bool> drawn(at.size(), false);
    for (std::size_t i : kept) drawn[i] = true;
    // Each cell's drawn point is the last one there: nothing later shares its cell, and every
    // point left out has a later drawn point in its cell.
    std::map<std::pair<float, float>, std::size_t> last;
    for (std::size_t i = 0; i < at.size(); ++i) last[cell_of(at[i])] = i;
    for (std::size_t i = 0; i < at.size(); ++i) EXPECT_EQ(drawn[i], last.at(cell_of(at[i])) == i);
}

TEST(CrowdedPoints, FortyThousandPointsDrawWithAFewVerticesEach) {
    test_support::ImGuiFrame imgui;
    auto scene = scenes::find_scene("step")->create();
    scene->set_parameter("points", 40000);
    const Dataset data = scene->generate();
    TraceRecorder recorder(data);
    // No step taken: every point alone, the most sets the views ever walk.
    Timeline timeline(data, recorder.take());
    Frame frame;
    frame.data = &data;
    frame.timeline = &timeline;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const int before = draw->VtxBuffer.Size;
    draw_data_view(draw, frame, DataViewSettings{}, Rect{ImVec2(0, 0), ImVec2(1280, 720)});
    const int vertices = draw->VtxBuffer.Size - before;
    // Squares take 4; a disc and its ring about 90 (the picture under kCrowdedPoints points).
    EXPECT_GT(vertices, 1000);
    EXPECT_LT(vertices, 4 * static_cast<int>(data.size()));
}

}  // namespace
}  // namespace cocotte::views
