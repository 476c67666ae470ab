// The subcommands of `cocotte`: each adds its options to the parser and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <cocotte/run/usage.hpp>
#include <functional>
#include <map>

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
Command add_explore_command(CLI::App& app);

// Parses the command line into `app` and runs the subcommand chosen, one of `commands`; prints
// a parse, usage or input error as `cocotte SUBCOMMAND: error: ...` and returns the exit code
// (kExitUsage for bad usage, kExitFailure for bad input or a failed run). Shared by `cocotte`
// and the renderer program behind `cocotte render`, so both answer alike.
int run_command_line(CLI::App& app, const std::map<CLI::App*, Command>& commands, int argc,
                     char** argv);

}  // namespace cocotte::cli
