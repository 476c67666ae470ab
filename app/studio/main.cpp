// Cocotte Studio: poll, step the playback, draw the views and panels, render, swap.
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "analysis.hpp"
#include "analysis_panel.hpp"
#include "canvas.hpp"
#include "explore.hpp"
#include "explore_panel.hpp"
#include "frame_stats.hpp"
#include "import_files.hpp"
#include "keys.hpp"
#include "options.hpp"
#include "panels.hpp"
#include "playback.hpp"
#include "screenshot.hpp"
#include "script.hpp"
#include "session.hpp"
#include "settings.hpp"
#include "startup.hpp"
#include "window.hpp"

namespace studio = cocotte::studio;

namespace {

// Feeds a script's events into ImGui's io, frame by frame, in place of GLFW's keyboard and mouse
// (a scripted run must not depend on where the real pointer is).
class ScriptPlayer {
  public:
    explicit ScriptPlayer(studio::Script script) : script_(std::move(script)) {}

    // Frame `frame` (0 before learning ends: nothing is injected then, as nothing is counted).
    void inject(ImGuiIO& io, int frame) {
        for (int key : held_) io.KeysDown[key] = false;
        held_.clear();
        bool click = false;
        for (const studio::ScriptEvent* event : frame > 0 ? script_.at(frame) : NoEvents{}) {
            using Kind = studio::ScriptEvent::Kind;
            if (event->kind == Kind::key) {
                const int key = *studio::glfw_key(event->text);
                io.KeysDown[key] = true;
                held_.push_back(key);
            } else if (event->kind == Kind::move || event->kind == Kind::click) {
                pointer_ = event->at;
                click |= event->kind == Kind::click;
            }
        }
        io.MousePos = pointer_;
        for (bool& down : io.MouseDown) down = false;
        io.MouseDown[0] = click;  // pressed for this frame, released the next
        io.MouseWheel = 0.0f;
        io.MouseWheelH = 0.0f;
    }

    // The files frame `frame` drops on the window, one list per `drop` line.
    std::vector<std::vector<std::string>> drops(int frame) const {
        std::vector<std::vector<std::string>> lists;
        for (const studio::ScriptEvent* event : frame > 0 ? script_.at(frame) : NoEvents{}) {
            if (event->kind == studio::ScriptEvent::Kind::drop) lists.push_back(event->files);
        }
        return lists;
    }

    // The Explore mode actions of frame `frame` ("start", "pause", "resume", "cancel").
    std::vector<std::string> explore_actions(int frame) const {
        std::vector<std::string> actions;
        for (const studio::ScriptEvent* event : frame > 0 ? script_.at(frame) : NoEvents{}) {
            if (event->kind == studio::ScriptEvent::Kind::explore) actions.push_back(event->text);
        }
        return actions;
    }

    // Frame `frame`'s `learner` and `learn` lines, in file order: what the user sets in the
    // "Parameters and learning" panel and its Learn button.
    void learner_actions(int frame, studio::Session& session, studio::StudioSettings& settings) {
        for (const studio::ScriptEvent* event : frame > 0 ? script_.at(frame) : NoEvents{}) {
            if (event->kind == studio::ScriptEvent::Kind::learner) {
                settings.learner = studio::learner_flags(event->flags, settings.learner);
            } else if (event->kind == studio::ScriptEvent::Kind::learn) {
                session.learn();
            }
        }
    }

    // After frame `frame` is rendered: screenshots, state and box lines; true when it asks to
    // quit. `panel` is the side panel's box (empty when hidden).
    bool after_render(int frame, const studio::Window& window, studio::Session& session,
                      const studio::StudioSettings& settings, const studio::Canvas& canvas,
                      cocotte::views::Rect panel, double replay_seconds, studio::Analysis& analysis,
                      const studio::ExploreMode& explore) {
        bool quit = false;
        for (const studio::ScriptEvent* event : frame > 0 ? script_.at(frame) : NoEvents{}) {
            using Kind = studio::ScriptEvent::Kind;
            if (event->kind == Kind::screenshot) {
                studio::write_png(event->text, window.read_pixels());
                std::cout << "screenshot written to " << event->text << "\n";
            } else if (event->kind == Kind::state) {
                print_state(frame, session, settings, replay_seconds, analysis, explore);
            } else if (event->kind == Kind::boxes) {
                print_boxes(frame, canvas, panel, analysis, explore);
            } else if (event->kind == Kind::wait) {
                waiting_ = true;
            } else if (event->kind == Kind::quit) {
                quit = true;
            }
        }
        return quit;
    }

    // After a `wait` line: true (no frame counts) while the studio is `busy` learning or
    // sweeping, then false for good.
    bool holding(bool busy) {
        if (waiting_ && !busy) waiting_ = false;
        return waiting_;
    }

  private:
    using NoEvents = std::vector<const studio::ScriptEvent*>;

    // "6,2,4": numbers joined by commas, one word of a state line.
    template <typename Number>
    static std::string joined(const std::vector<Number>& numbers) {
        std::string text;
        for (const Number number : numbers)
            text += (text.empty() ? "" : ",") + std::to_string(number);
        return text;
    }

    // One `box` line per box on screen: the panel (an ImGui window) and what the views drew.
    static void print_boxes(int frame, const studio::Canvas& canvas, cocotte::views::Rect panel,
                            studio::Analysis& analysis, const studio::ExploreMode& explore) {
        const auto line = [&](const std::string& name, const std::string& parent,
                              cocotte::views::Rect r) {
            std::cout << "box frame=" << frame << " name=" << name << " parent=" << parent
                      << " x0=" << r.min.x << " y0=" << r.min.y << " x1=" << r.max.x
                      << " y1=" << r.max.y << "\n";
        };
        if (panel.width() > 0) line("panel", "", panel);
        for (const cocotte::views::DrawnBox& box : canvas.record().boxes)
            line(box.name, box.parent, box.rect);
        for (const cocotte::views::ShortenedText& text : canvas.record().shortened)
            line("shortened", "", text.rect);
        if (explore.drawn_inputs) line("explore_inputs", "explore", *explore.drawn_inputs);
        if (explore.drawn_curves) line("explore_curves", "explore", *explore.drawn_curves);
        // The Analysis window's curve points, 2 pick radii wide: curve:SERIES:N:OUTPUT:METRIC.
        if (analysis.drawn_rect) {
            const cocotte::views::CurvesData& data = analysis.curves();
            const auto geometry =
                cocotte::views::learning_curves_geometry(data, *analysis.drawn_rect);
            line("curves", "analysis", *analysis.drawn_rect);
            const float r = cocotte::views::kCurvePointPickRadius;
            for (const cocotte::views::CurveLine& curve : geometry.lines) {
                for (std::size_t k = 0; k < curve.mean.size(); ++k) {
                    const ImVec2 at = curve.mean[k];
                    line("curve:" + data.series[curve.series].name + ":" +
                             std::to_string(data.series[curve.series].samples[k].n) + ":" +
                             data.outputs[curve.output] + ":" +
                             (curve.metric == cocotte::views::CurveMetric::complexity
                                  ? "complexity"
                                  : "error_rate"),
                         "curves",
                         cocotte::views::Rect{ImVec2(at.x - r, at.y - r),
                                              ImVec2(at.x + r, at.y + r)});
                }
            }
        }
        std::cout << std::flush;
    }

    // One line of key=value words, for tests to read.
    static void print_state(int frame, studio::Session& session,
                            const studio::StudioSettings& settings, double replay_seconds,
                            const studio::Analysis& analysis, const studio::ExploreMode& explore) {
        const auto point = [](std::optional<cocotte::PointIndex> p) {
            return p ? std::to_string(*p) : std::string("none");
        };
        const studio::Playback& playback = session.playback();
        std::cout << "state frame=" << frame << " scene=" << session.source_name()
                  << " step=" << playback.step() << " steps=" << playback.steps()
                  << " playing=" << playback.playing() << " panels=" << settings.panels_visible
                  << " learning=" << (session.job() != nullptr)
                  << " selected=" << point(session.selected())
                  << " hovered=" << point(session.hovered) << " output=" << session.output_name()
                  << " x=" << session.input_x_name();
        if (session.hovered) {
            const auto set = session.set_of(*session.hovered);
            std::cout << " hovered_set=" << (set ? std::to_string(*set) : std::string("none"));
        }
        const cocotte::views::InspectedSet inspected = session.inspected_set();
        std::cout << " pinned=" << point(session.pinned()) << " inspected="
                  << (inspected.reason == cocotte::views::InspectedSet::Reason::none
                          ? std::string("none")
                          : std::to_string(inspected.set))
                  << " ui_scale=" << settings.ui_scale << " imported=" << session.imported();
        // The panel's learner options, for the next Learn.
        const cocotte::LearnOptions& learner = settings.learner;
        std::cout << " mode=" << cocotte::to_string(learner.mode)
                  << " plus_passes=" << cocotte::to_string(learner.plus_passes)
                  << " batches=" << learner.batches.count
                  << " batches_every=" << learner.batches.every;
        if (session.imported()) std::cout << " rows=" << session.imported_files().rows;
        if (!session.error.empty()) std::cout << " error=1";
        std::cout << " replay=" << (session.replay() != nullptr)
                  << " replay_speed=" << settings.replay_speed << " replay_time=" << replay_seconds;
        // The shown run's size and model, and the Analysis sweep and the run opened from it.
        if (const studio::LearnedSession* shown = session.shown()) {
            std::size_t models = 0;
            std::vector<int> complexity(shown->run.data.output_names.size(), 0);
            if (shown->run.model) {
                for (const auto& group : shown->run.model->groups) {
                    models += group.skills.size();
                    for (std::size_t d = 0; d < group.outputs.size(); ++d)
                        complexity.at(group.outputs[d]) = group.total_complexity(d);
                }
            }
            std::cout << " points=" << shown->run.data.size() << " models=" << models
                      << " complexity=" << joined(complexity);
        }
        if (const studio::AnalysisJob* job = analysis.job()) {
            std::cout << " analysis=" << job->done() << "/" << job->total()
                      << " analysis_phase=" << job->phase()
                      << " curves=" << analysis.curves_visible;
        }
        if (const auto& opened = analysis.opened()) {
            std::cout << " analysis_run=" << opened->variant << "/" << opened->n << "/"
                      << opened->repeat << " run_models=" << opened->models
                      << " run_complexity=" << joined(opened->complexity);
        }
        if (!analysis.error.empty()) std::cout << " analysis_error=1";
        std::cout << " " << session.compare().state_words() << " " << explore.state_words() << "\n"
                  << std::flush;
    }

    studio::Script script_;
    std::vector<int> held_;
    ImVec2 pointer_{-1e30f, -1e30f};  // no pointer until the script moves it
    bool waiting_ = false;            // a `wait` line holds the frames
};

int run(const studio::StudioOptions& options) {
    std::optional<ScriptPlayer> script;
    if (!options.script.empty()) script.emplace(studio::load_script(options.script));
    const auto settings_path = studio::default_settings_path();
    studio::LoadedSettings loaded = studio::load_settings(settings_path);
    studio::StudioSettings& settings = loaded.settings;
    studio::apply_options(options, settings);

    studio::Window window(settings.window_width, settings.window_height, "Cocotte Studio");
    studio::Session session(settings);
    session.notice = loaded.notice;
    studio::open_first_session(session, settings, options);
    studio::Analysis analysis;
    if (!options.analysis.empty()) {
        studio::apply_analysis_spec(options.analysis, analysis.settings);
        analysis.section_open = true;
        analysis.start(session);
        if (!analysis.error.empty()) throw std::invalid_argument("--analysis: " + analysis.error);
    }
    studio::ExploreMode explore;
    if (!options.explore.empty()) {
        studio::apply_explore_spec(options.explore, explore.choices);
        explore.section_open = true;
    }
    bool explore_started = false;
    studio::Canvas canvas;
    studio::FrameStats stats;

    // Scripted runs advance by a fixed step, for ImGui too, and see only the script's pointer
    // (or none), so their frames repeat.
    const bool scripted = options.quit_after_frames >= 0 || options.max_frames > 0 || script;
    int frames = 0;
    int frames_after_learning = 0;
    int held_frames = 0;  // frames a script's `wait` held, left out of its count
    std::size_t runs_seen = 0;
    std::size_t selections_seen = 0;
    studio::ReplayClock replay_clock;
    double phase = 0.0;
    bool model_saved = false;
    bool compare_started = false;
    while (!window.should_close()) {
        window.set_ui_scale(settings.ui_scale);  // between frames: it rebuilds the font atlas
        // Before the frame starts, so a script knows whether this frame is the first learned one.
        session.poll();
        analysis.poll();
        explore.poll();
        // --explore: after the first run, so it explores the scene as the session shows it.
        if (!options.explore.empty() && !explore_started && session.finished_runs() > 0) {
            explore.start(session);
            if (!explore.error.empty()) throw std::invalid_argument("--explore: " + explore.error);
            explore_started = true;
        }
        // --compare: after the first run, so its output and axes are the session's.
        if (!options.compare.empty() && !compare_started && session.finished_runs() > 0) {
            session.learn_compare(
                cocotte::run::parse_compare_sets("--compare", options.compare, settings.learner));
            compare_started = true;
        }
        const bool learned =
            options.compare.empty() ? session.finished_runs() > 0 : session.compare().ended() > 0;
        if (learned && !options.save_model.empty() && !model_saved) {
            studio::save_learned_model(session, options.save_model);
            model_saved = true;
        }
        const bool holding = script && script->holding(session.job() != nullptr ||
                                                       analysis.running() || explore.busy());
        const int frame = learned && !holding ? frames_after_learning + 1 - held_frames : 0;
        // A held frame records nothing: sleeping leaves the cores to the workers it waits for.
        if (holding) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        window.begin_frame([&](ImGuiIO& io) {
            if (scripted) io.DeltaTime = static_cast<float>(cocotte::views::kFrameSeconds);
            if (script) script->inject(io, frame);
        });
        stats.started();

        // Files dropped on the window (a script's, in a scripted run) open as an import.
        std::vector<std::vector<std::string>> drops;
        if (script) drops = script->drops(frame);
        if (std::vector<std::string> dropped = window.take_dropped_files();
            !scripted && !dropped.empty())
            drops.push_back(std::move(dropped));
        for (const auto& files : drops) studio::open_dropped_files(session, files);
        if (script) {
            for (const std::string& action : script->explore_actions(frame)) {
                if (action == "start") {
                    explore.start(session);
                } else if (action == "cancel") {
                    explore.cancel();
                } else if (studio::ExploreJob* job = explore.job()) {
                    job->set_paused(action == "pause");
                }
            }
            script->learner_actions(frame, session, settings);
        }

        const double dt = scripted ? cocotte::views::kFrameSeconds : ImGui::GetIO().DeltaTime;
        studio::handle_keys(session, settings);
        session.playback().update(dt);
        replay_clock.update(dt, settings.replay_speed);
        phase += dt;
        // A finished run's highlights start their flashing afresh: frames counted from the end
        // of learning are then the same on every run (and match `cocotte render`'s).
        if (session.finished_runs() != runs_seen) {
            runs_seen = session.finished_runs();
            phase = 0.0;
        }

        const ImVec2 display = ImGui::GetIO().DisplaySize;
        const float panel = studio::draw_panels(session, settings, display.y, analysis, explore);
        if (settings.panels_visible) {
            studio::draw_analysis_curves(analysis, session, {ImVec2(panel, 0.0f), display});
            studio::draw_explore_window(explore, {ImVec2(panel, 0.0f), display});
        }
        studio::CanvasInput input;
        input.layout = settings.panels_visible ? settings.layout : "presentation";
        input.area = {ImVec2(panel, 0.0f), display};
        input.mouse = !scripted || script.has_value();
        input.explanation = settings.explanation;
        canvas.handle_pointer(session, input);
        // A newly selected experiment is replayed from its start.
        if (session.selections() != selections_seen) {
            selections_seen = session.selections();
            replay_clock.restart();
        }
        input.replay_time = replay_clock.seconds();
        input.replay_speed = settings.replay_speed;
        input.phase = phase;
        canvas.draw(session, input);
        stats.built();

        window.render();
        stats.rendered(ImGui::GetDrawData()->TotalVtxCount);
        if (learned) ++frames_after_learning;
        if (learned && holding) ++held_frames;
        const bool done = learned && options.quit_after_frames >= 0 &&
                          frames_after_learning >= options.quit_after_frames;
        const cocotte::views::Rect panel_box{ImVec2(0.0f, 0.0f), ImVec2(panel, display.y)};
        if (script && script->after_render(frame, window, session, settings, canvas, panel_box,
                                           replay_clock.seconds(), analysis, explore)) {
            window.request_close();
        }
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
