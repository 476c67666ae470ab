// The small index types every part of the learner shares: points of a dataset and sets of points.
#pragma once

#include <cstdint>

namespace cocotte {

// A row of the Dataset (an experiment).
using PointIndex = std::uint32_t;

// A set of points of one output group; a set starts as its only point's index and every new set
// gets the next unused id, so an id is never reused within a run.
using SetId = std::uint32_t;

}  // namespace cocotte
