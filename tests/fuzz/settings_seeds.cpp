// Writes settings files with the studio's own writer (settings_to_json), for make_seeds.py: the
// studio saves its settings only on a user's exit, never in a scripted run, so the seeds cannot
// come from a studio run. Usage: settings_seeds FOLDER (writes defaults.json and session.json).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "settings.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: settings_seeds FOLDER\n";
        return 2;
    }
    const std::filesystem::path folder = argv[1];
    using cocotte::studio::StudioSettings;
    const auto write = [&](const char* name, const StudioSettings& settings) {
        std::ofstream(folder / name, std::ios::binary)
            << cocotte::studio::settings_to_json(settings);
    };
    write("defaults.json", StudioSettings{});

    // A session a user leaves behind: an import, the learner changed in the panel, named skills.
    StudioSettings session;
    session.window_width = 1280;
    session.window_height = 720;
    session.layout = "presentation";
    session.panels_visible = false;
    session.ui_scale = 1.5f;
    session.panel_width = 420.0f;
    session.speed = 2.5;
    session.replay_speed = 0.5;
    session.scene = "step";
    session.parameters = {{"points", 40.0}, {"seed", 3.0}, {"noise", 0.04}};
    session.learner.mode = cocotte::LearnMode::cocotte_plus;
    session.learner.plus_passes = cocotte::PlusPasses::until_stable;
    session.learner.trees = 7;
    session.learner.batches.count = 3;
    session.learner.neighbours = 3;
    session.learner.neighbour_margin = 0.3;
    session.learner.drop_outliers = true;
    session.learner.outlier_max_points = 2;
    session.learner.forest_seed = 12345678901234ull;
    session.imported = true;
    session.import_csv = "data/ünïcode path/training.csv";
    session.two_inputs = true;
    session.input_x = 2;
    session.input_y = 3;
    session.explanation = cocotte::views::Explanation::detail;
    session.skill_names = {{"step", 1, "0123456789abcdef", "flat"},
                           {"training.csv", 42, "fedcba9876543210", "pushed \"far\""}};
    write("session.json", session);
    return 0;
}
