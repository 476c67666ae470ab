// The render loop over a learned run: one frame per K steps and the final state, as PNG files
// named by step, frames.csv, and the GIF and the video of the same frames.
#include "render_frames.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/views/compare.hpp>
#include <cocotte/views/views.hpp>

#include "frame_renderer.hpp"
#include "gif_writer.hpp"

namespace cocotte::render {
namespace {

using Clock = std::chrono::steady_clock;

// CPU seconds of every thread so far: on a shared machine, a steadier measure than wall time.
double cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6;
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// The steps drawn: 0, K, 2K, ... and always the last (the classified state).
std::vector<std::size_t> frame_steps(std::size_t steps, std::size_t every) {
    std::vector<std::size_t> list;
    for (std::size_t s = 0; s < steps; s += every) list.push_back(s);
    list.push_back(steps);
    return list;
}

// The experiment the scene view replays: the first point of the step's subject.
PointIndex subject_point(const Timeline& timeline, std::size_t group) {
    const TraceStep* step = timeline.last_step();
    if (step == nullptr || group >= timeline.state().groups.size()) return 0;
    const auto& sets = timeline.state().groups[group].sets;
    SetId id = 0;
    if (step->kind == TraceStep::Kind::merge) {
        id = step->merge.accepted ? step->merge.merged : step->merge.candidate.a;
    } else if (step->kind == TraceStep::Kind::artifact) {
        if (step->artifact.dissolved && !step->artifact.moves.empty())
            return step->artifact.moves.front().first;
        id = step->artifact.set;
    } else if (step->kind == TraceStep::Kind::pair) {
        if (step->pair.outcome == PlusPairStep::Outcome::steal)
            return step->pair.stolen_points.front();
        return step->pair.p;
    } else {
        return 0;
    }
    const auto it = sets.find(id);
    return it == sets.end() || it->second.points.empty() ? 0 : it->second.points.front();
}

std::string quote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// SIGPIPE ignored while it lives, so a writer to a program that died gets an error, not death.
class SigpipeIgnored {
  public:
    SigpipeIgnored() {
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        sigemptyset(&ignore.sa_mask);
        sigaction(SIGPIPE, &ignore, &previous_);
    }
    ~SigpipeIgnored() { sigaction(SIGPIPE, &previous_, nullptr); }
    SigpipeIgnored(const SigpipeIgnored&) = delete;
    SigpipeIgnored& operator=(const SigpipeIgnored&) = delete;

  private:
    struct sigaction previous_ {};
};

struct PipeCloser {
    void operator()(std::FILE* pipe) const {
        if (pipe != nullptr) pclose(pipe);
    }
};

// The frames, in frame order, piped to ffmpeg as one PNG stream: no file-name pattern to get
// wrong, whatever the steps drawn. ffmpeg writes a temporary file with the video's own
// extension (its format comes from it), renamed into place once ffmpeg succeeded.
void write_video(const RenderJob& job, const std::vector<std::string>& frame_files) {
    const std::filesystem::path& video = job.video;
    std::filesystem::path temporary = video;
    temporary.replace_filename(video.stem().string() + ".tmp-" +
                               std::to_string(static_cast<long>(getpid())) +
                               video.extension().string());
    // yuv420p (what players accept) needs even sizes: pad by a pixel when odd.
    const std::string command = quote(job.ffmpeg.string()) +
                                " -y -loglevel error -f image2pipe -c:v png -framerate " +
                                std::to_string(kAnimationFramesPerSecond) +
                                " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 "
                                "-pix_fmt yuv420p " +
                                quote(temporary.string());
    const SigpipeIgnored sigpipe_ignored;
    std::unique_ptr<std::FILE, PipeCloser> pipe(popen(command.c_str(), "w"));
    if (!pipe) throw std::runtime_error("cannot start ffmpeg to write " + video.string());
    bool fed = true;
    for (const std::string& name : frame_files) {
        const std::string png = read_text_file(job.out / name);
        if (std::fwrite(png.data(), 1, png.size(), pipe.get()) != png.size()) {
            fed = false;  // ffmpeg stopped reading: its status says why
            break;
        }
    }
    const int status = pclose(pipe.release());
    std::error_code ignored;
    if (!fed || status != 0) {
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error("ffmpeg failed to write " + video.string());
    }
    std::error_code error;
    std::filesystem::rename(temporary, video, error);
    if (error) {
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + video.string() + ": " + error.message());
    }
}

}  // namespace

std::string frame_file_name(std::size_t step) {
    char name[40];
    std::snprintf(name, sizeof name, "step_%06zu.png", step);
    return name;
}

std::string csv_field(std::string_view text) {
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::filesystem::path find_ffmpeg() {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return {};
    std::string_view folders(path);
    while (true) {
        const std::size_t colon = folders.find(':');
        // An empty entry is the current folder, as the shell reads it.
        const std::string_view folder = folders.substr(0, colon);
        const std::filesystem::path candidate =
            std::filesystem::path(folder.empty() ? "." : std::string(folder)) / "ffmpeg";
        std::error_code error;
        if (std::filesystem::is_regular_file(candidate, error) &&
            access(candidate.c_str(), X_OK) == 0)
            return candidate;
        if (colon == std::string_view::npos) return {};
        folders.remove_prefix(colon + 1);
    }
}

double replay_time_of_frame(std::size_t frame, double speed) {
    return views::clock_seconds(frame * kTicksPerRenderedFrame) * speed;
}

namespace {

// One frame of a render loop: how to draw it, and what frames.csv says of it after `frame,`.
struct FrameDrawer {
    // Draws frame `i` into `draw`, filling `window`; the frame's data is made before drawing.
    std::function<void(std::size_t i, ImDrawList* draw)> draw;
    std::function<std::string(std::size_t i)> csv_fields;
};

// Draws `steps.size()` frames, frame i named by steps[i], each encoded as PNG on a second thread
// while the next is drawn, then frames.csv (`csv_header`, then `i,` and the frame's fields per
// line), the GIF and the video.
RenderReport write_frames(const RenderJob& job, const std::vector<std::size_t>& steps,
                          const std::string& csv_header, const FrameDrawer& drawer) {
    FrameRenderer renderer(job.width, job.height, job.fonts_dir, job.ui_scale);
    // Opened before the first frame: a GIF that cannot be written costs no drawing.
    std::optional<GifWriter> gif;
    if (!job.gif.empty()) {
        gif.emplace(job.gif, job.width, job.height, 100 / kAnimationFramesPerSecond);
    }
    RenderReport report;
    std::vector<std::string> frame_files;
    std::string frames_csv = csv_header + "\n";
    std::array<Image, 2> images;
    PngEncoder encoder;
    std::future<void> pending;
    const Clock::time_point loop_start = Clock::now();
    const double cpu_start = cpu_seconds();
    Clock::time_point last_note = loop_start;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const Clock::time_point drawing = Clock::now();
        Image& image = images[i % 2];
        renderer.render([&](ImDrawList* draw) { drawer.draw(i, draw); }, image);
        report.draw_seconds += seconds_since(drawing);
        // Encoding runs on a second thread while the next frame is drawn: one frame in flight.
        if (pending.valid()) pending.get();
        frame_files.push_back(frame_file_name(steps[i]));
        frames_csv += std::to_string(i) + "," + drawer.csv_fields(i) + "\n";
        pending = std::async(std::launch::async, [&report, &encoder, &image, &gif,
                                                  path = job.out / frame_files.back()] {
            const Clock::time_point encoding = Clock::now();
            write_file_atomically(path, encoder.encode(image));
            report.encode_seconds += seconds_since(encoding);
            if (gif) {
                const Clock::time_point gif_encoding = Clock::now();
                gif->add_frame(image);
                report.gif_seconds += seconds_since(gif_encoding);
            }
        });
        ++report.frames;
        if (seconds_since(last_note) >= 1.0) {
            std::cerr << "cocotte render: frame " << i + 1 << " of " << steps.size() << "\n";
            last_note = Clock::now();
        }
    }
    if (pending.valid()) pending.get();
    report.wall_seconds = seconds_since(loop_start);
    report.cpu_seconds = cpu_seconds() - cpu_start;
    write_file_atomically(job.out / "frames.csv", frames_csv);
    if (gif) {
        gif->finish();
        report.gif_written = true;
    }
    if (!job.video.empty()) {
        write_video(job, frame_files);
        report.video_written = true;
    }
    return report;
}

views::Rect window_of(const RenderJob& job) {
    return views::Rect{ImVec2(0, 0),
                       ImVec2(static_cast<float>(job.width), static_cast<float>(job.height))};
}

}  // namespace

RenderReport render_frames(const RenderJob& job, run::LearnedRun& run) {
    const std::size_t group = job.group;
    views::ViewSettings settings;
    settings.captions = job.captions;
    settings.explanation = job.explanation;
    settings.data = job.data_view;
    const views::ViewCaches caches = views::compute_view_caches(run, group, settings.data);
    const Timeline& timeline = *run.timeline;
    std::map<PointIndex, scenes::Replay> replays;
    const views::Rect window = window_of(job);
    const std::vector<std::size_t> steps = frame_steps(timeline.steps(), job.every);
    std::cerr << "cocotte render: " << timeline.steps() << " steps, drawing " << steps.size()
              << " frames\n";
    float caption_font_size = 0.0f;
    FrameDrawer drawer;
    drawer.draw = [&](std::size_t i, ImDrawList* draw) {
        views::FrameMoment moment;
        moment.step = steps[i];
        moment.phase = views::clock_seconds(i * kTicksPerRenderedFrame);
        moment.replay_time = replay_time_of_frame(i, job.replay_speed);
        moment.replay_speed = job.replay_speed;
        if (run.scene && run.scene->can_replay()) {
            // The subject is the step's own: read from the state at this step.
            run.timeline->seek(steps[i]);
            const PointIndex p = subject_point(timeline, group);
            moment.selected = p;
            auto it = replays.find(p);
            if (it == replays.end())
                it = replays.emplace(p, run.scene->replay(run.data.input_row(p))).first;
            moment.replay = &it->second;
        }
        const views::Frame frame = views::make_frame(run, caches, job.title, moment);
        // The caption's size as the frames draw it, with the renderer's own font.
        if (i == 0) {
            caption_font_size =
                views::compute_layout(job.layout, window, settings.captions).caption_font_size;
        }
        views::draw_layout(draw, frame, settings, job.layout, window);
    };
    drawer.csv_fields = [&](std::size_t i) {
        const Trace& trace = timeline.trace();
        return std::to_string(steps[i]) + "," + csv_field(views::step_event(trace, steps[i])) +
               "," + csv_field(views::explain_step(trace, steps[i], job.explanation));
    };
    RenderReport report = write_frames(job, steps, "frame,step,event,caption", drawer);
    report.caption_font_size = caption_font_size;
    return report;
}

RenderReport render_compare_frames(const RenderJob& job, const std::array<CompareRunJob, 2>& runs) {
    views::ViewSettings settings;
    settings.captions = false;
    settings.data = job.data_view;
    std::array<views::ViewCaches, 2> caches;
    std::array<views::CompareRun, 2> compare_runs;
    for (std::size_t r = 0; r < 2; ++r) {
        caches[r] = views::compute_view_caches(*runs[r].run, job.group, settings.data);
        compare_runs[r] =
            views::CompareRun{runs[r].set.name, runs[r].set.options_text, runs[r].run, &caches[r]};
    }
    const views::CompareAlignment alignment =
        views::align_by_phase(runs[0].run->timeline->trace(), runs[1].run->timeline->trace());
    const views::Rect window = window_of(job);
    const std::vector<std::size_t> steps = frame_steps(alignment.compare_steps(), job.every);
    std::cerr << "cocotte render: " << alignment.compare_steps() << " compare steps ("
              << runs[0].set.name << " " << runs[0].run->timeline->steps() << " steps, "
              << runs[1].set.name << " " << runs[1].run->timeline->steps() << "), drawing "
              << steps.size() << " frames\n";
    FrameDrawer drawer;
    drawer.draw = [&](std::size_t i, ImDrawList* draw) {
        const views::CompareFrame frame =
            views::make_compare_frame(compare_runs, alignment, job.title, steps[i],
                                      views::clock_seconds(i * kTicksPerRenderedFrame));
        views::draw_compare_layout(draw, frame, settings, window);
    };
    drawer.csv_fields = [&](std::size_t i) {
        const views::CompareSpan* span = alignment.span_at(steps[i]);
        std::string fields = std::to_string(steps[i]) + "," +
                             std::string(views::learning_phase_name(
                                 span ? span->phase : views::LearningPhase::start));
        for (std::size_t r = 0; r < 2; ++r) {
            const std::size_t step = alignment.steps[steps[i]][r];
            // Appended piece by piece: GCC 12 warns (-Wrestrict) on the chained temporaries.
            fields += ',';
            fields += std::to_string(step);
            fields += ',';
            fields += csv_field(views::step_event(runs[r].run->timeline->trace(), step));
        }
        return fields;
    };
    return write_frames(job, steps, "frame,step,phase,a_step,a_event,b_step,b_event", drawer);
}

}  // namespace cocotte::render
