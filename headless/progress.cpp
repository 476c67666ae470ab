// Throttled progress lines on stderr.
#include "progress.hpp"

#include <cstdio>

namespace cocotte::cli {

void StderrProgress::progress(std::string_view phase, double fraction) {
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1)) return;
    if (phase == last_phase_ && now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    last_phase_ = std::string(phase);
    std::fprintf(stderr, "cocotte: %.*s %3.0f%% (%.1f s)\n", static_cast<int>(phase.size()),
                 phase.data(), 100.0 * fraction,
                 std::chrono::duration<double>(now - start_).count());
}

}  // namespace cocotte::cli
