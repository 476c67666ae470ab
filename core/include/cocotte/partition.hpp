// The sets of one output group during learning: their points and per-dimension models.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include <cocotte/complexity.hpp>
#include <cocotte/ids.hpp>

namespace cocotte {

struct PointSet {
    PointSet() = default;
    PointSet(SetId set_id, std::vector<PointIndex> set_points,
             std::vector<DimensionModel> set_models, std::vector<bool> set_unfitted = {})
        : id(set_id),
          points(std::move(set_points)),
          models(std::move(set_models)),
          unfitted(std::move(set_unfitted)) {}

    SetId id = 0;
    std::vector<PointIndex> points;      // sorted
    std::vector<DimensionModel> models;  // one per output of the group
    // Per output, empty when none: true while models[t] is the part's function the search
    // kept for the merge that made the set, not yet its family's Chebyshev fit. A learner whose
    // observer does not record every merge's models fits it when first read (merge.cpp).
    std::vector<bool> unfitted;

    SetView view() const { return SetView{&points, &models}; }
};

// Ordered by set id, so every walk over the sets is deterministic.
using Partition = std::map<SetId, PointSet>;

// Sum over sets of the complexity on each group dimension.
std::vector<int> total_complexity(const Partition& partition, std::size_t dimensions);

std::vector<PointIndex> sorted_union(const std::vector<PointIndex>& a,
                                     const std::vector<PointIndex>& b);

}  // namespace cocotte
