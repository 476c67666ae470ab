// The skills panel lists skills at the size it has: every skill in full where there is room,
// else a line per skill (the rest on hover) and "and N more", never no skill at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

#include <cocotte/run/learned_run.hpp>
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "../support/datasets.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

class SkillsPanel : public test_support::ImGuiFixture {
  protected:
    void SetUp() override {
        ImGuiFixture::SetUp();
        COCOTTE_SKIP_WITHOUT_ARM_DATA();
        run_.emplace(run::learn_run(run::FileSource{test_support::arm_file("training.csv"),
                                                    test_support::arm_file("structure.txt"),
                                                    std::nullopt,
                                                    {}},
                                    LearnOptions{}, nullptr));
        caches_ = compute_view_caches(*run_, 0, DataViewSettings{});
    }
    Frame frame_at(std::size_t step) {
        FrameMoment moment;
        moment.step = step;
        Frame frame = make_frame(*run_, caches_, "skills", moment);
        frame.record = &record_;
        return frame;
    }
    std::size_t skills() const { return run_->model->groups[0].skills.size(); }
    std::size_t rows() const {
        return static_cast<std::size_t>(
            std::count_if(record_.boxes.begin(), record_.boxes.end(),
                          [](const DrawnBox& box) { return box.name == "skills.row"; }));
    }

    std::optional<run::LearnedRun> run_;
    ViewCaches caches_;
    DrawRecord record_;
};

// The studio's window of 1280x720 with its 300-pixel side panel, captions on: the arm's file
// has nothing to replay, so the skills take the scene's place (before: "4 skills, too many
// lines to list in this panel").
TEST_F(SkillsPanel, ListsTheArmsSkillsAtTheStudiosSize) {
    const Layout layout =
        compute_layout("studio", Rect{ImVec2(300, 0), ImVec2(1280, 720)}, true, false);
    ASSERT_TRUE(layout.skills);
    const Frame frame = frame_at(run_->timeline->steps());
    const SkillsTableLayout table = skills_table_layout(frame, *layout.skills);
    ASSERT_EQ(skills(), 4u);
    EXPECT_EQ(table.form, SkillsTableLayout::Form::one_line);
    EXPECT_EQ(table.shown + table.more, skills());
    EXPECT_GE(table.shown, 1u);
    std::size_t headings = 0;
    for (const SkillsTableLine& line : table.lines) {
        EXPECT_LE(line.y + ImGui::GetFontSize() * theme().label_scale, table.area.max.y)
            << line.text;
        if (!line.skill) continue;
        ++headings;
        // One line per skill: its formula for each of x, y and z; the domain on hover.
        EXPECT_NE(line.text.find("x = "), std::string::npos) << line.text;
        EXPECT_NE(line.text.find("y = "), std::string::npos) << line.text;
        EXPECT_NE(line.text.find("z = "), std::string::npos) << line.text;
        EXPECT_NE(line.hover.find("\nwhere "), std::string::npos) << line.hover;
    }
    EXPECT_EQ(headings, table.shown);
    // As drawn: a row box per skill, each with its whole description under the pointer.
    draw_skills_table(ImGui::GetBackgroundDrawList(), frame, *layout.skills);
    EXPECT_EQ(rows(), table.shown);
    EXPECT_GE(record_.shortened.size(), table.shown);
}

// Shorter panels list fewer skills, a line each, and say how many more there are.
TEST_F(SkillsPanel, SaysHowManyMoreWhereTheyDoNotFit) {
    const Frame frame = frame_at(run_->timeline->steps());
    const float line = ImGui::GetFontSize() * theme().label_scale * 1.35f;
    std::size_t previous = 0;
    for (float height = 120.0f; height <= 200.0f; height += line) {
        const SkillsTableLayout table =
            skills_table_layout(frame, Rect{ImVec2(0, 0), ImVec2(380, height)});
        EXPECT_EQ(table.shown + table.more, skills()) << height;
        EXPECT_GE(table.shown, previous) << height;
        previous = table.shown;
        if (table.more == 0) continue;
        ASSERT_FALSE(table.lines.empty());
        const std::string& last = table.lines.back().text;
        EXPECT_EQ(last, table.shown == 0
                            ? std::to_string(table.more) + " skills, too many to list in this panel"
                            : "and " + std::to_string(table.more) +
                                  (table.more == 1 ? " more skill" : " more skills"))
            << height;
    }
    EXPECT_GE(previous, 2u) << "200 px list some skills";
    // A panel with room for one line below its note: the count, never nothing.
    const SkillsTableLayout tiny = skills_table_layout(frame, Rect{ImVec2(0, 0), ImVec2(380, 110)});
    ASSERT_FALSE(tiny.lines.empty());
    EXPECT_NE(tiny.lines.back().style, SkillsTableLine::Style::note);
}

// The presentation layout's table has a column to itself: every skill whole, as before.
TEST_F(SkillsPanel, ThePresentationLayoutShowsEverySkillInFull) {
    const Layout layout =
        compute_layout("presentation", Rect{ImVec2(0, 0), ImVec2(1280, 720)}, true, false);
    ASSERT_TRUE(layout.skills);
    const SkillsTableLayout table =
        skills_table_layout(frame_at(run_->timeline->steps()), *layout.skills);
    EXPECT_EQ(table.form, SkillsTableLayout::Form::full);
    EXPECT_EQ(table.shown, skills());
    EXPECT_EQ(table.more, 0u);
}

// Before the classifier, the step's sets: many, a line each, and the points still alone.
TEST_F(SkillsPanel, ListsTheStepsSetsMidLearning) {
    const Layout layout =
        compute_layout("studio", Rect{ImVec2(300, 0), ImVec2(1280, 720)}, true, false);
    const SkillsTableLayout table = skills_table_layout(frame_at(200), *layout.skills);
    EXPECT_GE(table.shown, 3u);
    EXPECT_GT(table.more, 0u);
    ASSERT_FALSE(table.lines.empty());
    const std::string& last = table.lines.back().text;
    EXPECT_EQ(last.rfind("and " + std::to_string(table.more) + " more sets, ", 0), 0u) << last;
    EXPECT_NE(last.find("points still alone"), std::string::npos) << last;
}

}  // namespace
}  // namespace cocotte::views
