// `cocotte learn`: learn the skills of a dataset, print them, save the model file.
#include <sys/resource.h>

#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/options.hpp>
#include <cocotte/run/skills.hpp>
#include <cocotte/trace.hpp>
#include <iostream>
#include <memory>
#include "commands.hpp"
#include "progress.hpp"

namespace cocotte::cli {
namespace {

struct LearnArguments {
    std::string data;
    std::string structure;
    run::SharedOptions shared{run::OptionGroups{.learner = true}};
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

// The skills for people (cocotte/run/skills.hpp), as the studio's table shows them: largest
// first, formulas at 3 digits, and where each applies.
void print_skills_table(const Model& model, const Dataset& data, std::ostream& out) {
    for (std::size_t g = 0; g < model.groups.size(); ++g) {
        const run::SkillsTable table = run::describe_skills(model, data, g);
        out << "skills table, group";
        for (const std::string& output : table.outputs) out << " " << output;
        out << ": " << table.skills.size() << (table.skills.size() == 1 ? " skill" : " skills")
            << " by points (each domain " << run::kDomainSource << ")\n";
        for (const run::SkillDescription& skill : table.skills) {
            out << "  skill " << skill.id << ", " << skill.points
                << (skill.points == 1 ? " point\n" : " points\n");
            for (const run::OutputFormula& formula : skill.formulas) {
                out << "    " << formula.output << " = " << formula.formula << "  (a "
                    << formula.words << ")\n";
            }
            out << "    domain: " << skill.domain_words << "\n";
        }
    }
}

int run_learn(const LearnArguments& arguments) {
    const LearnOptions options = run::learn_options(arguments.shared);
    if (!arguments.trace.empty()) run::refuse_untraceable_mode(options);
    const run::FileSource source{
        arguments.data, arguments.structure, run::parse_row_count(arguments.shared.points), {}};
    StderrProgress progress("cocotte");
    // The trace holds every step's models: recorded only when asked for.
    const run::LearnedRun learned = run::learn_run(
        source, options, &progress,
        arguments.trace.empty() ? run::TraceRecording::skip : run::TraceRecording::record);
    const Dataset& data = learned.data;
    const Model& model = *learned.model;
    const LearnStats& stats = learned.stats;
    save_model(model, arguments.output);
    if (learned.trace() != nullptr) save_trace(*learned.trace(), arguments.trace);
    print_skills(model, std::cout);
    print_skills_table(model, data, std::cout);
    if (arguments.stats) {
        std::cout << "stats: points=" << data.size() << " wall_seconds=" << stats.seconds
                  << " lp_solves=" << stats.lp_solves << " fits=" << stats.fits
                  << " failed_fits=" << stats.failed_fits << " merges_tried=" << stats.merges_tried
                  << " merges_accepted=" << stats.merges_accepted
                  << " artifacts_tried=" << stats.artifacts_tried
                  << " artifacts_dissolved=" << stats.artifacts_dissolved;
        if (options.mode == LearnMode::cocotte_plus) {
            std::cout << " pairs_popped=" << stats.pairs_popped
                      << " pairs_skipped=" << stats.pairs_skipped
                      << " steals_tried=" << stats.steals_tried
                      << " steals_accepted=" << stats.steals_accepted
                      << " remainder_refits=" << stats.remainder_refits
                      << " remainder_fallbacks=" << stats.remainder_fallbacks;
        }
        std::cout << " peak_rss_mb=" << peak_resident_megabytes() << "\n";
    }
    std::cout << "model written to " << arguments.output << "\n";
    if (!arguments.trace.empty()) {
        std::cout << "trace of " << learned.trace()->steps.size() << " steps written to "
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
    run::add_shared_options(app, arguments->shared);
    app.add_option("-o,--output", arguments->output, "model file to write (JSON)")->required();
    app.add_option("--trace", arguments->trace,
                   "also write every step the learner took (JSON, see README)");
    app.add_flag("--stats", arguments->stats, "print wall time, LP solves and merge counts");
    return [arguments] { return run_learn(*arguments); };
}

}  // namespace cocotte::cli
