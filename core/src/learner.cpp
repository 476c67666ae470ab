// The pipeline for every output group: merge, remove artifacts, train the classifier.
#include <cocotte/learner.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <cocotte/phase.hpp>

namespace cocotte {
namespace {

std::string describe_options(const LearnOptions& options) {
    std::ostringstream text;
    text << "metric=" << to_string(options.distance.metric)
         << " outputs_in_distance=" << (options.distance.use_outputs ? "yes" : "no")
         << " seed=" << options.forest_seed << " trees=" << options.trees
         << " fit=" << (options.reference_fit ? "reference" : "active-set")
         << " artifact_filter=" << (options.artifact_filter ? "yes" : "no");
    // Only COCOTTE+ says its mode, a set depth its depth and batches their plan: the text of a
    // run with the paper's settings in one go stays what earlier files hold.
    if (options.mode != LearnMode::cocotte) text << " mode=" << to_string(options.mode);
    if (options.plus_passes != PlusPasses::once)
        text << " plus_passes=" << to_string(options.plus_passes);
    if (options.forest_depth != 0) text << " forest_depth=" << options.forest_depth;
    if (options.precision_scale != 1.0) text << " precision_scale=" << options.precision_scale;
    if (options.neighbours != 0) {
        text << " neighbours=" << options.neighbours
             << " neighbour_margin=" << options.neighbour_margin;
    }
    if (options.batches.every > 0) {
        text << " batches_every=" << options.batches.every;
    } else if (options.batches.count > 1) {
        text << " batches=" << options.batches.count;
    }
    // Only dropping changes the model; finding outliers alone leaves it as it was.
    if (options.drop_outliers) {
        text << " drop_outliers=yes outlier_max_points=" << options.outlier_max_points;
    }
    return text.str();
}

// Hands the fits' LP solves to the observer.
class ObserverLpSink final : public LpSolveSink {
  public:
    explicit ObserverLpSink(LearnObserver& observer) : observer_(observer) {}
    void lp_solved(const LpSolveRecord& record) override { observer_.lp_solved(record); }

  private:
    LearnObserver& observer_;
};

// Finds the group's outliers, tells the observer, and drops their sets when asked.
void handle_outliers(PhaseContext& context, const LearnOptions& options, Partition& partition) {
    if (options.outlier_max_points < 1) {
        throw std::invalid_argument("learn: the outliers' largest set must hold at least 1 point");
    }
    OutlierReport report = find_outliers(context, partition, options.outlier_max_points);
    report.dropped = options.drop_outliers;
    if (report.dropped) drop_outliers(context, partition, report);
    if (context.observer) context.observer->outliers_found(report);
}

struct GroupRun {
    Partition partition;
    std::optional<Classifier> classifier;  // when learning got that far
};

struct Run {
    std::vector<GroupRun> groups;
    bool complete = true;
};

Model make_model(const Dataset& data, const LearnOptions& options, std::vector<GroupRun> groups,
                 std::size_t points) {
    Model model;
    model.input_names = data.input_names;
    model.output_names = data.output_names;
    model.training_points = points;
    model.options = describe_options(options);
    for (std::size_t g = 0; g < groups.size(); ++g) {
        GroupModel group;
        group.outputs = data.groups[g].outputs;
        for (auto& [id, set] : groups[g].partition) {
            group.skills.push_back(Skill{id, std::move(set.points), std::move(set.models)});
        }
        group.classifier = std::move(*groups[g].classifier);
        if (options.neighbours != 0) {
            const std::size_t points_held = std::accumulate(
                group.skills.begin(), group.skills.end(), std::size_t{0},
                [](std::size_t sum, const Skill& s) { return sum + s.points.size(); });
            // A rule over fewer points than asked for asks all of them.
            group.neighbour_rule = NeighbourRule::build(data, data.groups[g], group.skills,
                                                        std::min(options.neighbours, points_held),
                                                        options.neighbour_margin);
        }
        model.groups.push_back(std::move(group));
    }
    return model;
}

// The forest from inputs to set id, on the points the partition holds: every point, the first
// rows after a batch, or all but the dropped outliers.
Classifier train_classifier(const Dataset& data, const LearnOptions& options,
                            const Partition& partition) {
    ForestOptions forest;
    forest.trees = options.trees;
    forest.max_depth = options.forest_depth;
    forest.seed = options.forest_seed;
    std::vector<PointIndex> points;
    std::vector<SetId> labels(data.size());
    for (const auto& [id, set] : partition) {
        for (PointIndex p : set.points) labels[p] = id;
        points.insert(points.end(), set.points.begin(), set.points.end());
    }
    if (points.size() == data.size()) {
        return Classifier::train(data.inputs, labels, forest, options.threads);
    }
    std::sort(points.begin(), points.end());
    Eigen::MatrixXd inputs(static_cast<Eigen::Index>(points.size()), data.inputs.cols());
    std::vector<SetId> kept_labels;
    for (std::size_t row = 0; row < points.size(); ++row) {
        inputs.row(static_cast<Eigen::Index>(row)) = data.inputs.row(points[row]);
        kept_labels.push_back(labels[points[row]]);
    }
    return Classifier::train(inputs, kept_labels, forest, options.threads);
}

// One output group's learner across batches: COCOTTE's sets and merge history, or COCOTTE+'s
// trees.
struct GroupLearner {
    Partition partition;
    MergeHistory history;
    std::optional<PlusForest> forest;
    std::size_t points = 0;  // learned so far: the first `points` rows
};

// The sets so far as a finished run would leave them: COCOTTE's artifacts removed on a copy
// (the next batch opens the raw merge results, as the authors' "normal" mode does).
GroupRun finish_copy(const Dataset& data, const LearnOptions& options, const FitContext& fit,
                     RefusalMemory& refusals, std::size_t g, const GroupLearner& learner) {
    GroupRun result;
    if (learner.forest) {
        result.partition = learner.forest->partition();
    } else {
        result.partition = learner.partition;
        const PointDistance distance(data, data.groups[g], options.distance);
        LearnStats uncounted;  // the run's stats count the run's own steps only
        std::size_t steps = 0;
        PhaseContext context{data,
                             g,
                             data.groups[g],
                             distance,
                             fit,
                             nullptr,
                             uncounted,
                             0,
                             steps,
                             std::numeric_limits<std::size_t>::max(),
                             &refusals};
        remove_artifacts(context, result.partition, options.artifact_filter);
    }
    result.classifier = train_classifier(data, options, result.partition);
    return result;
}

Run run_pipeline(const Dataset& given, const LearnOptions& options, LearnObserver* observer,
                 LearnStats& stats, std::size_t step_limit) {
    given.validate();
    if (!(options.precision_scale >= kMinPrecisionScale &&
          options.precision_scale <= kMaxPrecisionScale)) {
        throw std::invalid_argument("learn: the precision scale must be from 0.001 to 10");
    }
    // Every phase reads the precisions from the data, so the learner sees them scaled.
    std::optional<Dataset> scaled;
    if (options.precision_scale != 1.0) {
        scaled.emplace(given);
        scaled->precisions *= options.precision_scale;
    }
    const Dataset& data = scaled ? *scaled : given;
    if (data.size() == 0) throw std::invalid_argument("learn: the dataset has no points");
    if (options.trees < 1) throw std::invalid_argument("learn: --trees must be at least 1");
    const std::vector<std::size_t> ends = batch_ends(data.size(), options.batches);
    const bool batched = ends.size() > 1;
    FitCounters counters;
    std::optional<ObserverLpSink> lp_sink;
    if (observer) lp_sink.emplace(*observer);
    FitContext fit{options.backend ? options.backend : make_glpk_backend(), options.reference_fit,
                   &counters, lp_sink ? &*lp_sink : nullptr, FitPhase::merging};
    if (observer) fit.cancel_requested = [observer] { return observer->cancel_requested(); };
    RefusalMemory refusals;
    std::size_t steps_taken = 0;
    std::vector<GroupLearner> learners(data.groups.size());
    // Per group, new sets get ids from data.size() on, in every batch: one batch is one go.
    std::vector<SetId> next_ids(data.groups.size(), static_cast<SetId>(data.size()));
    Run run;
    for (std::size_t k = 0; k < ends.size(); ++k) {
        const bool last = k + 1 == ends.size();
        const std::size_t end = ends[k];
        for (std::size_t g = 0; g < data.groups.size(); ++g) {
            const OutputGroup& group = data.groups[g];
            GroupLearner& learner = learners[g];
            if (observer && batched) {
                observer->batch_added(BatchAdded{g, k + 1, ends.size(), learner.points, end});
            }
            const PointDistance distance(data, group, options.distance);
            PhaseContext context{data,  g,           group,       distance,   fit,      observer,
                                 stats, next_ids[g], steps_taken, step_limit, &refusals};
            if (batched) context.history = &learner.history;
            if (options.mode == LearnMode::cocotte_plus) {
                // No artifact elimination: stealing is what dissolves frontier sets (VARIANTS.md
                // A.5). A batch adds its points and reruns stealing over all pairs (B.1).
                if (!learner.forest) {
                    learner.forest.emplace(data, group, end);
                } else {
                    learner.forest->add_points(end);
                }
                run_plus_phase(context, *learner.forest, options.plus_passes);
            } else if (k == 0) {
                // The first batch learns its points as in one go (the queue over them only).
                learner.partition = initial_partition(data, group, end);
                if (end == data.size()) {
                    run_merge_phase(context, learner.partition);
                } else {
                    const PointDistance head(data.head(end), group, options.distance);
                    PhaseContext first{data,        g,          group,     head,
                                       fit,         observer,   stats,     next_ids[g],
                                       steps_taken, step_limit, &refusals, &learner.history};
                    run_merge_phase(first, learner.partition);
                    context.next_id = first.next_id;
                }
            } else {
                run_rollback_batch(context, learner.partition, learner.points, end);
            }
            next_ids[g] = context.next_id;
            learner.points = end;
            if (!last) continue;
            GroupRun result;
            if (learner.forest) {
                result.partition = learner.forest->partition();
            } else {
                // Artifacts after the last batch only, as the authors' executable. They read
                // every set's models, as the model file does: all are fitted now.
                result.partition = std::move(learner.partition);
                fit_stored_models(data, group, fit, nullptr, result.partition);
                remove_artifacts(context, result.partition, options.artifact_filter);
            }
            if (!context.out_of_steps() && (options.find_outliers || options.drop_outliers)) {
                handle_outliers(context, options, result.partition);
            }
            if (!context.out_of_steps()) {
                ++steps_taken;
                result.classifier = train_classifier(data, options, result.partition);
                if (observer) {
                    observer->classifier_trained(ClassifierTrained{g, result.classifier->classes(),
                                                                   result.classifier->trees()});
                }
            } else {
                run.complete = false;
            }
            run.groups.push_back(std::move(result));
        }
        if (last || !observer || !observer->wants_batch_models()) continue;
        if (steps_taken >= step_limit || observer->cancel_requested()) continue;
        std::vector<GroupRun> groups;
        for (std::size_t g = 0; g < data.groups.size(); ++g) {
            // The model after the batch shows every set's fit; the history keeps them for the
            // next batch's kept and replayed sets.
            fit_stored_models(data, data.groups[g], fit, &learners[g].history,
                              learners[g].partition);
            groups.push_back(finish_copy(data, options, fit, refusals, g, learners[g]));
        }
        observer->batch_model(k + 1, make_model(data, options, std::move(groups), end));
    }
    stats.lp_solves = counters.lp_solves;
    stats.fits = counters.fits;
    stats.failed_fits = counters.failures;
    return run;
}

}  // namespace

Model learn(const Dataset& data, const LearnOptions& options, LearnObserver* observer,
            LearnStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    LearnStats local;
    Run run = run_pipeline(data, options, observer, local, std::numeric_limits<std::size_t>::max());
    if (!run.complete) throw LearnCancelled();

    Model model = make_model(data, options, std::move(run.groups), data.size());
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (stats) *stats = local;
    return model;
}

std::vector<Partition> partitions_after(const Dataset& data, const LearnOptions& options,
                                        std::size_t steps) {
    LearnStats stats;
    Run run = run_pipeline(data, options, nullptr, stats, steps);
    std::vector<Partition> partitions;
    for (auto& group : run.groups) partitions.push_back(std::move(group.partition));
    return partitions;
}

}  // namespace cocotte
