// The views without GL: hit-testing, timeline scrubbing, layouts, and every view drawing for
// both projections into a plain ImDrawList.
#include <gtest/gtest.h>

#include <cocotte/learner.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/views.hpp>
#include <optional>

#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

class ViewsTest : public ::testing::Test {
  protected:
    void SetUp() override {
        imgui_.emplace();
        // Two inputs, so both projections have something to show.
        auto scene = scenes::find_scene("pusher-table")->create();
        scene->set_parameter("points", 30);
        data_ = scene->generate();
        TraceRecorder recorder(data_);
        model_ = learn(data_, LearnOptions{}, &recorder);
        timeline_ = std::make_unique<Timeline>(data_, recorder.take());
        colours_ = compute_set_colours(timeline_->trace(), 0);
        complexity_ = compute_complexity_history(*timeline_, 0);
        frame_.data = &data_;
        frame_.timeline = timeline_.get();
        frame_.model = &model_;
        frame_.colours = &colours_;
        frame_.complexity = &complexity_;
    }
    void TearDown() override { imgui_.reset(); }

    std::optional<test_support::ImGuiFrame> imgui_;
    Dataset data_;
    Model model_;
    std::unique_ptr<Timeline> timeline_;
    SetColours colours_;
    ComplexityHistory complexity_;
    Frame frame_;
    const Rect window_{ImVec2(0, 0), ImVec2(1280, 720)};
};

TEST_F(ViewsTest, ComplexityHistoryCoversEveryStepAndKeepsTheSeek) {
    timeline_->seek(3);
    const ComplexityHistory history = compute_complexity_history(*timeline_, 0);
    EXPECT_EQ(history.totals.size(), timeline_->steps() + 1);
    EXPECT_EQ(timeline_->state().step, 3u);
    EXPECT_EQ(history.totals.front().front(), static_cast<int>(data_.size()));  // singletons
}

TEST_F(ViewsTest, HitTestFindsThePointDrawnThere) {
    const Layout layout = compute_layout("studio", window_);
    DataViewSettings settings;
    for (PointIndex p : {PointIndex{0}, PointIndex{7}, PointIndex{29}}) {
        const ImVec2 at = point_position(frame_, settings, *layout.data, p);
        const auto hit = hit_test_point(frame_, settings, *layout.data, ImVec2(at.x + 1, at.y));
        ASSERT_TRUE(hit.has_value());
        EXPECT_EQ(point_position(frame_, settings, *layout.data, *hit).x, at.x);
    }
    EXPECT_FALSE(hit_test_point(frame_, settings, *layout.data, ImVec2(2, 2)).has_value());
}

TEST_F(ViewsTest, TimelineClickMapsToSteps) {
    const Layout layout = compute_layout("studio", window_);
    const Rect bar = *layout.timeline;
    EXPECT_EQ(timeline_step_at(frame_, bar, bar.min.x - 50), 0u);
    EXPECT_EQ(timeline_step_at(frame_, bar, bar.max.x + 50), timeline_->steps());
    const std::size_t middle = timeline_step_at(frame_, bar, (bar.min.x + bar.max.x) / 2);
    EXPECT_NEAR(static_cast<double>(middle), timeline_->steps() / 2.0, 1.0);
}

TEST_F(ViewsTest, LayoutsPlaceTheirViewsInsideTheWindow) {
    for (const std::string& name : layout_names()) {
        const Layout l = compute_layout(name, window_);
        ASSERT_TRUE(l.data.has_value()) << name;
        EXPECT_TRUE(l.explanation.has_value()) << name;
        EXPECT_FALSE(compute_layout(name, window_, false).explanation.has_value()) << name;
        EXPECT_GE(l.data->min.x, 0);
        EXPECT_LE(l.data->max.y, 720);
    }
    EXPECT_TRUE(compute_layout("studio", window_).inspector.has_value());
    EXPECT_THROW(compute_layout("poster", window_), std::invalid_argument);
}

bool overlap(const Rect& a, const Rect& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

TEST_F(ViewsTest, PresentationGivesTheSkillsTableItsOwnRoom) {
    for (const ImVec2 size : {ImVec2(1280, 720), ImVec2(1920, 1080)}) {
        const Rect window{ImVec2(0, 0), size};
        for (const bool captions : {true, false}) {
            for (const bool replays : {true, false}) {
                const Layout l = compute_layout("presentation", window, captions, replays);
                ASSERT_TRUE(l.skills.has_value());
                EXPECT_EQ(l.scene.has_value(), replays) << "without a replay the table has it";
                // Room for a few skills: the title, a note and three rows of three lines.
                EXPECT_GE(l.skills->width(), 0.3f * size.x);
                EXPECT_GE(l.skills->height(), replays ? 0.3f * size.y : 0.6f * size.y);
                EXPECT_GE(l.skills->min.x, 0);
                EXPECT_GE(l.skills->min.y, 0);
                EXPECT_LE(l.skills->max.x, size.x);
                EXPECT_LE(l.skills->max.y, size.y);
                std::vector<Rect> others;
                for (const auto& r : {l.header, l.scene, l.data, l.complexity, l.inspector,
                                      l.timeline, l.explanation}) {
                    if (r) others.push_back(*r);
                }
                for (std::size_t i = 0; i < others.size(); ++i) {
                    EXPECT_FALSE(overlap(*l.skills, others[i])) << size.x << " view " << i;
                    for (std::size_t j = i + 1; j < others.size(); ++j)
                        EXPECT_FALSE(overlap(others[i], others[j])) << i << " and " << j;
                }
            }
        }
    }
    // The studio layout keeps its scene while there is one to replay; else the table takes it.
    const Layout replaying = compute_layout("studio", window_, true, true);
    const Layout formula = compute_layout("studio", window_, true, false);
    EXPECT_FALSE(replaying.skills.has_value());
    ASSERT_TRUE(formula.skills.has_value());
    EXPECT_FALSE(formula.scene.has_value());
    EXPECT_EQ(formula.skills->min.x, replaying.scene->min.x);
    EXPECT_EQ(formula.skills->max.y, replaying.scene->max.y);
}

TEST_F(ViewsTest, SkillsTableDrawsAtEveryStageAndInPlaceOfTheScene) {
    const run::SkillNames names = {{model_.groups[0].skills.front().id, "pushed"}};
    frame_.skill_names = &names;
    for (const bool replays : {true, false}) {
        frame_.can_replay = replays;
        for (std::size_t step : {std::size_t{0}, timeline_->steps() / 2, timeline_->steps()}) {
            timeline_->seek(step);
            ImDrawList* draw = ImGui::GetBackgroundDrawList();
            int before = draw->VtxBuffer.Size;
            draw_skills_table(draw, frame_, Rect{ImVec2(0, 0), ImVec2(420, 300)});
            EXPECT_GT(draw->VtxBuffer.Size, before) << step;
            before = draw->VtxBuffer.Size;
            draw_layout(draw, frame_, ViewSettings{}, "presentation", window_);
            EXPECT_GT(draw->VtxBuffer.Size, before);
        }
    }
    // Too small for a single row: the panel and its note, no crash.
    draw_skills_table(ImGui::GetBackgroundDrawList(), frame_, Rect{ImVec2(0, 0), ImVec2(80, 30)});
}

TEST_F(ViewsTest, TheSkillsNoteSaysWhoDecidesBetweenTheDomains) {
    // The default model predicts with the neighbour rule (K 5, M 0.5), --paper's with the forest.
    ASSERT_TRUE(model_.groups[0].neighbour_rule);
    EXPECT_EQ(skills_domain_note(model_.groups[0]),
              "where: each domain from its points; between them the forest decides, unless its "
              "vote margin is at most 0.5 or its skill explains none of the 5 nearest training "
              "points: then the skill explaining most of them");
    // Where the whole sentence would take a third line, the panel names the rule only.
    EXPECT_EQ(skills_domain_note(model_.groups[0], true),
              "where: each domain from its points; between them the forest decides, or else the "
              "5 nearest training points");
    const Model paper = learn(data_, paper_options());
    EXPECT_EQ(skills_domain_note(paper.groups[0]),
              "where: each domain from its points; between them the forest decides");
    EXPECT_EQ(skills_domain_note(paper.groups[0], true), skills_domain_note(paper.groups[0]));
    // The longer note takes more lines of the table, and still draws at a table's width.
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    timeline_->seek(timeline_->steps());
    const int before = draw->VtxBuffer.Size;
    draw_skills_table(draw, frame_, Rect{ImVec2(0, 0), ImVec2(420, 300)});
    EXPECT_GT(draw->VtxBuffer.Size, before);
}

TEST_F(ViewsTest, EveryViewDrawsForBothProjections) {
    for (Projection projection : {Projection::result_vs_input, Projection::two_inputs}) {
        ViewSettings settings;
        settings.data.projection = projection;
        const DomainMap domains = compute_domain_map(data_, model_, 0, settings.data, 32);
        EXPECT_EQ(domains.cells.size(), static_cast<std::size_t>(domains.columns * domains.rows));
        frame_.domains = &domains;
        frame_.hovered = 3;
        frame_.selected = 4;
        for (std::size_t step : {std::size_t{0}, std::size_t{5}, timeline_->steps()}) {
            timeline_->seek(step);
            ImDrawList* draw = ImGui::GetBackgroundDrawList();
            const int before = draw->VtxBuffer.Size;
            draw_layout(draw, frame_, settings, "studio", window_);
            EXPECT_GT(draw->VtxBuffer.Size, before);
        }
    }
}

}  // namespace
}  // namespace cocotte::views
