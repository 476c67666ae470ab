// The full state of learning at any step, forward or backward, from a dataset and its trace.
#pragma once

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include <cocotte/dataset.hpp>
#include <cocotte/trace.hpp>

namespace cocotte {

struct TimelineSet {
    SetId id = 0;
    std::vector<PointIndex> points;  // sorted
    // Shared with the trace step that made them: a state copy does not copy forms.
    std::shared_ptr<const std::vector<DimensionModel>> models;
    // The sets it was made of (a merge's two, a COCOTTE+ node's submodels), in id order; empty
    // for a point alone. Timeline::node gives each as it was made.
    std::vector<SetId> children{};
};

struct TimelineGroupState {
    std::map<SetId, TimelineSet> sets;
    // The ids of the sets of two points or more, in id order. At the start every point is a set
    // of its own: views of tens of thousands of points walk these instead of every set.
    std::set<SetId> grouped;
    std::vector<int> total_complexity;  // per output of the group
    bool classified = false;
    // Learning in batches: the latest batch begun (1-based; 0 before the first or in one go), of
    // how many (known from the start: 0 only in one go), and the rows learned from so far. The
    // later rows are alone in `sets` but not yet data: views do not draw them (`added`).
    std::size_t batch = 0;
    std::size_t batches = 0;
    std::size_t rows = 0;
    bool added(PointIndex p) const { return batches == 0 || p < rows; }
    // How many of the data's `points` rows are not added yet (each alone in `sets`).
    std::size_t rows_to_come(std::size_t points) const {
        return batches == 0 ? 0 : points - std::min(rows, points);
    }
    // COCOTTE+'s passes (traces of version 4): the latest pass begun, 1-based within its batch
    // (0 before the first), whether its end was passed (no further pass in this batch), and the
    // merges and steals of its pairs so far.
    std::size_t pass = 0;
    bool passes_ended = false;
    std::size_t pass_merges = 0;
    std::size_t pass_steals = 0;
    // The outliers found (sorted), once the outlier step is passed; dropped ones are in no set.
    std::vector<PointIndex> outliers;
    bool outliers_dropped = false;
};

// The set that holds point `p`, or null when no set does.
const TimelineSet* set_holding(const TimelineGroupState& state, PointIndex p);

struct TimelineState {
    std::size_t step = 0;  // steps applied: 0 is every point alone
    std::vector<TimelineGroupState> groups;
};

// Seeking costs at most one keyframe interval of steps forward from the nearest keyframe.
class Timeline {
  public:
    // `keyframe_interval` 0 picks about sqrt(steps). Throws std::invalid_argument when the
    // trace does not belong to the dataset (point count, names) or is inconsistent.
    Timeline(const Dataset& data, Trace trace, std::size_t keyframe_interval = 0);

    std::size_t steps() const { return trace_.steps.size(); }
    const Trace& trace() const { return trace_; }
    // The state after the first `step` steps (clamped to steps()).
    const TimelineState& seek(std::size_t step);
    const TimelineState& state() const { return current_; }
    // The step that led to the current state, or null at step 0.
    const TraceStep* last_step() const;
    // Set `id` of group `group` as it was made (a point alone, a merge's union, a COCOTTE+ node),
    // with its children: the submodel trees of COCOTTE+, the merge history batches replay. Null
    // for an id no step made. Known for traces with COCOTTE+ pairs or batches only (others do
    // not need it: their sets are the state's).
    const TimelineSet* node(std::size_t group, SetId id) const;
    // The number of learner steps (TraceStep::counts_as_learner_step) among the first `step`.
    std::size_t learner_steps(std::size_t step) const;

  private:
    using SharedModels = std::shared_ptr<const std::vector<DimensionModel>>;

    // Applies trace_.steps[state.step] to `state`.
    void apply(TimelineState& state) const;
    TimelineState initial_state(const Dataset& data) const;
    void apply_pair(TimelineGroupState& group, const PlusPairStep& pair, std::size_t index) const;
    void apply_rollback(TimelineGroupState& group, const RollbackStep& rollback,
                        std::size_t index) const;
    void check_steal(TimelineGroupState& group, const StealTry& tried, std::size_t index) const;
    void apply_pass(TimelineGroupState& group, const PlusPass& pass, std::size_t index) const;
    void apply_outliers(TimelineGroupState& group, const OutlierReport& report,
                        std::size_t index) const;
    // The sets made by merges and COCOTTE+ nodes, from the steps alone (before any is applied).
    void build_made_sets(const TimelineState& initial);
    // A set of the registry, or the point alone; throws naming `step` when unknown.
    TimelineSet made_set(std::size_t group, SetId id, std::size_t step) const;

    Trace trace_;
    std::vector<std::vector<SharedModels>> leaf_models_;  // per group, per point
    std::vector<std::map<SetId, TimelineSet>> made_;      // per group, by id
    std::vector<std::size_t> learner_steps_;              // prefix counts, steps() + 1 of them
    // Per step, the models it installs (a union's, or the updated sets' in order), made once.
    std::vector<std::vector<SharedModels>> step_models_;
    std::size_t interval_;
    std::vector<TimelineState> keyframes_;  // keyframes_[i] is the state at i * interval_
    TimelineState current_;
};

}  // namespace cocotte
