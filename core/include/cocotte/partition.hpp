// The sets of one output group during learning: their points and per-dimension models.
#pragma once

#include <map>
#include <vector>

#include <cocotte/complexity.hpp>
#include <cocotte/ids.hpp>

namespace cocotte {

struct PointSet {
    SetId id = 0;
    std::vector<PointIndex> points;      // sorted
    std::vector<DimensionModel> models;  // one per output of the group

    SetView view() const { return SetView{&points, &models}; }
};

// Ordered by set id, so every walk over the sets is deterministic.
using Partition = std::map<SetId, PointSet>;

// Sum over sets of the complexity on each group dimension.
std::vector<int> total_complexity(const Partition& partition, std::size_t dimensions);

std::vector<PointIndex> sorted_union(const std::vector<PointIndex>& a,
                                     const std::vector<PointIndex>& b);

}  // namespace cocotte
