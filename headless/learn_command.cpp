// `cocotte learn`: learn the skills of a dataset, print them, save the model file.
#include <sys/resource.h>

#include <cmath>
#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/options.hpp>
#include <cocotte/run/skills.hpp>
#include <cocotte/trace.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include "commands.hpp"
#include "file_roles.hpp"
#include "progress.hpp"

namespace cocotte::cli {
namespace {

struct LearnArguments {
    std::string data;
    std::string structure;
    run::SharedOptions shared{run::OptionGroups{.learner = true}};
    std::string output;
    std::string trace;
    bool trace_steals = false;
    std::string profile_lp;
    std::string batch_models;
    std::string outliers;  // CSV of the outliers, when given
    bool stats = false;
};

// DIR/batch-001.json, ...: 1-based, three digits at least, so the names sort in batch order.
std::filesystem::path batch_model_path(const std::string& directory, std::size_t batch) {
    std::string number = std::to_string(batch);
    if (number.size() < 3) number.insert(0, 3 - number.size(), '0');
    return std::filesystem::path(directory) / ("batch-" + number + ".json");
}

// `learn --batch-models DIR`: the model after every batch but the last (learn_run's own result,
// written by run_learn).
class BatchModelWriter final : public LearnObserver {
  public:
    BatchModelWriter(std::string directory, LearnOptions options)
        : directory_(std::move(directory)), options_(std::move(options)) {}
    bool records_merge_models() override { return false; }
    bool wants_batch_models() override { return true; }
    void batch_model(std::size_t batch, const Model& model) override {
        Model recorded = model;
        recorded.learned_with = LearnRecord{options_, std::nullopt};
        save_model(recorded, batch_model_path(directory_, batch).string());
    }

  private:
    std::string directory_;
    LearnOptions options_;
};

const char* purpose_name(FitGoal goal) {
    switch (goal) {
        case FitGoal::decide:
            return "complexity search";  // does a family within the level explain the union?
        case FitGoal::optimum:
            return "family choice";  // the optimum of each family at the level found
        case FitGoal::best:
            return "stored fit";  // the Chebyshev fit an accepted set stores
    }
    return "";
}

const char* phase_name(FitPhase phase) {
    switch (phase) {
        case FitPhase::merging:
            return "merging";
        case FitPhase::artifacts:
            return "artifacts";
        case FitPhase::outliers:
            return "outliers";
    }
    return "";
}

const char* outcome_name(LpOutcome outcome) {
    switch (outcome) {
        case LpOutcome::added_rows:
            return "added rows";
        case LpOutcome::refused:
            return "refused on the subset";
        case LpOutcome::explains:
            return "explains";
        case LpOutcome::cannot_explain:
            return "cannot explain";
        case LpOutcome::failed:
            return "failed";
    }
    return "";
}

// `learn --profile-lp`: one CSV row per LP solve, in the order the learner solved them.
class LpProfile final : public LearnObserver {
  public:
    explicit LpProfile(std::vector<std::string> input_names)
        : input_names_(std::move(input_names)) {
        text_ =
            "sequence,fit,round,phase,purpose,points,degree,inputs,monomials,lp_rows,lp_columns,"
            "iterations,microseconds,attempt,outcome\n";
    }

    // The LPs the run solves: a stored fit nothing reads is not one of them.
    bool records_merge_models() override { return false; }
    void lp_solved(const LpSolveRecord& record) override {
        std::string inputs;
        for (int dim : record.family.inputs) {
            if (!inputs.empty()) inputs += ' ';
            inputs += input_names_.at(static_cast<std::size_t>(dim));
        }
        text_ += std::to_string(record.sequence) + ',' + std::to_string(record.fit) + ',' +
                 std::to_string(record.round) + ',' + phase_name(record.phase) + ',' +
                 purpose_name(record.goal) + ',' + std::to_string(record.points) + ',' +
                 std::to_string(record.family.degree) + ',' + inputs + ',' +
                 std::to_string(record.monomials) + ',' + std::to_string(record.lp_rows) + ',' +
                 std::to_string(record.lp_columns) + ',' + std::to_string(record.iterations) + ',' +
                 std::to_string(std::llround(record.microseconds)) + ',' + record.attempt + ',' +
                 outcome_name(record.outcome) + '\n';
    }

    const std::string& text() const { return text_; }

  private:
    std::vector<std::string> input_names_;
    std::string text_;
};

// `learn --outliers`: every group's outlier report, as the learner found them.
class OutlierCollector final : public LearnObserver {
  public:
    bool records_merge_models() override { return false; }
    void outliers_found(const OutlierReport& report) override { reports_.push_back(report); }
    const std::vector<OutlierReport>& reports() const { return reports_; }

  private:
    std::vector<OutlierReport> reports_;
};

std::string short_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

// Why one set refused the point, output by output: "y error 12.4 and none within 5".
std::string describe_refusal(const OutlierRefusal& refusal, const Dataset& data,
                             const OutputGroup& group) {
    std::string text = std::to_string(refusal.set) + " at " + short_number(refusal.distance) + ":";
    for (std::size_t t = 0; t < group.outputs.size(); ++t) {
        // Appended piece by piece: GCC 12 warns falsely on "literal" + std::string.
        text += t == 0 ? " " : " / ";
        text += data.output_names[group.outputs[t]];
        const UnionComplexity& found = refusal.complexities[t];
        switch (found.outcome) {
            case UnionComplexity::Outcome::explained:
                text += " fits at " + std::to_string(found.complexity);
                break;
            case UnionComplexity::Outcome::unexplained_within_budget:
                text += " error " + short_number(refusal.errors[t]) + " and none within " +
                        std::to_string(refusal.budgets[t]);
                break;
            case UnionComplexity::Outcome::not_searched:
                text += " error " + short_number(refusal.errors[t]) + " not searched";
                break;
        }
    }
    return text;
}

// One row per outlier: its group, point, CSV line, set, the larger sets closest first, and why
// each refused (README, "Outliers").
std::string format_outliers(const std::vector<OutlierReport>& reports, const Dataset& data,
                            const std::vector<std::size_t>& row_lines) {
    std::string text = "group,point,line,set,nearest_sets,refusals\n";
    for (const OutlierReport& report : reports) {
        const OutputGroup& group = data.groups.at(report.group);
        for (const Outlier& outlier : report.outliers) {
            std::string sets;
            std::string reasons;
            for (const OutlierRefusal& refusal : outlier.refusals) {
                if (!sets.empty()) sets += ' ';
                sets += std::to_string(refusal.set);
                if (!reasons.empty()) reasons += "; ";
                reasons += describe_refusal(refusal, data, group);
            }
            text += std::to_string(report.group) + ',' + std::to_string(outlier.point) + ',' +
                    std::to_string(row_lines.at(outlier.point)) + ',' +
                    std::to_string(outlier.set) + ',' + sets + ',' + reasons + '\n';
        }
    }
    return text;
}

void print_outlier_counts(const std::vector<OutlierReport>& reports, const Dataset& data,
                          std::ostream& out) {
    for (const OutlierReport& report : reports) {
        out << "outliers of group";
        for (std::size_t index : data.groups.at(report.group).outputs) {
            out << " " << data.output_names[index];
        }
        out << ": " << report.outliers.size() << " in " << report.sets.size()
            << (report.sets.size() == 1 ? " set" : " sets") << " of at most " << report.max_points
            << (report.max_points == 1 ? " point" : " points")
            << (report.dropped ? ", dropped" : ", kept") << "\n";
    }
}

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
    if (arguments.trace_steals && arguments.trace.empty()) {
        throw std::invalid_argument("--trace-steals needs --trace FILE");
    }
    refuse_overwriting({{"--data", arguments.data}, {"--structure", arguments.structure}},
                       {{"-o", arguments.output},
                        {"--trace", arguments.trace},
                        {"--profile-lp", arguments.profile_lp},
                        {"--outliers", arguments.outliers}});
    LearnOptions options = run::learn_options(arguments.shared);
    if (!arguments.outliers.empty()) options.find_outliers = true;
    const run::FileSource source{
        arguments.data, arguments.structure, run::parse_row_count(arguments.shared.points), {}};
    StderrProgress progress("cocotte");
    run::SourceData loaded = run::load_source(source);
    std::optional<LpProfile> profile;
    std::vector<LearnObserver*> observers{&progress};
    std::optional<BatchModelWriter> batch_writer;
    if (!arguments.batch_models.empty()) {
        std::filesystem::create_directories(arguments.batch_models);
        batch_writer.emplace(arguments.batch_models, options);
        observers.push_back(&*batch_writer);
    }
    if (!arguments.profile_lp.empty()) {
        profile.emplace(loaded.data.input_names);
        observers.push_back(&*profile);
    }
    OutlierCollector outliers;
    if (options.find_outliers || options.drop_outliers) observers.push_back(&outliers);
    ObserverFanout observer(observers);
    // The trace holds every step's models: recorded only when asked for.
    const run::LearnedRun learned =
        run::learn_run(std::move(loaded), options, &observer,
                       arguments.trace.empty()  ? run::TraceRecording::skip
                       : arguments.trace_steals ? run::TraceRecording::record_steals
                                                : run::TraceRecording::record);
    const Dataset& data = learned.data;
    const Model& model = *learned.model;
    const LearnStats& stats = learned.stats;
    save_model(model, arguments.output);
    if (batch_writer) {
        const std::size_t batches = batch_ends(data.size(), options.batches).size();
        save_model(model, batch_model_path(arguments.batch_models, batches).string());
    }
    if (profile) write_file_atomically(arguments.profile_lp, profile->text());
    if (learned.trace() != nullptr) save_trace(*learned.trace(), arguments.trace);
    if (!arguments.outliers.empty()) {
        // The CSV lines of the rows learned from: the dataset keeps only their values.
        const CsvTable table = read_csv(arguments.data, source.rows);
        write_file_atomically(arguments.outliers,
                              format_outliers(outliers.reports(), data, table.row_lines));
    }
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
                      << " plus_passes=" << stats.plus_passes
                      << " steals_tried=" << stats.steals_tried
                      << " steals_accepted=" << stats.steals_accepted
                      << " remainder_refits=" << stats.remainder_refits
                      << " remainder_fallbacks=" << stats.remainder_fallbacks
                      << " remainder_bounds=" << stats.remainder_bounds;
        }
        std::cout << " peak_rss_mb=" << peak_resident_megabytes() << "\n";
    }
    print_outlier_counts(outliers.reports(), data, std::cout);
    std::cout << "model written to " << arguments.output << "\n";
    if (!arguments.outliers.empty()) {
        std::cout << "outliers written to " << arguments.outliers << "\n";
    }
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
    app.add_flag("--trace-steals", arguments->trace_steals,
                 "COCOTTE+: the trace also holds every steal tried, as a step of its own (else "
                 "each pair counts them)");
    app.add_option("--profile-lp", arguments->profile_lp,
                   "also write one CSV row per LP solve: purpose, set size, family, rows, "
                   "iterations, time (see README)");
    app.add_option("--batch-models", arguments->batch_models,
                   "also write the model after each batch: DIR/batch-001.json, ... (the last is "
                   "the -o model)");
    app.add_option("--outliers", arguments->outliers,
                   "also find the outliers (see --outlier-max-points) and write them (CSV: "
                   "group, point, line, set, nearest sets, why each refused)");
    app.add_flag("--stats", arguments->stats, "print wall time, LP solves and merge counts");
    return [arguments] { return run_learn(*arguments); };
}

}  // namespace cocotte::cli
