// Explore mode: the active exploration of `cocotte explore` (cocotte/run/explore.hpp) run on a
// worker thread over the studio's current scene. After every round the worker publishes a
// snapshot (the rounds so far, their learning curves and the last model's domains); the UI
// thread only draws the latest one, so the studio never waits for a round.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <cocotte/learn_options.hpp>
#include <cocotte/run/explore.hpp>
#include <cocotte/views/curves.hpp>
#include <cocotte/views/views.hpp>

namespace cocotte::studio {

class Session;

// What the user chooses in the panel: the command's options.
struct ExploreChoices {
    run::ExploreSettings settings;      // budget, start, batch, seed
    std::string strategy = "frontier";  // frontier, random or both, as `cocotte explore`
    std::size_t test_points = run::kDefaultExploreTestPoints;
    std::uint64_t test_seed = run::kDefaultExploreTestSeed;
    // Written after every round as `cocotte explore -o DIR` writes it (no curve.png); empty: none.
    std::string output;
    // Waits after this round (0: the random start) until resumed; empty: runs through.
    std::optional<std::size_t> pause_after;
};

// "frontier", "random", "both".
const std::vector<std::string>& explore_strategy_choices();
// The strategies a choice runs, in order. Throws std::invalid_argument for an unknown name.
std::vector<run::ExploreStrategy> explore_strategies(const std::string& choice);

// `--explore SPEC`: the command's options as words, e.g. `--budget 120 --start 40 --batch 20
// --strategy both --seed 3 --test-points 500 --test-seed 1000 -o DIR`, plus `--pause-after K`.
// Options left out keep their value in `choices`. Throws std::invalid_argument naming --explore
// and the option.
void apply_explore_spec(const std::string& spec, ExploreChoices& choices);

// An exploration ready to run: a registered scene and its parameters, the learner's options.
// It runs what `cocotte explore --seed S --forest-seed F` runs, S the choices' seed and F the
// options' forest seed (the command's --seed alone seeds the forest too).
struct ExploreRequest {
    std::string scene;
    std::map<std::string, double> parameters;
    LearnOptions options;
    ExploreChoices choices;
    // The inputs the snapshots plot (x, y) with the domains between them; empty: chosen from
    // round 0's model (x: the input most of its models depend on, y: the first other one) and
    // kept for every round.
    std::optional<std::size_t> input_x;
    std::optional<std::size_t> input_y;
};

// What the UI draws; made by the worker after every round, never changed after.
struct ExploreSnapshot {
    // One per strategy started, in order; the last is the one running (or the last run).
    std::vector<run::ExploreProgress> strategies;
    std::vector<std::string> input_names;
    std::vector<scenes::InputRange> ranges;
    views::CurvesData curves;  // every strategy's rounds, error and complexity per experiment
    // Per strategy: its last model's skills of group 0 (in the model's order) and their domains
    // over the plotted inputs, the other inputs at their medians.
    struct Plane {
        std::optional<views::DomainMap> domains;
        std::vector<SetId> skills;
    };
    std::vector<Plane> planes;
    std::size_t input_x = 0;
    std::size_t input_y = 1;
};

// One exploration on a worker thread; the destructor cancels it and joins (no thread outlives
// it). A cancel stops the round being learned at once and keeps the rounds finished.
class ExploreJob {
  public:
    // Throws std::invalid_argument for bad settings, an unknown scene or one that cannot run
    // chosen experiments, before any thread starts.
    explicit ExploreJob(ExploreRequest request);
    ~ExploreJob();
    ExploreJob(const ExploreJob&) = delete;
    ExploreJob& operator=(const ExploreJob&) = delete;

    const ExploreRequest& request() const { return request_; }
    void cancel();
    bool cancelling() const { return cancel_.load(); }
    // Pauses after the round being learned (the worker waits between rounds), or resumes.
    void set_paused(bool paused);
    bool pause_requested() const;
    // True while the worker waits between rounds.
    bool paused() const { return waiting_.load(); }
    bool finished() const { return finished_.load(std::memory_order_acquire); }
    // The latest snapshot (null before the first round ends); `version` counts them.
    std::shared_ptr<const ExploreSnapshot> snapshot() const;
    std::size_t version() const { return version_.load(); }
    // "generating the test set", "learning", "paused", "done", "cancelled", "failed".
    std::string phase() const;
    double seconds() const;  // since the job started (frozen when it ends)
    // Rounds and experiments of every strategy, finished and planned.
    std::size_t rounds_done() const { return rounds_done_.load(); }
    std::size_t rounds_total() const;
    std::size_t experiments_done() const { return experiments_done_.load(); }
    std::size_t experiments_total() const;
    const std::string& error() const { return error_; }  // valid after finished()

    // Recomputes the snapshot's domains over other inputs (the user's axes), on the UI thread.
    static std::shared_ptr<const ExploreSnapshot> with_axes(const ExploreSnapshot& snapshot,
                                                            std::size_t input_x,
                                                            std::size_t input_y);

  private:
    void run();
    void publish(const std::vector<run::ExploreProgress>& done);
    // In the round callback: waits while paused (or at the request's pause round), until
    // resumed or cancelled.
    void wait_if_paused(std::size_t round);

    ExploreRequest request_;
    std::vector<run::ExploreStrategy> strategies_;
    std::unique_ptr<scenes::Scene> scene_;  // the worker's own copy
    std::optional<std::size_t> input_x_;    // the worker's: the request's, or from round 0
    std::optional<std::size_t> input_y_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> finished_{false};
    std::atomic<bool> waiting_{false};
    std::atomic<std::size_t> version_{0};
    std::atomic<std::size_t> rounds_done_{0};
    std::atomic<std::size_t> experiments_done_{0};
    mutable std::mutex mutex_;  // guards everything below but thread_
    std::condition_variable resume_;
    bool pause_ = false;
    std::string phase_ = "generating the test set";
    std::shared_ptr<const ExploreSnapshot> snapshot_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::optional<std::chrono::steady_clock::time_point> end_;
    std::string error_;    // written before finished_ is released
    std::jthread thread_;  // last: starts after every member above exists
};

// The panel's state between frames: the choices, the job and what the window shows.
class ExploreMode {
  public:
    ExploreChoices choices;
    bool visible = false;       // the Explore window over the views
    bool section_open = false;  // the side panel's section (set to open it once)
    std::string error;          // the last failure to start, shown until the next start
    // The plotted inputs the user chose (empty: the job's own); applied to the next snapshot.
    std::optional<std::size_t> input_x;
    std::optional<std::size_t> input_y;

    // Explores the session's current scene with its parameters and learner options; a running
    // exploration is cancelled first. An imported dataset cannot run experiments: says so.
    void start(const Session& session);
    void cancel();
    // Drops replaced jobs whose threads have ended; call once a frame.
    void poll();
    const ExploreJob* job() const { return job_.get(); }
    ExploreJob* job() { return job_.get(); }
    // Running and not waiting between rounds: what a script's `wait` waits for.
    bool busy() const { return job_ && !job_->finished() && !job_->paused(); }
    // The snapshot to draw, with the domains over the chosen inputs; null before a round.
    std::shared_ptr<const ExploreSnapshot> shown();
    // The strategy the inputs plot shows (an index into the snapshot's strategies); past the
    // last: the last, the one running.
    std::size_t shown_strategy = static_cast<std::size_t>(-1);
    // Where the window last drew its plots, for a script's `boxes` lines.
    std::optional<views::Rect> drawn_inputs;
    std::optional<views::Rect> drawn_curves;

    // "explore=0", or "explore=1 explore_phase=... explore_rounds=R/T explore_experiments=E/B
    // explore_strategy=..." for the script's state line.
    std::string state_words() const;

  private:
    std::unique_ptr<ExploreJob> job_;
    std::vector<std::unique_ptr<ExploreJob>> retiring_;
    std::shared_ptr<const ExploreSnapshot> shown_;
    std::size_t shown_version_ = 0;
    std::size_t shown_generation_ = 0;
    std::size_t generation_ = 0;  // counts the explorations started
};

}  // namespace cocotte::studio
