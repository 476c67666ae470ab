// `cocotte render`: the studio's frames as PNG files, drawn offscreen (no display needed).
#include <cocotte/io.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/option_set.hpp>
#include <cocotte/run/options.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/fonts.hpp>
#include <cocotte/views/views.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "../arguments.hpp"
#include "../commands.hpp"
#include "../file_roles.hpp"
#include "../progress.hpp"
#include "frame_renderer.hpp"
#include "render_frames.hpp"

namespace cocotte::cli {
namespace {

struct RenderArguments {
    std::string scene;
    run::SharedOptions shared{run::OptionGroups{.learner = true, .scene = true}};
    std::string data;
    std::string structure;
    std::string out;
    std::string size = "1280x720";
    std::string every = "1";
    std::string layout = "studio";
    std::string projection;  // empty: the result against the first input
    std::string output;      // empty: the first output of the first group
    bool captions = false;
    float scale = 0.0f;  // 0: views::default_ui_scale of the size
    std::string gif;
    std::string explain = views::explanation_name(views::ViewSettings{}.explanation);
    std::string video;
    std::string save_model;  // empty: the model is not written
    std::string replay_speed = views::replay_speed_name(views::kDefaultReplaySpeed);
    std::vector<std::string> compare;  // two NAME=OPTIONS: learn both and draw them side by side
};

// Fails before the (possibly long) learning when no frame could be written.
void prepare_output(const std::filesystem::path& out) {
    std::error_code error;
    std::filesystem::create_directories(out, error);
    if (error || !std::filesystem::is_directory(out)) {
        throw std::invalid_argument("--out: cannot create the folder " + out.string() +
                                    (error ? ": " + error.message() : std::string()));
    }
    const std::filesystem::path probe = out / ".cocotte-render-probe";
    {
        std::ofstream file(probe);
        if (!file) throw std::invalid_argument("--out: cannot write into " + out.string());
    }
    std::filesystem::remove(probe, error);
}

// Fails before the learning when the GIF could not be written where asked: a file beside it is
// made and removed (the GIF itself is written through such a temporary file).
void prepare_gif(const std::filesystem::path& gif) {
    std::error_code ignored;
    if (std::filesystem::is_directory(gif, ignored))
        throw std::invalid_argument("--gif: " + gif.string() + " is a folder, not a file name");
    std::filesystem::path probe = gif;
    probe += ".cocotte-render-probe";
    {
        std::ofstream file(probe);
        if (!file) {
            throw std::invalid_argument("--gif: cannot write " + gif.string() + ": " +
                                        std::strerror(errno));
        }
    }
    std::filesystem::remove(probe, ignored);
}

std::string joined(const std::vector<std::string>& names) {
    std::string list;
    for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
    return list;
}

// `result:INPUT` or `inputs:INPUT_X,INPUT_Y`, by input name: the studio's two projections. Names
// are checked against the data, so this runs once the data is known but before learning.
views::DataViewSettings parse_projection(const std::string& text, const Dataset& data) {
    views::DataViewSettings settings;
    if (text.empty()) return settings;
    const std::string inputs = " (inputs: " + joined(data.input_names) + ")";
    const auto index_of = [&](const std::string& name) {
        const auto& names = data.input_names;
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) {
            throw std::invalid_argument("--projection: unknown input '" + name + "'" + inputs);
        }
        return static_cast<std::size_t>(it - names.begin());
    };
    const std::size_t colon = text.find(':');
    const std::string kind = text.substr(0, colon);
    const std::string rest = colon == std::string::npos ? std::string() : text.substr(colon + 1);
    if (kind == "result" && !rest.empty() && rest.find(',') == std::string::npos) {
        settings.projection = views::Projection::result_vs_input;
        settings.input_x = index_of(rest);
        return settings;
    }
    const std::size_t comma = rest.find(',');
    if (kind == "inputs" && comma != std::string::npos) {
        settings.projection = views::Projection::two_inputs;
        settings.input_x = index_of(rest.substr(0, comma));
        settings.input_y = index_of(rest.substr(comma + 1));
        if (settings.input_x == settings.input_y) {
            throw std::invalid_argument(
                "--projection: inputs:INPUT_X,INPUT_Y needs two different "
                "inputs, got '" +
                text + "'" + inputs);
        }
        return settings;
    }
    throw std::invalid_argument(
        "--projection must be result:INPUT or inputs:INPUT_X,INPUT_Y, got '" + text + "'" + inputs);
}

// The output group holding `name`, and the output's place in it: the sets, models and domains
// drawn are that group's.
void select_output(const std::string& name, const Dataset& data, render::RenderJob& job) {
    if (name.empty()) return;
    const auto& names = data.output_names;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
        throw std::invalid_argument("--output: unknown output '" + name +
                                    "' (outputs: " + joined(names) + ")");
    }
    const auto output = static_cast<std::size_t>(it - names.begin());
    for (std::size_t g = 0; g < data.groups.size(); ++g) {
        const auto& outputs = data.groups[g].outputs;
        const auto place = std::find(outputs.begin(), outputs.end(), output);
        if (place != outputs.end()) {
            job.group = g;
            job.data_view.output = static_cast<std::size_t>(place - outputs.begin());
            return;
        }
    }
    throw std::invalid_argument("--output: output '" + name + "' is in no output group");
}

// --scale: a plain decimal number in [kMinUiScale, kMaxUiScale]. CLI11's own range check lets
// "nan" through (no comparison with it is true), so the parser refuses the value here: bad usage,
// exit 2, as for the studio's --width.
CLI::Validator ui_scale_validator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            float value = 0.0f;
            const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(),
                                                       value, std::chars_format::fixed);
            if (text.empty() || error != std::errc() || stop != text.data() + text.size() ||
                !(value >= views::kMinUiScale && value <= views::kMaxUiScale)) {
                return "must be a number from 0.5 to 4 (1: the text size of a 1280x720 frame), "
                       "got '" +
                       text + "'";
            }
            return std::string();
        },
        "0.5 to 4");
}

// The scene, or the files: scene options apply to a scene only.
run::DataSource data_source(const RenderArguments& arguments) {
    const run::SharedOptions& shared = arguments.shared;
    if (!arguments.scene.empty()) {
        const scenes::SceneEntry& entry = run::scene_entry(arguments.scene);
        return run::SceneSource{entry.name, run::scene_parameters(shared, entry)};
    }
    if (arguments.data.empty() || arguments.structure.empty()) {
        throw std::invalid_argument(
            "give --scene NAME, or --data FILE.csv with --structure FILE.txt");
    }
    if (!shared.scene_seed.empty() || !shared.noise.empty() || !shared.settings.empty()) {
        throw std::invalid_argument("--scene-seed, --noise and --set apply to --scene only");
    }
    return run::FileSource{
        arguments.data, arguments.structure, run::parse_row_count(shared.points), {}};
}

void print_report(const render::RenderJob& job, const render::RenderReport& report) {
    const double frames = static_cast<double>(std::max<std::size_t>(report.frames, 1));
    std::cerr << "cocotte render: " << report.frames << " frames at " << job.width << "x"
              << job.height << ": drawing " << report.draw_seconds * 1000 / frames << " ms, PNG "
              << report.encode_seconds * 1000 / frames << " ms per frame, CPU "
              << report.cpu_seconds * 1000 / frames << " ms per frame; "
              << frames / std::max(report.wall_seconds, 1e-9) << " frames/s\n";
    std::cout << "wrote " << report.frames << " frames to " << job.out.string() << "\n";
    if (report.gif_written) {
        std::cerr << "cocotte render: GIF " << report.gif_seconds * 1000 / frames
                  << " ms per frame\n";
        std::cout << "wrote the GIF " << job.gif.string() << "\n";
    }
    if (report.video_written) std::cout << "wrote the video " << job.video.string() << "\n";
}

// Learns the same points with each option set, then draws both side by side.
int render_compare(const RenderArguments& arguments, render::RenderJob& job, run::SourceData source,
                   const std::array<run::OptionSet, 2>& sets) {
    std::array<run::LearnedRun, 2> learned;
    for (std::size_t r = 0; r < 2; ++r) {
        std::cerr << "cocotte render: learning " << source.data.size() << " points with "
                  << sets[r].name << " ("
                  << (sets[r].options_text.empty() ? "the defaults" : sets[r].options_text)
                  << ")\n";
        StderrProgress progress("cocotte render");
        // The second run learns a copy of the same points: both see exactly the same data.
        // Every steal tried is a step, as in the studio: the frames are the studio's steps.
        learned[r] = run::learn_run(r == 0 ? run::SourceData(source) : std::move(source),
                                    sets[r].options, &progress, run::TraceRecording::record_steals);
    }
    // One x axis for both halves, chosen from the first run's models, so both plot alike.
    if (arguments.projection.empty()) {
        job.data_view.input_x =
            views::default_input_x(*learned[0].model, job.group, job.data_view.output);
    }
    const render::RenderReport report = render::render_compare_frames(
        job,
        {render::CompareRunJob{sets[0], &learned[0]}, render::CompareRunJob{sets[1], &learned[1]}});
    print_report(job, report);
    return kExitSuccess;
}

int run_render(const RenderArguments& arguments) {
    render::RenderJob job;
    render::parse_frame_size("--size", arguments.size, job.width, job.height);
    job.ui_scale =
        arguments.scale > 0.0f ? arguments.scale : views::default_ui_scale(job.width, job.height);
    job.every =
        static_cast<std::size_t>(parse_integer("--every", arguments.every, 1, 1'000'000'000));
    const LearnOptions options = run::learn_options(arguments.shared);
    const bool comparing = !arguments.compare.empty();
    std::array<run::OptionSet, 2> compare_sets;
    if (comparing) {
        compare_sets = run::parse_compare_sets("--compare", arguments.compare, options);
        if (!arguments.save_model.empty()) {
            throw run::UsageError(
                "--save-model writes one run's model; with --compare, learn "
                "each option set with `cocotte learn`");
        }
        if (arguments.captions) {
            throw run::UsageError(
                "--captions: the compare frames have no caption line (each "
                "half says its phase and step)");
        }
    }
    if (!views::is_layout(arguments.layout)) {
        throw run::UsageError("--layout: " + run::unknown_name_message("layout", arguments.layout,
                                                                       views::layout_names()));
    }
    job.layout = arguments.layout;
    const run::DataSource source_spec = data_source(arguments);
    refuse_overwriting({{"--data", arguments.data}, {"--structure", arguments.structure}},
                       {{"--gif", arguments.gif},
                        {"--video", arguments.video},
                        {"--save-model", arguments.save_model},
                        {"--out", (std::filesystem::path(arguments.out) / "frames.csv").string()}});
    if (!arguments.video.empty()) {
        // Before anything is learned or drawn: a video that cannot be made wastes no time.
        job.ffmpeg = render::find_ffmpeg();
        if (job.ffmpeg.empty()) {
            throw std::invalid_argument(
                "--video " + arguments.video +
                ": ffmpeg is not on the PATH (apt-get install ffmpeg; --gif needs no ffmpeg); "
                "nothing was rendered");
        }
    }
    const auto explanation = views::parse_explanation(arguments.explain);
    if (!explanation) {
        throw run::UsageError("--explain: " +
                              run::unknown_name_message("explanation", arguments.explain,
                                                        views::explanation_names()));
    }
    job.explanation = *explanation;
    const auto replay_speed = views::parse_replay_speed(arguments.replay_speed);
    if (!replay_speed) {
        throw run::UsageError("--replay-speed must be one of " + views::replay_speed_list() +
                              ", got '" + arguments.replay_speed + "'");
    }
    job.replay_speed = *replay_speed;
    job.captions = arguments.captions;
    job.gif = arguments.gif;
    job.video = arguments.video;
    job.out = arguments.out;
    job.fonts_dir = views::find_theme_fonts_dir(views::theme_font_dirs()).string();
    run::SourceData source = run::load_source(source_spec);
    job.title = arguments.scene.empty() ? std::filesystem::path(arguments.data).filename().string()
                                        : arguments.scene;
    const Dataset& data = source.data;
    job.data_view = parse_projection(arguments.projection, data);
    select_output(arguments.output, data, job);
    prepare_output(job.out);
    if (!job.gif.empty()) prepare_gif(job.gif);
    if (comparing) return render_compare(arguments, job, std::move(source), compare_sets);
    std::cerr << "cocotte render: learning " << data.size() << " points\n";
    StderrProgress progress("cocotte render");
    // Every steal tried is a step, as in the studio: the frames are the studio's steps.
    run::LearnedRun learned =
        run::learn_run(std::move(source), options, &progress, run::TraceRecording::record_steals);
    if (arguments.projection.empty()) {
        job.data_view.input_x =
            views::default_input_x(*learned.model, job.group, job.data_view.output);
    }
    if (!arguments.save_model.empty()) save_model(*learned.model, arguments.save_model);
    const render::RenderReport report = render::render_frames(job, learned);
    std::cerr << "cocotte render: UI scale " << job.ui_scale << ", caption font "
              << report.caption_font_size << " px\n";
    if (!arguments.save_model.empty())
        std::cout << "model written to " << arguments.save_model << "\n";
    print_report(job, report);
    return kExitSuccess;
}

}  // namespace

Command add_render_command(CLI::App& app) {
    auto arguments = std::make_shared<RenderArguments>();
    auto* scene =
        app.add_option("--scene", arguments->scene, "scene to generate (see `cocotte scenes`)");
    run::add_shared_options(app, arguments->shared);
    auto* data =
        app.add_option("--data", arguments->data, "CSV of experiments (instead of --scene)");
    app.add_option("--structure", arguments->structure, "structure file of --data");
    scene->excludes(data);
    app.add_option("--out", arguments->out,
                   "folder for the frames, named by the step they show (step_000000.png, ...), "
                   "and frames.csv (frame,step,event,caption)")
        ->required();
    app.add_option("--size", arguments->size, "frame size WIDTHxHEIGHT")->capture_default_str();
    app.add_option("--scale", arguments->scale,
                   "the text size, as the studio's UI scale (default: 1 up to 1280x720, "
                   "growing with --size above: 1.5 at 1920x1080)")
        ->check(ui_scale_validator());
    app.add_option("--every", arguments->every, "draw one frame every K steps")
        ->capture_default_str();
    app.add_option("--layout", arguments->layout, "studio, data or presentation")
        ->capture_default_str();
    app.add_option("--projection", arguments->projection,
                   "data view: result:INPUT (the result against one input; default: the input most "
                   "final models depend on) "
                   "or inputs:INPUT_X,INPUT_Y (two inputs, the result as colour)");
    app.add_option("--output", arguments->output,
                   "the output to plot, by name (default: the first); its output group's sets, "
                   "models and domains are drawn");
    app.add_flag("--captions", arguments->captions, "draw the explanation line into each frame");
    app.add_option("--replay-speed", arguments->replay_speed,
                   "how fast the scene view replays the experiment over the frames: " +
                       views::replay_speed_list())
        ->capture_default_str();
    app.add_option("--explain", arguments->explain,
                   "the captions' words: class (plain words) or detail (the numbers compared)")
        ->capture_default_str();
    app.add_option("--gif", arguments->gif,
                   "also write the frames as this animated GIF (10 frames/s, the theme's palette)");
    app.add_option("--video", arguments->video,
                   "also write this MP4 (10 frames/s; needs ffmpeg on the PATH)");
    app.add_option("--save-model", arguments->save_model, "also write the learned model (JSON)");
    app.add_option("--compare", arguments->compare,
                   "learn the data with two option sets, \"A=LEARN OPTIONS\" \"B=LEARN OPTIONS\", "
                   "and draw both side by side, kept in step by phase (merging, artifacts, "
                   "classifier); learner options given outside the sets apply to both")
        ->expected(1, 2);
    return [arguments] { return run_render(*arguments); };
}

}  // namespace cocotte::cli
