// ImGui widgets of the Analysis panel; every action goes through Analysis or Session.
#include "analysis_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cocotte/run/sweep.hpp>
#include <cstdio>
#include <string>

namespace cocotte::studio {
namespace {

void tooltip(const char* text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// "12 / 30 runs, 4.1 s, about 6 s left", or how it ended.
std::string progress_text(const AnalysisJob& job) {
    char text[160];
    const std::optional<double> left = job.seconds_left();
    if (!job.finished() && left) {
        std::snprintf(text, sizeof text, "%zu / %zu runs, %.1f s, about %.0f s left", job.done(),
                      job.total(), job.seconds(), *left);
    } else {
        std::snprintf(text, sizeof text, "%s: %zu / %zu runs, %.1f s", job.phase().c_str(),
                      job.done(), job.total(), job.seconds());
    }
    return text;
}

void test_source(AnalysisSettings& settings, const Session& session) {
    if (session.imported()) {
        ImGui::TextDisabled("test data: a held-out file");
        ImGui::InputText("test CSV", &settings.test_csv);
        ImGui::InputText("test structure", &settings.test_structure);
        return;
    }
    // A scene's test data: the same scene and parameters with another scene seed.
    std::uint64_t scene_seed = 0;
    int scene_points = 0;
    for (const auto& p : session.scene().parameters()) {
        if (p.name == "seed") scene_seed = static_cast<std::uint64_t>(p.value);
        if (p.name == "points") scene_points = static_cast<int>(p.value);
    }
    std::uint64_t seed = settings.test_scene_seed.value_or(scene_seed + 1);
    const std::uint64_t step = 1;
    if (ImGui::InputScalar("test scene seed", ImGuiDataType_U64, &seed, &step))
        settings.test_scene_seed = seed;
    tooltip("the test data: this scene generated again with this seed (default: its seed + 1)");
    int points = settings.test_points.value_or(scene_points);
    if (ImGui::InputInt("test points", &points)) settings.test_points = std::max(1, points);
    tooltip("how many test experiments (default: as many as the training points)");
}

}  // namespace

void analysis_section(Analysis& analysis, Session& session) {
    if (analysis.section_open) {
        ImGui::SetNextItemOpen(true);
        analysis.section_open = false;
    }
    if (!ImGui::CollapsingHeader("Analysis: learning curves")) return;
    AnalysisSettings& s = analysis.settings;
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
    ImGui::InputTextWithHint("points", "1/4, 1/2, 3/4 of the data", &s.points);
    tooltip("the subset sizes n, comma separated (e.g. 10,20,30)");
    if (ImGui::InputInt("repeats", &s.repeats)) s.repeats = std::clamp(s.repeats, 1, 1000);
    tooltip("random subsets per variant and n");
    const std::uint64_t step = 1;
    ImGui::InputScalar("subset seed", ImGuiDataType_U64, &s.seed, &step);
    tooltip("run (n, repeat) draws its subset from this seed, as cocotte sweep --seed");
    test_source(s, session);
    ImGui::PopItemWidth();
    ImGui::TextDisabled("more variants: NAME=OPTIONS");
    tooltip(
        "swept beside default (the learner's defaults): one NAME=LEARN OPTIONS a line, as "
        "cocotte sweep --variant, e.g. euclidean=--metric euclidean");
    ImGui::InputTextMultiline("##variants", &s.variants,
                              ImVec2(-1.0f, ImGui::GetTextLineHeight() * 3.5f));
    for (const std::string& name : run::baseline_names()) {
        const auto place = std::find(s.baselines.begin(), s.baselines.end(), name);
        bool on = place != s.baselines.end();
        if (ImGui::Checkbox(name.c_str(), &on)) {
            if (on) {
                s.baselines.push_back(name);  // after those already chosen
            } else {
                s.baselines.erase(place);
            }
        }
    }
    const AnalysisJob* job = analysis.job();
    if (analysis.running()) {
        const float fraction =
            job->total() == 0 ? 0.0f
                              : static_cast<float>(job->done()) / static_cast<float>(job->total());
        ImGui::ProgressBar(fraction, ImVec2(-1.0f, 0.0f), progress_text(*job).c_str());
        if (ImGui::Button(job->cancelling() ? "Cancelling..." : "Cancel", ImVec2(-1.0f, 0.0f)))
            analysis.cancel();
    } else {
        if (ImGui::Button("Run the sweep", ImVec2(-1.0f, 0.0f))) analysis.start(session);
        if (job) ImGui::TextDisabled("%s", progress_text(*job).c_str());
    }
    if (job && ImGui::Button(analysis.curves_visible ? "Hide the curves" : "Show the curves",
                             ImVec2(-1.0f, 0.0f)))
        analysis.curves_visible = !analysis.curves_visible;
    if (const auto& opened = analysis.opened()) {
        ImGui::TextWrapped("In the timeline: %s, n %zu, repeat %zu", opened->variant.c_str(),
                           opened->n, opened->repeat);
    }
    const std::string& error =
        job && job->finished() && !job->error().empty() ? job->error() : analysis.error;
    if (!error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.08f, 0.08f, 1.0f));
        ImGui::TextWrapped("%s", error.c_str());
        ImGui::PopStyleColor();
    }
}

void draw_analysis_curves(Analysis& analysis, Session& session, views::Rect area) {
    analysis.drawn_rect.reset();
    const AnalysisJob* job = analysis.job();
    if (!analysis.curves_visible || job == nullptr || area.width() < 64 || area.height() < 64)
        return;
    ImGui::SetNextWindowPos(area.min);
    ImGui::SetNextWindowSize(ImVec2(area.width(), area.height()));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoScrollbar;
    const std::string title = "Analysis: " + job->request().title + "###analysis";
    if (ImGui::Begin(title.c_str(), &analysis.curves_visible, flags)) {
        ImGui::Text("%s   test data: %s", progress_text(*job).c_str(),
                    job->request().test_name.c_str());
        if (analysis.running()) {
            ImGui::SameLine();
            if (ImGui::SmallButton(job->cancelling() ? "Cancelling..." : "Cancel"))
                analysis.cancel();
        }
        ImGui::TextDisabled(
            "Click a point of a COCOTTE variant: its run (the repeat nearest the mean of the "
            "clicked quantity) opens in the timeline.");
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        const ImVec2 size = ImGui::GetContentRegionAvail();
        const views::CurvesData& data = analysis.curves();
        if (data.series.empty() || size.x < 32 || size.y < 32) {
            ImGui::TextDisabled("The curves appear as the runs finish.");
        } else {
            const views::Rect rect{origin, ImVec2(origin.x + size.x, origin.y + size.y)};
            ImGui::InvisibleButton("curves", size);
            views::draw_learning_curves(ImGui::GetWindowDrawList(), data, rect);
            analysis.drawn_rect = rect;
            if (ImGui::IsItemHovered()) {
                const views::CurvesGeometry geometry = views::learning_curves_geometry(data, rect);
                const ImVec2 pointer = ImGui::GetIO().MousePos;
                if (const auto hit = views::curve_point_at(data, geometry, pointer)) {
                    const views::CurveSample& sample =
                        data.series[hit->series].samples[hit->sample];
                    const views::CurveStat& stat = hit->metric == views::CurveMetric::complexity
                                                       ? sample.complexity[hit->output]
                                                       : sample.error_rate[hit->output];
                    const double scale = hit->metric == views::CurveMetric::complexity ? 1 : 100;
                    ImGui::SetTooltip(
                        "%s, n %zu, %s %s: %.3g \xC2\xB1 %.2g%s (%zu runs)",
                        data.series[hit->series].name.c_str(), hit->n,
                        data.outputs[hit->output].c_str(),
                        hit->metric == views::CurveMetric::complexity ? "complexity" : "error rate",
                        stat.mean * scale, stat.sd * scale,
                        hit->metric == views::CurveMetric::complexity ? "" : " %", sample.runs);
                    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) analysis.open(*hit, session);
                }
            }
        }
    }
    ImGui::End();
}

}  // namespace cocotte::studio
