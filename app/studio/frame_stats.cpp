// Mean, 95th percentile and worst frame time, and the mean of each part, one line a series.
#include "frame_stats.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace cocotte::studio {
namespace {

double ms_between(std::chrono::steady_clock::time_point a,
                  std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

void print_series(std::ostream& out, const char* name, const std::vector<FrameStats::Sample>& s) {
    if (s.empty()) {
        out << "frames " << name << ": none\n";
        return;
    }
    std::vector<double> totals;
    double wait = 0.0;
    double build = 0.0;
    double render = 0.0;
    double swap = 0.0;
    double vertices = 0.0;
    for (const auto& sample : s) {
        totals.push_back(sample.total_ms);
        wait += sample.wait_ms;
        build += sample.build_ms;
        render += sample.render_ms;
        swap += sample.swap_ms;
        vertices += sample.vertices;
    }
    std::sort(totals.begin(), totals.end());
    const auto n = static_cast<double>(s.size());
    double mean = 0.0;
    for (double t : totals) mean += t / n;
    const double p95 = totals[std::min(totals.size() - 1, totals.size() * 95 / 100)];
    char line[256];
    std::snprintf(line, sizeof line,
                  "frames %s: %zu, mean %.2f ms (%.0f fps), p95 %.2f ms, max %.2f ms; "
                  "wait %.2f + build %.2f + render %.2f + swap %.2f ms; %.0f vertices\n",
                  name, s.size(), mean, 1000.0 / mean, p95, totals.back(), wait / n, build / n,
                  render / n, swap / n, vertices / n);
    out << line;
}

}  // namespace

void FrameStats::started() {
    started_ = Clock::now();
}

void FrameStats::built() {
    built_ = Clock::now();
}

void FrameStats::rendered(int vertices) {
    rendered_ = Clock::now();
    vertices_ = vertices;
}

void FrameStats::frame_done(bool learning) {
    const Clock::time_point now = Clock::now();
    const Sample sample{ms_between(last_, now),       ms_between(last_, started_),
                        ms_between(started_, built_), ms_between(built_, rendered_),
                        ms_between(rendered_, now),   vertices_};
    last_ = now;
    if (first_) {  // the first frame includes start-up
        first_ = false;
        return;
    }
    (learning ? learning_ : idle_).push_back(sample);
}

void FrameStats::print(std::ostream& out) const {
    print_series(out, "while learning", learning_);
    print_series(out, "after learning", idle_);
}

}  // namespace cocotte::studio
