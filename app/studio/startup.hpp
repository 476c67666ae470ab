// Between the command line, the remembered settings and the first session: which wins.
#pragma once

#include <filesystem>

#include "options.hpp"
#include "session.hpp"
#include "settings.hpp"

namespace cocotte::studio {

// Command-line window size, layout and scene override the remembered ones.
void apply_options(const StudioOptions& options, StudioSettings& settings);

// Opens the remembered (or asked-for) scene or import, applies --points and --seed, and
// starts learning. A remembered import that no longer loads falls back to the default scene.
void open_first_session(Session& session, StudioSettings& settings, const StudioOptions& options);

// Saves on exit, except for scripted runs (a test must not rewrite a person's settings) and a
// damaged file that could not be moved aside. A failed write is reported on stderr.
void save_settings_if_allowed(const std::filesystem::path& path, const StudioSettings& settings,
                              const LoadedSettings& loaded, const StudioOptions& options);

}  // namespace cocotte::studio
