// Learning a run on a worker thread, so the UI thread never blocks.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <cocotte/learner.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/views/views.hpp>

namespace cocotte::studio {

// What the views show: a learned run (or a preview of its points, with an empty trace and no
// model) and the views' caches for one output group.
struct LearnedSession {
    std::string title;
    run::LearnedRun run;
    views::ViewCaches views;
};

struct LearnRequest {
    std::string title;
    // The worker loads its own copy of the source: the UI keeps editing its scene.
    run::DataSource source;
    LearnOptions options;
    views::DataViewSettings view_settings;
    // Learns these rows of the source's points alone when set (a run of the Analysis panel's
    // sweep, opened in the timeline).
    std::optional<std::vector<PointIndex>> subset;
};

// One run; the destructor cancels it and joins the thread (RAII: no thread outlives it).
class LearningJob {
  public:
    explicit LearningJob(LearnRequest request);
    ~LearningJob();
    LearningJob(const LearningJob&) = delete;
    LearningJob& operator=(const LearningJob&) = delete;

    // Fraction of the current phase, and its name ("generating", "merging", ...).
    double fraction() const { return fraction_.load(std::memory_order_relaxed); }
    std::string phase() const;
    double seconds() const;  // since the job started
    bool finished() const { return finished_.load(std::memory_order_acquire); }
    void cancel() { cancel_.store(true, std::memory_order_relaxed); }
    bool cancelling() const { return cancel_.load(std::memory_order_relaxed); }

    // The generated points, all alone, once generation is done (taken once).
    std::unique_ptr<LearnedSession> take_preview();
    // After finished(): the learned session, or null with error() set (empty if cancelled).
    std::unique_ptr<LearnedSession> take_result();
    const std::string& error() const { return error_; }  // valid after finished()
    bool was_cancelled() const { return was_cancelled_; }

  private:
    class Observer;
    void run(const LearnRequest& request);
    void set_phase(std::string_view phase, double fraction);

    std::atomic<double> fraction_{0.0};
    std::atomic<bool> cancel_{false};
    std::atomic<bool> finished_{false};
    mutable std::mutex mutex_;  // guards phase_ and preview_
    std::string phase_ = "starting";
    std::unique_ptr<LearnedSession> preview_;
    // Written by the worker before finished_ is released, read by the UI after acquiring it.
    std::unique_ptr<LearnedSession> result_;
    std::string error_;
    bool was_cancelled_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::jthread thread_;  // last: starts after every member above exists
};

}  // namespace cocotte::studio
