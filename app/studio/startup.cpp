// Start-up and shut-down decisions of the studio, kept out of the main loop.
#include "startup.hpp"

#include <cocotte/model_file.hpp>
#include <cocotte/run/learned_run.hpp>
#include <exception>
#include <iostream>
#include <stdexcept>

namespace cocotte::studio {

namespace {
constexpr const char* kDefaultScene = "pusher-table";
}

void apply_options(const StudioOptions& options, StudioSettings& settings) {
    if (options.width) settings.window_width = *options.width;
    if (options.height) settings.window_height = *options.height;
    if (options.ui_scale_percent)
        settings.ui_scale = static_cast<float>(*options.ui_scale_percent) / 100.0f;
    if (!options.layout.empty()) settings.layout = options.layout;
    if (!views::is_layout(settings.layout)) settings.layout = "studio";
    if (const auto explanation = views::parse_explanation(options.explain))
        settings.explanation = *explanation;  // checked by parse_options
    if (const auto speed = views::parse_replay_speed(options.replay_speed))
        settings.replay_speed = *speed;  // checked by parse_options
    if (!options.scene.empty()) {
        if (options.scene != settings.scene || settings.imported) settings.parameters.clear();
        settings.scene = options.scene;
        settings.imported = false;
    }
    if (!options.data.empty()) {
        settings.imported = true;
        settings.import_csv = options.data;
        settings.import_structure = options.structure;
    }
    settings.learner = run::learn_options(options.shared, settings.learner);
    // The scene options are checked on a scratch copy of the scene now, before a window opens,
    // so that a bad value is named even without a display. An import is checked when it opens:
    // its ranges depend on the file.
    if (!settings.imported && scenes::find_scene(settings.scene) != nullptr) {
        run::scene_parameters(options.shared, run::scene_entry(settings.scene));
    }
}

void open_first_session(Session& session, StudioSettings& settings, const StudioOptions& options) {
    bool opened = false;
    if (settings.imported) {
        opened = session.import_dataset(settings.import_csv, settings.import_structure);
    }
    if (!opened) opened = session.open_scene(settings.scene);
    if (!opened) {
        settings.parameters.clear();
        session.open_scene(kDefaultScene);
    }
    session.apply_scene_options(options.shared);
    session.set_autoplay(options.play);
    session.request_output(options.output);
    session.learn();
}

void save_learned_model(const Session& session, const std::string& path) {
    const LearnedSession* shown = session.shown();
    if (shown == nullptr || !shown->run.model) {
        throw std::runtime_error("--save-model: the first learning run has no model (" +
                                 session.error + ")");
    }
    save_model(*shown->run.model, path);
    std::cout << "model written to " << path << "\n";
}

void save_settings_if_allowed(const std::filesystem::path& path, const StudioSettings& settings,
                              const LoadedSettings& loaded, const StudioOptions& options) {
    if (options.quit_after_frames >= 0 || options.max_frames > 0 || !options.script.empty() ||
        !loaded.writable) {
        return;
    }
    try {
        save_settings(path, settings);
    } catch (const std::exception& failure) {
        std::cerr << "cocotte-studio: cannot save the settings: " << failure.what() << "\n";
    }
}

}  // namespace cocotte::studio
