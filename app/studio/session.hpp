// The studio's working state: the source of experiments, the learning job, what is shown,
// the playback and the selected experiment. The panels, keys and canvas all act on it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <cocotte/run/options.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/views.hpp>

#include "compare.hpp"
#include "file_browser.hpp"
#include "learning_job.hpp"
#include "playback.hpp"
#include "settings.hpp"

namespace cocotte::studio {

class Session {
  public:
    // `settings` (owned by main) holds the remembered session and is kept up to date.
    explicit Session(StudioSettings& settings);

    // A registered scene, with the remembered parameters when it is the remembered scene.
    // False (and a message) for an unknown name.
    bool open_scene(const std::string& name);
    // The scene before or after the current one in the registry's order, wrapping.
    void open_neighbour_scene(int delta);
    // An imported dataset; on failure shows the error and keeps the current session (and the
    // files the next Learn reads).
    bool import_dataset(const std::string& csv, const std::string& structure);
    // The imported files and the size of their data, what the panel shows in place of a
    // scene's parameters. Meaningful while imported().
    struct ImportedFiles {
        std::string csv;
        std::string structure;
        std::size_t rows = 0;
        std::size_t inputs = 0;
        std::size_t outputs = 0;
    };
    const ImportedFiles& imported_files() const { return imported_files_; }
    // The import panel's browser, opened the first time in the folder of the last import
    // (else the working folder).
    FileBrowser& file_browser();
    // The UI's editable scene (the worker gets its own copy of the parameters).
    const scenes::Scene& scene() const { return *scene_; }
    const std::string& source_name() const { return source_name_; }
    bool imported() const { return settings_.imported; }
    void set_parameter(const std::string& name, double value);
    // The command line's scene options (--points, the scene seed, --noise, --set) on the
    // current scene or import. Throws std::invalid_argument naming the option.
    void apply_scene_options(const run::SharedOptions& options);

    // The rows the next Learn takes: the scene's points, or the import's rows (its "points"
    // when set): the most batches it can be learned in.
    std::size_t points_to_learn() const;

    void learn();  // replaces a running job
    // Learns `request` instead of the current source and options (e.g. a run of the Analysis
    // panel); replaces a running job.
    void learn(LearnRequest request);
    // What learn() learns: the current source, its parameters and the learner options.
    LearnRequest request() const;
    void cancel_learning();
    const LearningJob* job() const { return job_.get(); }
    // Takes the job's preview or result; call once a frame.
    void poll();
    std::size_t finished_runs() const { return finished_runs_; }
    void set_autoplay(bool play) { autoplay_ = play; }

    LearnedSession* shown() { return shown_.get(); }
    const LearnedSession* shown() const { return shown_.get(); }
    // The playback the keys and the panel move: compare mode's while it is shown.
    Playback& playback() { return compare_.showing() ? compare_.playback() : playback_; }
    const Playback& playback() const {
        return compare_.showing() ? compare_.playback() : playback_;
    }
    // Compare mode: learns the current source with both option sets (the shown output group),
    // shown in place of the single run until a new Learn or CompareMode::close().
    void learn_compare(std::array<run::OptionSet, 2> sets);
    CompareMode& compare() { return compare_; }
    const CompareMode& compare() const { return compare_; }
    // The frame to draw; seeks the shown timeline to the playback's step.
    views::Frame frame(double replay_time, double phase);

    views::DataViewSettings view_settings() const;
    // Everything the views draw with: the data view's settings and the pinned point.
    views::ViewSettings frame_settings() const;
    // The panel's axes: a change of axis is the user's choice, kept over the default.
    void set_view_settings(const views::DataViewSettings& view);
    void set_group(std::size_t group);
    // Plots output `column` (an index into the dataset's output names) and draws its group.
    void set_output(std::size_t column);
    // The output the command line asked for, by name, applied to every learned result; an
    // unknown name is shown as an error and the first output is plotted.
    void request_output(const std::string& name) { requested_output_ = name; }
    // The name of the plotted output and of the x axis ("" before any data).
    std::string output_name() const;
    std::string input_x_name() const;

    std::optional<PointIndex> hovered;
    std::optional<PointIndex> selected() const { return selected_; }
    // Counts select() calls (a click, or a new session opening on its first experiment): the
    // main loop restarts the replay's clock when it changes.
    std::size_t selections() const { return selections_; }
    // Replays that experiment in the scene view; a scene that cannot replay says so.
    void select(PointIndex point);
    const scenes::Replay* replay() const { return replay_ ? &*replay_ : nullptr; }
    // A click on a point pins it: selected, and the inspector shows its set at every step
    // (otherwise the inspector follows the step). Escape, a click on empty space in the data
    // view or a new session unpins; the selection (the scene's replay) stays.
    void pin(PointIndex point);
    void unpin() { pinned_.reset(); }
    std::optional<PointIndex> pinned() const { return pinned_; }
    // The set the inspector shows at the current step (seeks the shown timeline).
    views::InspectedSet inspected_set();

    // The set holding `point` at the current step of the shown group.
    std::optional<SetId> set_of(PointIndex point) const;

    // The final model's skills of the shown group with the user's names; empty before a model.
    const run::SkillsTable& skills() const { return skills_; }
    const run::SkillNames& skill_names() const { return skill_names_; }
    // Names skill `id` of the shown model (an empty name removes it); remembered in the
    // settings for this source and this very set of points.
    void rename_skill(SetId id, const std::string& name);

    std::string error;   // last failure, shown until dismissed
    std::string notice;  // e.g. the damaged settings file

  private:
    void adopt(std::unique_ptr<LearnedSession> session, bool learned);
    // Sets the axes, and the domains they need, without counting as the user's choice.
    void apply_view_settings(const views::DataViewSettings& view);
    void remember_parameters();
    // The names of the shown model's skills from the settings, and its table with them.
    void refresh_skills();

    StudioSettings& settings_;
    std::unique_ptr<scenes::Scene> scene_;
    ImportedFiles imported_files_;
    std::optional<FileBrowser> file_browser_;
    std::string source_name_;
    std::unique_ptr<LearningJob> job_;
    // Replaced jobs, cancelled, until their threads end: joining one at once could block the
    // UI for a whole dataset generation, which does not poll the cancel flag.
    std::vector<std::unique_ptr<LearningJob>> retiring_;
    std::unique_ptr<LearnedSession> shown_;
    // The session before a job's preview replaced it: back on screen if the job fails.
    std::unique_ptr<LearnedSession> previous_;
    std::size_t previous_step_ = 0;  // the playback's step in `previous_`
    Playback playback_;
    std::optional<PointIndex> selected_;
    std::optional<PointIndex> pinned_;
    std::optional<scenes::Replay> replay_;
    std::size_t finished_runs_ = 0;
    std::size_t selections_ = 0;
    bool autoplay_ = false;
    std::size_t output_ = 0;  // the plotted output's place in the shown group
    std::string requested_output_;
    // Until the user picks an axis, the x axis is the default for the learned models.
    bool axis_chosen_ = false;
    run::SkillNames skill_names_;
    run::SkillsTable skills_;
    CompareMode compare_;
};

}  // namespace cocotte::studio
