// What one learning run counted: time, solver work, merges and artifacts tried and done.
#pragma once

#include <cstdint>

namespace cocotte {

struct LearnStats {
    double seconds = 0.0;
    std::uint64_t lp_solves = 0;
    std::uint64_t fits = 0;
    std::uint64_t failed_fits = 0;
    std::uint64_t merges_tried = 0;
    std::uint64_t merges_accepted = 0;
    std::uint64_t artifacts_tried = 0;
    std::uint64_t artifacts_dissolved = 0;
};

}  // namespace cocotte
