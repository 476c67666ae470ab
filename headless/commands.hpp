// The subcommands of `cocotte`: each adds its options to the parser and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <cocotte/run/usage.hpp>
#include <functional>

namespace cocotte::cli {

// Exit codes shared by every subcommand.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;  // bad input, or the work failed
using run::kExitUsage;                  // bad command line, the same in every program

using Command = std::function<int()>;

Command add_learn_command(CLI::App& app);
Command add_predict_command(CLI::App& app);
Command add_evaluate_command(CLI::App& app);
Command add_scenes_command(CLI::App& app);
Command add_generate_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_sweep_run_command(CLI::App& app);

}  // namespace cocotte::cli
