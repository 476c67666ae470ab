// `cocotte`: learn, predict, evaluate, list scenes, generate data, render frames and sweep.
#include <cocotte/io.hpp>
#include <iostream>
#include <map>

#include "commands.hpp"

int main(int argc, char** argv) {
    using namespace cocotte::cli;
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
    add(add_render_command, "render", "draw the learning as PNG frames, without a display");
    add(add_sweep_command, "sweep",
        "learning curves: learn subsets of every size, score them on a test file");
    add(add_sweep_run_command, "sweep-run",
        "one run of a sweep emitted with `sweep --emit-jobs`, into DIR/runs/K.csv");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return cocotte::run::report_parse_error(app, error);
    }
    for (auto& [sub, command] : commands) {
        if (!sub->parsed()) continue;
        try {
            return command();
        } catch (const cocotte::run::UsageError& error) {
            std::cerr << "cocotte " << sub->get_name() << ": error: " << error.what() << "\n";
            return kExitUsage;
        } catch (const cocotte::InputError& error) {
            std::cerr << "cocotte " << sub->get_name() << ": error: " << error.what() << "\n";
            return kExitFailure;
        } catch (const std::exception& error) {
            std::cerr << "cocotte " << sub->get_name() << ": error: " << error.what() << "\n";
            return kExitFailure;
        }
    }
    return kExitUsage;
}
