// What the merge and artifact phases share while learning one output group.
#pragma once

#include <cocotte/dataset.hpp>
#include <cocotte/fit.hpp>
#include <cocotte/learn_stats.hpp>
#include <cocotte/linkage.hpp>
#include <cocotte/observer.hpp>
#include <cocotte/outliers.hpp>
#include <cocotte/partition.hpp>
#include <cocotte/plus_forest.hpp>

namespace cocotte {

struct PhaseContext {
    const Dataset& data;
    std::size_t group_index;
    const OutputGroup& group;
    const PointDistance& distance;
    const FitContext& fit;
    LearnObserver* observer;  // may be null
    LearnStats& stats;
    SetId next_id;  // ids of new sets are handed out in creation order
    // Every merge attempt, artifact attempt and classifier training is one step; learning
    // stops once `step_limit` steps are taken (a replay test, the studio's cancel).
    std::size_t& steps_taken;
    std::size_t step_limit;
    RefusalMemory* refusals = nullptr;  // the run's proved refusals (complexity.hpp)

    bool out_of_steps() const {
        return steps_taken >= step_limit || (observer && observer->cancel_requested());
    }
};

// Step 1a: every point alone, then closest pairs first, merged when the rule holds.
Partition initial_partition(const Dataset& data, const OutputGroup& group);
void run_merge_phase(PhaseContext& context, Partition& partition);

// Step 1b: sets whose points can all be rehomed without raising the total complexity are
// dissolved, smallest set first (ties by id), until a full pass dissolves nothing.
void remove_artifacts(PhaseContext& context, Partition& partition, bool use_filter);

// COCOTTE+ (VARIANTS.md A.3-A.5): every pair of points in different top-level models, once,
// closest first; a merge, or a strictly cheaper steal of a submodel. Replaces both steps above.
void run_plus_phase(PhaseContext& context, PlusForest& forest);

// After either: the points of sets of at most `max_points` points that no larger set takes in
// under the rule for one point (README, "Outliers"). Reads the partition, changes nothing.
OutlierReport find_outliers(PhaseContext& context, const Partition& partition,
                            std::size_t max_points);

// Removes the report's sets: their outliers leave the partition, their other points join the
// closest larger set that takes them in. Records the moves and updated models in `report`.
void drop_outliers(PhaseContext& context, Partition& partition, OutlierReport& report);

}  // namespace cocotte
