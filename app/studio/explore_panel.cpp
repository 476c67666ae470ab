// Explore mode's widgets: the section of the side panel and the window over the views, which
// draws the latest snapshot the worker published and never waits for it.
#include "explore_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cocotte/views/theme.hpp>
#include <cstdio>
#include <string>

namespace cocotte::studio {
namespace {

void tooltip(const char* text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// Text of the current ImGui font at `scale` times its size.
void text_at(ImDrawList* draw, ImVec2 at, ImU32 colour, float scale, const std::string& text) {
    draw->AddText(ImGui::GetFont(), ImGui::GetFontSize() * scale, at, colour, text.c_str());
}

ImVec2 text_extent(float scale, const std::string& text) {
    return ImGui::GetFont()->CalcTextSizeA(ImGui::GetFontSize() * scale, 1e9f, 0.0f, text.c_str());
}

// A tick value as short as it reads: 0.25, 1.5, 12.
std::string tick_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

// The chosen experiments' marker: a red disc with a white edge reads on every domain colour.
void chosen_marker(ImDrawList* draw, ImVec2 at, float radius) {
    draw->AddCircleFilled(at, radius + 1.5f, IM_COL32(255, 255, 255, 255), 16);
    draw->AddCircleFilled(at, radius, views::theme().refused, 16);
}

// Candidates are many (40 per choice): a small square without anti-aliasing is 4 vertices,
// where a ring is about 40 that software GL would spend the frame on.
void candidate_marker(ImDrawList* draw, ImVec2 at, float radius) {
    const ImDrawListFlags flags = draw->Flags;
    draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    const float half = std::round(radius * 0.5f);
    const ImVec2 centre(std::round(at.x), std::round(at.y));
    draw->AddRectFilled(ImVec2(centre.x - half, centre.y - half),
                        ImVec2(centre.x + half, centre.y + half),
                        views::with_alpha(views::theme().text_dim, 0.45f));
    draw->Flags = flags;
}

void earlier_marker(ImDrawList* draw, ImVec2 at, float radius) {
    draw->AddCircleFilled(at, radius, views::with_alpha(views::theme().axis, 0.7f), 8);
}

}  // namespace

std::string explore_progress_text(const ExploreJob& job, const ExploreSnapshot* snapshot) {
    const run::ExploreSettings& settings = job.request().choices.settings;
    const std::size_t per_strategy = run::explore_round_count(settings);
    char text[256];
    if (snapshot == nullptr) {
        std::snprintf(text, sizeof text, "%s: round 0 / %zu, 0 of %zu experiments, %.1f s",
                      job.finished() ? job.phase().c_str() : "learning the random start",
                      per_strategy, settings.budget, job.seconds());
        return text;
    }
    const run::ExploreProgress& progress = snapshot->strategies.back();
    const std::size_t round = progress.rounds.back().round;
    std::string state;
    if (job.finished()) {
        state = job.phase();
    } else if (job.paused()) {
        state = "paused";
    } else if (progress.data.size() < settings.budget) {
        state = "learning round " + std::to_string(round + 1);
    } else {
        state = "starting the next strategy";
    }
    std::snprintf(text, sizeof text,
                  "%s round %zu / %zu, %zu of %zu experiments \xC2\xB7 %s, %.1f s",
                  run::to_string(progress.strategy).c_str(), round, per_strategy - 1,
                  progress.data.size(), settings.budget, state.c_str(), job.seconds());
    return text;
}

void explore_section(ExploreMode& explore, Session& session) {
    if (explore.section_open) {
        ImGui::SetNextItemOpen(true);
        explore.section_open = false;
    }
    if (!ImGui::CollapsingHeader("Explore: choose the experiments")) return;
    ImGui::PushID("explore");
    ExploreChoices& c = explore.choices;
    run::ExploreSettings& s = c.settings;
    ImGui::TextWrapped(
        "Runs new experiments in the scene: a random start, then rounds that choose where the "
        "skills are least certain (frontier) or at random, learning again after each.");
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
    const std::size_t one = 1;
    ImGui::InputScalar("budget", ImGuiDataType_U64, &s.budget, &one);
    s.budget = std::clamp<std::size_t>(s.budget, 1, 1'000'000);
    tooltip("experiments in all (--budget)");
    ImGui::InputScalar("start", ImGuiDataType_U64, &s.start, &one);
    s.start = std::clamp<std::size_t>(s.start, 1, s.budget);
    tooltip("random experiments learned first, round 0 (--start)");
    ImGui::InputScalar("batch", ImGuiDataType_U64, &s.batch, &one);
    s.batch = std::clamp<std::size_t>(s.batch, 1, 1'000'000);
    tooltip("experiments chosen per round after the start (--batch)");
    if (ImGui::BeginCombo("strategy", c.strategy.c_str())) {
        for (const std::string& name : explore_strategy_choices()) {
            if (ImGui::Selectable(name.c_str(), name == c.strategy)) c.strategy = name;
        }
        ImGui::EndCombo();
    }
    tooltip(
        "frontier: where the skills are least certain; random: the baseline; both: one after "
        "the other, on one curve plot");
    ImGui::InputScalar("explore seed", ImGuiDataType_U64, &s.seed, &one);
    tooltip(
        "seed of the experiments chosen and their noise (cocotte explore --seed); the forest's "
        "is the forest seed of \"Parameters and learning\" (--forest-seed)");
    ImGui::InputScalar("test points", ImGuiDataType_U64, &c.test_points, &one);
    c.test_points = std::clamp<std::size_t>(c.test_points, 1, 1'000'000);
    tooltip("the fixed test set every round is scored on (--test-points)");
    ImGui::InputScalar("test seed", ImGuiDataType_U64, &c.test_seed, &one);
    tooltip("scene seed of the test set (--test-seed)");
    ImGui::PopItemWidth();
    ExploreJob* job = explore.job();
    const bool running = job != nullptr && !job->finished();
    if (running) {
        const std::shared_ptr<const ExploreSnapshot> snapshot = explore.shown();
        const float fraction =
            static_cast<float>(job->experiments_done()) /
            static_cast<float>(std::max<std::size_t>(1, job->experiments_total()));
        char overlay[64];
        std::snprintf(overlay, sizeof overlay, "%zu / %zu rounds", job->rounds_done(),
                      job->rounds_total());
        ImGui::ProgressBar(fraction, ImVec2(-1.0f, 0.0f), overlay);
        ImGui::TextWrapped("%s", explore_progress_text(*job, snapshot.get()).c_str());
        const bool pausing = job->pause_requested();
        if (ImGui::Button(pausing ? (job->paused() ? "Resume" : "Resume (pausing...)")
                                  : "Pause after this round",
                          ImVec2(-1.0f, 0.0f)))
            job->set_paused(!pausing);
        if (ImGui::Button(job->cancelling() ? "Cancelling..." : "Cancel, keep the rounds done",
                          ImVec2(-1.0f, 0.0f)))
            explore.cancel();
    } else {
        if (ImGui::Button(("Explore " + session.source_name()).c_str(), ImVec2(-1.0f, 0.0f)))
            explore.start(session);
        if (job)
            ImGui::TextWrapped("%s", explore_progress_text(*job, explore.shown().get()).c_str());
    }
    if (job && ImGui::Button(explore.visible ? "Hide the exploration" : "Show the exploration",
                             ImVec2(-1.0f, 0.0f)))
        explore.visible = !explore.visible;
    const std::string& error =
        job && job->finished() && !job->error().empty() ? job->error() : explore.error;
    if (!error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.08f, 0.08f, 1.0f));
        ImGui::TextWrapped("%s", error.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::PopID();
}

void draw_explore_inputs(ImDrawList* draw, const ExploreSnapshot& snapshot, std::size_t strategy,
                         views::Rect rect) {
    const views::Theme& t = views::theme();
    draw->AddRectFilled(rect.min, rect.max, t.panel);
    draw->AddRect(rect.min, rect.max, t.panel_border);
    const run::ExploreProgress& progress = snapshot.strategies.at(strategy);
    const ExploreSnapshot::Plane& plane = snapshot.planes.at(strategy);
    const run::ExploreRound& round = progress.rounds.back();
    const float pad = t.padding;
    const float line = ImGui::GetFontSize();

    // Title, and the legend under it.
    std::size_t chosen_count = 0;
    for (const std::size_t r : progress.round_of) chosen_count += r == round.round ? 1 : 0;
    char title[160];
    if (round.round == 0) {
        std::snprintf(title, sizeof title, "%s, round 0: %zu random experiments to start",
                      run::to_string(progress.strategy).c_str(), chosen_count);
    } else {
        std::snprintf(title, sizeof title, "%s, round %zu: %zu chosen of %zu candidates",
                      run::to_string(progress.strategy).c_str(), round.round, chosen_count,
                      static_cast<std::size_t>(round.candidates.rows()));
    }
    float y = rect.min.y + pad;
    text_at(draw, ImVec2(rect.min.x + pad, y), t.text, t.title_scale, title);
    y += line * t.title_scale + pad * 0.5f;
    float x = rect.min.x + pad;
    const auto entry = [&](auto marker, const std::string& name) {
        const float width = line * 1.2f + text_extent(t.label_scale, name).x + line;
        if (x + width > rect.max.x - pad && x > rect.min.x + pad) {
            x = rect.min.x + pad;
            y += line * 1.3f;
        }
        marker(ImVec2(x + line * 0.5f, y + line * 0.5f));
        text_at(draw, ImVec2(x + line * 1.2f, y), t.text, t.label_scale, name);
        x += width;
    };
    const float r = t.point_radius;
    entry([&](ImVec2 at) { chosen_marker(draw, at, r); },
          round.round == 0 ? "round 0's experiments"
                           : "chosen in round " + std::to_string(round.round));
    if (round.candidates.rows() > 0)
        entry([&](ImVec2 at) { candidate_marker(draw, at, r * 0.8f); }, "its candidates");
    if (round.round > 0)
        entry([&](ImVec2 at) { earlier_marker(draw, at, r * 0.6f); }, "earlier experiments");
    for (std::size_t k = 0; k < plane.skills.size(); ++k) {
        entry(
            [&](ImVec2 at) {
                draw->AddRectFilled(ImVec2(at.x - line * 0.45f, at.y - line * 0.45f),
                                    ImVec2(at.x + line * 0.45f, at.y + line * 0.45f),
                                    views::palette_colour(static_cast<int>(k), 0.45f));
            },
            "domain of skill " + std::to_string(plane.skills[k]));
    }
    y += line * 1.5f;

    // The plot: x and y are the two inputs, each over its whole range.
    const std::size_t ix = snapshot.input_x;
    const std::size_t iy = snapshot.input_y;
    const std::string x_name = snapshot.input_names.at(ix);
    const std::string y_name = snapshot.input_names.at(iy);
    const float tick_h = line * t.tick_scale;
    // Room above the plot for the y axis' name, clear of the legend.
    const views::Rect plot{
        ImVec2(rect.min.x + pad + tick_h * 5.0f + line * 1.4f, y + pad + line * 0.75f),
        ImVec2(rect.max.x - pad * 2.0f, rect.max.y - pad * 2.0f - tick_h - line * 2.4f)};
    if (plot.width() < 40 || plot.height() < 40) return;
    const scenes::InputRange& rx = snapshot.ranges.at(ix);
    const scenes::InputRange& ry = snapshot.ranges.at(iy);
    const auto to_screen = [&](double vx, double vy) {
        const double fx = (vx - rx.min) / (rx.max - rx.min);
        const double fy = (vy - ry.min) / (ry.max - ry.min);
        return ImVec2(plot.min.x + static_cast<float>(fx) * plot.width(),
                      plot.max.y - static_cast<float>(fy) * plot.height());
    };
    draw->PushClipRect(plot.min, plot.max, true);
    if (plane.domains) {
        // One rectangle per run of equal cells along a row: a few hundred where a cell each
        // would be 9 216, which software GL would spend the frame on.
        const views::DomainMap& d = *plane.domains;
        const double cw = (d.x_max - d.x_min) / d.columns;
        const double ch = (d.y_max - d.y_min) / d.rows;
        for (int row = 0; row < d.rows; ++row) {
            for (int col = 0; col < d.columns;) {
                const SetId id = d.cells[static_cast<std::size_t>(row * d.columns + col)];
                int end = col + 1;
                while (end < d.columns &&
                       d.cells[static_cast<std::size_t>(row * d.columns + end)] == id)
                    ++end;
                const auto at = std::find(plane.skills.begin(), plane.skills.end(), id);
                if (at != plane.skills.end()) {
                    const ImVec2 a = to_screen(d.x_min + col * cw, d.y_min + (row + 1) * ch);
                    const ImVec2 b = to_screen(d.x_min + end * cw, d.y_min + row * ch);
                    // Rounded edges: neighbours meet without a gap or an overlap, which the
                    // translucent fill would show as a darker line.
                    draw->AddRectFilled(
                        ImVec2(std::round(a.x), std::round(a.y)),
                        ImVec2(std::round(b.x), std::round(b.y)),
                        views::palette_colour(static_cast<int>(at - plane.skills.begin()), 0.3f));
                }
                col = end;
            }
        }
    }
    const Eigen::MatrixXd& inputs = progress.data.inputs;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        if (progress.round_of[static_cast<std::size_t>(i)] == round.round) continue;
        earlier_marker(draw,
                       to_screen(inputs(i, static_cast<Eigen::Index>(ix)),
                                 inputs(i, static_cast<Eigen::Index>(iy))),
                       r * 0.6f);
    }
    for (Eigen::Index i = 0; i < round.candidates.rows(); ++i) {
        candidate_marker(draw,
                         to_screen(round.candidates(i, static_cast<Eigen::Index>(ix)),
                                   round.candidates(i, static_cast<Eigen::Index>(iy))),
                         r * 0.8f);
    }
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        if (progress.round_of[static_cast<std::size_t>(i)] != round.round) continue;
        chosen_marker(draw,
                      to_screen(inputs(i, static_cast<Eigen::Index>(ix)),
                                inputs(i, static_cast<Eigen::Index>(iy))),
                      r);
    }
    draw->PopClipRect();

    // Axes: the frame, ticks at the ends and the middle, the inputs' names.
    draw->AddRect(plot.min, plot.max, t.axis);
    for (int k = 0; k <= 4; ++k) {
        const double f = k / 4.0;
        const std::string tx = tick_text(rx.min + f * (rx.max - rx.min));
        const ImVec2 px = to_screen(rx.min + f * (rx.max - rx.min), ry.min);
        draw->AddLine(px, ImVec2(px.x, px.y + 4.0f), t.axis);
        text_at(draw, ImVec2(px.x - text_extent(t.tick_scale, tx).x * 0.5f, px.y + 5.0f),
                t.text_dim, t.tick_scale, tx);
        const std::string ty = tick_text(ry.min + f * (ry.max - ry.min));
        const ImVec2 py = to_screen(rx.min, ry.min + f * (ry.max - ry.min));
        draw->AddLine(py, ImVec2(py.x - 4.0f, py.y), t.axis);
        text_at(draw, ImVec2(py.x - 6.0f - text_extent(t.tick_scale, ty).x, py.y - tick_h * 0.5f),
                t.text_dim, t.tick_scale, ty);
    }
    const float below = plot.max.y + 6.0f + tick_h + 2.0f;
    text_at(draw,
            ImVec2((plot.min.x + plot.max.x - text_extent(t.label_scale, x_name).x) * 0.5f, below),
            t.text, t.label_scale, x_name);
    // The y axis' name above its top tick: ImGui draws no rotated text.
    text_at(draw, ImVec2(rect.min.x + pad, plot.min.y - line * 1.25f), t.text, t.label_scale,
            y_name);
    // What the domains are a slice at, when the scene has more inputs than the plot.
    if (plane.domains && snapshot.input_names.size() > 2) {
        std::string slice = "domains with ";
        bool first = true;
        for (std::size_t j = 0; j < snapshot.input_names.size(); ++j) {
            if (j == ix || j == iy) continue;
            std::vector<double> values(
                progress.data.inputs.col(static_cast<Eigen::Index>(j)).begin(),
                progress.data.inputs.col(static_cast<Eigen::Index>(j)).end());
            std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
            slice += (first ? "" : ", ") + snapshot.input_names[j] + " at its median " +
                     tick_text(values[values.size() / 2]);
            first = false;
        }
        text_at(draw, ImVec2(plot.min.x, below + line * 1.2f), t.text_dim, t.tick_scale, slice);
    }
}

void draw_explore_window(ExploreMode& explore, views::Rect area) {
    explore.drawn_inputs.reset();
    explore.drawn_curves.reset();
    ExploreJob* job = explore.job();
    if (!explore.visible || job == nullptr || area.width() < 64 || area.height() < 64) return;
    ImGui::SetNextWindowPos(area.min);
    ImGui::SetNextWindowSize(ImVec2(area.width(), area.height()));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoScrollbar;
    const std::string title =
        "Explore: " + job->request().scene + " (" + job->request().choices.strategy + ")###explore";
    if (ImGui::Begin(title.c_str(), &explore.visible, flags)) {
        const std::shared_ptr<const ExploreSnapshot> snapshot = explore.shown();
        const float fraction =
            static_cast<float>(job->experiments_done()) /
            static_cast<float>(std::max<std::size_t>(1, job->experiments_total()));
        ImGui::ProgressBar(fraction, ImVec2(ImGui::GetContentRegionAvail().x * 0.45f, 0.0f),
                           explore_progress_text(*job, snapshot.get()).c_str());
        if (!job->finished()) {
            ImGui::SameLine();
            const bool pausing = job->pause_requested();
            if (ImGui::SmallButton(pausing ? "Resume" : "Pause")) job->set_paused(!pausing);
            ImGui::SameLine();
            if (ImGui::SmallButton(job->cancelling() ? "Cancelling..." : "Cancel"))
                explore.cancel();
        }
        if (snapshot && snapshot->input_names.size() >= 2) {
            const auto axis = [&](const char* label, std::size_t shown,
                                  std::optional<std::size_t>& choice) {
                ImGui::SameLine();
                ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
                if (ImGui::BeginCombo(label, snapshot->input_names[shown].c_str())) {
                    for (std::size_t j = 0; j < snapshot->input_names.size(); ++j) {
                        if (ImGui::Selectable(snapshot->input_names[j].c_str(), j == shown))
                            choice = j;
                    }
                    ImGui::EndCombo();
                }
            };
            axis("x", snapshot->input_x, explore.input_x);
            axis("y", snapshot->input_y, explore.input_y);
            if (snapshot->strategies.size() > 1) {
                ImGui::SameLine();
                ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
                const std::size_t last = snapshot->strategies.size() - 1;
                const std::size_t shown = std::min(explore.shown_strategy, last);
                if (ImGui::BeginCombo(
                        "shown", run::to_string(snapshot->strategies[shown].strategy).c_str())) {
                    for (std::size_t k = 0; k <= last; ++k) {
                        const std::string name = run::to_string(snapshot->strategies[k].strategy);
                        if (ImGui::Selectable(name.c_str(), k == shown))
                            explore.shown_strategy = k == last ? static_cast<std::size_t>(-1) : k;
                    }
                    ImGui::EndCombo();
                }
            }
        }
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        const ImVec2 size = ImGui::GetContentRegionAvail();
        if (!snapshot || size.x < 64 || size.y < 64) {
            ImGui::TextDisabled(
                "The first round appears once its %zu random experiments are "
                "learned.",
                job->request().choices.settings.start);
        } else {
            ImDrawList* draw = ImGui::GetWindowDrawList();
            const float gap = views::theme().padding;
            const float split = std::floor(size.x * 0.52f);
            const views::Rect inputs{origin,
                                     ImVec2(origin.x + split - gap * 0.5f, origin.y + size.y)};
            const views::Rect curves{ImVec2(origin.x + split + gap * 0.5f, origin.y),
                                     ImVec2(origin.x + size.x, origin.y + size.y)};
            const std::size_t strategy =
                std::min(explore.shown_strategy, snapshot->strategies.size() - 1);
            draw_explore_inputs(draw, *snapshot, strategy, inputs);
            views::draw_learning_curves(draw, snapshot->curves, curves);
            explore.drawn_inputs = inputs;
            explore.drawn_curves = curves;
            ImGui::Dummy(size);
        }
    }
    ImGui::End();
}

}  // namespace cocotte::studio
