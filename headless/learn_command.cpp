// `cocotte learn`: learn the skills of a dataset, print them, save the model file.
#include <sys/resource.h>

#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/trace.hpp>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>

#include "arguments.hpp"
#include "commands.hpp"
#include "progress.hpp"

namespace cocotte::cli {
namespace {

struct LearnArguments {
    std::string data;
    std::string structure;
    std::string points;  // empty: all rows
    std::string seed = "1";
    std::string trees = "100";
    std::string metric = to_string(DistanceOptions{}.metric);
    bool distance_outputs = DistanceOptions{}.use_outputs;
    bool reference_fit = false;
    bool no_artifact_filter = false;
    std::string output;
    std::string trace;
    bool stats = false;
};

// The process's peak resident memory so far, in MiB (Linux reports kilobytes).
double peak_resident_megabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void print_skills(const Model& model, std::ostream& out) {
    for (const auto& group : model.groups) {
        out << "group";
        for (std::size_t index : group.outputs) out << " " << model.output_names[index];
        out << ": " << group.skills.size() << (group.skills.size() == 1 ? " skill" : " skills")
            << " from " << model.training_points << " points\n";
        for (const auto& skill : group.skills) {
            out << "  skill " << skill.id << " (" << skill.points.size() << " points)\n";
            for (std::size_t t = 0; t < group.outputs.size(); ++t) {
                const DimensionModel& m = skill.models[t];
                out << "    " << model.output_names[group.outputs[t]] << ": complexity "
                    << m.complexity << ", " << m.form.family.describe(model.input_names) << ": "
                    << m.form.formula(model.input_names) << "\n";
            }
        }
        out << "  total complexity:";
        for (std::size_t t = 0; t < group.outputs.size(); ++t) {
            out << " " << model.output_names[group.outputs[t]] << "=" << group.total_complexity(t);
        }
        out << "\n";
    }
}

int run_learn(const LearnArguments& arguments) {
    LearnOptions options;
    options.seed = static_cast<std::uint64_t>(
        parse_integer("--seed", arguments.seed, 0, std::numeric_limits<std::int64_t>::max()));
    options.trees = static_cast<int>(parse_integer("--trees", arguments.trees, 1, 100000));
    const std::optional<std::size_t> rows = parse_row_count(arguments.points);
    const auto metric = parse_metric(arguments.metric);
    if (!metric) {
        throw std::invalid_argument("--metric must be euclidean or manhattan, got '" +
                                    arguments.metric + "'");
    }
    options.distance.metric = *metric;
    options.distance.use_outputs = arguments.distance_outputs;
    options.reference_fit = arguments.reference_fit;
    options.artifact_filter = !arguments.no_artifact_filter;

    const Dataset data = read_dataset(arguments.data, arguments.structure, rows);
    StderrProgress progress;
    TraceRecorder recorder(data);
    // The trace holds every step's models: recorded only when asked for.
    std::vector<LearnObserver*> listeners{&progress};
    if (!arguments.trace.empty()) listeners.push_back(&recorder);
    ObserverFanout observers(listeners);
    LearnStats stats;
    const Model model = learn(data, options, &observers, &stats);
    save_model(model, arguments.output);
    if (!arguments.trace.empty()) save_trace(recorder.trace(), arguments.trace);
    print_skills(model, std::cout);
    if (arguments.stats) {
        std::cout << "stats: points=" << data.size() << " wall_seconds=" << stats.seconds
                  << " lp_solves=" << stats.lp_solves << " fits=" << stats.fits
                  << " failed_fits=" << stats.failed_fits << " merges_tried=" << stats.merges_tried
                  << " merges_accepted=" << stats.merges_accepted
                  << " artifacts_tried=" << stats.artifacts_tried
                  << " artifacts_dissolved=" << stats.artifacts_dissolved
                  << " peak_rss_mb=" << peak_resident_megabytes() << "\n";
    }
    std::cout << "model written to " << arguments.output << "\n";
    if (!arguments.trace.empty()) {
        std::cout << "trace of " << recorder.trace().steps.size() << " steps written to "
                  << arguments.trace << "\n";
    }
    return kExitSuccess;
}

}  // namespace

Command add_learn_command(CLI::App& app) {
    auto arguments = std::make_shared<LearnArguments>();
    app.add_option("--data", arguments->data, "CSV of experiments (header row)")->required();
    app.add_option("--structure", arguments->structure, "structure file: inputs, outputs, groups")
        ->required();
    app.add_option("--points", arguments->points, "use the first N data rows");
    app.add_option("--seed", arguments->seed, "random seed of the classifier")
        ->capture_default_str();
    app.add_option("--trees", arguments->trees, "trees in the random forest")
        ->capture_default_str();
    app.add_option("--metric", arguments->metric, "set distance: euclidean or manhattan")
        ->capture_default_str();
    app.add_flag("--distance-outputs,!--inputs-only-distance", arguments->distance_outputs,
                 "count the group's outputs in the set distance (default) or only the inputs");
    app.add_flag("--reference-fit", arguments->reference_fit,
                 "solve every LP on all points (slow baseline)");
    app.add_flag("--no-artifact-filter", arguments->no_artifact_filter,
                 "try to dissolve every set, not only those already explained elsewhere");
    app.add_option("-o,--output", arguments->output, "model file to write (JSON)")->required();
    app.add_option("--trace", arguments->trace,
                   "also write every step the learner took (JSON, see README)");
    app.add_flag("--stats", arguments->stats, "print wall time, LP solves and merge counts");
    return [arguments] { return run_learn(*arguments); };
}

}  // namespace cocotte::cli
