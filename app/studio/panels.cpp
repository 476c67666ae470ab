// ImGui widgets of the side panel; every action goes through Session or the settings.
#include "panels.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <array>
#include <cocotte/neighbour_rule.hpp>
#include <cocotte/run/options.hpp>
#include <cocotte/views/views.hpp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "analysis_panel.hpp"
#include "compare_panel.hpp"
#include "explore_panel.hpp"
#include "keys.hpp"

namespace cocotte::studio {
namespace {

constexpr std::array<float, 6> kScales = {0.75f, 1.0f, 1.25f, 1.5f, 2.0f, 2.5f};

void messages(Session& session) {
    const auto show = [](std::string& text, ImVec4 colour, const char* id) {
        if (text.empty()) return;
        ImGui::PushStyleColor(ImGuiCol_Text, colour);
        ImGui::TextWrapped("%s", text.c_str());
        ImGui::PopStyleColor();
        ImGui::PushID(id);
        if (ImGui::SmallButton("Dismiss")) text.clear();
        ImGui::PopID();
        ImGui::Separator();
    };
    show(session.error, ImVec4(0.75f, 0.08f, 0.08f, 1.0f), "error");
    show(session.notice, ImVec4(0.55f, 0.35f, 0.0f, 1.0f), "notice");
}

void scene_picker(Session& session) {
    if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const auto& registry = scenes::scene_registry();
    std::string category;
    bool open = false;
    for (const auto& entry : registry) {
        if (entry.category != category) {
            if (open) ImGui::TreePop();
            category = entry.category;
            open = ImGui::TreeNodeEx(category.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
        }
        if (!open) continue;
        const bool current = !session.imported() && session.source_name() == entry.name;
        if (ImGui::Selectable(entry.name.c_str(), current) && !current) {
            if (session.open_scene(entry.name)) session.learn();
        }
        if (ImGui::IsItemHovered() && !entry.description.empty()) {
            ImGui::SetTooltip("%s", entry.description.c_str());
        }
    }
    if (open) ImGui::TreePop();
}

void parameter_widget(Session& session, const scenes::Parameter& p) {
    // The scene's seed is named apart from the forest's, as on the command line.
    const char* label = p.name == "seed" ? "scene seed" : p.name.c_str();
    if (p.name == "seed") {
        auto seed = static_cast<std::uint64_t>(p.value);
        const std::uint64_t step = 1;
        if (ImGui::InputScalar(label, ImGuiDataType_U64, &seed, &step)) {
            session.set_parameter(p.name, static_cast<double>(seed));
        }
    } else if (p.integer) {
        int value = static_cast<int>(p.value);
        const int lo = static_cast<int>(p.min);
        const int hi = static_cast<int>(std::min(p.max, 1e6));
        const ImGuiSliderFlags flags =
            (hi - lo > 1000 ? ImGuiSliderFlags_Logarithmic : 0) | ImGuiSliderFlags_AlwaysClamp;
        if (ImGui::SliderInt(label, &value, lo, hi, "%d", flags)) {
            session.set_parameter(p.name, value);
        }
    } else {
        double value = p.value;
        if (ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &p.min, &p.max, "%.3f",
                                ImGuiSliderFlags_AlwaysClamp)) {
            session.set_parameter(p.name, value);
        }
    }
    if (ImGui::IsItemHovered() && !p.help.empty()) ImGui::SetTooltip("%s", p.help.c_str());
}

// Also over a greyed-out control: it says why the control does not apply.
void tooltip(const char* text) {
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", text);
}

// How the rows come: in one go, in K batches or in batches of N rows (in file order), K and N at
// most the `points` the next Learn takes (0: not known, the command line's limit).
void batch_options(BatchOptions& batches, std::size_t points) {
    enum class Way { one_go, count, every };
    const Way way = batches.every > 0 ? Way::every : batches.count > 1 ? Way::count : Way::one_go;
    const std::int64_t most =
        points > 0 ? std::min<std::int64_t>(static_cast<std::int64_t>(points), run::kMaxRows)
                   : run::kMaxRows;
    const std::array<const char*, 3> names = {"one go", "K batches", "batches of N rows"};
    if (ImGui::BeginCombo("learn in", names[static_cast<std::size_t>(way)])) {
        for (const Way choice : {Way::one_go, Way::count, Way::every}) {
            if (!ImGui::Selectable(names[static_cast<std::size_t>(choice)], choice == way) ||
                choice == way) {
                continue;
            }
            batches = BatchOptions{};
            // The fewest batches that are not one go; half the rows a batch.
            if (choice == Way::count)
                batches.count = static_cast<std::size_t>(std::min<std::int64_t>(2, most));
            if (choice == Way::every)
                batches.every = static_cast<std::size_t>(std::max<std::int64_t>(1, most / 2));
        }
        ImGui::EndCombo();
    }
    tooltip(
        "learn the rows in batches, the next rows in file order each time: K batches "
        "(--batches K) or batches of N rows (--batches-every N); COCOTTE rolls old merges "
        "back where new points come close, COCOTTE+ reruns its pairs");
    if (way == Way::one_go) return;
    std::size_t& value = way == Way::count ? batches.count : batches.every;
    int shown = static_cast<int>(
        std::min<std::size_t>(value, static_cast<std::size_t>(std::numeric_limits<int>::max())));
    if (ImGui::InputInt(way == Way::count ? "batches (K)" : "rows a batch (N)", &shown)) {
        value = static_cast<std::size_t>(std::clamp<std::int64_t>(shown, 1, most));
    }
    tooltip(way == Way::count
                ? "K batches of floor(n/K) rows, the rest in the last (--batches)"
                : "N rows a batch, a shorter rest joining the last (--batches-every)");
    if (points > 0) ImGui::TextDisabled("of the %zu rows the next Learn takes", points);
}

}  // namespace

void learner_options(LearnOptions& options, std::size_t points) {
    const bool plus = options.mode == LearnMode::cocotte_plus;
    const std::string mode = to_string(options.mode);
    if (ImGui::BeginCombo("mode", mode.c_str())) {
        for (const LearnMode choice : {LearnMode::cocotte, LearnMode::cocotte_plus}) {
            if (ImGui::Selectable(to_string(choice).c_str(), choice == options.mode)) {
                options.mode = choice;
            }
        }
        ImGui::EndCombo();
    }
    tooltip(
        "the learner (--mode): cocotte, the paper's merging then artifact elimination; "
        "cocotte-plus, the authors' later point stealing over trees of submodels");
    ImGui::BeginDisabled(!plus);
    const std::string passes = to_string(options.plus_passes);
    if (ImGui::BeginCombo("plus passes", passes.c_str())) {
        for (const PlusPasses choice : {PlusPasses::once, PlusPasses::until_stable}) {
            if (ImGui::Selectable(to_string(choice).c_str(), choice == options.plus_passes)) {
                options.plus_passes = choice;
            }
        }
        ImGui::EndCombo();
    }
    ImGui::EndDisabled();
    tooltip(plus ? "COCOTTE+'s passes over its pairs (--plus-passes): once, the authors'; "
                   "until-stable repeats whole passes until one changes nothing (a deviation "
                   "from the authors)"
                 : "COCOTTE+ only (--plus-passes): COCOTTE has no passes of point stealing");
    const std::string metric = to_string(options.distance.metric);
    if (ImGui::BeginCombo("metric", metric.c_str())) {
        for (const Metric choice : {Metric::manhattan, Metric::euclidean}) {
            if (ImGui::Selectable(to_string(choice).c_str(), choice == options.distance.metric)) {
                options.distance.metric = choice;
            }
        }
        ImGui::EndCombo();
    }
    tooltip("set distance (--metric)");
    ImGui::Checkbox("distance outputs", &options.distance.use_outputs);
    tooltip(
        "count the group's outputs in the set distance, or only the inputs "
        "(--distance-outputs, --inputs-only-distance)");
    ImGui::BeginDisabled(plus);
    ImGui::Checkbox("artifact filter", &options.artifact_filter);
    ImGui::EndDisabled();
    tooltip(plus ? "COCOTTE only (--no-artifact-filter): COCOTTE+ has no artifact elimination"
                 : "dissolve only sets already explained elsewhere (off: --no-artifact-filter)");
    ImGui::Checkbox("reference fit", &options.reference_fit);
    tooltip("solve every LP on all points (slow baseline, --reference-fit)");
    double scale = options.precision_scale;
    if (ImGui::SliderScalar("precision scale", ImGuiDataType_Double, &scale, &kMinPrecisionScale,
                            &kMaxPrecisionScale, "%.3g",
                            ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
        options.precision_scale = std::clamp(scale, kMinPrecisionScale, kMaxPrecisionScale);
    }
    tooltip(
        "learn as if every precision were S times the data's (--precision-scale); 1 is "
        "the paper's rule");
    batch_options(options.batches, points);
    ImGui::Checkbox("drop outliers", &options.drop_outliers);
    tooltip("leave the outliers out of the classifier and the skills (--drop-outliers)");
    ImGui::BeginDisabled(!options.drop_outliers);
    int largest = static_cast<int>(options.outlier_max_points);
    if (ImGui::InputInt("max outlier set", &largest)) {
        options.outlier_max_points = static_cast<std::size_t>(
            std::clamp<std::int64_t>(largest, 1, run::kMaxOutlierSetPoints));
    }
    ImGui::EndDisabled();
    tooltip(options.drop_outliers
                ? "the largest set whose points can be outliers: points no larger set takes in "
                  "(--outlier-max-points)"
                : "only when outliers are dropped (--outlier-max-points)");

    ImGui::Separator();
    ImGui::TextDisabled("the classifier");
    int neighbours = static_cast<int>(options.neighbours);
    if (ImGui::InputInt("neighbours", &neighbours)) {
        options.neighbours =
            static_cast<std::size_t>(std::clamp(neighbours, 0, static_cast<int>(kMaxNeighbours)));
    }
    tooltip(
        "the neighbour rule (--neighbours K): where the forest's vote margin is at most the "
        "margin below, the skill explaining most of the K nearest training points; 0 is the "
        "forest alone, the paper");
    ImGui::BeginDisabled(options.neighbours == 0);
    double margin = options.neighbour_margin;
    if (ImGui::SliderScalar("vote margin", ImGuiDataType_Double, &margin, &run::kMinNeighbourMargin,
                            &run::kMaxNeighbourMargin, "%.2f", ImGuiSliderFlags_AlwaysClamp)) {
        options.neighbour_margin =
            std::clamp(margin, run::kMinNeighbourMargin, run::kMaxNeighbourMargin);
    }
    ImGui::EndDisabled();
    tooltip(options.neighbours == 0
                ? "only with the neighbour rule, neighbours 1 or more (--neighbour-margin)"
                : "the forest's vote margin at or below which the neighbour rule decides "
                  "(--neighbour-margin)");
    if (ImGui::InputInt("trees", &options.trees)) {
        options.trees = std::clamp(options.trees, 1, run::kMaxTrees);
    }
    tooltip("trees in the random forest (--trees)");
    // 0 is LearnOptions' own "the authors' depth", which --forest-depth says by its absence.
    if (ImGui::InputInt("forest depth", &options.forest_depth)) {
        options.forest_depth = std::clamp(options.forest_depth, 0, kMaxForestDepth);
    }
    tooltip(
        "the largest depth of the forest's trees (--forest-depth D); 0: twice the number of "
        "inputs, the authors' setting");
    if (options.forest_depth == 0) ImGui::TextDisabled("depth 0: twice the inputs (the authors')");
    const std::uint64_t step = 1;
    ImGui::InputScalar("forest seed", ImGuiDataType_U64, &options.forest_seed, &step);
    tooltip("seed of the classifier's random forest (--forest-seed)");
}

namespace {

// An import in place of a scene's parameters: the files and the size of their data.
void imported_files(const Session& session) {
    const Session::ImportedFiles& files = session.imported_files();
    const auto file_line = [](const char* label, const std::string& path) {
        ImGui::TextDisabled("%s", label);
        ImGui::SameLine();
        ImGui::TextUnformatted(std::filesystem::path(path).filename().string().c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
    };
    file_line("data", files.csv);
    file_line("structure", files.structure);
    ImGui::TextDisabled("%zu rows, %zu inputs, %zu outputs", files.rows, files.inputs,
                        files.outputs);
}

void learning(Session& session, StudioSettings& settings) {
    if (!ImGui::CollapsingHeader("Parameters and learning", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
    if (session.imported()) {
        imported_files(session);  // its rows are the data: no points, seed or noise to set
    } else {
        for (const auto& parameter : session.scene().parameters()) {
            parameter_widget(session, parameter);
        }
    }
    learner_options(settings.learner, session.points_to_learn());
    ImGui::PopItemWidth();

    const LearningJob* job = session.job();
    if (job == nullptr) {
        if (ImGui::Button("Learn", ImVec2(-1.0f, 0.0f))) session.learn();
    } else {
        char overlay[96];
        std::snprintf(overlay, sizeof overlay, "%s %.0f%%  (%.1f s)", job->phase().c_str(),
                      100.0 * job->fraction(), job->seconds());
        ImGui::ProgressBar(static_cast<float>(job->fraction()), ImVec2(-1.0f, 0.0f), overlay);
        if (ImGui::Button(job->cancelling() ? "Cancelling..." : "Cancel", ImVec2(-1.0f, 0.0f))) {
            session.cancel_learning();
        }
    }
    if (const LearnedSession* shown = session.shown(); shown && shown->run.model && !job) {
        ImGui::TextDisabled("%zu points, %zu steps, learned in %.2f s", shown->run.data.size(),
                            shown->run.timeline->steps(), shown->run.stats.seconds);
    }
}

// A folder's entries: a folder opens, a .csv becomes the CSV, any other file the structure.
void file_browser(FileBrowser& browser, StudioSettings& settings) {
    if (ImGui::SmallButton("Up")) browser.up();
    ImGui::SameLine();
    if (ImGui::SmallButton("Refresh")) browser.refresh();
    ImGui::SameLine();
    ImGui::TextDisabled("%s", browser.folder().filename().string().c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", browser.folder().string().c_str());
    if (!browser.error().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.08f, 0.08f, 1.0f));
        ImGui::TextWrapped("%s", browser.error().c_str());
        ImGui::PopStyleColor();
    }
    const float rows = 7.0f;
    ImGui::BeginChild("files", ImVec2(-1.0f, ImGui::GetTextLineHeightWithSpacing() * rows), true);
    std::string entered;
    for (const FileBrowser::Entry& entry : browser.entries()) {
        const std::string path = (browser.folder() / entry.name).string();
        const bool picked = path == settings.import_csv || path == settings.import_structure;
        const std::string label = entry.folder ? entry.name + "/" : entry.name;
        if (!ImGui::Selectable(label.c_str(), picked)) continue;
        if (entry.folder) {
            entered = entry.name;  // after the loop: entering replaces the list being drawn
        } else if (std::filesystem::path(entry.name).extension() == ".csv") {
            settings.import_csv = path;
        } else {
            settings.import_structure = path;
        }
    }
    ImGui::EndChild();
    if (!entered.empty()) browser.enter(entered);
}

void import_panel(Session& session, StudioSettings& settings) {
    if (!ImGui::CollapsingHeader("Import a dataset")) return;
    ImGui::TextWrapped("The authors' format: a CSV with a header row and a structure file.");
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 5.0f);
    ImGui::InputText("CSV", &settings.import_csv);
    ImGui::InputText("structure", &settings.import_structure);
    ImGui::PopItemWidth();
    file_browser(session.file_browser(), settings);
    if (ImGui::Button("Import and learn", ImVec2(-1.0f, 0.0f))) {
        const std::string csv = settings.import_csv;
        const std::string structure = settings.import_structure;
        if (session.import_dataset(csv, structure)) session.learn();
    }
    ImGui::TextDisabled("or drop a CSV (and its structure file) on the window");
}

void playback_panel(Session& session) {
    if (!ImGui::CollapsingHeader("Playback", ImGuiTreeNodeFlags_DefaultOpen)) return;
    Playback& playback = session.playback();
    const float w =
        (ImGui::GetContentRegionAvail().x - 4.0f * ImGui::GetStyle().ItemSpacing.x) / 5.0f;
    if (ImGui::Button("|<", ImVec2(w, 0))) playback.first();
    ImGui::SameLine();
    if (ImGui::Button("<", ImVec2(w, 0))) playback.step_back();
    ImGui::SameLine();
    if (ImGui::Button(playback.playing() ? "Pause" : "Play", ImVec2(w, 0))) playback.toggle();
    ImGui::SameLine();
    if (ImGui::Button(">", ImVec2(w, 0))) playback.step_forward();
    ImGui::SameLine();
    if (ImGui::Button(">|", ImVec2(w, 0))) playback.last();
    int step = static_cast<int>(playback.step());
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 4.0f);
    if (ImGui::SliderInt("step", &step, 0, static_cast<int>(playback.steps()))) {
        playback.pause();
        playback.seek(static_cast<std::size_t>(step));
    }
    double speed = playback.speed();
    if (ImGui::SliderScalar("speed", ImGuiDataType_Double, &speed, &Playback::kMinSpeed,
                            &Playback::kMaxSpeed, "%.2f steps/s", ImGuiSliderFlags_Logarithmic)) {
        playback.set_speed(speed);
    }
    ImGui::PopItemWidth();
}

void view_panel(Session& session, StudioSettings& settings) {
    if (!ImGui::CollapsingHeader("View")) return;
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 5.0f);
    if (ImGui::BeginCombo("layout", settings.layout.c_str())) {
        for (const std::string& name : views::layout_names()) {
            if (ImGui::Selectable(name.c_str(), name == settings.layout)) settings.layout = name;
        }
        ImGui::EndCombo();
    }
    views::DataViewSettings view = session.view_settings();
    bool two = view.projection == views::Projection::two_inputs;
    if (ImGui::Checkbox("two inputs, result as colour", &two)) {
        view.projection = two ? views::Projection::two_inputs : views::Projection::result_vs_input;
    }
    if (const LearnedSession* shown = session.shown()) {
        const auto& names = shown->run.data.input_names;
        const auto input_combo = [&](const char* label, std::size_t& index) {
            if (!ImGui::BeginCombo(label, names[index].c_str())) return;
            for (std::size_t i = 0; i < names.size(); ++i) {
                if (ImGui::Selectable(names[i].c_str(), i == index)) index = i;
            }
            ImGui::EndCombo();
        };
        input_combo("x axis", view.input_x);
        if (two) input_combo("y axis", view.input_y);
        // An output brings its group's sets, models and domains, as `cocotte render --output`.
        const auto& outputs = shown->run.data.output_names;
        const std::string current = session.output_name();
        if (outputs.size() > 1 && ImGui::BeginCombo("output", current.c_str())) {
            for (std::size_t i = 0; i < outputs.size(); ++i) {
                if (ImGui::Selectable(outputs[i].c_str(), outputs[i] == current)) {
                    session.set_output(i);
                    view = session.view_settings();
                }
            }
            ImGui::EndCombo();
        }
    }
    session.set_view_settings(view);
    const std::string& explanation = views::explanation_name(settings.explanation);
    if (ImGui::BeginCombo("captions", explanation.c_str())) {
        for (const std::string& name : views::explanation_names()) {
            if (ImGui::Selectable(name.c_str(), name == explanation))
                settings.explanation = *views::parse_explanation(name);
        }
        ImGui::EndCombo();
    }
    tooltip("class: the steps in plain words; detail: the numbers compared (--explain)");
    const std::string replay = views::replay_speed_name(settings.replay_speed);
    if (ImGui::BeginCombo("replay speed", replay.c_str())) {
        for (const double speed : views::replay_speeds()) {
            if (ImGui::Selectable(views::replay_speed_name(speed).c_str(),
                                  speed == settings.replay_speed))
                settings.replay_speed = speed;
        }
        ImGui::EndCombo();
    }
    tooltip("how fast the scene view replays the experiment (--replay-speed)");
    char scale_text[16];
    std::snprintf(scale_text, sizeof scale_text, "%.0f%%", settings.ui_scale * 100.0f);
    if (ImGui::BeginCombo("UI scale", scale_text)) {
        for (float scale : kScales) {
            std::snprintf(scale_text, sizeof scale_text, "%.0f%%", scale * 100.0f);
            if (ImGui::Selectable(scale_text, scale == settings.ui_scale))
                settings.ui_scale = scale;
        }
        ImGui::EndCombo();
    }
    ImGui::PopItemWidth();
}

// The final skills with their formulas and domains, each with a name the user may give it
// ("untouched", "pushed", "fallen"), saved with the session for this data.
void skills_panel(Session& session) {
    if (!ImGui::CollapsingHeader("Skills", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const run::SkillsTable& table = session.skills();
    if (table.skills.empty()) {
        ImGui::TextDisabled(session.job() ? "The skills appear when learning ends."
                                          : "No learned model yet.");
        return;
    }
    ImGui::TextDisabled("each domain %s", run::kDomainSource);
    for (const run::SkillDescription& skill : table.skills) {
        ImGui::PushID(static_cast<int>(skill.id));
        ImGui::TextDisabled("skill %u, %zu %s", skill.id, skill.points,
                            skill.points == 1 ? "point" : "points");
        std::string name = skill.name;
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::InputTextWithHint("##name", "name it (e.g. pushed)", &name))
            session.rename_skill(skill.id, name);
        for (const run::OutputFormula& formula : skill.formulas) {
            ImGui::TextWrapped("%s = %s", formula.output.c_str(), formula.formula.c_str());
        }
        ImGui::TextWrapped("where %s", skill.domain_words.c_str());
        ImGui::PopID();
        ImGui::Separator();
    }
}

// While the panels are hidden a running job still shows its progress in a corner.
void progress_overlay(const Session& session) {
    const LearningJob* job = session.job();
    if (job == nullptr) return;
    ImGui::SetNextWindowPos(ImVec2(12.0f, 12.0f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("##progress", nullptr, flags)) {
        ImGui::Text("Learning: %s", job->phase().c_str());
        ImGui::ProgressBar(static_cast<float>(job->fraction()),
                           ImVec2(ImGui::GetFontSize() * 14.0f, 0.0f));
    }
    ImGui::End();
}

}  // namespace

float draw_panels(Session& session, StudioSettings& settings, float height, Analysis& analysis,
                  ExploreMode& explore) {
    if (!settings.panels_visible) {
        progress_overlay(session);
        return 0.0f;
    }
    const float scale = settings.ui_scale;
    // At most a third of the window: a large UI scale must leave the views their room.
    const float widest = std::max(200.0f, ImGui::GetIO().DisplaySize.x / 3.0f);
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(std::min(settings.panel_width * scale, widest), height),
                             ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(200.0f * scale, widest), height),
                                        ImVec2(std::min(1200.0f * scale, widest), height));
    float width = 0.0f;
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("Cocotte Studio", nullptr, flags)) {
        messages(session);
        scene_picker(session);
        learning(session, settings);
        compare_panel(session, settings);
        import_panel(session, settings);
        analysis_section(analysis, session);
        explore_section(explore, session);
        playback_panel(session);
        skills_panel(session);
        view_panel(session, settings);
        if (ImGui::CollapsingHeader("Keys")) ImGui::TextUnformatted(key_help());
    }
    width = ImGui::GetWindowWidth();
    ImGui::End();
    settings.panel_width = width / scale;
    return width;
}

}  // namespace cocotte::studio
