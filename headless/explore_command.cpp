// `cocotte explore`: active exploration of a scene (run/explore.hpp). Writes DIR/curve.csv (one
// row per round and strategy), the experiments of each strategy as data.csv + structure.txt
// (DIR/ for one strategy, DIR/frontier/ and DIR/random/ for both) and DIR/curve.png, after every
// round, so Ctrl-C keeps the rounds finished.

#include <atomic>
#include <chrono>
#include <cocotte/errors.hpp>
#include <cocotte/io.hpp>
#include <cocotte/run/explore.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/options.hpp>
#include <cocotte/run/sweep.hpp>
#include <cocotte/run/usage.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "interrupt.hpp"
#include "render/frame_size.hpp"
#include "renderer_process.hpp"

namespace cocotte::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kMaxBudget = 1'000'000;
constexpr std::int64_t kMaxTestPoints = 1'000'000;
constexpr std::int64_t kMaxExploreSeed = std::numeric_limits<std::int64_t>::max();
constexpr const char* kBothStrategies = "both";

struct ExploreArguments {
    std::string scene;
    run::SharedOptions shared{run::OptionGroups{.learner = true, .scene = true}};
    std::string budget;
    std::string start;
    std::string batch;
    std::string strategy = "frontier";
    std::string test_points = std::to_string(run::kDefaultExploreTestPoints);
    std::string test_seed = std::to_string(run::kDefaultExploreTestSeed);
    std::string curve_size = render::kDefaultCurvesSize;
    std::string output;
};

using cli::InterruptGuard;

// A count or seed of the command's own: out of range is bad usage (exit 2), as the issue asks.
std::int64_t usage_integer(const std::string& option, const std::string& text, std::int64_t low,
                           std::int64_t high) {
    try {
        return run::parse_integer(option, text, low, high);
    } catch (const std::invalid_argument& error) {
        throw run::UsageError(error.what());
    }
}

run::ExploreSettings settings_of(const ExploreArguments& arguments) {
    run::ExploreSettings settings;
    settings.budget =
        static_cast<std::size_t>(usage_integer("--budget", arguments.budget, 1, kMaxBudget));
    if (!arguments.start.empty()) {
        settings.start = static_cast<std::size_t>(usage_integer(
            "--start", arguments.start, 1, static_cast<std::int64_t>(settings.budget)));
    } else {
        settings.start = std::min(settings.start, settings.budget);
    }
    if (!arguments.batch.empty()) {
        settings.batch =
            static_cast<std::size_t>(usage_integer("--batch", arguments.batch, 1, kMaxBudget));
    }
    if (!arguments.shared.seed.empty()) {
        settings.seed = static_cast<std::uint64_t>(
            usage_integer("--seed", arguments.shared.seed, 0, kMaxExploreSeed));
    }
    return settings;
}

std::vector<run::ExploreStrategy> strategies_of(const std::string& name) {
    if (name == kBothStrategies)
        return {run::ExploreStrategy::frontier, run::ExploreStrategy::random};
    return {*run::parse_explore_strategy(name)};
}

// curve.png through the sweep's learning-curves view: each strategy a line over the
// experiments spent, one run per point (its runs file is written beside it and removed).
void draw_curve(const fs::path& folder, const std::vector<run::ExploreProgress>& done,
                std::uint64_t seed, const std::string& size) {
    const run::RunsTable table = run::explore_runs_table(done, seed);
    if (table.rows.empty()) return;
    std::string text = run::runs_header(table.outputs);
    for (const run::RunRow& row : table.rows) text += run::format_run_row(row);
    const fs::path runs = folder / ".curve-runs.csv";
    write_file_atomically(runs, text);
    draw_curves_png(runs, folder / "curve.png", size, run::kExploreCurveXLabel);
    fs::remove(runs);
}

std::string round_line(const run::ExploreProgress& progress, std::size_t budget, double seconds) {
    const run::ExploreRound& round = progress.rounds.back();
    std::string line = "cocotte explore: " + run::to_string(progress.strategy) + " round " +
                       std::to_string(round.round) + ": " + std::to_string(round.experiments) +
                       " of " + std::to_string(budget) + " experiments, " +
                       std::to_string(round.models) + " models, test error";
    for (std::size_t j = 0; j < round.error_rate.size(); ++j) {
        char percent[32];
        std::snprintf(percent, sizeof percent, " %.2f%%", 100.0 * round.error_rate[j]);
        line += " " + progress.data.output_names[j] + percent;
    }
    char elapsed[32];
    std::snprintf(elapsed, sizeof elapsed, " (%.1f s)", seconds);
    return line + elapsed;
}

int run_explore(const ExploreArguments& arguments) {
    // From the start: a Ctrl-C while the test set is generated stops before the first round.
    InterruptGuard guard;
    if (!arguments.shared.points.empty()) {
        throw run::UsageError("--points does not apply to explore: --budget sets the experiments");
    }
    if (!arguments.shared.scene_seed.empty()) {
        throw run::UsageError(
            "--scene-seed does not apply to explore: --seed seeds the experiments, --test-seed "
            "the test set");
    }
    const run::ExploreSettings settings = settings_of(arguments);
    const auto test_points =
        usage_integer("--test-points", arguments.test_points, 1, kMaxTestPoints);
    const auto test_seed = usage_integer("--test-seed", arguments.test_seed, 0, kMaxExploreSeed);
    const LearnOptions options = run::learn_options(arguments.shared);
    const scenes::SceneEntry& entry = run::scene_entry(arguments.scene);
    const std::unique_ptr<scenes::Scene> scene = entry.create();
    run::apply_scene_options(arguments.shared, *scene);
    if (scene->input_ranges().empty()) {
        throw std::invalid_argument("scene " + entry.name +
                                    " cannot run experiments at chosen inputs, so it cannot be "
                                    "explored");
    }
    // The test set: the scene as given, generated with its own seed and size.
    const Dataset test =
        run::generate_explore_test_set(entry, *scene, static_cast<std::size_t>(test_points),
                                       static_cast<std::uint64_t>(test_seed));

    const fs::path folder = arguments.output;
    fs::create_directories(folder);
    const std::vector<run::ExploreStrategy> strategies = strategies_of(arguments.strategy);
    const bool per_strategy_folders = strategies.size() > 1;
    std::fprintf(stderr,
                 "cocotte explore: %s on %s, budget %zu (%zu random, then batches of %zu), "
                 "each round learned again from scratch; test set of %lld points (scene seed "
                 "%lld)\n",
                 arguments.strategy.c_str(), entry.name.c_str(), settings.budget, settings.start,
                 settings.batch, static_cast<long long>(test_points),
                 static_cast<long long>(test_seed));

    const auto began = std::chrono::steady_clock::now();
    std::vector<run::ExploreProgress> done;
    for (const run::ExploreStrategy strategy : strategies) {
        if (InterruptGuard::interrupted()) break;
        done.emplace_back();
        done.back().strategy = strategy;
        const auto on_round = [&](const run::ExploreProgress& progress) {
            done.back() = progress;
            run::write_explore_files(folder, done, per_strategy_folders);
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
            std::fprintf(stderr, "%s\n", round_line(progress, settings.budget, seconds).c_str());
        };
        done.back() = run::explore(*scene, test, strategy, settings, options,
                                   InterruptGuard::flag(), on_round);
    }
    draw_curve(folder, done, settings.seed, arguments.curve_size);
    const bool finished = !done.empty() && done.size() == strategies.size() &&
                          done.back().data.size() == settings.budget;
    if (InterruptGuard::interrupted() && !finished) {
        std::fprintf(stderr, "cocotte explore: interrupted: the rounds finished are kept in %s\n",
                     folder.string().c_str());
        return 130;  // the shell's code for a SIGINT
    }
    std::cout << "explored " << entry.name << " with " << arguments.strategy << ": "
              << (folder / "curve.csv").string() << ", " << (folder / "curve.png").string() << "\n";
    return kExitSuccess;
}

}  // namespace

Command add_explore_command(CLI::App& app) {
    auto arguments = std::make_shared<ExploreArguments>();
    const run::ExploreSettings defaults;
    app.add_option("--scene", arguments->scene, "scene name (see `cocotte scenes`)")->required();
    app.add_option("--budget", arguments->budget, "experiments in all")->required();
    app.add_option("--start", arguments->start,
                   "random experiments learned first (default " + std::to_string(defaults.start) +
                       ", at most the budget)");
    app.add_option("--batch", arguments->batch,
                   "experiments chosen per round after the start (default " +
                       std::to_string(defaults.batch) + ")");
    std::vector<std::string> strategies = run::explore_strategy_names();
    strategies.push_back(kBothStrategies);
    app.add_option("--strategy", arguments->strategy,
                   "how rounds choose: frontier (where the skills are least certain), random, "
                   "or both, one after the other")
        ->capture_default_str()
        ->check(CLI::IsMember(strategies));
    app.add_option("--test-points", arguments->test_points, "points of the test set")
        ->capture_default_str();
    app.add_option("--test-seed", arguments->test_seed,
                   "scene seed of the test set, generated as `cocotte generate` does")
        ->capture_default_str();
    app.add_option("--curve-size", arguments->curve_size, "size WIDTHxHEIGHT of DIR/curve.png")
        ->capture_default_str()
        ->check(render::frame_size_validator());
    run::add_shared_options(app, arguments->shared);
    // The shared schema's words, said for explore: the budget and --test-seed take the places of
    // --points and --scene-seed (both still parsed, to refuse them by name).
    app.get_option("--seed")->description(
        "seed of the experiments chosen, their noise and the forest (--forest-seed wins for the "
        "forest; default " +
        std::to_string(defaults.seed) + ")");
    app.get_option("--points")->group("");
    app.get_option("--scene-seed")->group("");
    app.add_option("-o,--output", arguments->output, "directory to write")->required();
    return [arguments] { return run_explore(*arguments); };
}

}  // namespace cocotte::cli
