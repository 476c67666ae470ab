// The Analysis panel in the studio under xvfb-run: `--analysis` sweeps the scene on worker
// threads, the curves window shows the runs' learning curves (its markers where the views put
// them, in the series' colours), and a click on a curve point opens that run in the timeline:
// the subset of the sweep's run, learned with the variant's options, as the normal session.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <atomic>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/sweep_runner.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/views/curves.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.hpp"
#include "../support/scratch.hpp"
#include "analysis.hpp"

namespace {

namespace fs = std::filesystem;
namespace run = cocotte::run;
using cocotte::test_support::quote;

using Words = std::map<std::string, std::string>;

// The lines of `out` starting with `kind` ("state" or "box"), as key=value maps.
std::vector<Words> lines_of(const std::string& out, const std::string& kind) {
    std::vector<Words> list;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(kind + " ", 0) != 0) continue;
        Words words;
        std::istringstream in(line.substr(kind.size() + 1));
        for (std::string word; in >> word;) {
            const std::size_t eq = word.find('=');
            if (eq != std::string::npos) words[word.substr(0, eq)] = word.substr(eq + 1);
        }
        list.push_back(words);
    }
    return list;
}

// The sweep the tests ask for: pusher-table's 60 points (scene seed 1), tested on 60 more
// generated with scene seed 2, three sizes, three repeats, a second variant and two baselines.
const std::string kScene = "--scene pusher-table --points 60 --seed 1 --width 1280 --height 720";
const std::string kSweep =
    "--points 15,30,45 --repeats 3 --seed 1 --variant \"inputs-only=--inputs-only-distance\" "
    "--baseline nearest-neighbour --baseline global-polynomial --jobs 2";

cocotte::Dataset pusher_points(int seed) {
    auto scene = cocotte::scenes::find_scene("pusher-table")->create();
    scene->set_parameter("points", 60);
    scene->set_parameter("seed", seed);
    return scene->generate();
}

class StudioAnalysis : public ::testing::Test {
  protected:
    void SetUp() override {
        COCOTTE_SKIP_WITHOUT_XVFB();
        scratch_.emplace();
        dir_ = scratch_->path();
        fs::create_directories(dir_ / "config");
    }
    cocotte::test_support::ProcessResult studio(const std::string& script) const {
        const fs::path file = dir_ / "script.txt";
        std::ofstream(file) << script;
        // --max-frames: a sweep that never ends fails the test instead of hanging it.
        return cocotte::test_support::run_command(
            "cd " + quote(dir_.string()) + " && XDG_CONFIG_HOME=" +
                quote((dir_ / "config").string()) + " " + cocotte::test_support::kXvfbRun + " " +
                quote(COCOTTE_STUDIO) + " " + kScene + " --analysis " + quote(kSweep) +
                " --max-frames 20000 --script " + quote(file.string()),
            *scratch_);
    }
    std::optional<cocotte::test_support::ScratchDir> scratch_;
    fs::path dir_;
};

struct Pixel {
    int r = 0, g = 0, b = 0;
};

Pixel pixel_at(const fs::path& png, int x, int y, int& width, int& height) {
    int channels = 0;
    unsigned char* data = stbi_load(png.c_str(), &width, &height, &channels, 3);
    if (data == nullptr) return {};
    const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x)) *
                           3;
    const Pixel p{data[at], data[at + 1], data[at + 2]};
    stbi_image_free(data);
    return p;
}

TEST_F(StudioAnalysis, ASweepsCurvesAndAClickOpensItsRunInTheTimeline) {
    // 1. The sweep ends; the curves are drawn and their points listed.
    const auto first = studio(
        "1 wait\n"
        "2 state\n"
        "2 boxes\n"
        "2 screenshot analysis.png\n"
        "2 quit\n");
    ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
    const auto states = lines_of(first.out, "state");
    ASSERT_EQ(states.size(), 1u) << first.out;
    EXPECT_EQ(states[0].at("analysis"), "36/36") << "4 series x 3 sizes x 3 repeats";
    EXPECT_EQ(states[0].at("analysis_phase"), "done");
    EXPECT_EQ(states[0].at("curves"), "1");
    EXPECT_EQ(states[0].at("points"), "60") << "the scene's own run stays in the timeline";

    std::map<std::string, Words> boxes;
    for (const Words& box : lines_of(first.out, "box")) boxes[box.at("name")] = box;
    ASSERT_TRUE(boxes.contains("curves")) << first.out;
    EXPECT_GE(std::stof(boxes.at("curves").at("x0")), 300.0f) << "right of the side panel";
    const auto centre = [&](const std::string& name) {
        const Words& box = boxes.at(name);
        return std::pair{static_cast<int>((std::stof(box.at("x0")) + std::stof(box.at("x1"))) / 2),
                         static_cast<int>((std::stof(box.at("y0")) + std::stof(box.at("y1"))) / 2)};
    };
    for (const std::string series : {"default", "inputs-only", "nearest-neighbour"}) {
        for (const std::string n : {"15", "30", "45"}) {
            for (const std::string metric : {"complexity", "error_rate"}) {
                EXPECT_TRUE(boxes.contains("curve:" + series + ":" + n + ":x_object:" + metric))
                    << series << " " << n << " " << metric;
            }
        }
    }
    // The nearest neighbour's complexity (n stored points) stands apart from the others: its
    // marker's centre is in its own colour (series 2, after default and inputs-only).
    const auto [nx, ny] = centre("curve:nearest-neighbour:30:x_object:complexity");
    int width = 0, height = 0;
    const Pixel marker = pixel_at(dir_ / "analysis.png", nx, ny, width, height);
    ASSERT_EQ(width, 1280);
    ASSERT_EQ(height, 720);
    const ImU32 colour = cocotte::views::curve_colour(2);
    EXPECT_NEAR(marker.r, static_cast<int>(colour & 0xFF), 2);
    EXPECT_NEAR(marker.g, static_cast<int>((colour >> 8) & 0xFF), 2);
    EXPECT_NEAR(marker.b, static_cast<int>((colour >> 16) & 0xFF), 2);

    // 2. The same sweep, and a click on default's complexity at n = 30.
    const auto [x, y] = centre("curve:default:30:x_object:complexity");
    const auto second = studio(
        "1 wait\n"
        "3 click " +
        std::to_string(x) + " " + std::to_string(y) +
        "\n"
        "4 wait\n"
        "5 state\n"
        "5 screenshot run.png\n"
        "5 quit\n");
    ASSERT_EQ(second.exit_code, 0) << second.out << second.err;
    const auto after = lines_of(second.out, "state");
    ASSERT_EQ(after.size(), 1u) << second.out;
    const Words& s = after[0];
    EXPECT_EQ(s.at("learning"), "0");
    EXPECT_EQ(s.at("curves"), "0") << "the curves make way for the timeline";
    EXPECT_EQ(s.at("points"), "30") << "the run's subset";
    EXPECT_EQ(s.at("step"), "0");
    EXPECT_GT(std::stoi(s.at("steps")), 0);
    EXPECT_EQ(s.at("models"), s.at("run_models"));
    EXPECT_EQ(s.at("complexity"), s.at("run_complexity")) << "the sweep's run, learned again";

    // The run opened is the repeat nearest the mean of default's x_object complexity at n = 30,
    // and the timeline's model is what that run's subset learns with the default options.
    const cocotte::Dataset training = pusher_points(1);
    const run::SweepTest test = run::make_sweep_test(training, pusher_points(2), "test");
    const auto variants = run::parse_variants({"inputs-only=--inputs-only-distance"},
                                              {"nearest-neighbour", "global-polynomial"});
    const auto tasks = run::plan_tasks(variants.size(), {15, 30, 45}, 3);
    const std::atomic<bool> no_cancel{false};
    run::RunsTable runs{training.output_names, {}};
    for (const auto& row : run::run_sweep_tasks(tasks, variants, 1, training, test, 2, no_cancel))
        runs.rows.push_back(*row);
    const auto repeat = cocotte::studio::repeat_nearest_mean(
        runs, "default", 30, 0, cocotte::views::CurveMetric::complexity);
    ASSERT_TRUE(repeat);
    EXPECT_EQ(s.at("analysis_run"), "default/30/" + std::to_string(*repeat));
    const auto rows = run::task_rows(run::SweepTask{0, 30, *repeat}, 1, training.size());
    const run::LearnedRun learned =
        run::learn_run(run::SourceData{training.subset(rows), nullptr, std::nullopt},
                       cocotte::LearnOptions{}, nullptr, run::TraceRecording::skip);
    std::string complexity;
    for (std::size_t column = 0; column < training.output_names.size(); ++column) {
        for (const auto& group : learned.model->groups) {
            for (std::size_t d = 0; d < group.outputs.size(); ++d) {
                if (group.outputs[d] != column) continue;
                if (!complexity.empty()) complexity += ',';
                complexity += std::to_string(group.total_complexity(d));
            }
        }
    }
    EXPECT_EQ(s.at("complexity"), complexity);
}

}  // namespace
