// The studio's working state: opening sources, running jobs, adopting their results, selecting.
#include "session.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>

namespace cocotte::studio {

Session::Session(StudioSettings& settings) : settings_(settings) {
    playback_.set_speed(settings_.speed);
}

bool Session::open_scene(const std::string& name) {
    const scenes::SceneEntry* entry = scenes::find_scene(name);
    if (entry == nullptr) {
        error = "There is no scene called '" + name + "'.";
        return false;
    }
    auto scene = entry->create();
    // Remembered values apply only to the scene they were remembered for; one that the scene
    // no longer accepts is dropped rather than refusing to open.
    if (!settings_.imported && settings_.scene == name) {
        for (const auto& [parameter, value] : settings_.parameters) {
            try {
                scene->set_parameter(parameter, value);
            } catch (const std::exception&) {
            }
        }
    }
    scene_ = std::move(scene);
    source_name_ = name;
    settings_.scene = name;
    settings_.imported = false;
    remember_parameters();
    return true;
}

void Session::open_neighbour_scene(int delta) {
    const auto& registry = scenes::scene_registry();
    if (registry.empty()) return;
    const auto n = static_cast<int>(registry.size());
    int index = 0;
    for (int i = 0; i < n; ++i) {
        if (registry[static_cast<std::size_t>(i)].name == source_name_) index = i;
    }
    if (settings_.imported) delta = delta > 0 ? delta - 1 : delta;  // from an import: 1st/last
    const int next = ((index + delta) % n + n) % n;
    if (open_scene(registry[static_cast<std::size_t>(next)].name)) learn();
}

bool Session::import_dataset(const std::string& csv, const std::string& structure) {
    std::unique_ptr<scenes::Scene> scene;
    ImportedFiles files{csv, structure};
    try {
        scene = scenes::open_dataset_scene(csv, structure);
        const Dataset data = scene->generate();
        files.rows = data.size();
        files.inputs = data.input_count();
        files.outputs = data.output_names.size();
    } catch (const std::exception& failure) {
        error = "Cannot import the dataset: " + std::string(failure.what());
        return false;
    }
    scene_ = std::move(scene);
    imported_files_ = std::move(files);
    settings_.import_csv = csv;
    settings_.import_structure = structure;
    source_name_ = std::filesystem::path(csv).filename().string();
    settings_.imported = true;
    remember_parameters();
    return true;
}

FileBrowser& Session::file_browser() {
    if (!file_browser_) {
        const std::filesystem::path folder =
            std::filesystem::path(settings_.import_csv).parent_path();
        std::error_code error;
        file_browser_.emplace(
            std::filesystem::is_directory(folder, error) ? folder : std::filesystem::path("."));
    }
    return *file_browser_;
}

void Session::set_parameter(const std::string& name, double value) {
    try {
        scene_->set_parameter(name, value);
    } catch (const std::exception& failure) {
        error = failure.what();
    }
    remember_parameters();
}

void Session::apply_scene_options(const run::SharedOptions& options) {
    run::apply_scene_options(options, *scene_);
    remember_parameters();
}

void Session::remember_parameters() {
    if (settings_.imported) return;  // an import's points/noise are not the scene's
    settings_.parameters.clear();
    for (const auto& parameter : scene_->parameters()) {
        settings_.parameters[parameter.name] = parameter.value;
    }
}

LearnRequest Session::request() const {
    std::map<std::string, double> parameters;
    for (const auto& parameter : scene_->parameters()) parameters[parameter.name] = parameter.value;
    LearnRequest request;
    request.title = source_name_;
    if (settings_.imported) {
        request.source =
            run::FileSource{settings_.import_csv, settings_.import_structure, {}, parameters};
    } else {
        request.source = run::SceneSource{source_name_, parameters};
    }
    request.options = settings_.learner;
    request.view_settings = view_settings();
    return request;
}

std::size_t Session::points_to_learn() const {
    std::size_t points = settings_.imported ? imported_files_.rows : 0;
    for (const auto& parameter : scene_->parameters()) {
        // An import's "points" is 0 for all of its rows.
        if (parameter.name == "points" && parameter.value >= 1.0) {
            points = static_cast<std::size_t>(parameter.value);
        }
    }
    return points;
}

void Session::learn() {
    learn(request());
}

void Session::learn(LearnRequest request) {
    if (job_) {
        job_->cancel();
        retiring_.push_back(std::move(job_));
    }
    job_ = std::make_unique<LearningJob>(std::move(request));
    compare_.close();  // the compare was of the data and options before
}

void Session::learn_compare(std::array<run::OptionSet, 2> sets) {
    compare_.start(request(), shown_ ? shown_->views.group : 0, std::move(sets));
}

void Session::cancel_learning() {
    if (job_) job_->cancel();
}

void Session::poll() {
    compare_.poll(error);
    std::erase_if(retiring_, [](const auto& job) { return job->finished(); });
    if (!job_) return;
    if (auto preview = job_->take_preview()) {
        if (!previous_) {
            previous_ = std::move(shown_);
            previous_step_ = playback_.step();
        }
        adopt(std::move(preview), false);
    }
    if (!job_->finished()) return;
    if (auto result = job_->take_result()) {
        adopt(std::move(result), true);
        previous_.reset();
    } else {
        if (!job_->was_cancelled()) error = "Learning failed: " + job_->error();
        if (previous_) {
            // Back where the user was: the same session at the same step.
            adopt(std::move(previous_), true);
            playback_.seek(previous_step_);
        }
    }
    job_.reset();
    ++finished_runs_;
}

void Session::adopt(std::unique_ptr<LearnedSession> session, bool learned) {
    shown_ = std::move(session);
    const std::size_t steps = shown_->run.timeline->steps();
    playback_.reset(steps, learned && autoplay_);
    hovered.reset();
    selected_.reset();
    pinned_.reset();
    replay_.reset();
    if (!requested_output_.empty()) {
        const auto& names = shown_->run.data.output_names;
        const auto it = std::find(names.begin(), names.end(), requested_output_);
        if (it == names.end()) {
            std::string list;
            for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
            error = "--output: unknown output '" + requested_output_ + "' (outputs: " + list + ")";
        } else {
            set_output(static_cast<std::size_t>(it - names.begin()));
        }
    }
    if (learned && !axis_chosen_ && shown_->run.model) {
        views::DataViewSettings view = view_settings();
        view.input_x = views::default_input_x(*shown_->run.model, shown_->views.group, view.output);
        apply_view_settings(view);
    }
    refresh_skills();
    // Open on an experiment so the scene view is never empty.
    const run::LearnedRun& run = shown_->run;
    if (run.data.size() > 0 && run.scene && run.scene->can_replay()) select(0);
}

views::Frame Session::frame(double replay_time, double phase) {
    if (!shown_) return {};
    views::FrameMoment moment;
    moment.step = playback_.step();
    moment.phase = phase;
    moment.replay_time = replay_time;
    moment.hovered = hovered;
    moment.selected = selected_;
    moment.replay = replay();
    views::Frame frame = views::make_frame(shown_->run, shown_->views, shown_->title, moment);
    frame.skill_names = &skill_names_;
    return frame;
}

views::DataViewSettings Session::view_settings() const {
    views::DataViewSettings view;
    view.projection =
        settings_.two_inputs ? views::Projection::two_inputs : views::Projection::result_vs_input;
    const std::size_t inputs = shown_ ? shown_->run.data.input_count() : 0;
    const auto clamp = [&](int index) {
        return inputs == 0 ? std::size_t{0} : std::min(static_cast<std::size_t>(index), inputs - 1);
    };
    view.input_x = clamp(settings_.input_x);
    view.input_y = clamp(settings_.input_y);
    view.output = output_;
    return view;
}

views::ViewSettings Session::frame_settings() const {
    views::ViewSettings settings;
    settings.data = view_settings();
    settings.pinned_point = pinned_;
    return settings;
}

void Session::set_view_settings(const views::DataViewSettings& view) {
    const views::DataViewSettings before = view_settings();
    if (view.input_x != before.input_x || view.input_y != before.input_y) axis_chosen_ = true;
    apply_view_settings(view);
}

void Session::apply_view_settings(const views::DataViewSettings& view) {
    const views::DataViewSettings before = view_settings();
    settings_.two_inputs = view.projection == views::Projection::two_inputs;
    settings_.input_x = static_cast<int>(view.input_x);
    settings_.input_y = static_cast<int>(view.input_y);
    const views::DataViewSettings after = view_settings();
    const bool changed = before.projection != after.projection || before.input_x != after.input_x ||
                         before.input_y != after.input_y;
    if (changed && shown_ && shown_->run.model) {
        shown_->views.domains = views::compute_domain_map(shown_->run.data, *shown_->run.model,
                                                          shown_->views.group, after);
    }
}

void Session::set_group(std::size_t group) {
    if (!shown_ || group == shown_->views.group || group >= shown_->run.data.groups.size()) return;
    output_ = 0;
    shown_->views = views::compute_view_caches(shown_->run, group, view_settings());
    refresh_skills();
}

void Session::set_output(std::size_t column) {
    if (!shown_) return;
    const auto& groups = shown_->run.data.groups;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const auto place = std::find(groups[g].outputs.begin(), groups[g].outputs.end(), column);
        if (place == groups[g].outputs.end()) continue;
        set_group(g);
        output_ = static_cast<std::size_t>(place - groups[g].outputs.begin());
        if (!axis_chosen_ && shown_->run.model) {
            views::DataViewSettings view = view_settings();
            view.input_x = views::default_input_x(*shown_->run.model, g, output_);
            apply_view_settings(view);
        }
        return;
    }
}

std::string Session::output_name() const {
    if (!shown_) return {};
    const Dataset& data = shown_->run.data;
    const std::size_t group = shown_->views.group;
    if (group >= data.groups.size() || data.groups[group].outputs.empty()) return {};
    const auto& outputs = data.groups[group].outputs;
    return data.output_names[outputs[std::min(output_, outputs.size() - 1)]];
}

std::string Session::input_x_name() const {
    if (!shown_ || shown_->run.data.input_count() == 0) return {};
    return shown_->run.data.input_names[view_settings().input_x];
}

void Session::select(PointIndex point) {
    if (!shown_ || point >= shown_->run.data.size()) return;
    selected_ = point;
    ++selections_;
    replay_.reset();
    const run::LearnedRun& run = shown_->run;
    if (!run.scene || !run.scene->can_replay()) return;
    try {
        replay_ = run.scene->replay(run.data.input_row(point));
    } catch (const std::exception& failure) {
        error = "Cannot replay experiment " + std::to_string(point) + ": " + failure.what();
    }
}

void Session::pin(PointIndex point) {
    if (!shown_ || point >= shown_->run.data.size()) return;
    select(point);
    pinned_ = point;
}

views::InspectedSet Session::inspected_set() {
    if (!shown_) return {};
    return views::inspected_set(frame(0.0, 0.0), frame_settings());
}

std::optional<SetId> Session::set_of(PointIndex point) const {
    if (!shown_) return std::nullopt;
    const TimelineState& state = shown_->run.timeline->state();
    if (shown_->views.group >= state.groups.size()) return std::nullopt;
    const TimelineSet* set = set_holding(state.groups[shown_->views.group], point);
    return set ? std::optional<SetId>(set->id) : std::nullopt;
}

}  // namespace cocotte::studio

namespace cocotte::studio {

void Session::refresh_skills() {
    skill_names_.clear();
    skills_ = {};
    if (!shown_ || !shown_->run.model) return;
    const run::LearnedRun& run = shown_->run;
    const std::size_t group = shown_->views.group;
    // The source is the one the shown run was learned from (its title), not the one being
    // edited. The ids and digests first (no names), then the names that belong to exactly those.
    const run::SkillsTable unnamed = run::describe_skills(*run.model, run.data, group);
    for (const run::SkillDescription& skill : unnamed.skills) {
        for (const SkillNameEntry& entry : settings_.skill_names) {
            if (entry.source == shown_->title && entry.skill == skill.id &&
                entry.digest == skill.digest)
                skill_names_[skill.id] = entry.name;
        }
    }
    skills_ = run::describe_skills(*run.model, run.data, group, &skill_names_);
}

void Session::rename_skill(SetId id, const std::string& name) {
    const auto skill = std::find_if(skills_.skills.begin(), skills_.skills.end(),
                                    [&](const run::SkillDescription& s) { return s.id == id; });
    if (skill == skills_.skills.end()) return;
    const std::string digest = skill->digest;
    std::erase_if(settings_.skill_names, [&](const SkillNameEntry& entry) {
        return entry.source == shown_->title && entry.skill == id && entry.digest == digest;
    });
    if (!name.empty()) settings_.skill_names.push_back({shown_->title, id, digest, name});
    refresh_skills();
}

}  // namespace cocotte::studio
