// CLI11 parsing of the studio's options; scene names are checked against the registry.
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/option_set.hpp>
#include <cocotte/run/usage.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/views.hpp>
#include <iostream>

#include "analysis.hpp"
#include "explore.hpp"

namespace cocotte::studio {
namespace {

std::string scene_list() {
    std::string names;
    for (const std::string& name : run::scene_names()) names += (names.empty() ? "" : ", ") + name;
    return names;
}

// Why --analysis SPEC is refused, or empty.
std::string analysis_spec_error(const std::string& spec) {
    AnalysisSettings scratch;
    try {
        apply_analysis_spec(spec, scratch);
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return {};
}

// Why --explore SPEC is refused, or empty.
std::string explore_spec_error(const std::string& spec) {
    ExploreChoices scratch;
    try {
        apply_explore_spec(spec, scratch);
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return {};
}

}  // namespace

ParsedOptions parse_options(int argc, char** argv) {
    ParsedOptions parsed;
    StudioOptions& o = parsed.options;
    CLI::App app("Cocotte Studio: watch COCOTTE discover skills, step by step", "cocotte-studio");
    auto* scene = app.add_option("--scene", o.scene, "scene to open (" + scene_list() + ")");
    auto* data = app.add_option("--data", o.data, "import this CSV instead of a scene");
    auto* structure = app.add_option("--structure", o.structure, "structure file of --data");
    scene->excludes(data);
    data->needs(structure);
    structure->needs(data);
    run::add_shared_options(app, o.shared);
    app.add_option("--output", o.output,
                   "the output to plot, by name (default: the first); its output group's sets, "
                   "models and domains are drawn");
    app.add_option("--save-model", o.save_model,
                   "write the model when the first learning run ends (JSON, as cocotte learn)");
    app.add_flag("--play", o.play, "play the timeline as soon as learning ends");
    app.add_option("--screenshot", o.screenshot, "write the window as a PNG, then quit");
    app.add_option("--quit-after-frames", o.quit_after_frames,
                   "quit after N frames, counted from the end of the first learning run")
        ->check(CLI::Range(0, 100000000));
    app.add_option("--max-frames", o.max_frames,
                   "quit after N frames in all, even while learning (benchmarks)")
        ->check(CLI::Range(1, 100000000));
    app.add_option(
        "--script", o.script,
        "play FILE's lines 'FRAME key NAME|move X Y|click X Y|screenshot FILE|state|boxes|"
        "drop FILE...|explore ACTION|learner FLAGS...|learn|wait|quit', frames counted from the "
        "end of the first learning run");
    app.add_flag("--frame-stats", o.frame_stats,
                 "print frame times (while learning and after) on exit");
    app.add_option("--layout", o.layout, "view layout: studio, data or presentation");
    app.add_option("--explain", o.explain,
                   "captions in plain words for a class, or the numbers compared: class or "
                   "detail (default: the remembered choice, else " +
                       views::explanation_name(views::ViewSettings{}.explanation) + ")");
    app.add_option("--width", o.width, "window width")->check(CLI::Range(320, 16384));
    app.add_option("--height", o.height, "window height")->check(CLI::Range(240, 16384));
    // The range the settings file accepts (0.5x to 3x), in the panel's own unit.
    app.add_option("--ui-scale", o.ui_scale_percent,
                   "text and widget size in percent (the panel's UI scale, e.g. 200)")
        ->check(CLI::Range(50, 300));
    app.add_option("--replay-speed", o.replay_speed,
                   "how fast the scene view replays the experiment: " + views::replay_speed_list() +
                       " (default: the remembered choice, else " +
                       views::replay_speed_name(views::kDefaultReplaySpeed) + ")");
    app.add_option("--analysis", o.analysis,
                   "open the Analysis panel and sweep at once: \"--points 10,20 --repeats 3 "
                   "[--seed S] [--test-seed S --test-points N | --test CSV --test-structure F] "
                   "[--variant NAME=OPTIONS]... [--baseline NAME]... [--jobs N]\"");
    app.add_option("--explore", o.explore,
                   "open Explore mode and explore the scene once it is learned: \"--budget N "
                   "[--start K] [--batch B] [--strategy frontier|random|both] [--seed S] "
                   "[--test-points N] [--test-seed S] [-o DIR] [--pause-after ROUND]\"");
    app.add_option("--compare", o.compare,
                   "learn the data with two option sets too, \"A=LEARN OPTIONS\" \"B=LEARN "
                   "OPTIONS\", and show them side by side, kept in step by phase; learner "
                   "options outside the sets apply to both")
        ->expected(1, 2);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        parsed.exit_code = run::report_parse_error(app, error);
        return parsed;
    }
    std::string invalid;
    try {
        // Checked now: the scene options once a scene is open.
        run::learn_options(o.shared);
        if (!o.compare.empty()) run::parse_compare_sets("--compare", o.compare);
    } catch (const run::UsageError& error) {
        std::cerr << "cocotte-studio: error: " << error.what() << "\n";
        parsed.exit_code = run::kExitUsage;
        return parsed;
    } catch (const std::invalid_argument& error) {
        invalid = error.what();
    }
    if (!invalid.empty()) {
        std::cerr << "cocotte-studio: error: " << invalid << "\n";
        parsed.exit_code = 1;
    } else if (!o.scene.empty() && scenes::find_scene(o.scene) == nullptr) {
        std::cerr << "cocotte-studio: error: --scene: "
                  << run::unknown_name_message("scene", o.scene, run::scene_names()) << "\n";
        parsed.exit_code = run::kExitUsage;
    } else if (!o.layout.empty() && !views::is_layout(o.layout)) {
        std::cerr << "cocotte-studio: error: --layout: "
                  << run::unknown_name_message("layout", o.layout, views::layout_names()) << "\n";
        parsed.exit_code = run::kExitUsage;
    } else if (!o.explain.empty() && !views::parse_explanation(o.explain)) {
        std::cerr << "cocotte-studio: error: --explain: "
                  << run::unknown_name_message("explanation", o.explain, views::explanation_names())
                  << "\n";
        parsed.exit_code = run::kExitUsage;
    } else if (!o.replay_speed.empty() && !views::parse_replay_speed(o.replay_speed)) {
        std::cerr << "cocotte-studio: error: --replay-speed must be one of "
                  << views::replay_speed_list() << ", got '" << o.replay_speed << "'\n";
        parsed.exit_code = run::kExitUsage;
    } else if (!o.analysis.empty() && !analysis_spec_error(o.analysis).empty()) {
        std::cerr << "cocotte-studio: error: " << analysis_spec_error(o.analysis) << "\n";
        parsed.exit_code = run::kExitUsage;
    } else if (!o.explore.empty() && !explore_spec_error(o.explore).empty()) {
        std::cerr << "cocotte-studio: error: " << explore_spec_error(o.explore) << "\n";
        parsed.exit_code = run::kExitUsage;
    } else if (!o.screenshot.empty() && o.quit_after_frames < 0) {
        o.quit_after_frames = 1;  // a screenshot needs an end: the first learned frame
    }
    return parsed;
}

}  // namespace cocotte::studio
