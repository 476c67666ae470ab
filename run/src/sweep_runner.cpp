// A sweep's variants, plan and runs, and the threads that learn them (moved from `cocotte
// sweep`, whose logic they keep, so the studio sweeps the same way).
#include <cocotte/run/sweep_runner.hpp>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cocotte/errors.hpp>
#include <cocotte/io.hpp>
#include <cocotte/run/evaluation.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/options.hpp>
#include <cocotte/run/usage.hpp>
#include <exception>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace cocotte::run {

std::string join_words(const std::vector<std::string>& words) {
    std::string text;
    for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
    return text;
}

LearnOptions parse_variant_options(const std::string& name, const std::vector<std::string>& words) {
    return parse_option_words("--variant " + name, words, LearnOptions{},
                              "the sweep's own (the subset sizes), not a variant's");
}

std::vector<Variant> parse_variants(const std::vector<std::string>& variant_texts,
                                    const std::vector<std::string>& baseline_names) {
    std::vector<Variant> variants{Variant{kDefaultVariant, "", LearnOptions{}, std::nullopt}};
    std::set<std::string> given;
    for (const std::string& text : variant_texts) {
        const std::size_t equals = text.find('=');
        const std::string name = text.substr(0, equals);
        if (equals == std::string::npos || !valid_option_set_name(name)) {
            throw UsageError(
                "--variant expects NAME=\"LEARN OPTIONS\" with NAME made of "
                "letters, digits, '-', '_' and '.', got '" +
                text + "'");
        }
        if (parse_baseline(name)) {
            throw UsageError("--variant " + name + ": the name of a baseline");
        }
        if (!given.insert(name).second) {
            throw UsageError("--variant " + name + " is given twice");
        }
        const std::vector<std::string> words = split_words(text.substr(equals + 1));
        Variant variant{name, join_words(words), parse_variant_options(name, words), std::nullopt};
        if (name == kDefaultVariant) {
            variants.front() = std::move(variant);
        } else {
            variants.push_back(std::move(variant));
        }
    }
    for (const std::string& name : baseline_names) {
        const std::optional<Baseline> baseline = parse_baseline(name);
        if (!baseline) {
            throw UsageError("--baseline: " +
                             unknown_name_message("baseline", name, run::baseline_names()));
        }
        if (!given.insert(name).second) {
            throw UsageError("--baseline " + name + " is given twice");
        }
        variants.push_back(Variant{name, "", LearnOptions{}, baseline});
    }
    return variants;
}

std::vector<std::size_t> parse_points(const std::string& text) {
    std::vector<std::size_t> points;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma - start);
        const auto n = static_cast<std::size_t>(parse_integer("--points", item, 1, 1'000'000'000));
        if (std::find(points.begin(), points.end(), n) != points.end()) {
            throw std::invalid_argument("--points lists " + item + " twice");
        }
        points.push_back(n);
        if (comma == std::string::npos) return points;
        start = comma + 1;
    }
}

std::vector<SweepTask> plan_tasks(std::size_t variants, const std::vector<std::size_t>& sizes,
                                  std::size_t repeats) {
    std::vector<SweepTask> tasks;
    for (std::size_t v = 0; v < variants; ++v) {
        for (std::size_t n : sizes) {
            for (std::size_t r = 1; r <= repeats; ++r) tasks.push_back(SweepTask{v, n, r});
        }
    }
    return tasks;
}

void check_same_columns(const Dataset& training, const Dataset& test, const std::string& test_file,
                        const std::string& training_file) {
    const auto list = [](const std::vector<std::string>& names) {
        std::string text;
        for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
        return text;
    };
    if (test.input_names != training.input_names) {
        throw InputError(test_file, 1, "inputs",
                         "the test inputs (" + list(test.input_names) + ") differ from " +
                             training_file + "'s (" + list(training.input_names) + ")");
    }
    if (test.output_names != training.output_names) {
        throw InputError(test_file, 1, "outputs",
                         "the test outputs (" + list(test.output_names) + ") differ from " +
                             training_file + "'s (" + list(training.output_names) + ")");
    }
}

SweepTest read_sweep_test(const Dataset& training, const std::filesystem::path& csv,
                          const std::filesystem::path& structure,
                          const std::string& training_file) {
    SweepTest test;
    const Structure test_structure = read_structure(structure);
    const CsvTable table = read_csv(csv);
    test.data = make_dataset(test_structure, table);
    check_same_columns(training, test.data, csv.string(), training_file);
    test.inputs = select_columns(table, training.input_names);
    test.structure_file = test_structure.file;
    return test;
}

SweepTest make_sweep_test(const Dataset& training, Dataset test, const std::string& name) {
    check_same_columns(training, test, name, "the training data");
    SweepTest sweep_test;
    sweep_test.inputs = test.inputs;  // already in the training's input order (same names)
    sweep_test.data = std::move(test);
    sweep_test.structure_file = name;
    return sweep_test;
}

std::vector<PointIndex> task_rows(const SweepTask& task, std::uint64_t sweep_seed,
                                  std::size_t training_rows) {
    return subset_rows(subset_seed(sweep_seed, task.n, task.repeat), task.n, training_rows);
}

RunRow run_one(const SweepTask& task, const Variant& variant, std::uint64_t sweep_seed,
               const Dataset& training, const SweepTest& sweep_test, LearnObserver* observer) {
    const Dataset& test = sweep_test.data;
    const Eigen::MatrixXd& test_inputs = sweep_test.inputs;
    const std::string& test_structure = sweep_test.structure_file;
    const auto start = std::chrono::steady_clock::now();
    RunRow row;
    row.variant = variant.name;
    row.n = task.n;
    row.repeat = task.repeat;
    row.seed = subset_seed(sweep_seed, task.n, task.repeat);
    const Dataset subset = training.subset(subset_rows(row.seed, task.n, training.size()));
    const auto points = static_cast<double>(test.size());
    if (variant.baseline) {
        const BaselineFit fit = fit_baseline(*variant.baseline, subset, test_inputs);
        row.models = fit.models;
        row.complexity = fit.complexity;
        row.lp_solves = fit.lp_solves;
        for (Eigen::Index column = 0; column < test.outputs.cols(); ++column) {
            row.error_rate.push_back(
                static_cast<double>(count_errors(fit.predictions.col(column), test, column)) /
                points);
        }
    } else {
        const LearnedRun learned = learn_run(SourceData{subset, nullptr, std::nullopt},
                                             variant.options, observer, TraceRecording::skip);
        const auto groups = score_model(*learned.model, test, test_inputs, test_structure);
        row.lp_solves = learned.stats.lp_solves;
        row.complexity.assign(test.output_names.size(), 0);
        row.error_rate.assign(test.output_names.size(), 0.0);
        for (const GroupScore& group : groups) {
            row.models += group.models;
            for (const DimensionScore& dimension : group.dimensions) {
                const auto column =
                    static_cast<std::size_t>(output_column(test, dimension.name, test_structure));
                row.complexity[column] = dimension.total_complexity;
                row.error_rate[column] = dimension.error_rate();
            }
        }
    }
    row.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return row;
}

namespace {

// Stops a running learner when the caller cancels or another run failed.
class StopWhen final : public LearnObserver {
  public:
    StopWhen(const std::atomic<bool>& cancel, const std::atomic<bool>& failed)
        : cancel_(cancel), failed_(failed) {}
    bool records_merge_models() override { return false; }
    bool cancel_requested() override { return cancel_.load() || failed_.load(); }

  private:
    const std::atomic<bool>& cancel_;
    const std::atomic<bool>& failed_;
};

}  // namespace

std::vector<std::optional<RunRow>> run_sweep_tasks(
    const std::vector<SweepTask>& tasks, const std::vector<Variant>& variants,
    std::uint64_t sweep_seed, const Dataset& training, const SweepTest& test, std::size_t jobs,
    const std::atomic<bool>& cancel, const RunFinished& on_finished) {
    std::vector<std::optional<RunRow>> rows(tasks.size());
    const std::size_t workers = std::min(std::max<std::size_t>(jobs, 1), tasks.size());
    std::mutex mutex;  // guards rows, finished, failure and the callback
    std::size_t finished = 0;
    std::exception_ptr failure;
    std::atomic<bool> failed{false};
    std::atomic<std::size_t> next{0};
    {
        std::vector<std::jthread> pool;
        for (std::size_t w = 0; w < workers; ++w) {
            pool.emplace_back([&] {
                StopWhen stop(cancel, failed);
                while (!stop.cancel_requested()) {
                    const std::size_t index = next.fetch_add(1);
                    if (index >= tasks.size()) return;
                    const SweepTask& task = tasks[index];
                    try {
                        // With several runs at once the cores are full: each run's forest trains
                        // on its own thread (the model is the same on any count).
                        Variant variant = variants.at(task.variant);
                        if (workers > 1) variant.options.threads = 1;
                        RunRow row = run_one(task, variant, sweep_seed, training, test, &stop);
                        const std::lock_guard lock(mutex);
                        rows[index] = std::move(row);
                        ++finished;
                        if (on_finished) on_finished(index, *rows[index], finished);
                    } catch (const LearnCancelled&) {
                        return;
                    } catch (...) {
                        const std::lock_guard lock(mutex);
                        if (!failure) failure = std::current_exception();
                        failed.store(true);  // the other workers stop too
                        return;
                    }
                }
            });
        }
    }  // the workers join here
    if (failure) std::rethrow_exception(failure);
    return rows;
}

}  // namespace cocotte::run
