// The pipeline for every output group: merge, remove artifacts, train the classifier.
#include <cocotte/learner.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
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
    // Only COCOTTE+ says its mode: COCOTTE's text stays what earlier files hold.
    if (options.mode != LearnMode::cocotte) text << " mode=" << to_string(options.mode);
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

// The forest from inputs to set id, on the points the partition holds (all of them, unless
// outliers were dropped).
Classifier train_classifier(const Dataset& data, const Partition& partition,
                            const ForestOptions& forest) {
    std::vector<PointIndex> points;
    std::vector<SetId> labels(data.size());
    for (const auto& [id, set] : partition) {
        for (PointIndex p : set.points) labels[p] = id;
        points.insert(points.end(), set.points.begin(), set.points.end());
    }
    if (points.size() == data.size()) return Classifier::train(data.inputs, labels, forest);
    std::sort(points.begin(), points.end());
    Eigen::MatrixXd inputs(static_cast<Eigen::Index>(points.size()), data.inputs.cols());
    std::vector<SetId> kept_labels;
    for (std::size_t row = 0; row < points.size(); ++row) {
        inputs.row(static_cast<Eigen::Index>(row)) = data.inputs.row(points[row]);
        kept_labels.push_back(labels[points[row]]);
    }
    return Classifier::train(inputs, kept_labels, forest);
}

struct GroupRun {
    Partition partition;
    std::optional<Classifier> classifier;  // when learning got that far
};

struct Run {
    std::vector<GroupRun> groups;
    bool complete = true;
};

Run run_pipeline(const Dataset& data, const LearnOptions& options, LearnObserver* observer,
                 LearnStats& stats, std::size_t step_limit) {
    data.validate();
    if (data.size() == 0) throw std::invalid_argument("learn: the dataset has no points");
    if (options.trees < 1) throw std::invalid_argument("learn: --trees must be at least 1");
    FitCounters counters;
    std::optional<ObserverLpSink> lp_sink;
    if (observer) lp_sink.emplace(*observer);
    FitContext fit{options.backend ? options.backend : make_glpk_backend(), options.reference_fit,
                   &counters, lp_sink ? &*lp_sink : nullptr, FitPhase::merging};
    if (observer) fit.cancel_requested = [observer] { return observer->cancel_requested(); };
    RefusalMemory refusals;
    std::size_t steps_taken = 0;
    Run run;
    for (std::size_t g = 0; g < data.groups.size(); ++g) {
        const OutputGroup& group = data.groups[g];
        GroupRun result{initial_partition(data, group), std::nullopt};
        const PointDistance distance(data, group, options.distance);
        PhaseContext context{data,        g,          group,    distance,
                             fit,         observer,   stats,    static_cast<SetId>(data.size()),
                             steps_taken, step_limit, &refusals};
        if (options.mode == LearnMode::cocotte_plus) {
            // No artifact elimination: stealing is what dissolves frontier sets (VARIANTS.md A.5).
            PlusForest forest(data, group);
            run_plus_phase(context, forest);
            result.partition = forest.partition();
        } else {
            run_merge_phase(context, result.partition);
            remove_artifacts(context, result.partition, options.artifact_filter);
        }
        if (!context.out_of_steps() && (options.find_outliers || options.drop_outliers)) {
            handle_outliers(context, options, result.partition);
        }
        if (!context.out_of_steps()) {
            ++steps_taken;
            ForestOptions forest;
            forest.trees = options.trees;
            forest.seed = options.forest_seed;
            result.classifier = train_classifier(data, result.partition, forest);
            if (observer) {
                observer->classifier_trained(
                    ClassifierTrained{g, result.classifier->classes(), result.classifier->trees()});
            }
        } else {
            run.complete = false;
        }
        run.groups.push_back(std::move(result));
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

    Model model;
    model.input_names = data.input_names;
    model.output_names = data.output_names;
    model.training_points = data.size();
    model.options = describe_options(options);
    for (std::size_t g = 0; g < run.groups.size(); ++g) {
        GroupModel group;
        group.outputs = data.groups[g].outputs;
        for (auto& [id, set] : run.groups[g].partition) {
            group.skills.push_back(Skill{id, std::move(set.points), std::move(set.models)});
        }
        group.classifier = std::move(*run.groups[g].classifier);
        model.groups.push_back(std::move(group));
    }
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
