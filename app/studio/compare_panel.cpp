// The "Compare" section: A is the options of "Parameters and learning", B is set here; both are
// learned on worker threads, with progress and cancel, then shown side by side.
#include "compare_panel.hpp"

#include <imgui.h>

#include <cstdio>

#include "panels.hpp"

namespace cocotte::studio {
namespace {

run::OptionSet option_set(std::string name, const LearnOptions& options) {
    return run::OptionSet{std::move(name), run::describe_learn_options(options), options};
}

}  // namespace

void compare_panel(Session& session, StudioSettings& settings) {
    if (!ImGui::CollapsingHeader("Compare")) return;
    ImGui::PushID("compare");
    CompareMode& compare = session.compare();
    if (compare.learning()) {
        for (const auto& job : compare.jobs()) {
            char overlay[96];
            std::snprintf(overlay, sizeof overlay, "%s %.0f%%", job->phase().c_str(),
                          100.0 * job->fraction());
            ImGui::ProgressBar(static_cast<float>(job->fraction()), ImVec2(-1.0f, 0.0f), overlay);
        }
        const bool cancelling = compare.jobs()[0]->cancelling();
        if (ImGui::Button(cancelling ? "Cancelling..." : "Cancel the compare", ImVec2(-1.0f, 0.0f)))
            compare.cancel();
    } else if (compare.showing()) {
        const auto& sets = compare.sets();
        for (const run::OptionSet& set : sets) {
            ImGui::TextWrapped(
                "%s: %s", set.name.c_str(),
                set.options_text.empty() ? "the default options" : set.options_text.c_str());
        }
        ImGui::TextDisabled("%zu compare steps, both runs in step by phase",
                            compare.alignment().compare_steps());
        if (ImGui::Button("Back to the single run", ImVec2(-1.0f, 0.0f))) compare.close();
    }
    if (!compare.learning()) {
        ImGui::TextWrapped("A: the options of \"Parameters and learning\"; B:");
        ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
        learner_options(compare.second_options(), session.points_to_learn());
        ImGui::PopItemWidth();
        if (ImGui::Button("Learn A and B side by side", ImVec2(-1.0f, 0.0f))) {
            session.learn_compare(
                {option_set("A", settings.learner), option_set("B", compare.second_options())});
        }
    }
    ImGui::PopID();
}

}  // namespace cocotte::studio
