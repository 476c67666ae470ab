// COCOTTE+'s tree of submodels under one top-level model, as outline lines for the inspector.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <cocotte/timeline.hpp>

namespace cocotte::views::detail {

struct SubmodelLine {
    std::size_t depth = 0;  // 0: the top-level model itself
    SetId id = 0;
    std::string text;     // "node 47: 3 points, cost 2 (y constant)"
    bool stolen = false;  // the submodel the step just stole (under the thief's new node)
    bool thief = false;   // the thief's side of the step's new node
};

// The tree below `root` (as made, Timeline::node), depth first, children in id order, at most
// `max_lines` lines (the last one then says how many submodels are left out). Empty for a set
// without submodels (a point alone, or a trace without COCOTTE+ steps).
std::vector<SubmodelLine> submodel_tree(const Timeline& timeline, std::size_t group, SetId root,
                                        const std::vector<std::string>& output_names,
                                        std::size_t max_lines);

}  // namespace cocotte::views::detail
