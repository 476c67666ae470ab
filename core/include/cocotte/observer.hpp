// The learner's report of every step, with stable set ids: what the trace and studio read.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <cocotte/complexity.hpp>
#include <cocotte/fit.hpp>
#include <cocotte/ids.hpp>
#include <cocotte/outliers.hpp>
#include <cocotte/plus_forest.hpp>
#include <cocotte/polynomial.hpp>

namespace cocotte {

struct MergeCandidate {
    std::size_t group = 0;
    SetId a = 0;
    SetId b = 0;
    double distance = 0.0;
};

struct MergeAttempt {
    MergeCandidate candidate;
    bool accepted = false;
    SetId merged = 0;  // the union's id, when accepted
    // Per output dimension of the group.
    std::vector<int> complexity_a;
    std::vector<int> complexity_b;
    std::vector<UnionComplexity> complexity_union;
    std::vector<int> budgets;            // comp_j(A) + comp_j(B)
    std::vector<DimensionModel> models;  // the union's, when accepted
    std::size_t failed_fits = 0;         // fits the solver could not decide
};

struct ArtifactAttempt {
    std::size_t group = 0;
    SetId set = 0;
    std::size_t points = 0;
    bool dissolved = false;
    std::vector<std::pair<PointIndex, SetId>> moves;  // where each point went, when dissolved
    // The sets that received points, with their models afterwards (ordered by id).
    std::vector<std::pair<SetId, std::vector<DimensionModel>>> updated;
    std::string reason;  // why it stayed, when kept
};

struct ClassifierTrained {
    std::size_t group = 0;
    std::vector<SetId> sets;  // the classes, in order
    int trees = 0;
};

// One popped pair COCOTTE+ evaluated (VARIANTS.md A.3): a change to a group's trees (step 4),
// a merge or a steal of submodel `stolen` from `victim` by `thief` (plus_changed), or neither
// (plus_refused: `removed` are the two models, nothing else is set).
struct PlusChange {
    enum class Kind { merge, steal };
    // What is left of the victim (A.4): one orphan kept as it is, a refit flat node, or a flat
    // node that kept the victim's functions because the refit failed.
    enum class Remainder { none, orphan, refit, fallback };
    std::size_t group = 0;
    Kind kind = Kind::merge;
    PointIndex p = 0;  // the popped pair, p < q
    PointIndex q = 0;
    double distance = 0.0;
    SetId victim = 0;  // steal only
    SetId stolen = 0;
    SetId thief = 0;
    Remainder remainder = Remainder::none;
    std::vector<SetId> removed;  // the two top-level models replaced
    std::vector<SetId> added;    // what replaced them: the union; or the thief's new node, then R
    int cost_before = 0;         // sum over L of cost, before and after
    int cost_after = 0;
    std::size_t roots_before = 0;  // |L|
    std::size_t roots_after = 0;
    std::size_t steals_tried = 0;        // submodels S looked at for this pair (A.3.3 b, c)
    const PlusForest* forest = nullptr;  // the trees after the change
};

// The remainder kind as the trace file and the explanation line spell it.
inline const char* remainder_name(PlusChange::Remainder remainder) {
    switch (remainder) {
        case PlusChange::Remainder::none:
            return "none";
        case PlusChange::Remainder::orphan:
            return "orphan";
        case PlusChange::Remainder::refit:
            return "refit";
        case PlusChange::Remainder::fallback:
            return "fallback";
    }
    return "none";
}

// One submodel S COCOTTE+ looked at as a steal while evaluating a popped pair (VARIANTS.md
// A.3.3 b, c; E's steal-tried): S taken from top-level model `victim` by top-level model `thief`,
// against the cheapest option so far. Reported before the pair's plus_changed or plus_refused.
struct StealTry {
    enum class Verdict {
        bound,          // cannot be strictly cheaper whatever the fits (each model costs n_out
                        // or more, R's exact cost when known): no fit was tried
        thief_refused,  // no family within the budgets (capped at what could win) explains V
        not_cheaper,    // cost(V) + cost(R) >= best (R is not refitted once V alone loses)
        cheaper,        // the cheapest so far: taken unless a later steal is cheaper still
    };
    std::size_t group = 0;
    SetId victim = 0;
    SetId stolen = 0;
    SetId thief = 0;
    Verdict verdict = Verdict::bound;
    int best = 0;             // the cost to beat: no change's, the merge's or a cheaper steal's
    int thief_cost = -1;      // cost(V) = cost(fit(thief, S)), when fitted
    int remainder_cost = -1;  // cost(R), when known
    PlusChange::Remainder remainder = PlusChange::Remainder::none;  // when R was made
};

// A verdict as the trace file and the explanation line spell it.
inline const char* verdict_name(StealTry::Verdict verdict) {
    switch (verdict) {
        case StealTry::Verdict::bound:
            return "bound";
        case StealTry::Verdict::thief_refused:
            return "thief-refused";
        case StealTry::Verdict::not_cheaper:
            return "not-cheaper";
        case StealTry::Verdict::cheaper:
            return "cheaper";
    }
    return "bound";
}

// A batch of rows joins a group's learner (VARIANTS.md B): rows [first_row, end_row).
struct BatchAdded {
    std::size_t group = 0;
    std::size_t batch = 0;  // 1-based
    std::size_t batches = 0;
    std::size_t first_row = 0;
    std::size_t end_row = 0;
};

// COCOTTE+'s passes over every pair (`--plus-passes`, VARIANTS.md D.5): each pass of a batch
// (or of the one go) is announced as it starts, and the batch's last pass is followed by its
// end, so a viewer can tell where a pass begins, why another one runs and why none follows. A
// pass the step limit or a cancel cut short has no end.
struct PlusPass {
    enum class Kind { started, ended };
    // Why no further pass runs: one pass is all the option asks for (the authors'), or the last
    // pass changed nothing (until-stable).
    enum class End { once, stable };
    std::size_t group = 0;
    Kind kind = Kind::started;
    std::size_t pass = 1;  // 1-based within the batch; ended: the last pass
    // started: what the previous pass changed (the reason for this one; 0 before the first);
    // ended: what the last pass changed.
    std::size_t merges = 0;
    std::size_t steals = 0;
    End end = End::once;  // ended only
};

// A pass step and an end as the trace file and the explanation line spell them.
inline const char* pass_step_name(PlusPass::Kind kind) {
    return kind == PlusPass::Kind::started ? "started" : "ended";
}
inline const char* pass_end_name(PlusPass::End end) {
    return end == PlusPass::End::stable ? "stable" : "once";
}

// One step of COCOTTE's rollback (VARIANTS.md B.2) on an old node of the merge history.
struct RollbackStep {
    enum class Kind {
        opened,       // a new point within B(m): m's children become candidates or entries
        kept,         // m stays a candidate unchanged
        validated,    // the old merge m replayed, old functions, no refit
        rolled_back,  // a child of m was first consumed by another merge: m is dropped
    };
    std::size_t group = 0;
    Kind kind = Kind::kept;
    SetId node = 0;
    double distance = 0.0;  // opened, kept: the closest new point; validated: delta(m)
    double bound = 0.0;     // opened, kept: B(m), the largest delta in m's subtree
    SetId child = 0;        // rolled back: the child consumed first (or the dropped child entry)
    SetId consumer = 0;     // rolled back: the set that consumed it (or the child entry's id)
};

struct Model;

class LearnObserver {
  public:
    virtual ~LearnObserver() = default;
    virtual void merge_tried(const MergeCandidate&) {}
    virtual void merge_accepted(const MergeAttempt&) {}
    virtual void merge_refused(const MergeAttempt&) {}
    virtual void artifact_tried(std::size_t /*group*/, SetId /*set*/) {}
    virtual void artifact_dissolved(const ArtifactAttempt&) {}
    virtual void artifact_kept(const ArtifactAttempt&) {}
    virtual void classifier_trained(const ClassifierTrained&) {}
    // Every LP solve of every fit, in order (learn --profile-lp).
    virtual void lp_solved(const LpSolveRecord&) {}
    virtual void plus_changed(const PlusChange&) {}
    virtual void plus_refused(const PlusChange&) {}
    virtual void steal_tried(const StealTry&) {}
    virtual void plus_pass(const PlusPass&) {}
    // True (the default) when merge_accepted's models must be the sets' stored models, each its
    // family's Chebyshev fit (the trace, the studio). When every observer answers false, a set's
    // stored fit is made only once something reads it (the search, artifacts, the model file),
    // and merge_accepted may carry the part's function the search kept instead.
    virtual bool records_merge_models() { return true; }
    virtual void batch_added(const BatchAdded&) {}
    virtual void rollback_step(const RollbackStep&) {}
    // True to get batch_model after every batch but the last (the last one is learn()'s
    // result): the sets so far, their artifacts removed (on a copy, COCOTTE) and a classifier.
    virtual bool wants_batch_models() { return false; }
    virtual void batch_model(std::size_t /*batch*/, const Model&) {}
    // Once per output group, before its classifier, when the options find outliers.
    virtual void outliers_found(const OutlierReport&) {}
    // `fraction` in [0, 1] of the phase, for progress bars.
    virtual void progress(std::string_view /*phase*/, double /*fraction*/) {}
    // Polled after every step; true makes learn() stop and throw LearnCancelled.
    virtual bool cancel_requested() { return false; }
};

// Forwards every event to several observers, in order; cancels when any of them asks.
class ObserverFanout final : public LearnObserver {
  public:
    explicit ObserverFanout(std::vector<LearnObserver*> observers);
    void merge_tried(const MergeCandidate& candidate) override;
    void merge_accepted(const MergeAttempt& attempt) override;
    void merge_refused(const MergeAttempt& attempt) override;
    void artifact_tried(std::size_t group, SetId set) override;
    void artifact_dissolved(const ArtifactAttempt& attempt) override;
    void artifact_kept(const ArtifactAttempt& attempt) override;
    void classifier_trained(const ClassifierTrained& trained) override;
    void lp_solved(const LpSolveRecord& record) override;
    void plus_changed(const PlusChange& change) override;
    void plus_refused(const PlusChange& change) override;
    void steal_tried(const StealTry& tried) override;
    void plus_pass(const PlusPass& pass) override;
    void batch_added(const BatchAdded& added) override;
    void rollback_step(const RollbackStep& step) override;
    bool records_merge_models() override;
    bool wants_batch_models() override;
    void batch_model(std::size_t batch, const Model& model) override;
    void outliers_found(const OutlierReport& report) override;
    void progress(std::string_view phase, double fraction) override;
    bool cancel_requested() override;

  private:
    std::vector<LearnObserver*> observers_;
};

}  // namespace cocotte
