// Between the command line, the remembered settings and the first session: which wins.
#pragma once

#include <filesystem>

#include "options.hpp"
#include "session.hpp"
#include "settings.hpp"

namespace cocotte::studio {

// Command-line window size, layout, scene and learner options override the remembered ones.
void apply_options(const StudioOptions& options, StudioSettings& settings);

// Opens the remembered (or asked-for) scene or import, applies the scene options (--points,
// the scene seed, --noise, --set; throws std::invalid_argument for a bad one), and starts
// learning. A remembered import that no longer loads falls back to the default scene.
void open_first_session(Session& session, StudioSettings& settings, const StudioOptions& options);

// --save-model: writes the shown run's model (call once the first learning run has ended).
// Throws when that run failed or the file cannot be written.
void save_learned_model(const Session& session, const std::string& path);

// Saves on exit, except for scripted runs (a test must not rewrite a person's settings) and a
// damaged file that could not be moved aside. A failed write is reported on stderr.
void save_settings_if_allowed(const std::filesystem::path& path, const StudioSettings& settings,
                              const LoadedSettings& loaded, const StudioOptions& options);

}  // namespace cocotte::studio
