// `cocotte-render`: the renderer program behind `cocotte render` (which hands it its whole
// command line) and behind a sweep's curves.png (`curves`, run by the sweep). Its messages
// name `cocotte render` as the command the user typed.
#include <map>

#include "../commands.hpp"
#include "curves_picture.hpp"

int main(int argc, char** argv) {
    using namespace cocotte::cli;
    CLI::App app{"cocotte-render: the renderer behind `cocotte render`", "cocotte"};
    app.require_subcommand(1);
    std::map<CLI::App*, Command> commands;
    CLI::App* render =
        app.add_subcommand("render", "draw the learning as PNG frames, without a display");
    commands[render] = add_render_command(*render);
    CLI::App* curves = app.add_subcommand("curves", "a sweep's learning curves as a PNG");
    curves->group("");  // started by `cocotte sweep`, not by users
    commands[curves] = cocotte::render::add_curves_command(*curves);
    return run_command_line(app, commands, argc, argv);
}
