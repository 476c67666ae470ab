#include <cocotte/io.hpp>
#include <iostream>

#include "commands.hpp"

namespace cocotte::cli {

int run_command_line(CLI::App& app, const std::map<CLI::App*, Command>& commands, int argc,
                     char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return run::report_parse_error(app, error);
    }
    for (const auto& [sub, command] : commands) {
        if (!sub->parsed()) continue;
        try {
            return command();
        } catch (const run::UsageError& error) {
            std::cerr << "cocotte " << sub->get_name() << ": error: " << error.what() << "\n";
            return kExitUsage;
        } catch (const InputError& error) {
            std::cerr << "cocotte " << sub->get_name() << ": error: " << error.what() << "\n";
            return kExitFailure;
        } catch (const std::exception& error) {
            std::cerr << "cocotte " << sub->get_name() << ": error: " << error.what() << "\n";
            return kExitFailure;
        }
    }
    return kExitUsage;
}

}  // namespace cocotte::cli
