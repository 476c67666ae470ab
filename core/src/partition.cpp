// Partition helpers.
#include <cocotte/partition.hpp>

#include <algorithm>

namespace cocotte {

std::vector<int> total_complexity(const Partition& partition, std::size_t dimensions) {
    std::vector<int> totals(dimensions, 0);
    for (const auto& [id, set] : partition) {
        for (std::size_t t = 0; t < dimensions; ++t) totals[t] += set.models[t].complexity;
    }
    return totals;
}

std::vector<PointIndex> sorted_union(const std::vector<PointIndex>& a,
                                     const std::vector<PointIndex>& b) {
    std::vector<PointIndex> out;
    out.reserve(a.size() + b.size());
    std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

}  // namespace cocotte
