// `cocotte generate`: a scene's dataset written as DIR/data.csv and DIR/structure.txt, ready
// for `cocotte learn`; every parameter is checked before anything is written.
#include <charconv>
#include <cocotte/io.hpp>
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
    std::string points;
    std::string seed;
    std::string noise;
    std::vector<std::string> settings;  // NAME=VALUE
    std::string output;
};

double parse_number(const std::string& option, const std::string& text) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (text.empty() || error != std::errc() || stop != end) {
        throw std::invalid_argument(option + " must be a number, got '" + text + "'");
    }
    return value;
}

// The scene's own message names the parameter and its range; the option is added in front.
void apply(scenes::Scene& scene, const std::string& option, const std::string& name,
           const std::string& text) {
    try {
        scene.set_parameter(name, parse_number(option, text));
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(option + ": " + error.what());
    }
}

void apply_setting(scenes::Scene& scene, const std::string& setting) {
    const std::size_t equals = setting.find('=');
    if (equals == std::string::npos || equals == 0) {
        throw std::invalid_argument("--set expects NAME=VALUE, got '" + setting + "'");
    }
    apply(scene, "--set " + setting.substr(0, equals), setting.substr(0, equals),
          setting.substr(equals + 1));
}

int run_generate(const GenerateArguments& arguments) {
    const scenes::SceneEntry* entry = scenes::find_scene(arguments.scene);
    if (!entry) {
        throw run::UsageError(
            "--scene: " + run::unknown_name_message("scene", arguments.scene, run::scene_names()));
    }
    std::unique_ptr<scenes::Scene> scene = entry->create();
    if (!arguments.points.empty()) apply(*scene, "--points", "points", arguments.points);
    if (!arguments.seed.empty()) apply(*scene, "--seed", "seed", arguments.seed);
    if (!arguments.noise.empty()) apply(*scene, "--noise", "noise", arguments.noise);
    for (const std::string& setting : arguments.settings) apply_setting(*scene, setting);

    const Dataset data = scene->generate();
    const std::string csv = format_csv(data);
    const std::string structure = format_structure(data);
    const std::filesystem::path directory = arguments.output;
    std::filesystem::create_directories(directory);
    write_file_atomically(directory / "data.csv", csv);
    write_file_atomically(directory / "structure.txt", structure);

    std::cout << "scene " << entry->name << ":";
    for (const scenes::Parameter& parameter : scene->parameters()) {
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
    app.add_option("--points", arguments->points, "number of experiments");
    app.add_option("--seed", arguments->seed, "random seed");
    app.add_option("--noise", arguments->noise, "amplitude of the noise added to the outputs");
    app.add_option("--set", arguments->settings, "any scene parameter, as NAME=VALUE")
        ->allow_extra_args(false);
    app.add_option("-o,--output", arguments->output, "directory to write")->required();
    return [arguments] { return run_generate(*arguments); };
}

}  // namespace cocotte::cli
