// The full state of learning at any step, forward or backward, from a dataset and its trace.
#pragma once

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
};

struct TimelineGroupState {
    std::map<SetId, TimelineSet> sets;
    // The ids of the sets of two points or more, in id order. At the start every point is a set
    // of its own: views of tens of thousands of points walk these instead of every set.
    std::set<SetId> grouped;
    std::vector<int> total_complexity;  // per output of the group
    bool classified = false;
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

  private:
    // Applies trace_.steps[state.step] to `state`.
    void apply(TimelineState& state) const;
    TimelineState initial_state(const Dataset& data) const;

    using SharedModels = std::shared_ptr<const std::vector<DimensionModel>>;
    Trace trace_;
    // Per step, the models it installs (a union's, or the updated sets' in order), made once.
    std::vector<std::vector<SharedModels>> step_models_;
    std::size_t interval_;
    std::vector<TimelineState> keyframes_;  // keyframes_[i] is the state at i * interval_
    TimelineState current_;
};

}  // namespace cocotte
