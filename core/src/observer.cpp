// Fan-out of learner events to several observers.
#include <cocotte/observer.hpp>

namespace cocotte {

ObserverFanout::ObserverFanout(std::vector<LearnObserver*> observers)
    : observers_(std::move(observers)) {}

void ObserverFanout::merge_tried(const MergeCandidate& candidate) {
    for (auto* o : observers_) o->merge_tried(candidate);
}
void ObserverFanout::merge_accepted(const MergeAttempt& attempt) {
    for (auto* o : observers_) o->merge_accepted(attempt);
}
void ObserverFanout::merge_refused(const MergeAttempt& attempt) {
    for (auto* o : observers_) o->merge_refused(attempt);
}
void ObserverFanout::artifact_tried(std::size_t group, SetId set) {
    for (auto* o : observers_) o->artifact_tried(group, set);
}
void ObserverFanout::artifact_dissolved(const ArtifactAttempt& attempt) {
    for (auto* o : observers_) o->artifact_dissolved(attempt);
}
void ObserverFanout::artifact_kept(const ArtifactAttempt& attempt) {
    for (auto* o : observers_) o->artifact_kept(attempt);
}
void ObserverFanout::classifier_trained(const ClassifierTrained& trained) {
    for (auto* o : observers_) o->classifier_trained(trained);
}
void ObserverFanout::lp_solved(const LpSolveRecord& record) {
    for (auto* o : observers_) o->lp_solved(record);
}

void ObserverFanout::plus_changed(const PlusChange& change) {
    for (auto* o : observers_) o->plus_changed(change);
}

void ObserverFanout::plus_refused(const PlusChange& change) {
    for (auto* o : observers_) o->plus_refused(change);
}

void ObserverFanout::steal_tried(const StealTry& tried) {
    for (auto* o : observers_) o->steal_tried(tried);
}

void ObserverFanout::plus_pass(const PlusPass& pass) {
    for (auto* o : observers_) o->plus_pass(pass);
}

void ObserverFanout::batch_added(const BatchAdded& added) {
    for (auto* o : observers_) o->batch_added(added);
}
void ObserverFanout::rollback_step(const RollbackStep& step) {
    for (auto* o : observers_) o->rollback_step(step);
}
bool ObserverFanout::records_merge_models() {
    bool recorded = false;
    for (auto* o : observers_) recorded = o->records_merge_models() || recorded;
    return recorded;
}
bool ObserverFanout::wants_batch_models() {
    bool wanted = false;
    for (auto* o : observers_) wanted = o->wants_batch_models() || wanted;
    return wanted;
}
void ObserverFanout::batch_model(std::size_t batch, const Model& model) {
    for (auto* o : observers_) {
        if (o->wants_batch_models()) o->batch_model(batch, model);
    }
}
void ObserverFanout::outliers_found(const OutlierReport& report) {
    for (auto* o : observers_) o->outliers_found(report);
}

void ObserverFanout::progress(std::string_view phase, double fraction) {
    for (auto* o : observers_) o->progress(phase, fraction);
}
bool ObserverFanout::cancel_requested() {
    bool cancel = false;
    for (auto* o : observers_) cancel = o->cancel_requested() || cancel;
    return cancel;
}

}  // namespace cocotte
