// Cocotte Studio: poll, step the playback, draw the views and panels, render, swap.
#include <imgui.h>

#include <cmath>
#include <exception>
#include <iostream>

#include "canvas.hpp"
#include "frame_stats.hpp"
#include "keys.hpp"
#include "options.hpp"
#include "panels.hpp"
#include "screenshot.hpp"
#include "session.hpp"
#include "settings.hpp"
#include "startup.hpp"
#include "window.hpp"

namespace studio = cocotte::studio;

namespace {

int run(const studio::StudioOptions& options) {
    const auto settings_path = studio::default_settings_path();
    studio::LoadedSettings loaded = studio::load_settings(settings_path);
    studio::StudioSettings& settings = loaded.settings;
    studio::apply_options(options, settings);

    studio::Window window(settings.window_width, settings.window_height, "Cocotte Studio");
    studio::Session session(settings);
    session.notice = loaded.notice;
    studio::open_first_session(session, settings, options);
    studio::Canvas canvas;
    studio::FrameStats stats;

    // Scripted runs advance by a fixed step and ignore the pointer, so their frames repeat.
    const bool scripted = options.quit_after_frames >= 0 || options.max_frames > 0;
    int frames = 0;
    int frames_after_learning = 0;
    double replay_time = 0.0;
    double phase = 0.0;
    while (!window.should_close()) {
        window.set_ui_scale(settings.ui_scale);  // between frames: it rebuilds the font atlas
        window.begin_frame();
        stats.started();
        session.poll();

        const double dt = scripted ? 1.0 / 60.0 : ImGui::GetIO().DeltaTime;
        studio::handle_keys(session, settings);
        session.playback().update(dt);
        replay_time += dt;
        phase += dt;

        const ImVec2 display = ImGui::GetIO().DisplaySize;
        const float panel = studio::draw_panels(session, settings, display.y);
        studio::CanvasInput input;
        input.layout = settings.panels_visible ? settings.layout : "presentation";
        input.area = {ImVec2(panel, 0.0f), display};
        input.replay_time = replay_time;
        input.phase = phase;
        input.mouse = !scripted;
        canvas.draw(session, input);
        stats.built();

        window.render();
        stats.rendered(ImGui::GetDrawData()->TotalVtxCount);
        const bool learned = session.finished_runs() > 0;
        const bool done = learned && options.quit_after_frames >= 0 &&
                          ++frames_after_learning >= options.quit_after_frames;
        if (done || ++frames == options.max_frames) {
            if (!options.screenshot.empty()) {
                studio::write_png(options.screenshot, window.read_pixels());
                std::cout << "screenshot written to " << options.screenshot << "\n";
            }
            window.request_close();
        }
        window.swap();
        stats.frame_done(session.job() != nullptr);
    }
    settings.window_width = window.width();
    settings.window_height = window.height();
    studio::save_settings_if_allowed(settings_path, settings, loaded, options);
    if (options.frame_stats) stats.print(std::cout);
    if (!session.error.empty()) std::cerr << "cocotte-studio: " << session.error << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const studio::ParsedOptions parsed = studio::parse_options(argc, argv);
    if (parsed.exit_code) return *parsed.exit_code;
    try {
        return run(parsed.options);
    } catch (const std::exception& failure) {
        std::cerr << "cocotte-studio: " << failure.what() << "\n";
        return 1;
    }
}
