// Learning a dataset and drawing its timeline as numbered PNG frames (and a video with ffmpeg).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <cocotte/run/learned_run.hpp>
#include <cocotte/views/views.hpp>

namespace cocotte::render {

struct RenderJob {
    std::string title;
    std::filesystem::path out;
    int width = 1280;
    int height = 720;
    std::size_t every = 1;
    std::string layout = "studio";
    views::DataViewSettings data_view;  // the data view's projection and output
    std::size_t group = 0;              // the output group drawn
    bool captions = false;
    views::Explanation explanation = views::ViewSettings{}.explanation;  // the captions' words
    std::filesystem::path video;                                         // empty: none
    std::string fonts_dir;
};

struct RenderReport {
    std::size_t frames = 0;
    double draw_seconds = 0.0;    // ImGui + GL + read-back
    double encode_seconds = 0.0;  // PNG encoding and writing (on a second thread)
    double wall_seconds = 0.0;    // the whole frame loop
    double cpu_seconds = 0.0;     // CPU time of the frame loop, every thread
    bool video_written = false;
};

// Animation time between two rendered frames: two ticks of the frame clock (1/30 s), as the
// frames have always been drawn.
inline constexpr std::size_t kTicksPerRenderedFrame = 2;

// Draws `run` (learned with its trace) as out/frame_000000.png ... Progress goes to stderr.
// Throws std::runtime_error (or InputError) when a frame cannot be made or written.
RenderReport render_frames(const RenderJob& job, run::LearnedRun& run);

}  // namespace cocotte::render
