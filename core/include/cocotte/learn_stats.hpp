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
    // COCOTTE+ only (merges_tried counts its pairs that crossed two models).
    std::uint64_t pairs_popped = 0;   // every pair of points, once a pass
    std::uint64_t plus_passes = 0;    // passes over the pairs, every batch's
    std::uint64_t pairs_skipped = 0;  // both points already in one model
    std::uint64_t steals_tried = 0;   // thief fits looked at
    std::uint64_t steals_accepted = 0;
    std::uint64_t remainder_refits = 0;     // flat remainder nodes fitted
    std::uint64_t remainder_fallbacks = 0;  // of those, refits that failed: the victim's functions
    std::uint64_t remainder_bounds = 0;     // remainders proved to cost the tree's without a refit
};

}  // namespace cocotte
