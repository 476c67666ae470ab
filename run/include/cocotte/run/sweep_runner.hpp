// A sweep's runs, shared by `cocotte sweep` and the studio's Analysis panel: the variants (named
// learner option sets, or baselines), the plan of tasks (variant, n, repeat), one run (a seeded
// subset learned and scored on the test data), and a runner that learns the tasks on N threads
// with a progress callback and a cancel flag. Results come back in task order whatever the
// thread count, and a run's row is the same whichever thread learned it.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cocotte/dataset.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/observer.hpp>
#include <cocotte/run/option_set.hpp>
#include <cocotte/run/sweep.hpp>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cocotte::run {

// The variant every sweep learns, with the learner's defaults unless a variant of that name
// replaces its options.
inline constexpr const char* kDefaultVariant = "default";

// A named set of learner options, or a baseline.
struct Variant {
    std::string name;
    std::string options_text;  // the learn options as given, words joined by one space
    LearnOptions options;
    std::optional<Baseline> baseline;
};

// One run of a sweep.
struct SweepTask {
    std::size_t variant = 0;  // index into the sweep's variants
    std::size_t n = 0;
    std::size_t repeat = 0;  // 1-based
};

std::string join_words(const std::vector<std::string>& words);

// The variant's learn options, read by the learn command's own schema. Throws UsageError naming
// the variant for an unknown option or for --points (the sweep's own), std::invalid_argument
// for a bad value.
LearnOptions parse_variant_options(const std::string& name, const std::vector<std::string>& words);

// `default` first (replaced in place by a variant of that name), then the `NAME=LEARN OPTIONS`
// variants, then the baselines by name, each in the order given. Throws UsageError naming the
// option for a bad name, a baseline's name as a variant, or a name given twice.
std::vector<Variant> parse_variants(const std::vector<std::string>& variants,
                                    const std::vector<std::string>& baselines);

// "50,100,150": distinct sizes from 1, in the order given. Throws std::invalid_argument naming
// --points.
std::vector<std::size_t> parse_points(const std::string& text);

// Every (variant, n, repeat) in the runs file's order: variant as given, then n as given, then
// repeat from 1.
std::vector<SweepTask> plan_tasks(std::size_t variants, const std::vector<std::size_t>& sizes,
                                  std::size_t repeats);

// The test data of a sweep: the points, their inputs in the training data's input order, and
// the structure file named in messages.
struct SweepTest {
    Dataset data;
    Eigen::MatrixXd inputs;  // test points x the training's inputs
    std::string structure_file;
};

// The test file must describe the same inputs and outputs as the training data; throws
// InputError naming `test_file` otherwise.
void check_same_columns(const Dataset& training, const Dataset& test, const std::string& test_file,
                        const std::string& training_file);

// Reads a held-out CSV and its structure file, checked against the training data's columns
// (`training_file` is named in messages).
SweepTest read_sweep_test(const Dataset& training, const std::filesystem::path& csv,
                          const std::filesystem::path& structure, const std::string& training_file);

// Test data that is already a dataset with the training's inputs (e.g. a scene generated with
// another seed); `name` stands for the structure file in messages.
SweepTest make_sweep_test(const Dataset& training, Dataset test, const std::string& name);

// The rows of the training data run (n, repeat) learns from: run::subset_rows of its subset seed.
std::vector<PointIndex> task_rows(const SweepTask& task, std::uint64_t sweep_seed,
                                  std::size_t training_rows);

// One run: the subset, the learner or baseline, its score on the test data. The learner polls
// `observer` (may be null) and throws LearnCancelled when it asks to stop; a baseline does not
// poll it.
RunRow run_one(const SweepTask& task, const Variant& variant, std::uint64_t sweep_seed,
               const Dataset& training, const SweepTest& test, LearnObserver* observer);

// What the runner reports after each finished run, from the thread that finished it, under the
// runner's lock (so calls never overlap): the task's index in `tasks`, its row, and the runs
// finished so far in this call.
using RunFinished =
    std::function<void(std::size_t task_index, const RunRow& row, std::size_t finished)>;

// The runs of `tasks` learned by up to `jobs` threads, each taking the next task in order. A run
// starts only while `cancel` is false, and a running learner stops when it turns true; the runs
// finished before stay. A failing run (or callback) stops the others and its exception is
// rethrown once every thread has joined. The result has one entry per task, in task order:
// the row, or empty for a run cancelled or never started.
std::vector<std::optional<RunRow>> run_sweep_tasks(
    const std::vector<SweepTask>& tasks, const std::vector<Variant>& variants,
    std::uint64_t sweep_seed, const Dataset& training, const SweepTest& test, std::size_t jobs,
    const std::atomic<bool>& cancel, const RunFinished& on_finished = {});

}  // namespace cocotte::run
