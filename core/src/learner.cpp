// The pipeline for every output group: merge, remove artifacts, train the classifier.
#include <cocotte/learner.hpp>

#include <chrono>
#include <sstream>
#include <stdexcept>

#include <cocotte/phase.hpp>

namespace cocotte {
namespace {

std::string describe_options(const LearnOptions& options) {
    std::ostringstream text;
    text << "metric=" << to_string(options.distance.metric)
         << " outputs_in_distance=" << (options.distance.use_outputs ? "yes" : "no")
         << " seed=" << options.seed << " trees=" << options.trees
         << " fit=" << (options.reference_fit ? "reference" : "active-set")
         << " artifact_filter=" << (options.artifact_filter ? "yes" : "no");
    return text.str();
}

GroupModel learn_group(const Dataset& data, std::size_t group_index, const LearnOptions& options,
                       const FitContext& fit, LearnObserver* observer, LearnStats& stats) {
    const OutputGroup& group = data.groups[group_index];
    const PointDistance distance(data, group, options.distance);
    PhaseContext context{data, group_index, group, distance,
                         fit,  observer,    stats, static_cast<SetId>(data.size())};
    Partition partition = initial_partition(data, group);
    run_merge_phase(context, partition);
    remove_artifacts(context, partition, options.artifact_filter);

    GroupModel model;
    model.outputs = group.outputs;
    std::vector<SetId> labels(data.size());
    for (auto& [id, set] : partition) {
        for (PointIndex p : set.points) labels[p] = id;
        model.skills.push_back(Skill{id, std::move(set.points), std::move(set.models)});
    }
    ForestOptions forest;
    forest.trees = options.trees;
    forest.seed = options.seed;
    model.classifier = Classifier::train(data.inputs, labels, forest);
    if (observer) {
        observer->classifier_trained(
            ClassifierTrained{group_index, model.classifier.classes(), model.classifier.trees()});
    }
    return model;
}

}  // namespace

Model learn(const Dataset& data, const LearnOptions& options, LearnObserver* observer,
            LearnStats* stats) {
    data.validate();
    if (data.size() == 0) throw std::invalid_argument("learn: the dataset has no points");
    if (options.trees < 1) throw std::invalid_argument("learn: --trees must be at least 1");
    const auto start = std::chrono::steady_clock::now();
    LearnStats local;
    FitCounters counters;
    FitContext fit{options.backend ? options.backend : make_glpk_backend(), options.reference_fit,
                   &counters};

    Model model;
    model.input_names = data.input_names;
    model.output_names = data.output_names;
    model.training_points = data.size();
    model.options = describe_options(options);
    for (std::size_t g = 0; g < data.groups.size(); ++g) {
        model.groups.push_back(learn_group(data, g, options, fit, observer, local));
    }
    local.lp_solves = counters.lp_solves;
    local.fits = counters.fits;
    local.failed_fits = counters.failures;
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (stats) *stats = local;
    return model;
}

}  // namespace cocotte
