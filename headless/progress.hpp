// Progress of a long run on stderr: quiet for the first second, then a line per second.
#pragma once

#include <chrono>
#include <cocotte/observer.hpp>
#include <string>

namespace cocotte::cli {

class StderrProgress final : public LearnObserver {
  public:
    void progress(std::string_view phase, double fraction) override;

  private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_ = start_;
    std::string last_phase_;
};

}  // namespace cocotte::cli
