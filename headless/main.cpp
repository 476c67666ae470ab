// `cocotte`: learn, predict, evaluate, list scenes, generate data, render frames, sweep and
// explore. `render` runs in the renderer program (renderer_process.hpp), so that the other commands
// start without loading OSMesa and LLVM.
#include <iostream>
#include <map>
#include <string_view>

#include "commands.hpp"
#include "renderer_process.hpp"

int main(int argc, char** argv) {
    using namespace cocotte::cli;
    if (argc >= 2 && std::string_view(argv[1]) == "render") {
        try {
            exec_renderer(argc, argv);
        } catch (const std::exception& error) {
            std::cerr << "cocotte render: error: " << error.what() << "\n";
            return kExitFailure;
        }
    }
    CLI::App app{"cocotte: discover skills (COCOTTE, ICDL-EPIROB 2016) in experiment data",
                 "cocotte"};
    app.require_subcommand(1);
    std::map<CLI::App*, Command> commands;
    const auto add = [&](Command (*factory)(CLI::App&), const char* name, const char* description) {
        CLI::App* sub = app.add_subcommand(name, description);
        commands[sub] = factory(*sub);
    };
    add(add_learn_command, "learn", "learn skills from a CSV and a structure file");
    add(add_predict_command, "predict", "predict the outputs of new inputs with a model");
    add(add_evaluate_command, "evaluate", "measure a model's complexity and error on a test file");
    add(add_scenes_command, "scenes", "list the scenes and their parameters");
    add(add_generate_command, "generate", "write a scene's dataset as data.csv and structure.txt");
    // Listed in the help only: `cocotte render ...` is handed to the renderer program above.
    app.add_subcommand("render", "draw the learning as PNG frames, without a display")
        ->allow_extras();
    add(add_sweep_command, "sweep",
        "learning curves: learn subsets of every size, score them on a test file");
    add(add_sweep_run_command, "sweep-run",
        "one run of a sweep emitted with `sweep --emit-jobs`, into DIR/runs/K.csv");
    add(add_explore_command, "explore",
        "active exploration: choose a scene's experiments round by round, learn, score");
    return run_command_line(app, commands, argc, argv);
}
