// `cocotte sweep`: learning curves. Every (variant or baseline, n, repeat) run learns from a
// seeded subset of n training rows and is scored on the test file; runs go to DIR/runs.csv as
// they finish (so Ctrl-C keeps them and a rerun skips them), and DIR/summary.csv gives the mean
// and standard deviation per variant and n.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cocotte/errors.hpp>
#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/run/evaluation.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/options.hpp>
#include <cocotte/run/sweep.hpp>
#include <cocotte/run/sweep_runner.hpp>
#include <cocotte/run/usage.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

#include "commands.hpp"
#include "file_roles.hpp"
#include "interrupt.hpp"
#include "render/frame_size.hpp"
#include "renderer_process.hpp"

namespace cocotte::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kMaxRepeats = 100000;
constexpr std::int64_t kMaxJobs = 1024;
constexpr std::int64_t kMaxSweepSeed = std::numeric_limits<std::int64_t>::max();
constexpr const char* kOptionsFile = "sweep.txt";
constexpr const char* kRunsFile = "runs.csv";
constexpr const char* kSummaryFile = "summary.csv";
constexpr const char* kRunFolder = "runs";  // runs/K.csv: run K of an emitted sweep

struct SweepArguments {
    std::string data;
    std::string structure;
    std::string test;
    std::string test_structure;
    std::string points;
    std::string repeats = "10";
    std::string seed = "1";
    std::vector<std::string> variants;   // NAME=LEARN OPTIONS
    std::vector<std::string> baselines;  // names
    std::string jobs;                    // empty: the hardware's threads
    std::string output;
    std::string curves_size = render::kDefaultCurvesSize;
    std::string emit_jobs;           // the jobs file to write instead of running
    std::string collect;             // the folder whose runs/ to gather instead of running
    std::vector<std::string> given;  // the options on the command line, by their long names
};

using run::kDefaultVariant;
using Variant = run::Variant;
using Task = run::SweepTask;

using cli::InterruptGuard;

std::string absolute_text(const std::string& path) {
    return fs::weakly_canonical(fs::absolute(path)).string();
}

// What makes two sweeps the same: the options that change any run's row. `--jobs` and the
// folder are not among them. One line per option, "NAME VALUE".
std::vector<std::pair<std::string, std::string>> sweep_identity(
    const SweepArguments& arguments, const std::vector<Variant>& variants) {
    std::vector<std::pair<std::string, std::string>> lines = {
        {"--data", absolute_text(arguments.data)},
        {"--structure", absolute_text(arguments.structure)},
        {"--test", absolute_text(arguments.test)},
        {"--test-structure", absolute_text(arguments.test_structure)},
        {"--points", arguments.points},
        {"--repeats", arguments.repeats},
        {"--seed", arguments.seed},
    };
    for (const Variant& variant : variants) {
        if (variant.baseline) {
            lines.emplace_back("--baseline", variant.name);
        } else {
            lines.emplace_back("--variant", variant.name + "=" + variant.options_text);
        }
    }
    return lines;
}

std::string format_identity(const std::vector<std::pair<std::string, std::string>>& lines) {
    std::string text = "cocotte-sweep 1\n";
    for (const auto& [name, value] : lines) text += name + " " + value + "\n";
    return text;
}

// Refuses a folder swept with other options, naming the first that differs.
void check_same_sweep(const fs::path& file,
                      const std::vector<std::pair<std::string, std::string>>& ours) {
    const std::string text = read_text_file(file);
    if (text == format_identity(ours)) return;
    std::vector<std::pair<std::string, std::string>> theirs;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    if (line != "cocotte-sweep 1") {
        throw InputError(file.string(), 1, "format", "not a cocotte sweep's options file");
    }
    while (std::getline(in, line)) {
        const std::size_t space = line.find(' ');
        theirs.emplace_back(line.substr(0, space),
                            space == std::string::npos ? "" : line.substr(space + 1));
    }
    const std::string folder = file.parent_path().string();
    for (std::size_t k = 0; k < std::max(ours.size(), theirs.size()); ++k) {
        if (k < ours.size() && k < theirs.size() && ours[k] == theirs[k]) continue;
        const auto& differing = k < ours.size() ? ours[k] : theirs[k];
        const std::string there = k < theirs.size() ? "'" + theirs[k].second + "'" : "not given";
        const std::string here = k < ours.size() ? "'" + ours[k].second + "'" : "not given";
        throw InputError(file.string(), k + 2, differing.first,
                         folder + " was swept with other options: " + differing.first + " was " +
                             there + " there and is " + here +
                             " now (use another -o folder, or the same options)");
    }
}

// Runs done, runs to do and the time left, on stderr: a line per second at most, and the last.
class SweepProgress {
  public:
    SweepProgress(std::size_t to_do) : to_do_(to_do) {}

    void run_finished() {
        ++done_;
        const auto now = Clock::now();
        if (done_ < to_do_ && now - last_ < std::chrono::seconds(1)) return;
        last_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double left =
            elapsed / static_cast<double>(done_) * static_cast<double>(to_do_ - done_);
        std::fprintf(stderr, "cocotte sweep: %zu/%zu runs done (%.1f s), about %.0f s left\n",
                     done_, to_do_, elapsed, left);
    }

  private:
    using Clock = std::chrono::steady_clock;
    std::size_t to_do_;
    std::size_t done_ = 0;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_ = start_;
};

// Appends each finished run's row to the runs file, flushed at once, from any worker.
class RunsAppender {
  public:
    RunsAppender(const fs::path& path, bool write_header, const std::vector<std::string>& outputs)
        : file_(std::fopen(path.c_str(), "ab")), path_(path) {
        if (file_ == nullptr) {
            throw InputError(path.string(), 0, "file", "cannot be opened for writing");
        }
        if (write_header) append(run::runs_header(outputs));
    }
    ~RunsAppender() { std::fclose(file_); }
    RunsAppender(const RunsAppender&) = delete;
    RunsAppender& operator=(const RunsAppender&) = delete;

    // One fwrite per line: a kill can cut only the last line, which a resume leaves out.
    void append(const std::string& line) {
        if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() ||
            std::fflush(file_) != 0) {
            throw InputError(path_.string(), 0, "file", "cannot be written");
        }
    }

  private:
    std::FILE* file_;
    fs::path path_;
};

// What a sweep's options decide: its variants, sizes and runs, in the runs file's order.
struct SweepPlan {
    std::vector<Variant> variants;
    std::vector<std::size_t> sizes;
    std::size_t repeats = 0;
    std::uint64_t seed = 0;
    std::vector<Task> tasks;  // variant as given, then n, then repeat
};

SweepPlan make_plan(const SweepArguments& arguments) {
    SweepPlan plan;
    plan.variants = run::parse_variants(arguments.variants, arguments.baselines);
    plan.sizes = run::parse_points(arguments.points);
    plan.repeats = static_cast<std::size_t>(
        run::parse_integer("--repeats", arguments.repeats, 1, kMaxRepeats));
    plan.seed =
        static_cast<std::uint64_t>(run::parse_integer("--seed", arguments.seed, 0, kMaxSweepSeed));
    plan.tasks = run::plan_tasks(plan.variants.size(), plan.sizes, plan.repeats);
    return plan;
}

// The training and test data of a sweep, checked against each other and the sizes.
struct SweepData {
    Dataset training;
    run::SweepTest test;
};

SweepData load_data(const SweepArguments& arguments, const std::vector<std::size_t>& sizes) {
    SweepData data;
    data.training = read_dataset(arguments.data, arguments.structure);
    data.training.validate();
    data.test = run::read_sweep_test(data.training, arguments.test, arguments.test_structure,
                                     arguments.data);
    for (std::size_t n : sizes) {
        if (n > data.training.size()) {
            throw std::invalid_argument("--points " + std::to_string(n) + " is more than the " +
                                        std::to_string(data.training.size()) + " rows of " +
                                        arguments.data);
        }
    }
    return data;
}

// At n = all training rows every repeat draws the same subset (all of them) and the learners
// and baselines are seeded by their options, not the subset seed: repeat 1's row, with the
// repeat's own number and seed, is what learning it again would give.
bool is_copy(const Task& task, std::size_t training_rows) {
    return task.n == training_rows && task.repeat > 1;
}

run::RunRow copy_row(const run::RunRow& first, const Task& task, std::uint64_t sweep_seed) {
    run::RunRow row = first;
    row.repeat = task.repeat;
    row.seed = run::subset_seed(sweep_seed, task.n, task.repeat);
    return row;
}

// Makes `folder` this sweep's: a new folder gets the options file; one swept before must have
// been swept with the same options.
void claim_folder(const fs::path& folder,
                  const std::vector<std::pair<std::string, std::string>>& identity) {
    fs::create_directories(folder);
    const fs::path options_file = folder / kOptionsFile;
    if (fs::exists(options_file)) {
        check_same_sweep(options_file, identity);
    } else if (fs::exists(folder / kRunsFile)) {
        throw InputError((folder / kRunsFile).string(), 0, "file",
                         "a runs file without its sweep's options (" + std::string(kOptionsFile) +
                             "): move it away or choose another -o folder");
    } else {
        write_file_atomically(options_file, format_identity(identity));
    }
}

// The options `cocotte sweep` needs unless it collects, and those --collect takes from the
// folder instead.
void check_sweep_usage(const SweepArguments& arguments) {
    const auto given = [&](const std::string& name) {
        return std::find(arguments.given.begin(), arguments.given.end(), name) !=
               arguments.given.end();
    };
    if (!arguments.collect.empty()) {
        for (const std::string& name : arguments.given) {
            if (name == "--collect") continue;
            throw run::UsageError("--collect DIR reads the sweep's options from DIR/" +
                                  std::string(kOptionsFile) + ": " + name +
                                  " cannot be given with it");
        }
        return;
    }
    for (const char* name :
         {"--data", "--structure", "--test", "--test-structure", "--points", "--output"}) {
        if (!given(name)) throw run::UsageError(std::string(name) + " is required");
    }
    if (!arguments.emit_jobs.empty() && given("--jobs")) {
        throw run::UsageError(
            "--jobs with --emit-jobs: the engine that runs the jobs file decides how many run at "
            "once (e.g. parallel -j N)");
    }
}

// A word the shell reads back as itself: single quotes, each ' written '\''.
std::string shell_quote(const std::string& word) {
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// The sweep a folder's options file describes, as if its options were given again.
struct FolderSweep {
    SweepArguments arguments;
    SweepPlan plan;
};

FolderSweep read_folder_sweep(const fs::path& folder) {
    const fs::path file = folder / kOptionsFile;
    if (!fs::exists(file)) {
        throw InputError(file.string(), 0, "file",
                         "is missing: " + folder.string() +
                             " is not a sweep folder (cocotte sweep ... --emit-jobs FILE -o DIR "
                             "makes one)");
    }
    const run::SweepManifest manifest =
        run::parse_sweep_manifest(read_text_file(file), file.string());
    FolderSweep sweep;
    SweepArguments& arguments = sweep.arguments;
    arguments.data = manifest.data;
    arguments.structure = manifest.structure;
    arguments.test = manifest.test;
    arguments.test_structure = manifest.test_structure;
    arguments.points = manifest.points;
    arguments.repeats = manifest.repeats;
    arguments.seed = manifest.seed;
    arguments.variants = manifest.variants;
    arguments.baselines = manifest.baselines;
    arguments.output = folder.string();
    try {
        sweep.plan = make_plan(arguments);
    } catch (const std::invalid_argument& error) {
        throw InputError(file.string(), 0, "options", error.what());
    }
    return sweep;
}

std::string describe_run(std::size_t k, const Task& task, const SweepPlan& plan) {
    return "run " + std::to_string(k) + " (variant " + plan.variants[task.variant].name + ", n " +
           std::to_string(task.n) + ", repeat " + std::to_string(task.repeat) + ")";
}

fs::path run_file(const fs::path& folder, std::size_t k) {
    return folder / kRunFolder / (std::to_string(k) + ".csv");
}

// Run k's file, read and checked to hold run k's row alone.
run::RunsTable read_run_file(const fs::path& file, std::size_t k, const Task& task,
                             const SweepPlan& plan) {
    const run::RunsTable table = run::parse_runs_file(read_text_file(file), file.string());
    if (table.rows.size() != 1) {
        throw InputError(file.string(), table.rows.empty() ? 2 : 3, "variant",
                         "expected the one row of " + describe_run(k, task, plan) + ", found " +
                             std::to_string(table.rows.size()));
    }
    const run::RunRow& row = table.rows.front();
    const auto check = [&](bool same, const char* field, const std::string& found) {
        if (!same) {
            throw InputError(file.string(), 2, field,
                             "is " + found + ", but the file is " + describe_run(k, task, plan) +
                                 "'s: not this sweep's run");
        }
    };
    check(row.variant == plan.variants[task.variant].name, "variant", row.variant);
    check(row.n == task.n, "n", std::to_string(row.n));
    check(row.repeat == task.repeat, "repeat", std::to_string(row.repeat));
    check(row.seed == run::subset_seed(plan.seed, task.n, task.repeat), "seed",
          std::to_string(row.seed));
    return table;
}

int run_emit_jobs(const SweepArguments& arguments);
int run_collect(const std::string& folder_text);

int run_sweep(const SweepArguments& arguments) {
    check_sweep_usage(arguments);
    if (!arguments.collect.empty()) return run_collect(arguments.collect);
    const std::vector<FileRole> inputs{{"--data", arguments.data},
                                       {"--structure", arguments.structure},
                                       {"--test", arguments.test},
                                       {"--test-structure", arguments.test_structure}};
    std::vector<FileRole> outputs{{"--emit-jobs", arguments.emit_jobs}};
    for (const char* name : {kRunsFile, kSummaryFile, kOptionsFile, "curves.png"}) {
        outputs.push_back({"-o", (fs::path(arguments.output) / name).string()});
    }
    refuse_overwriting(inputs, outputs);
    if (!arguments.emit_jobs.empty()) return run_emit_jobs(arguments);
    const SweepPlan plan = make_plan(arguments);
    const std::vector<Variant>& variants = plan.variants;
    const std::vector<Task>& tasks = plan.tasks;
    const std::uint64_t sweep_seed = plan.seed;
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const auto jobs =
        arguments.jobs.empty()
            ? static_cast<std::size_t>(hardware)
            : static_cast<std::size_t>(run::parse_integer("--jobs", arguments.jobs, 1, kMaxJobs));

    const SweepData data = load_data(arguments, plan.sizes);
    const Dataset& training = data.training;
    const run::SweepTest& test = data.test;

    const fs::path folder = arguments.output;
    claim_folder(folder, sweep_identity(arguments, variants));
    const fs::path runs_file = folder / kRunsFile;
    run::RunsTable finished{training.output_names, {}};
    if (fs::exists(runs_file)) {
        finished = run::parse_runs_file(read_text_file(runs_file), runs_file.string());
        if (finished.outputs != training.output_names) {
            throw InputError(runs_file.string(), 1, "header",
                             "its outputs differ from " + arguments.data + "'s");
        }
    }

    using Key = std::tuple<std::string, std::size_t, std::size_t>;
    const auto key_of = [&](const Task& task) {
        return Key{variants[task.variant].name, task.n, task.repeat};
    };
    std::map<Key, run::RunRow> rows;
    for (const run::RunRow& row : finished.rows) rows[{row.variant, row.n, row.repeat}] = row;
    // Copies are not learned: each is made when its repeat 1 is known.
    std::vector<Task> to_do;
    std::size_t copies = 0;
    for (const Task& task : tasks) {
        if (rows.contains(key_of(task))) continue;
        if (is_copy(task, training.size())) {
            ++copies;
        } else {
            to_do.push_back(task);
        }
    }
    // The largest subsets first: every learner's and baseline's time grows with n, so the runs
    // left when the queue empties are short ones and no long run ends last alone. Only the order
    // of learning changes: runs.csv is rewritten in the plan's order when the sweep ends.
    std::stable_sort(to_do.begin(), to_do.end(),
                     [](const Task& a, const Task& b) { return a.n > b.n; });
    const std::size_t workers = std::min(jobs, to_do.size());
    std::fprintf(stderr, "cocotte sweep: %zu runs, %zu already done, %zu to do (%zu jobs)\n",
                 tasks.size(), tasks.size() - to_do.size() - copies, to_do.size() + copies,
                 workers);
    if (copies > 0) {
        std::fprintf(stderr,
                     "cocotte sweep: %zu of them at n = all %zu training rows are copies of "
                     "repeat 1 (the same subset)\n",
                     copies, training.size());
    }

    const InterruptGuard guard;
    {
        RunsAppender appender(runs_file, !fs::exists(runs_file), training.output_names);
        SweepProgress progress(to_do.size() + copies);
        const auto keep = [&](run::RunRow row, const Task& task) {
            appender.append(run::format_run_row(row));
            rows[key_of(task)] = std::move(row);
            progress.run_finished();
        };
        // The copies of a finished repeat 1 at n = all rows that are not kept yet.
        const auto make_copies = [&](const Task& first) {
            if (first.n != training.size() || first.repeat != 1) return;
            for (std::size_t r = 2; r <= plan.repeats; ++r) {
                const Task copy{first.variant, first.n, r};
                if (!rows.contains(key_of(copy))) {
                    keep(copy_row(rows.at(key_of(first)), copy, sweep_seed), copy);
                }
            }
        };
        // A repeat 1 an earlier sweep of this folder finished: its copies now.
        for (const Task& task : tasks) {
            if (rows.contains(key_of(task))) make_copies(task);
        }
        // Each run's row is kept as it finishes (the runner calls back under its lock).
        (void)run::run_sweep_tasks(to_do, variants, sweep_seed, training, test, workers,
                                   InterruptGuard::flag(),
                                   [&](std::size_t index, const run::RunRow& row, std::size_t) {
                                       const Task& task = to_do[index];
                                       keep(row, task);
                                       make_copies(task);
                                   });
    }

    // The runs file again, in the fixed order whatever order the runs finished in.
    run::RunsTable ordered{training.output_names, {}};
    for (const Task& task : tasks) {
        const auto found = rows.find({variants[task.variant].name, task.n, task.repeat});
        if (found != rows.end()) ordered.rows.push_back(found->second);
    }
    std::string text = run::runs_header(ordered.outputs);
    for (const run::RunRow& row : ordered.rows) text += run::format_run_row(row);
    write_file_atomically(runs_file, text);
    write_file_atomically(folder / kSummaryFile, run::format_summary(ordered));
    draw_curves_png(runs_file, folder / "curves.png", arguments.curves_size);
    // A Ctrl-C after the last run finished loses nothing: the sweep is complete.
    if (InterruptGuard::interrupted() && ordered.rows.size() < tasks.size()) {
        std::fprintf(stderr,
                     "cocotte sweep: interrupted: %zu of %zu runs done and kept in %s; run the "
                     "same command again to finish\n",
                     ordered.rows.size(), tasks.size(), runs_file.c_str());
        return 130;  // the shell's code for a SIGINT
    }
    std::cout << "sweep of " << tasks.size() << " runs written to " << runs_file.string() << " and "
              << (folder / kSummaryFile).string() << "\n";
    return kExitSuccess;
}

// Writes one `cocotte sweep-run DIR K` line per run, in the runs file's order (K from 1, as a
// Slurm array's task ids and the lines of the file count).
int run_emit_jobs(const SweepArguments& arguments) {
    const SweepPlan plan = make_plan(arguments);
    // Bad data fails here, once, not in every job.
    (void)load_data(arguments, plan.sizes);
    const fs::path folder = absolute_text(arguments.output);
    claim_folder(folder, sweep_identity(arguments, plan.variants));
    fs::create_directories(folder / kRunFolder);
    const std::string program = fs::read_symlink("/proc/self/exe").string();
    std::string text;
    for (std::size_t k = 1; k <= plan.tasks.size(); ++k) {
        text += shell_quote(program) + " sweep-run " + shell_quote(folder.string()) + " " +
                std::to_string(k) + "\n";
    }
    write_file_atomically(arguments.emit_jobs, text);
    std::cout << plan.tasks.size() << " jobs written to " << arguments.emit_jobs
              << ": run them (e.g. parallel -j 2 < " << arguments.emit_jobs
              << "), then cocotte sweep --collect " << folder.string() << "\n";
    return kExitSuccess;
}

// Gathers runs/K.csv into runs.csv and summary.csv, as the sweep in-process writes them.
int run_collect(const std::string& folder_text) {
    const fs::path folder = folder_text;
    const FolderSweep sweep = read_folder_sweep(folder);
    const SweepPlan& plan = sweep.plan;
    run::RunsTable table;
    fs::path first_file;
    std::vector<std::string> missing;
    for (std::size_t k = 1; k <= plan.tasks.size(); ++k) {
        const Task& task = plan.tasks[k - 1];
        const fs::path file = run_file(folder, k);
        if (!fs::exists(file)) {
            missing.push_back(describe_run(k, task, plan) + ": " + file.string() + " is missing");
            continue;
        }
        run::RunsTable one = read_run_file(file, k, task, plan);
        if (first_file.empty()) {
            first_file = file;
            table.outputs = one.outputs;
        } else if (one.outputs != table.outputs) {
            throw InputError(file.string(), 1, "header",
                             "its outputs differ from " + first_file.string() + "'s");
        }
        table.rows.push_back(std::move(one.rows.front()));
    }
    if (!missing.empty()) {
        constexpr std::size_t kListed = 20;
        std::string text = std::to_string(missing.size()) + " of " +
                           std::to_string(plan.tasks.size()) +
                           " runs are missing (run line K of the jobs file again for run K):";
        for (std::size_t m = 0; m < std::min(missing.size(), kListed); ++m) {
            text += "\n  " + missing[m];
        }
        if (missing.size() > kListed) {
            text += "\n  and " + std::to_string(missing.size() - kListed) + " more";
        }
        throw std::runtime_error(text);
    }
    std::string text = run::runs_header(table.outputs);
    for (const run::RunRow& row : table.rows) text += run::format_run_row(row);
    write_file_atomically(folder / kRunsFile, text);
    write_file_atomically(folder / kSummaryFile, run::format_summary(table));
    // The picture the sweep in-process draws, at its default size (--collect takes no option).
    draw_curves_png(folder / kRunsFile, folder / "curves.png", render::kDefaultCurvesSize);
    std::cout << plan.tasks.size() << " runs collected into " << (folder / kRunsFile).string()
              << ", " << (folder / kSummaryFile).string() << " and "
              << (folder / "curves.png").string() << "\n";
    return kExitSuccess;
}

struct SweepRunArguments {
    std::string folder;
    std::string run;
};

// One run of an emitted sweep: run K of the folder's sweep, into runs/K.csv (atomically: a
// killed job leaves no file, and --collect names the run).
int run_sweep_run(const SweepRunArguments& arguments) {
    const fs::path folder = arguments.folder;
    const FolderSweep sweep = read_folder_sweep(folder);
    const SweepPlan& plan = sweep.plan;
    const auto k = static_cast<std::size_t>(
        run::parse_integer("K", arguments.run, 1, static_cast<std::int64_t>(plan.tasks.size())));
    const Task& task = plan.tasks[k - 1];
    const fs::path file = run_file(folder, k);
    if (fs::exists(file)) {
        // A job run again (a rerun of the whole jobs file, a requeued array task): kept if sound.
        try {
            (void)read_run_file(file, k, task, plan);
            std::cout << describe_run(k, task, plan) << " already done: " << file.string() << "\n";
            return kExitSuccess;
        } catch (const InputError& error) {
            std::fprintf(stderr, "cocotte sweep-run: learning %s again: %s\n",
                         describe_run(k, task, plan).c_str(), error.what());
        }
    }
    const SweepData data = load_data(sweep.arguments, plan.sizes);
    const run::RunRow row = run::run_one(task, plan.variants[task.variant], plan.seed,
                                         data.training, data.test, nullptr);
    fs::create_directories(file.parent_path());
    write_file_atomically(file,
                          run::runs_header(data.training.output_names) + run::format_run_row(row));
    std::cout << describe_run(k, task, plan) << " written to " << file.string() << "\n";
    return kExitSuccess;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
    auto arguments = std::make_shared<SweepArguments>();
    // Required unless --collect: checked by the command, which knows which form was meant.
    app.add_option("--data", arguments->data, "training CSV (header row) (required)");
    app.add_option("--structure", arguments->structure,
                   "structure file of the training CSV (required)");
    app.add_option("--test", arguments->test,
                   "test CSV with the same inputs and outputs (required)");
    app.add_option("--test-structure", arguments->test_structure,
                   "structure file of the test CSV (precisions as columns or constants) "
                   "(required)");
    app.add_option("--points", arguments->points,
                   "the subset sizes, comma separated (e.g. 50,100,150) (required)");
    app.add_option("--repeats", arguments->repeats, "runs per variant and size (default 10)");
    app.add_option("--seed", arguments->seed,
                   "seed of the subsets: run (n, repeat) draws its rows from it (default 1)");
    app.add_option("--variant", arguments->variants,
                   "NAME=\"LEARN OPTIONS\": learn with these options too (any option of "
                   "`cocotte learn`'s learner options); `default` is always swept")
        ->allow_extra_args(false);
    app.add_option("--baseline", arguments->baselines,
                   "nearest-neighbour, global-polynomial or forest-regression")
        ->allow_extra_args(false);
    app.add_option("--jobs", arguments->jobs,
                   "runs learned at once (default: the hardware's threads)");
    app.add_option("-o,--output", arguments->output,
                   "folder for runs.csv and summary.csv (required)");
    app.add_option("--emit-jobs", arguments->emit_jobs,
                   "write FILE, one `cocotte sweep-run DIR K` command per run, instead of "
                   "running them (for GNU parallel or a Slurm array; then --collect DIR)")
        ->type_name("FILE");
    app.add_option("--collect", arguments->collect,
                   "gather DIR/runs/K.csv of an emitted sweep into DIR/runs.csv and "
                   "DIR/summary.csv (the options come from DIR/sweep.txt)")
        ->type_name("DIR");
    app.add_option("--curves-size", arguments->curves_size,
                   "size WIDTHxHEIGHT of DIR/curves.png, the learning curves")
        ->capture_default_str()
        ->check(render::frame_size_validator());
    return [arguments, &app] {
        for (const CLI::Option* option : app.get_options()) {
            if (option->count() > 0 && !option->get_lnames().empty()) {
                arguments->given.push_back("--" + option->get_lnames().front());
            }
        }
        return run_sweep(*arguments);
    };
}

Command add_sweep_run_command(CLI::App& app) {
    auto arguments = std::make_shared<SweepRunArguments>();
    app.add_option("DIR", arguments->folder, "the sweep folder (its sweep.txt)")->required();
    app.add_option("K", arguments->run, "the run, from 1: line K of the jobs file")->required();
    return [arguments] { return run_sweep_run(*arguments); };
}

}  // namespace cocotte::cli
