// `cocotte scenes`: every registered scene with its description and parameters.
#include <cocotte/scenes/scene.hpp>
#include <cocotte/scenes/settings_fields.hpp>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"

namespace cocotte::cli {
namespace {

void print_parameter(const scenes::Parameter& parameter, std::ostream& out) {
    out << "    " << std::left << std::setw(16) << parameter.name << " " << std::setw(8)
        << scenes::format_value(parameter.value) << " [" << scenes::format_value(parameter.min)
        << ", " << scenes::format_value(parameter.max) << "]" << (parameter.integer ? " whole" : "")
        << "  " << parameter.help << "\n";
}

int run_scenes() {
    std::string category;
    for (const scenes::SceneEntry& entry : scenes::scene_registry()) {
        if (entry.category != category) {
            category = entry.category;
            std::cout << category << "\n";
        }
        std::cout << "  " << entry.name << ": " << entry.description << "\n";
        for (const scenes::Parameter& parameter : entry.create()->parameters()) {
            print_parameter(parameter, std::cout);
        }
    }
    return kExitSuccess;
}

}  // namespace

Command add_scenes_command(CLI::App& /*app*/) {
    return [] { return run_scenes(); };
}

}  // namespace cocotte::cli
