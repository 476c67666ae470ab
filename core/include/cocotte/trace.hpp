// The step trace: every step the learner took, recorded from its observer events, and its file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <cocotte/dataset.hpp>
#include <cocotte/learn_options.hpp>
#include <cocotte/observer.hpp>

namespace cocotte {

inline constexpr const char* kTraceFormat = "cocotte-trace";
// Version 2 adds COCOTTE+'s pairs, batches, rollback steps and outliers; version 3 the steals
// tried, and writes refused pairs and steals tried as compact rows (a `rows` step holds a run of
// them); version 4 COCOTTE+'s passes (`pass` steps). A trace is written as the oldest of 3 and 4
// that holds its steps: one without passes (COCOTTE's) is byte for byte what version 3 wrote, so
// readers of version 3 still read it. Version 1 files (merges, artifacts and the classifier
// only), 2 and 3 files are still read.
inline constexpr int kTraceVersion = 4;
inline constexpr int kPassTraceVersion = 4;  // the first with `pass` steps
inline constexpr int kOldestTraceVersion = 1;

// A node COCOTTE+ built at a step (VARIANTS.md A.1): its children and functions; its points are
// its children's.
struct TraceNode {
    SetId id = 0;
    std::vector<SetId> children;         // in id order
    std::vector<DimensionModel> models;  // one per output of the group
};

// One pair COCOTTE+ popped from two top-level models (a skipped pair is not a step).
struct PlusPairStep {
    enum class Outcome { refused, merge, steal };
    std::size_t group = 0;
    Outcome outcome = Outcome::refused;
    PointIndex p = 0;  // p < q
    PointIndex q = 0;
    double distance = 0.0;
    std::vector<SetId> removed;    // T_p, T_q
    std::vector<SetId> added;      // merge: the union; steal: the thief's new node, then R
    std::vector<TraceNode> nodes;  // the nodes built at this step, by id
    std::size_t steals_tried = 0;
    // Steal only: the stolen submodel S as it was (its points and functions) and what was left.
    SetId victim = 0;
    SetId stolen = 0;
    SetId thief = 0;
    PlusChange::Remainder remainder = PlusChange::Remainder::none;
    std::vector<PointIndex> stolen_points;
    std::vector<DimensionModel> stolen_models;
    int cost_before = 0;  // sum over L of cost; merge and steal only
    int cost_after = 0;
    std::size_t roots_before = 0;
    std::size_t roots_after = 0;
};

struct TraceStep {
    // merge, artifact, classifier and (COCOTTE+) pair steps are learner steps, as is a rollback
    // step that validates an old merge; batch, the other rollback steps, outliers and the steals
    // tried (before the pair they were tried for) are events between them (see
    // counts_as_learner_step); so is the start and end of COCOTTE+'s passes.
    enum class Kind { merge, artifact, classifier, pair, batch, rollback, outliers, steal, pass };
    Kind kind = Kind::merge;
    MergeAttempt merge;            // kind == merge
    ArtifactAttempt artifact;      // kind == artifact
    ClassifierTrained classifier;  // kind == classifier
    PlusPairStep pair;             // kind == pair
    BatchAdded batch;              // kind == batch
    RollbackStep rollback;         // kind == rollback
    OutlierReport outliers;        // kind == outliers
    StealTry steal;                // kind == steal
    PlusPass pass;                 // kind == pass

    std::size_t group() const;
    // True for the steps a learner stopped after `step_limit` steps counts (PhaseContext).
    bool counts_as_learner_step() const;
};

struct Trace {
    std::size_t points = 0;
    std::vector<std::string> input_names;
    std::vector<std::string> output_names;
    std::vector<OutputGroup> groups;
    std::vector<TraceStep> steps;
    std::optional<LearnRecord> learned_with;  // the options and source, when they were recorded
};

// What a trace records beyond every learner step and event: every steal COCOTTE+ tries is a
// step of its own when asked (the studio, `learn --trace-steals`); else each pair counts them
// (`steals_tried`). An arm-2016 run tries 84 643 steals for 30 159 pairs.
enum class StealDetail { counted, recorded };

// Records a learning run; pass it as the learner's observer (it forwards nothing).
class TraceRecorder final : public LearnObserver {
  public:
    explicit TraceRecorder(const Dataset& data, StealDetail steals = StealDetail::counted);
    void merge_accepted(const MergeAttempt& attempt) override;
    void merge_refused(const MergeAttempt& attempt) override;
    void artifact_dissolved(const ArtifactAttempt& attempt) override;
    void artifact_kept(const ArtifactAttempt& attempt) override;
    void classifier_trained(const ClassifierTrained& trained) override;
    void plus_changed(const PlusChange& change) override;
    void plus_refused(const PlusChange& change) override;
    void steal_tried(const StealTry& tried) override;
    void plus_pass(const PlusPass& pass) override;
    void batch_added(const BatchAdded& added) override;
    void rollback_step(const RollbackStep& step) override;
    void outliers_found(const OutlierReport& report) override;
    const Trace& trace() const { return trace_; }
    Trace take() { return std::move(trace_); }

  private:
    Trace trace_;
    StealDetail steals_;
    std::vector<SetId> next_node_;  // per group: the first COCOTTE+ node id not yet recorded
};

// The version a trace is written as: kPassTraceVersion when it holds a pass step, else 3.
int trace_version(const Trace& trace);
std::string trace_to_json(const Trace& trace);
// Reads versions 1 to 4. Throws InputError naming `file_name` and the field for anything
// malformed.
Trace trace_from_json(const std::string& text, const std::string& file_name);
void save_trace(const Trace& trace, const std::filesystem::path& path);
Trace load_trace(const std::filesystem::path& path);

}  // namespace cocotte
