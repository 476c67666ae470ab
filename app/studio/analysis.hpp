// The Analysis panel's state: a sweep of the current data (its learning curves) on worker
// threads, and the run of a curve point opened in the timeline. The sweep is the one
// `cocotte sweep` runs (cocotte/run/sweep_runner.hpp): each run learns a seeded subset of n of
// the source's points with a variant's options and is scored on test data of the same kind.
#pragma once

#include <atomic>
#include <chrono>
#include <cocotte/run/sweep_runner.hpp>
#include <cocotte/views/curves.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "learning_job.hpp"

namespace cocotte::studio {

class Session;

// What the user chooses in the panel. Text fields are kept as typed and checked by Run.
struct AnalysisSettings {
    // The subset sizes, e.g. "10,20,30"; empty: a quarter, a half and three quarters of the
    // points (rounded down, at least 2).
    std::string points;
    int repeats = 5;
    std::uint64_t seed = 1;  // the subsets' seed, as `cocotte sweep --seed`
    // A scene's test data: the same scene and parameters generated with another scene seed
    // (empty: the scene's seed + 1) and this many points (empty: as many as the training).
    std::optional<std::uint64_t> test_scene_seed;
    std::optional<int> test_points;
    // An import's test data: a held-out CSV and its structure file (required for an import).
    std::string test_csv;
    std::string test_structure;
    // One `NAME=LEARN OPTIONS` per line, beside `default` (the learner's defaults), as
    // `cocotte sweep --variant`.
    std::string variants = "euclidean=--metric euclidean";
    std::vector<std::string> baselines = {"nearest-neighbour"};  // in the curves' order
    // Runs learned at once; 0: the hardware's threads.
    int jobs = 0;
};

// A sweep ready to run: the source of the training points, the test data's source, the
// variants and the plan.
struct AnalysisRequest {
    std::string title;       // the source's name
    run::DataSource source;  // the training points, as the studio learns them
    run::DataSource test;    // a scene with another seed, or a held-out file
    std::string test_name;   // the test data in words, for the panel
    std::string points;      // as typed; empty: the default sizes
    std::size_t repeats = 1;
    std::uint64_t seed = 1;
    std::vector<run::Variant> variants;
    std::size_t jobs = 1;
};

// Builds the request from the settings and the source the studio would learn now. Throws
// std::invalid_argument (run::UsageError is one) naming the field for bad settings.
AnalysisRequest make_analysis_request(const AnalysisSettings& settings, const LearnRequest& base);

// `--analysis SPEC`: the sweep's options as words, e.g. `--points 10,20 --repeats 3 --seed 1
// --test-seed 2 --test-points 60 --variant "euclidean=--metric euclidean" --baseline
// nearest-neighbour --jobs 2` (an import: `--test CSV --test-structure FILE`). The variants and
// baselines are those given (none: the default variant alone). Throws std::invalid_argument
// naming --analysis and the option.
void apply_analysis_spec(const std::string& spec, AnalysisSettings& settings);

// The default sizes for `rows` training points: a quarter, a half, three quarters.
std::vector<std::size_t> default_sizes(std::size_t rows);

// A sweep on worker threads; the destructor cancels it and joins (no thread outlives it).
class AnalysisJob {
  public:
    explicit AnalysisJob(AnalysisRequest request);
    ~AnalysisJob();
    AnalysisJob(const AnalysisJob&) = delete;
    AnalysisJob& operator=(const AnalysisJob&) = delete;

    const AnalysisRequest& request() const { return request_; }
    void cancel() { cancel_.store(true); }
    bool cancelling() const { return cancel_.load(); }
    bool finished() const { return finished_.load(std::memory_order_acquire); }
    std::string phase() const;  // "generating the points", "learning", "done", "cancelled"
    std::size_t done() const { return done_.load(); }
    std::size_t total() const { return total_.load(); }
    double seconds() const;  // since the job started (frozen when it ends)
    // The time left at the pace so far; empty before the first run ends.
    std::optional<double> seconds_left() const;
    // Bumped by every finished run: the panel redraws its curves when it changes.
    std::size_t version() const { return done(); }
    // The finished runs, in task order whatever order they finished in.
    run::RunsTable runs() const;
    // The tasks and the row count of the training points (valid once done() or finished()).
    std::vector<run::SweepTask> tasks() const;
    std::size_t training_rows() const;
    const std::string& error() const { return error_; }  // valid after finished()

  private:
    void run();

    AnalysisRequest request_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> finished_{false};
    std::atomic<std::size_t> done_{0};
    std::atomic<std::size_t> total_{0};
    mutable std::mutex mutex_;  // guards everything below but thread_
    std::string phase_ = "generating the points";
    std::vector<run::SweepTask> tasks_;
    std::vector<std::optional<run::RunRow>> rows_;
    std::vector<std::string> outputs_;
    std::size_t training_rows_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::optional<std::chrono::steady_clock::time_point> end_;
    std::string error_;    // written before finished_ is released
    std::jthread thread_;  // last: starts after every member above exists
};

// The repeat of (variant, n) a click on its curve point opens: the one whose value of the
// clicked quantity (an output's complexity or error rate) is nearest the mean of its runs, the
// lowest repeat on a tie. Empty when the runs hold none of (variant, n).
std::optional<std::size_t> repeat_nearest_mean(const run::RunsTable& runs,
                                               const std::string& variant, std::size_t n,
                                               std::size_t output, views::CurveMetric metric);

// The run opened from a curve point.
struct OpenedRun {
    std::string variant;
    std::size_t n = 0;
    std::size_t repeat = 0;
    std::size_t models = 0;                // the sweep's row: the models its learned model has
    std::vector<std::int64_t> complexity;  // and its total complexity per output
};

// The panel's state between frames: the settings, the sweep, its curves and the opened run.
class Analysis {
  public:
    AnalysisSettings settings;
    bool curves_visible = false;  // the curves window over the views
    bool section_open = false;    // the side panel's section (set to open it once)
    std::string error;            // the last failure, shown in the panel until the next Run

    // Starts a sweep of the session's current source; a running one is cancelled first.
    void start(const Session& session);
    void cancel();
    // Drops the replaced sweeps whose threads have ended; call once a frame.
    void poll();
    const AnalysisJob* job() const { return job_.get(); }
    bool running() const { return job_ && !job_->finished(); }
    // The curves of the finished runs (rebuilt when a run finishes); empty without a sweep.
    const views::CurvesData& curves();
    // Opens the run of a curve point in the session's timeline: the repeat nearest the mean
    // (repeat_nearest_mean), learned from the same subset with the variant's options. A
    // baseline has no timeline: says so in `error`.
    void open(const views::CurvePointHit& hit, Session& session);
    const std::optional<OpenedRun>& opened() const { return opened_; }
    // Where the curves were last drawn, for a script's `boxes` lines.
    std::optional<views::Rect> drawn_rect;

  private:
    std::unique_ptr<AnalysisJob> job_;
    // Replaced sweeps, cancelled, until their threads end: joining at once could block the UI
    // for a baseline's fit, which does not poll the cancel flag.
    std::vector<std::unique_ptr<AnalysisJob>> retiring_;
    views::CurvesData curves_;
    std::size_t generation_ = 0;  // counts the sweeps started
    std::size_t curves_generation_ = 0;
    std::size_t curves_version_ = 0;  // the job's version() + 1 the curves are of; 0: none
    std::optional<OpenedRun> opened_;
};

}  // namespace cocotte::studio
