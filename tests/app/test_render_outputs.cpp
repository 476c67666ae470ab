// What `cocotte render` writes beside the frames: frames.csv (one row per frame, named by its
// step), the animated GIF (read back with giflib) and the video, which needs ffmpeg.
#include <gif_lib.h>
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <cocotte/learner.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/trace.hpp>
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "../headless/cli_runner.hpp"
#include "gif_writer.hpp"
#include "render_frames.hpp"

namespace cocotte::testing {
namespace {

namespace fs = std::filesystem;

// Quick to learn and to draw, with accepted and refused merges, an artifact step and the
// classifier; --every 7 so that a frame's index and its step differ.
const std::string kRender =
    "render --scene step --points 40 --seed 1 --size 320x200 --every 7 --captions";

// The learning `kRender` does, redone here.
struct StepRun {
    Dataset data;
    std::unique_ptr<Timeline> timeline;
    StepRun() {
        auto scene = scenes::find_scene("step")->create();
        scene->set_parameter("points", 40);
        scene->set_parameter("seed", 1);
        data = scene->generate();
        TraceRecorder recorder(data);
        LearnOptions options;
        options.forest_seed = 1;
        learn(data, options, &recorder);
        timeline = std::make_unique<Timeline>(data, recorder.take());
    }
};

// RFC 4180 records: fields split at commas outside quotes, "" inside quotes a quote.
std::vector<std::vector<std::string>> parse_csv_records(const std::string& text) {
    std::vector<std::vector<std::string>> records;
    std::vector<std::string> record;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            record.push_back(field);
            field.clear();
        } else if (c == '\n') {
            record.push_back(field);
            field.clear();
            records.push_back(record);
            record.clear();
        } else {
            field += c;
        }
    }
    EXPECT_FALSE(quoted) << "an unterminated quoted field";
    EXPECT_TRUE(field.empty() && record.empty()) << "the last record has no line end";
    return records;
}

struct Rgb {
    int width = 0, height = 0;
    std::vector<unsigned char> bytes;
};

Rgb decode_png(const fs::path& png) {
    Rgb image;
    int channels = 0;
    unsigned char* data = stbi_load(png.c_str(), &image.width, &image.height, &channels, 3);
    if (data == nullptr) return image;
    image.bytes.assign(data, data + static_cast<std::size_t>(image.width) * image.height * 3);
    stbi_image_free(data);
    return image;
}

struct GifCloser {
    void operator()(GifFileType* gif) const {
        int ignored = 0;
        DGifCloseFile(gif, &ignored);
    }
};
using GifFile = std::unique_ptr<GifFileType, GifCloser>;

// The whole GIF in memory (DGifSlurp), or null with the failure recorded.
GifFile read_gif(const fs::path& path) {
    int error = 0;
    GifFile gif(DGifOpenFileName(path.c_str(), &error));
    if (!gif) {
        ADD_FAILURE() << path << ": " << GifErrorString(error);
        return nullptr;
    }
    if (DGifSlurp(gif.get()) != GIF_OK) {
        ADD_FAILURE() << path << ": " << GifErrorString(gif->Error);
        return nullptr;
    }
    return gif;
}

// The scene view's replay over the rendered frames runs on the frame clock times the speed,
// as the studio's does: at 2x, frame 15 (half a second of frames) is a second into the replay.
TEST(RenderReplay, TheReplaySpeedScalesTheReplaysTimeOverTheFrames) {
    EXPECT_DOUBLE_EQ(render::replay_time_of_frame(0, 2.0), 0.0);
    EXPECT_DOUBLE_EQ(render::replay_time_of_frame(15, 1.0), 0.5);
    EXPECT_DOUBLE_EQ(render::replay_time_of_frame(15, 2.0), 1.0);
    EXPECT_DOUBLE_EQ(render::replay_time_of_frame(15, 0.25), 0.125);
}

TEST(RenderFramesCsv, OneRowPerFrameNamedByItsStepWithTheStepsExplanation) {
    ScratchDir scratch("render-frames-csv");
    const CliResult r = run_cli(kRender + " --out " + quote(scratch / "f"), scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto frames = frames_in(scratch / "f");
    const auto records = parse_csv_records(read_text(scratch / "f/frames.csv"));
    ASSERT_FALSE(records.empty());
    EXPECT_EQ(records.front(), (std::vector<std::string>{"frame", "step", "event", "caption"}));
    ASSERT_EQ(records.size(), frames.size() + 1) << "a header and one row per frame";

    StepRun run;
    const Trace& trace = run.timeline->trace();
    const std::size_t steps = run.timeline->steps();
    ASSERT_GT(steps, 14u);
    std::set<std::string> events;
    bool comma_seen = false;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const auto& row = records[i + 1];
        ASSERT_EQ(row.size(), 4u) << "row " << i;
        EXPECT_EQ(row[0], std::to_string(i));
        // Every 7th step, then the classified state.
        const std::size_t step = i + 1 == frames.size() ? steps : i * 7;
        EXPECT_EQ(row[1], std::to_string(step)) << "row " << i;
        EXPECT_EQ(frames[i].filename(), frame_name(step)) << "row " << i;
        EXPECT_EQ(row[2], views::step_event(trace, step)) << "row " << i;
        EXPECT_EQ(row[3], views::explain_step(trace, step, views::ViewSettings{}.explanation))
            << "row " << i;
        events.insert(row[2]);
        comma_seen |= row[3].find(',') != std::string::npos;
    }
    EXPECT_TRUE(comma_seen) << "the captions hold commas: their quoting is exercised";
    EXPECT_TRUE(events.count("start") && events.count("classified")) << r.out;
}

TEST(RenderFramesCsv, EventsNameWhatEachKindOfStepDid) {
    StepRun run;
    const Trace& trace = run.timeline->trace();
    EXPECT_EQ(views::step_event(trace, 0), "start");
    std::set<std::string> seen;
    for (std::size_t k = 1; k <= trace.steps.size(); ++k) {
        const TraceStep& s = trace.steps[k - 1];
        const std::string_view event = views::step_event(trace, k);
        seen.insert(std::string(event));
        switch (s.kind) {
            case TraceStep::Kind::merge:
                EXPECT_EQ(event, s.merge.accepted ? "merged" : "refused") << "step " << k;
                break;
            case TraceStep::Kind::artifact:
                EXPECT_EQ(event, s.artifact.dissolved ? "dissolved" : "kept") << "step " << k;
                break;
            case TraceStep::Kind::classifier:
                EXPECT_EQ(event, "classified") << "step " << k;
                break;
            case TraceStep::Kind::pair:
            case TraceStep::Kind::batch:
            case TraceStep::Kind::rollback:
            case TraceStep::Kind::outliers:
            case TraceStep::Kind::steal:
            case TraceStep::Kind::pass:
                ADD_FAILURE() << "a COCOTTE run in one go has no step of kind "
                              << static_cast<int>(s.kind);
                break;
        }
    }
    // This run has every kind the frames show but a dissolved artifact.
    for (const char* kind : {"merged", "refused", "kept", "classified"})
        EXPECT_TRUE(seen.count(kind)) << kind;
}

TEST(RenderFramesCsv, FieldsAreQuotedAsRfc4180Says) {
    EXPECT_EQ(render::csv_field("merged"), "merged");
    EXPECT_EQ(render::csv_field(""), "");
    EXPECT_EQ(render::csv_field("sets 1 and 2, complexity 2"), "\"sets 1 and 2, complexity 2\"");
    EXPECT_EQ(render::csv_field("the \"reason\""), "\"the \"\"reason\"\"\"");
    EXPECT_EQ(render::csv_field("two\nlines"), "\"two\nlines\"");
    // And the parser above reads them back.
    const std::string line = render::csv_field("a, \"b\"") + "," + render::csv_field("c") + "\n";
    EXPECT_EQ(parse_csv_records(line), (std::vector<std::vector<std::string>>{{"a, \"b\"", "c"}}));
}

TEST(RenderGif, ReadsBackAsTheFramesWithTheThemePaletteAndRepeatsExactly) {
    ScratchDir scratch("render-gif");
    const auto render = [&](const std::string& name) {
        const CliResult r = run_cli(kRender + " --out " + quote(scratch / name) + " --gif " +
                                        quote(scratch / (name + ".gif")),
                                    scratch);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_NE(r.out.find("wrote the GIF"), std::string::npos) << r.out;
    };
    render("a");
    render("b");
    const std::string bytes = read_text(scratch / "a.gif");
    ASSERT_FALSE(bytes.empty());
    EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
    EXPECT_EQ(bytes, read_text(scratch / "b.gif")) << "two runs give the same GIF";
    for (const auto& entry : fs::directory_iterator(scratch.path()))
        EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();

    const GifFile gif = read_gif(scratch / "a.gif");
    ASSERT_TRUE(gif);
    const auto frames = frames_in(scratch / "a");
    ASSERT_GE(frames.size(), 3u);
    EXPECT_EQ(static_cast<std::size_t>(gif->ImageCount), frames.size());
    EXPECT_EQ(gif->SWidth, 320);
    EXPECT_EQ(gif->SHeight, 200);
    ASSERT_NE(gif->SColorMap, nullptr);
    ASSERT_EQ(gif->SColorMap->ColorCount, 256);
    const auto palette = render::gif_palette();
    for (int i = 0; i < 256; ++i) {
        const GifColorType c = gif->SColorMap->Colors[i];
        EXPECT_EQ(c.Red, palette[i].r) << i;
        EXPECT_EQ(c.Green, palette[i].g) << i;
        EXPECT_EQ(c.Blue, palette[i].b) << i;
    }
    for (int k = 0; k < gif->ImageCount; ++k) {
        const SavedImage& image = gif->SavedImages[k];
        EXPECT_EQ(image.ImageDesc.Width, 320);
        EXPECT_EQ(image.ImageDesc.Height, 200);
        GraphicsControlBlock control{};
        ASSERT_EQ(DGifSavedExtensionToGCB(gif.get(), k, &control), GIF_OK) << "frame " << k;
        EXPECT_EQ(control.DelayTime, 100 / render::kAnimationFramesPerSecond) << "frame " << k;
        // Each pixel is the PNG's, mapped to its nearest palette entry.
        const Rgb png = decode_png(frames[static_cast<std::size_t>(k)]);
        ASSERT_EQ(png.width, 320);
        std::size_t wrong = 0;
        long error = 0;
        for (std::size_t p = 0; p < 320u * 200u; ++p) {
            const render::PaletteColour colour{png.bytes[p * 3], png.bytes[p * 3 + 1],
                                               png.bytes[p * 3 + 2]};
            const std::uint8_t index = image.RasterBits[p];
            wrong += index != render::nearest_palette_index(palette, colour);
            error += std::abs(palette[index].r - colour.r) + std::abs(palette[index].g - colour.g) +
                     std::abs(palette[index].b - colour.b);
        }
        EXPECT_EQ(wrong, 0u) << "frame " << k;
        // The palette is made for these frames: on average a channel is off by under 2 levels.
        EXPECT_LT(static_cast<double>(error) / (320.0 * 200.0 * 3.0), 2.0) << "frame " << k;
    }
}

TEST(RenderGif, AnUnwritableGifIsNamedBeforeAnythingIsDrawn) {
    ScratchDir scratch("render-gif-unwritable");
    // A file inside a plain file cannot be made, even by root.
    write_text(scratch / "blocker", "not a folder");
    const std::string gif = scratch / "blocker/out.gif";
    const CliResult r =
        run_cli(kRender + " --out " + quote(scratch / "f") + " --gif " + quote(gif), scratch);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("--gif: cannot write " + gif), std::string::npos) << r.err;
    EXPECT_TRUE(frames_in(scratch / "f").empty()) << "refused before the first frame";

    fs::create_directories(scratch / "folder.gif");
    const CliResult folder = run_cli(
        kRender + " --out " + quote(scratch / "g") + " --gif " + quote(scratch / "folder.gif"),
        scratch);
    EXPECT_EQ(folder.exit_code, 1) << folder.err;
    EXPECT_NE(folder.err.find("folder.gif is a folder"), std::string::npos) << folder.err;
}

TEST(RenderGif, WriterRefusesAFrameOfAnotherSizeNamingItsFile) {
    ScratchDir scratch("render-gif-writer");
    const fs::path path = scratch / "w.gif";
    {
        render::GifWriter writer(path, 64, 48, 10);
        render::Image wrong;
        wrong.width = 48;
        wrong.height = 64;
        wrong.rgba.assign(48u * 64u * 4u, 255);
        try {
            writer.add_frame(wrong);
            ADD_FAILURE() << "a 48x64 frame went into a 64x48 GIF";
        } catch (const std::exception& error) {
            EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos)
                << error.what();
        }
    }
    // Unfinished: neither the GIF nor its temporary file is left.
    EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(RenderGif, ThePaletteHoldsTheThemeColoursOnceEach) {
    const auto palette = render::gif_palette();
    std::set<std::tuple<int, int, int>> distinct;
    for (const auto& c : palette) distinct.insert({c.r, c.g, c.b});
    EXPECT_EQ(distinct.size(), 256u) << "no entry wasted on a repeat";
    const auto has = [&](ImU32 colour) {
        const std::tuple<int, int, int> rgb{(colour >> IM_COL32_R_SHIFT) & 0xFF,
                                            (colour >> IM_COL32_G_SHIFT) & 0xFF,
                                            (colour >> IM_COL32_B_SHIFT) & 0xFF};
        return distinct.count(rgb) == 1;
    };
    const views::Theme& t = views::theme();
    for (ImU32 c : {t.background, t.panel, t.text, t.text_dim, t.singleton, t.accepted, t.refused})
        EXPECT_TRUE(has(c)) << std::hex << c;
    for (std::size_t i = 0; i < views::palette_size(); ++i) {
        EXPECT_TRUE(has(views::palette_colour(static_cast<int>(i)))) << "set colour " << i;
        EXPECT_TRUE(has(views::lighten(views::palette_colour(static_cast<int>(i)), 0.6f)))
            << "lightened set colour " << i;
    }
    // An entry is its own nearest.
    for (int i = 0; i < 256; ++i) EXPECT_EQ(render::nearest_palette_index(palette, palette[i]), i);
    EXPECT_EQ(palette, render::gif_palette()) << "the same every time";
}

// A folder holding only an ffmpeg that records what it was given, for PATH.
fs::path fake_ffmpeg(const ScratchDir& scratch) {
    const fs::path bin = scratch.path() / "fake-bin";
    fs::create_directories(bin);
    const fs::path program = bin / "ffmpeg";
    // Only absolute paths: PATH holds this folder alone.
    write_text(program,
               "#!/bin/sh\n"
               "printf '%s\\n' \"$@\" > " +
                   quote((scratch.path() / "ffmpeg-arguments.txt").string()) +
                   "\n"
                   "/bin/cat > " +
                   quote((scratch.path() / "ffmpeg-input.bin").string()) +
                   "\n"
                   "for last in \"$@\"; do :; done\n"
                   "printf 'video' > \"$last\"\n");
    fs::permissions(program, fs::perms::owner_all);
    return bin;
}

TEST(RenderVideo, WithoutFfmpegOnThePathExitsOneNamingItAndDrawsNothing) {
    ScratchDir scratch("render-video-no-ffmpeg");
    fs::create_directories(scratch.path() / "empty-bin");
    const CliResult r = test_support::run_command(
        "PATH=" + quote(scratch / "empty-bin") + " " + quote(COCOTTE_CLI) + " " + kRender +
            " --out " + quote(scratch / "f") + " --video " + quote(scratch / "out.mp4"),
        scratch);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("ffmpeg is not on the PATH"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--video " + (scratch / "out.mp4")), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("learning"), std::string::npos) << "checked before learning: " << r.err;
    EXPECT_FALSE(fs::exists(scratch / "f")) << "no frames folder, no frames";
    EXPECT_FALSE(fs::exists(scratch / "out.mp4"));
}

TEST(RenderVideo, FfmpegGetsTheFramesInFrameOrderAtTenPerSecond) {
    ScratchDir scratch("render-video-fake-ffmpeg");
    const fs::path bin = fake_ffmpeg(scratch);
    const CliResult r = test_support::run_command(
        "PATH=" + quote(bin.string()) + " " + quote(COCOTTE_CLI) + " " + kRender + " --out " +
            quote(scratch / "f") + " --video " + quote(scratch / "out.mp4"),
        scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote the video"), std::string::npos) << r.out;
    // Written through a temporary file with the video's extension, renamed into place.
    EXPECT_EQ(read_text(scratch / "out.mp4"), "video");
    const std::string arguments = read_text(scratch / "ffmpeg-arguments.txt");
    EXPECT_NE(arguments.find("-framerate\n10\n"), std::string::npos) << arguments;
    EXPECT_NE(arguments.find(".mp4\n"), std::string::npos) << arguments;
    // The input is every PNG frame, in frames.csv's order.
    std::string expected;
    const auto records = parse_csv_records(read_text(scratch / "f/frames.csv"));
    ASSERT_GT(records.size(), 2u);
    for (std::size_t i = 1; i < records.size(); ++i)
        expected += read_text(scratch.path() / "f" / frame_name(std::stoul(records[i][1])));
    EXPECT_EQ(read_text(scratch / "ffmpeg-input.bin"), expected);
    for (const auto& entry : fs::directory_iterator(scratch.path()))
        EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace cocotte::testing
