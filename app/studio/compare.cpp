// Compare mode's state: two learning jobs, their results aligned by phase, the playback.
#include "compare.hpp"

#include <algorithm>
#include <exception>

namespace cocotte::studio {

void CompareMode::start(const LearnRequest& request, std::size_t group,
                        std::array<run::OptionSet, 2> sets) {
    cancel();
    for (auto& job : jobs_) {
        if (job) retiring_.push_back(std::move(job));
    }
    request_ = request;
    group_ = group;
    sets_ = std::move(sets);
    for (std::size_t r = 0; r < 2; ++r) {
        LearnRequest one = request;
        one.options = sets_[r].options;
        jobs_[r] = std::make_unique<LearningJob>(std::move(one));
    }
}

void CompareMode::cancel() {
    for (auto& job : jobs_) {
        if (job) job->cancel();
    }
}

void CompareMode::close() {
    cancel();
    for (auto& job : jobs_) {
        if (job) retiring_.push_back(std::move(job));
    }
    shown_.reset();
}

void CompareMode::poll(std::string& error) {
    std::erase_if(retiring_, [](const auto& job) { return job->finished(); });
    if (!learning() || !jobs_[0]->finished() || !jobs_[1]->finished()) return;
    auto shown = std::make_unique<Shown>();
    shown->title = request_.title;
    std::string failure;
    bool cancelled = false;
    for (std::size_t r = 0; r < 2; ++r) {
        shown->sessions[r] = jobs_[r]->take_result();
        cancelled |= jobs_[r]->was_cancelled();
        if (!shown->sessions[r] && !jobs_[r]->was_cancelled() && failure.empty())
            failure = "Learning " + sets_[r].name + " failed: " + jobs_[r]->error();
    }
    jobs_ = {};
    ++ended_;
    if (!failure.empty()) error = failure;
    if (!failure.empty() || cancelled) return;
    try {
        std::array<run::LearnedRun*, 2> runs = {&shown->sessions[0]->run, &shown->sessions[1]->run};
        const std::size_t group = std::min(group_, runs[0]->data.groups.size() - 1);
        shown->view = request_.view_settings;
        // One x axis for both halves, from the first set's models: the same picture frame.
        if (shown->view.projection == views::Projection::result_vs_input && runs[0]->model)
            shown->view.input_x =
                views::default_input_x(*runs[0]->model, group, shown->view.output);
        for (std::size_t r = 0; r < 2; ++r) {
            // The job prepared group 0 with the request's axes; redone only when they changed.
            views::ViewCaches& caches = shown->sessions[r]->views;
            if (caches.group != group) {
                caches = views::compute_view_caches(*runs[r], group, shown->view);
            } else if (runs[r]->model) {
                caches.domains =
                    views::compute_domain_map(runs[r]->data, *runs[r]->model, group, shown->view);
            }
        }
        shown->alignment =
            views::align_by_phase(runs[0]->timeline->trace(), runs[1]->timeline->trace());
    } catch (const std::exception& problem) {
        error = std::string("Compare failed: ") + problem.what();
        return;
    }
    playback_.reset(shown->alignment.compare_steps());
    shown_ = std::move(shown);
}

views::CompareFrame CompareMode::frame(double phase) {
    std::array<views::CompareRun, 2> runs;
    for (std::size_t r = 0; r < 2; ++r) {
        LearnedSession& session = *shown_->sessions[r];
        runs[r] =
            views::CompareRun{sets_[r].name, sets_[r].options_text, &session.run, &session.views};
    }
    return views::make_compare_frame(runs, shown_->alignment, shown_->title, playback_.step(),
                                     phase);
}

std::string CompareMode::state_words() {
    if (!showing()) return "compare=0";
    const std::size_t step = playback_.step();
    const views::CompareSpan* span = shown_->alignment.span_at(step);
    const std::array<std::size_t, 2>& at = shown_->alignment.steps[step];
    return "compare=1 compare_step=" + std::to_string(step) +
           " compare_steps=" + std::to_string(shown_->alignment.compare_steps()) + " phase=" +
           std::string(
               views::learning_phase_name(span ? span->phase : views::LearningPhase::start)) +
           " a=" + sets_[0].name + " a_step=" + std::to_string(at[0]) + " b=" + sets_[1].name +
           " b_step=" + std::to_string(at[1]);
}

}  // namespace cocotte::studio
