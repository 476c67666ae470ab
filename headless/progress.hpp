// Progress of a long run on stderr, for every command that learns: quiet for the first second,
// then a line per second or per new phase.
#pragma once

#include <chrono>
#include <cocotte/observer.hpp>
#include <cstdio>
#include <string>

namespace cocotte::cli {

class StderrProgress final : public LearnObserver {
  public:
    // `program` starts every line, e.g. "cocotte" or "cocotte render".
    explicit StderrProgress(std::string program) : program_(std::move(program)) {}
    bool records_merge_models() override { return false; }

    void progress(std::string_view phase, double fraction) override {
        const auto now = Clock::now();
        if (now - start_ < std::chrono::seconds(1)) return;
        if (phase == last_phase_ && now - last_ < std::chrono::seconds(1)) return;
        last_ = now;
        last_phase_ = std::string(phase);
        std::fprintf(stderr, "%s: %.*s %3.0f%% (%.1f s)\n", program_.c_str(),
                     static_cast<int>(phase.size()), phase.data(), 100.0 * fraction,
                     std::chrono::duration<double>(now - start_).count());
    }

  private:
    using Clock = std::chrono::steady_clock;
    std::string program_;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_ = start_;
    std::string last_phase_;
};

}  // namespace cocotte::cli
