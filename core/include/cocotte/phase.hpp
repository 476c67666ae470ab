// What the merge and artifact phases share while learning one output group.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_set>

#include <cocotte/dataset.hpp>
#include <cocotte/fit.hpp>
#include <cocotte/learn_options.hpp>
#include <cocotte/learn_stats.hpp>
#include <cocotte/linkage.hpp>
#include <cocotte/observer.hpp>
#include <cocotte/outliers.hpp>
#include <cocotte/partition.hpp>
#include <cocotte/plus_forest.hpp>

namespace cocotte {

// COCOTTE's merge trees, kept while learning in batches (VARIANTS.md B.2): every accepted merge
// as a binary node, with its set as it was made (points and functions: a replayed node is that
// same set, not refitted).
class MergeHistory {
  public:
    struct Node {
        SetId children[2] = {0, 0};  // the two sets merged
        float delta = 0.0f;          // their distance when merged (the pair's key)
        float bound = 0.0f;          // B(m): the largest delta in the node's subtree
        PointSet set;
    };
    void record(SetId a, SetId b, float delta, const PointSet& merged);
    // `set`'s stored model on output `t` was fitted after the merge that made it: a node of
    // that id keeps the fit too, so a replayed or kept node does not fit it again.
    void record_fit(const PointSet& set, std::size_t t);
    // Null for a set that no merge made (a point alone).
    const Node* find(SetId id) const;
    // Refused pairs, by id: an id is always the same set (new sets get new ids, a replayed node
    // is the old set), and the same two sets are refused again, so a later batch skips them.
    void record_refusal(SetId a, SetId b);
    bool refused(SetId a, SetId b) const;

  private:
    static std::uint64_t code(SetId a, SetId b) {
        return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    }
    std::map<SetId, Node> nodes_;
    std::unordered_set<std::uint64_t> refused_;
};

struct PhaseContext {
    const Dataset& data;
    std::size_t group_index;
    const OutputGroup& group;
    const PointDistance& distance;
    const FitContext& fit;
    LearnObserver* observer;  // may be null
    LearnStats& stats;
    SetId next_id;  // ids of new sets are handed out in creation order
    // Every merge attempt, artifact attempt, COCOTTE+ pair evaluated (not skipped), replayed
    // old merge (batches) and classifier training is one step; learning
    // stops once `step_limit` steps are taken (a replay test, the studio's cancel).
    std::size_t& steps_taken;
    std::size_t step_limit;
    RefusalMemory* refusals = nullptr;  // the run's proved refusals (complexity.hpp)
    MergeHistory* history = nullptr;    // learning in batches: every accepted merge is recorded

    bool out_of_steps() const {
        return steps_taken >= step_limit || (observer && observer->cancel_requested());
    }
};

// Step 1a: every point alone, then closest pairs first, merged when the rule holds.
// The first `count` points (all of them when omitted), each alone.
Partition initial_partition(const Dataset& data, const OutputGroup& group, std::size_t count);
inline Partition initial_partition(const Dataset& data, const OutputGroup& group) {
    return initial_partition(data, group, data.size());
}
void run_merge_phase(PhaseContext& context, Partition& partition);

// One merge attempt of sets `a` and `b` at `distance` (a step, with its observer events): on
// success both leave `partition` and their union joins it under the returned new id.
std::optional<SetId> attempt_merge(PhaseContext& context, Partition& partition, SetId a, SetId b,
                                   double distance);

// Makes `set`'s stored model on output `t` of `group` its family's Chebyshev fit when it is
// still the part's function a merge kept (PointSet::unfitted); `history`, when given, keeps
// the fit with the set's node.
void fit_stored_model(const Dataset& data, const OutputGroup& group, const FitContext& fit,
                      MergeHistory* history, PointSet& set, std::size_t t);
// The same for every output of every set: the sets a learner hands on (artifacts, a model).
void fit_stored_models(const Dataset& data, const OutputGroup& group, const FitContext& fit,
                       MergeHistory* history, Partition& partition);

// COCOTTE's next batch (VARIANTS.md B.2): the points [old_count, new_count) join `partition`,
// the old sets those points come within B(m) of are opened, their old merges replayed while
// nothing new took a side first, then every candidate pair as in the merge phase. Needs
// `context.history`; `context.distance` covers at least the first new_count points.
void run_rollback_batch(PhaseContext& context, Partition& partition, std::size_t old_count,
                        std::size_t new_count);

// Step 1b: sets whose points can all be rehomed without raising the total complexity are
// dissolved, smallest set first (ties by id), until a full pass dissolves nothing.
void remove_artifacts(PhaseContext& context, Partition& partition, bool use_filter);

// COCOTTE+ (VARIANTS.md A.3-A.5): every pair of points in different top-level models, once,
// closest first; a merge, or a strictly cheaper steal of a submodel. Replaces both steps above.
// Over the pairs of the forest's points so far (its added points, PlusForest::add_points); once,
// or again until a whole pass changes nothing.
void run_plus_phase(PhaseContext& context, PlusForest& forest,
                    PlusPasses passes = PlusPasses::once);

// After either: the points of sets of at most `max_points` points that no larger set takes in
// under the rule for one point (README, "Outliers"). Reads the partition, changes nothing.
OutlierReport find_outliers(PhaseContext& context, const Partition& partition,
                            std::size_t max_points);

// Removes the report's sets: their outliers leave the partition, their other points join the
// closest larger set that takes them in. Records the moves and updated models in `report`.
void drop_outliers(PhaseContext& context, Partition& partition, OutlierReport& report);

}  // namespace cocotte
