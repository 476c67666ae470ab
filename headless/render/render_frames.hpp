// Learning a dataset and drawing its timeline as PNG frames named by step, with frames.csv, and
// optionally an animated GIF (giflib) and a video (ffmpeg).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <array>

#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/option_set.hpp>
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
    float ui_scale = 1.0f;         // the font atlas's scale (views::default_ui_scale)
    std::filesystem::path gif;     // empty: none
    std::filesystem::path video;   // empty: none
    std::filesystem::path ffmpeg;  // the program writing `video` (find_ffmpeg)
    views::Explanation explanation = views::ViewSettings{}.explanation;  // the captions' words
    std::string fonts_dir;
    double replay_speed = views::kDefaultReplaySpeed;  // the scene view's replay over the frames
};

struct RenderReport {
    std::size_t frames = 0;
    double draw_seconds = 0.0;       // ImGui + GL + read-back
    double encode_seconds = 0.0;     // PNG encoding and writing (on a second thread)
    double wall_seconds = 0.0;       // the whole frame loop
    double cpu_seconds = 0.0;        // CPU time of the frame loop, every thread
    double gif_seconds = 0.0;        // GIF encoding and writing (on the second thread)
    float caption_font_size = 0.0f;  // pixels: the explanation line's, measured in the frames
    bool gif_written = false;
    bool video_written = false;
};

// Animation time between two rendered frames: two ticks of the frame clock (1/30 s), as the
// frames have always been drawn.
inline constexpr std::size_t kTicksPerRenderedFrame = 2;

// The frame rate of the GIF and of the video: ten rendered frames per second.
inline constexpr int kAnimationFramesPerSecond = 10;

// Seconds into the scene view's replay in rendered frame `frame` (counted from 0) at `speed`:
// the frame clock's time, sped up or slowed down, as the studio's replay at that speed.
double replay_time_of_frame(std::size_t frame, double speed);

// The frame showing the state after `step` applied steps: "step_000150.png" (at least six
// digits; frames.csv, not the names' order, is the frame order beyond 999999 steps).
std::string frame_file_name(std::size_t step);

// `text` as one RFC 4180 field: in double quotes, its quotes doubled, when it holds a comma, a
// quote or a line break; as it is otherwise.
std::string csv_field(std::string_view text);

// The ffmpeg program on the PATH (the first executable `ffmpeg` in its folders), or an empty path
// when there is none: checked before anything is learned or drawn.
std::filesystem::path find_ffmpeg();

// Draws `run` (learned with its trace) as out/step_000000.png ..., one file per frame, and
// writes out/frames.csv (`frame,step,event,caption`: the frame's index, the step it shows, the
// step's views::step_event and its views::explain_step), then the GIF and the video when asked.
// Progress goes to stderr. Throws std::runtime_error (or InputError) when a frame, the GIF or
// the video cannot be made or written.
RenderReport render_frames(const RenderJob& job, run::LearnedRun& run);

// One side of `cocotte render --compare`: the option set and the run learned with it.
struct CompareRunJob {
    run::OptionSet set;
    run::LearnedRun* run = nullptr;
};

// Draws both runs side by side (views::draw_compare_layout), kept in step by phase
// (views::align_by_phase): one frame every `job.every` compare steps and the last, named by the
// compare step (step_000000.png, ...), and out/frames.csv `frame,step,phase,a_step,a_event,
// b_step,b_event`: the frame's index, its compare step and phase, then each run's own step and
// its views::step_event, the first option set's (a) and the second's (b). The GIF and the video
// as render_frames writes them. `job.layout`, the captions and the replay do not apply.
RenderReport render_compare_frames(const RenderJob& job, const std::array<CompareRunJob, 2>& runs);

}  // namespace cocotte::render
