// Seek cost of the timeline on a long trace: random seeks (a scrub bar dragged anywhere) and
// single steps backward (the Left key), after learning a CSV or a synthetic surface.
// Usage: bench_timeline [DATA.csv STRUCTURE.txt] [--points N]
#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/timeline.hpp>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Three regions over two inputs (as in the learner tests), n points.
cocotte::Dataset surface(std::size_t n) {
    cocotte::Dataset data;
    data.input_names = {"u", "v"};
    data.output_names = {"y"};
    data.groups = {cocotte::OutputGroup{{0}}};
    data.inputs.resize(static_cast<Eigen::Index>(n), 2);
    data.outputs.resize(static_cast<Eigen::Index>(n), 1);
    data.precisions = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(n), 1, 0.01);
    std::mt19937_64 random(1);
    const auto uniform = [&] { return static_cast<double>(random() >> 11) * 0x1.0p-53; };
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
        const double u = uniform(), v = uniform();
        data.inputs(i, 0) = u;
        data.inputs(i, 1) = v;
        data.outputs(i, 0) =
            (u < 0.3 ? 0.2 : (v > 0.5 ? u * u + v : 1.0 - u)) + (uniform() - 0.5) * 0.01;
    }
    return data;
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t points = 10000;
    std::string csv, structure;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--points" && i + 1 < argc) {
            points = std::stoul(argv[++i]);
        } else if (csv.empty()) {
            csv = arg;
        } else {
            structure = arg;
        }
    }
    const cocotte::Dataset data =
        csv.empty() ? surface(points) : cocotte::read_dataset(csv, structure, points);
    auto start = Clock::now();
    cocotte::TraceRecorder recorder(data);
    cocotte::learn(data, cocotte::LearnOptions{}, &recorder);
    const double learn_seconds = seconds_since(start);
    start = Clock::now();
    cocotte::Timeline timeline(data, recorder.take());
    const double build_seconds = seconds_since(start);

    std::mt19937 random(2);
    const int seeks = 2000;
    double worst = 0.0;
    start = Clock::now();
    for (int i = 0; i < seeks; ++i) {
        const auto begin = Clock::now();
        timeline.seek(random() % (timeline.steps() + 1));
        worst = std::max(worst, seconds_since(begin));
    }
    const double random_mean = seconds_since(start) / seeks;
    timeline.seek(timeline.steps());
    start = Clock::now();
    for (std::size_t k = timeline.steps(); k-- > 0;) timeline.seek(k);
    const double back_mean = seconds_since(start) / static_cast<double>(timeline.steps());
    std::printf(
        "points=%zu steps=%zu learn=%.2f s timeline_build=%.3f s random_seek_mean=%.3f ms "
        "random_seek_max=%.3f ms step_back_mean=%.3f ms\n",
        data.size(), timeline.steps(), learn_seconds, build_seconds, 1000 * random_mean,
        1000 * worst, 1000 * back_mean);
    return 0;
}
