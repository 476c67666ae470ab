// The complexity view reads at the end of learning: a logarithmic axis gives the last totals
// their height, and each output's label sits beside the plot, never on a curve or another label.
#include <gtest/gtest.h>

#include <cocotte/learner.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/views.hpp>
#include <optional>

#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

bool overlap(const Rect& a, const Rect& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

class ComplexityViewTest : public ::testing::Test {
  protected:
    void SetUp() override {
        imgui_.emplace();
        auto scene = scenes::find_scene("pusher-table")->create();
        scene->set_parameter("points", 30);
        data_ = scene->generate();
        TraceRecorder recorder(data_);
        learn(data_, LearnOptions{}, &recorder);
        timeline_ = std::make_unique<Timeline>(data_, recorder.take());
        // 300 singletons merged one step at a time down to 6, for three outputs: two equal
        // totals all along, the case where labels would fall on each other.
        for (int step = 0; step <= 294; ++step) {
            const int total = 300 - step;
            history_.totals.push_back({total, total, std::max(3, total / 2)});
        }
        frame_.timeline = timeline_.get();
        frame_.complexity = &history_;
        frame_.record = &record_;
    }
    void TearDown() override { imgui_.reset(); }

    std::optional<test_support::ImGuiFrame> imgui_;
    Dataset data_;
    std::unique_ptr<Timeline> timeline_;
    ComplexityHistory history_;
    DrawRecord record_;
    Frame frame_;
};

TEST_F(ComplexityViewTest, TheLastTotalsTakeAReadableShareOfTheHeight) {
    const PlotMapping m = complexity_view_mapping(frame_, Rect{ImVec2(0, 0), ImVec2(640, 240)});
    ASSERT_TRUE(m.log_y);
    const float six = m.to_screen(294, 6).y;
    const float twelve = m.to_screen(294, 12).y;
    const float three_hundred = m.to_screen(0, 300).y;
    // On a linear axis from 0 to 300, 6 to 12 is 2 % of the height; here each doubling is the
    // same share, about a ninth of the plot.
    EXPECT_GT(six - twelve, 0.1f * m.plot.height());
    EXPECT_GE(three_hundred, m.plot.min.y);
    EXPECT_LE(six, m.plot.max.y);
    EXPECT_LT(three_hundred, twelve);
}

TEST_F(ComplexityViewTest, OneLabelPerOutputBesideThePlotAtEveryStepAndSize) {
    for (const ImVec2 size : {ImVec2(640, 240), ImVec2(420, 160), ImVec2(900, 120)}) {
        for (std::size_t step : {std::size_t{0}, timeline_->steps()}) {
            timeline_->seek(step);
            record_.clear();
            const Rect rect{ImVec2(10, 10), ImVec2(10 + size.x, 10 + size.y)};
            draw_complexity_view(ImGui::GetBackgroundDrawList(), frame_, rect);
            std::vector<Rect> labels;
            std::optional<Rect> plot;
            for (const DrawnBox& box : record_.boxes) {
                if (box.name == "complexity.value") labels.push_back(box.rect);
                if (box.name == "complexity.plot") plot = box.rect;
            }
            const std::string where = std::to_string(static_cast<int>(size.x)) + "x" +
                                      std::to_string(static_cast<int>(size.y)) + " step " +
                                      std::to_string(step);
            ASSERT_TRUE(plot.has_value()) << where;
            ASSERT_EQ(labels.size(), 3u) << where;
            for (std::size_t a = 0; a < labels.size(); ++a) {
                EXPECT_FALSE(overlap(labels[a], *plot)) << where << " label " << a;
                EXPECT_GE(labels[a].min.y, rect.min.y) << where;
                EXPECT_LE(labels[a].max.y, rect.max.y) << where;
                EXPECT_LE(labels[a].max.x, rect.max.x) << where;
                for (std::size_t b = a + 1; b < labels.size(); ++b)
                    EXPECT_FALSE(overlap(labels[a], labels[b])) << where << " " << a << "/" << b;
            }
            EXPECT_TRUE(record_.shortened.empty()) << where;
        }
    }
}

}  // namespace
}  // namespace cocotte::views

namespace cocotte::views {
namespace {

// Issue 15: learning in batches, the rows of later batches wait alone but are not data yet; the
// total complexity counts only the rows added: none before the first batch, and at every step
// the sum of the complexities of the sets of added rows.
TEST(ComplexityHistory, ABatchedRunCountsOnlyTheRowsAdded) {
    auto scene = scenes::find_scene("pusher-table")->create();
    scene->set_parameter("points", 24);
    const Dataset data = scene->generate();
    LearnOptions options;
    options.batches.count = 3;
    options.trees = 5;
    TraceRecorder recorder(data);
    learn(data, options, &recorder);
    Timeline timeline(data, recorder.take());
    const ComplexityHistory history = compute_complexity_history(timeline, 0);
    ASSERT_EQ(history.totals.size(), timeline.steps() + 1);
    const std::size_t outputs = data.groups[0].outputs.size();
    EXPECT_EQ(history.totals[0], std::vector<int>(outputs, 0));
    bool waiting_rows_seen = false;
    for (std::size_t step = 0; step <= timeline.steps(); ++step) {
        const TimelineGroupState& state = timeline.seek(step).groups[0];
        waiting_rows_seen |= state.rows_to_come(data.size()) > 0 && state.rows > 0;
        std::vector<int> added(outputs, 0);
        for (const auto& [id, set] : state.sets) {
            if (!state.added(set.points.front())) continue;
            for (std::size_t d = 0; d < outputs; ++d) added[d] += (*set.models)[d].complexity;
        }
        ASSERT_EQ(history.totals[step], added) << "step " << step;
    }
    EXPECT_TRUE(waiting_rows_seen);
    // Drawn at the start, where no row is in yet: a label per output, no curve below the axis.
    test_support::ImGuiFrame imgui;
    DrawRecord record;
    Frame frame;
    frame.timeline = &timeline;
    frame.complexity = &history;
    frame.data = &data;
    frame.record = &record;
    timeline.seek(0);
    draw_complexity_view(ImGui::GetBackgroundDrawList(), frame,
                         Rect{ImVec2(10, 10), ImVec2(650, 250)});
    std::size_t labels = 0;
    for (const DrawnBox& box : record.boxes) labels += box.name == "complexity.value";
    EXPECT_EQ(labels, outputs);
}

}  // namespace
}  // namespace cocotte::views
