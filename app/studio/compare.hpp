// Compare mode: the session's data learned with two option sets on worker threads, shown side
// by side (views::draw_compare_layout) and played by compare step, both runs kept in step by
// phase (views::align_by_phase).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <cocotte/run/option_set.hpp>
#include <cocotte/views/compare.hpp>

#include "learning_job.hpp"
#include "playback.hpp"

namespace cocotte::studio {

class CompareMode {
  public:
    // Learns `request`'s source once per option set (two LearningJobs), replacing a compare
    // running or shown; `group` is the output group shown. The data view uses
    // `request.view_settings`, its x axis (result against an input) chosen from the first
    // set's models when learning ends, so both halves plot the same axes.
    void start(const LearnRequest& request, std::size_t group, std::array<run::OptionSet, 2> sets);
    void cancel();  // both jobs
    // Back to the single run (a new Learn, another scene or the panel's button).
    void close();
    // Takes both results once both jobs ended; call once a frame. A failure of either run is
    // written to `error` and nothing is shown.
    void poll(std::string& error);

    bool learning() const { return jobs_[0] != nullptr; }
    bool showing() const { return shown_ != nullptr; }
    // Compare runs ended so far, shown or failed: scripts count frames from the first.
    std::size_t ended() const { return ended_; }
    const std::array<std::unique_ptr<LearningJob>, 2>& jobs() const { return jobs_; }
    const std::array<run::OptionSet, 2>& sets() const { return sets_; }
    Playback& playback() { return playback_; }
    const Playback& playback() const { return playback_; }
    // Meaningful while showing().
    const views::CompareAlignment& alignment() const { return shown_->alignment; }
    const views::DataViewSettings& view_settings() const { return shown_->view; }
    // The frame at the playback's compare step; seeks both runs. Call while showing().
    views::CompareFrame frame(double phase);
    // The panel's second option set (B), edited for the next compare; A is the session's own
    // learner options. It starts as the defaults: the panel shows what differs.
    LearnOptions& second_options() { return second_options_; }

    // "compare=1 compare_step=... compare_steps=... phase=... a_step=... b_step=...", for the
    // script's state line; "compare=0" when nothing is shown.
    std::string state_words();

  private:
    struct Shown {
        std::string title;
        std::array<std::unique_ptr<LearnedSession>, 2> sessions;
        views::CompareAlignment alignment;
        views::DataViewSettings view;
    };

    std::array<std::unique_ptr<LearningJob>, 2> jobs_;
    // Replaced jobs, cancelled, until their threads end (as the session keeps its own).
    std::vector<std::unique_ptr<LearningJob>> retiring_;
    LearnRequest request_;  // of the jobs running: the title and view settings
    std::size_t group_ = 0;
    std::array<run::OptionSet, 2> sets_;
    std::unique_ptr<Shown> shown_;
    Playback playback_;
    std::size_t ended_ = 0;
    LearnOptions second_options_;
};

}  // namespace cocotte::studio
