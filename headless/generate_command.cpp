// `cocotte generate`: a scene's dataset written as DIR/data.csv and DIR/structure.txt, ready
// for `cocotte learn`; every parameter is checked before anything is written.
#include <cocotte/io.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/options.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/scenes/settings_fields.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "commands.hpp"

namespace cocotte::cli {
namespace {

struct GenerateArguments {
    std::string scene;
    run::SharedOptions shared{run::OptionGroups{.scene = true}};
    std::string output;
};

int run_generate(const GenerateArguments& arguments) {
    const scenes::SceneEntry& entry = run::scene_entry(arguments.scene);
    const run::SourceData source = run::load_source(
        run::SceneSource{entry.name, run::scene_parameters(arguments.shared, entry)});
    const Dataset& data = source.data;
    const std::string csv = format_csv(data);
    const std::string structure = format_structure(data);
    const std::filesystem::path directory = arguments.output;
    std::filesystem::create_directories(directory);
    write_file_atomically(directory / "data.csv", csv);
    write_file_atomically(directory / "structure.txt", structure);

    std::cout << "scene " << entry.name << ":";
    for (const scenes::Parameter& parameter : source.scene->parameters()) {
        std::cout << " " << parameter.name << "=" << scenes::format_value(parameter.value);
    }
    std::cout << "\nwrote " << (directory / "data.csv").string() << " (" << data.size()
              << " points) and " << (directory / "structure.txt").string() << "\n";
    return kExitSuccess;
}

}  // namespace

Command add_generate_command(CLI::App& app) {
    auto arguments = std::make_shared<GenerateArguments>();
    app.add_option("--scene", arguments->scene, "scene name (see `cocotte scenes`)")->required();
    run::add_shared_options(app, arguments->shared);
    app.add_option("-o,--output", arguments->output, "directory to write")->required();
    return [arguments] { return run_generate(*arguments); };
}

}  // namespace cocotte::cli
