// The render loop over a learned run: one frame per K steps and the final state, as PNG.
#include "render_frames.hpp"

#include <sys/resource.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/views/views.hpp>

#include "frame_renderer.hpp"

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

bool ffmpeg_installed() {
    return std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
}

bool write_video(const RenderJob& job) {
    if (!ffmpeg_installed()) {
        std::cerr << "cocotte render: ffmpeg is not installed; skipping --video "
                  << job.video.string() << "\n";
        return false;
    }
    // yuv420p (what players accept) needs even sizes: pad by a pixel when odd.
    const std::string command =
        "ffmpeg -y -loglevel error -framerate 10 -i " +
        quote((job.out / "frame_%06d.png").string()) +
        " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p " +
        quote(job.video.string());
    if (std::system(command.c_str()) != 0)
        throw std::runtime_error("ffmpeg failed to write " + job.video.string());
    return true;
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

    FrameRenderer renderer(job.width, job.height, job.fonts_dir);
    const views::Rect window{ImVec2(0, 0),
                             ImVec2(static_cast<float>(job.width), static_cast<float>(job.height))};
    const std::vector<std::size_t> steps = frame_steps(timeline.steps(), job.every);
    std::cerr << "cocotte render: " << timeline.steps() << " steps, drawing " << steps.size()
              << " frames\n";
    RenderReport report;
    std::array<Image, 2> images;
    PngEncoder encoder;
    std::future<void> pending;
    const Clock::time_point loop_start = Clock::now();
    const double cpu_start = cpu_seconds();
    Clock::time_point last_note = loop_start;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        views::FrameMoment moment;
        moment.step = steps[i];
        moment.phase = views::clock_seconds(i * kTicksPerRenderedFrame);
        moment.replay_time = moment.phase;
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
        const Clock::time_point drawing = Clock::now();
        Image& image = images[i % 2];
        renderer.render(
            [&](ImDrawList* draw) {
                views::draw_layout(draw, frame, settings, job.layout, window);
            },
            image);
        report.draw_seconds += seconds_since(drawing);
        // Encoding runs on a second thread while the next frame is drawn: one frame in flight.
        if (pending.valid()) pending.get();
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06zu.png", i);
        pending =
            std::async(std::launch::async, [&report, &encoder, &image, path = job.out / name] {
                const Clock::time_point encoding = Clock::now();
                write_file_atomically(path, encoder.encode(image));
                report.encode_seconds += seconds_since(encoding);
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
    if (!job.video.empty()) report.video_written = write_video(job);
    return report;
}

}  // namespace cocotte::render
