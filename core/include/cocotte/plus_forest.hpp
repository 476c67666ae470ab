// COCOTTE+'s models (../shared/docs/VARIANTS.md A.1): trees of submodels whose roots are the
// group's sets. A leaf is one point with the constant function; a node has two or more children
// and one function per output that explains every point below it. Nodes never change once
// built; a steal reuses subtrees and discards the nodes above the stolen one.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include <cocotte/complexity.hpp>
#include <cocotte/dataset.hpp>
#include <cocotte/ids.hpp>
#include <cocotte/partition.hpp>

namespace cocotte {

struct PlusNode {
    // Stable: a leaf's id is its point's index, every new node gets the next unused id (in the
    // order they are built), so an id is never reused and nothing depends on addresses.
    SetId id = 0;
    std::vector<SetId> children;         // in id order; empty for a leaf
    std::vector<PointIndex> points;      // sorted
    std::vector<DimensionModel> models;  // one per output of the group

    bool is_leaf() const { return children.empty(); }
    // cost(T) = sum_j comp_j(T): a leaf costs n_out (the fix of VARIANTS.md D.1).
    int cost() const;
    SetView view() const { return SetView{&points, &models}; }
};

class PlusForest {
  public:
    static constexpr SetId kNoParent = std::numeric_limits<SetId>::max();

    // Every point of `data` a leaf (id = its index), and the first `points` of them roots of L
    // in point order (VARIANTS.md A.2); new nodes get ids from data.size() on.
    PlusForest(const Dataset& data, const OutputGroup& group, std::size_t points);
    PlusForest(const Dataset& data, const OutputGroup& group)
        : PlusForest(data, group, data.size()) {}
    // The next batch (VARIANTS.md B.1): the leaves of the points up to `points` join L.
    void add_points(std::size_t points);

    const PlusNode& node(SetId id) const { return nodes_.at(id); }
    // L, the top-level models, in the order they were appended.
    const std::vector<SetId>& roots() const { return roots_; }
    SetId root_of(PointIndex p) const { return root_of_point_.at(p); }
    SetId parent(SetId id) const { return parent_.at(id); }
    bool alive(SetId id) const { return alive_.at(id) != 0; }
    // The branch of p: leaf(p), its parent, ..., its root.
    std::vector<SetId> branch(PointIndex p) const;
    // sum over L of cost.
    int total_cost() const;
    // The points added so far: the pairs COCOTTE+ looks at are among them.
    std::size_t point_count() const { return added_points_; }
    SetId next_id() const { return static_cast<SetId>(nodes_.size()); }

    // A new node over `children` (put in id order); its points are theirs. Not a root yet.
    SetId add_node(std::vector<SetId> children, std::vector<DimensionModel> models);
    // Takes `removed` out of L and appends `added` (roots now: no parent). `discarded` are nodes
    // that leave every tree (the path a steal cut through).
    void replace_roots(const std::vector<SetId>& removed, const std::vector<SetId>& added,
                       const std::vector<SetId>& discarded);

    // The top-level models as the classifier and the model file take them, ordered by id.
    Partition partition() const;

  private:
    std::vector<PlusNode> nodes_;  // by id; discarded nodes stay (ids are never reused)
    std::vector<SetId> parent_;
    std::vector<char> alive_;
    std::vector<SetId> roots_;
    std::vector<SetId> root_of_point_;
    std::size_t added_points_ = 0;
};

}  // namespace cocotte
