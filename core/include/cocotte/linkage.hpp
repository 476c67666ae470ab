// Distances between points and the closest-first queue of candidate pairs (single linkage).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_set>
#include <variant>
#include <vector>

#include <cocotte/dataset.hpp>
#include <cocotte/distance_options.hpp>
#include <cocotte/ids.hpp>

namespace cocotte {

// Distance between two points over the inputs (and the group's outputs when asked), on raw
// values.
class PointDistance {
  public:
    PointDistance(const Dataset& data, const OutputGroup& group, DistanceOptions options);
    double operator()(PointIndex a, PointIndex b) const;
    // The distances from `a` to the `count` points from `first` on, rounded to float, into `out`:
    // operator()'s values (each sum in the same order), many points at a time. `sums` is scratch.
    void distances_from(PointIndex a, PointIndex first, std::size_t count, float* out,
                        std::vector<double>& sums) const;
    std::size_t size() const { return static_cast<std::size_t>(coordinates_.cols()); }
    const Eigen::MatrixXd& coordinates() const { return coordinates_; }  // coordinates x points
    Metric metric() const { return metric_; }

  private:
    Eigen::MatrixXd coordinates_;  // coordinates x points
    Metric metric_;
};

// The queue itself is linear in the points; beyond this many, learning would run for hours
// (its LP solves grow about as n^1.5): refused up front.
inline constexpr std::size_t kMaxLinkagePoints = 200000;

// Up to this many points LinkageQueue keeps every point distance (a float each, n(n - 1) / 2 of
// them: 2 MiB here) and answers in O(n) per step; beyond, the kd-tree. On the 14-input arm (300
// points) the dense queue costs a third of the tree's instructions: in 14 dimensions the tree
// prunes little and each search recomputes bounds that the matrix keeps.
inline constexpr std::size_t kDenseLinkagePoints = 1024;

// A pair of live sets, a < b, and their single-linkage distance.
struct LinkageCandidate {
    SetId a = 0;
    SetId b = 0;
    double distance = 0.0;
};

// What every queue below does: candidate pairs of live sets, closest first. Starts with one set
// per point (set id = point index). A refused pair is not offered again until one of its sides
// changes; ties are broken by the smaller set id, then the larger. Set distances are single
// linkage over the point distances rounded to float. `merged_id` (larger than every id so far)
// replaces both `a` and `b`; its distance to a set is the smaller of theirs. The queues give the
// same candidates at every step (tests/core/test_linkage_equivalence.cpp); LinkageQueue picks
// one by the point count.

// Over a kd-tree of the points: memory linear in the points.
class TreeLinkageQueue {
  public:
    using Candidate = LinkageCandidate;

    explicit TreeLinkageQueue(const PointDistance& distance);
    std::optional<Candidate> next() const { return top_; }
    void merged(SetId a, SetId b, SetId merged_id);
    void refused(SetId a, SetId b);
    std::size_t live_sets() const { return live_count_; }

  private:
    // A point's best partner, as the pair key (distance, smaller id, larger id). Point entries
    // in the heap are lower bounds that are made exact only when they reach the top.
    struct Entry {
        float distance;
        SetId low;
        SetId high;
        PointIndex point;
        std::uint32_t version;
    };
    struct Node {
        std::uint32_t begin, end;   // range in order_
        std::uint32_t left, right;  // children; kLeaf for a leaf
        bool uniform;               // all its points in one set (sets only grow: stays true)
        SetId min_id;               // at most the smallest set id among its points
    };
    struct Search;

    static constexpr std::uint32_t kLeaf = std::numeric_limits<std::uint32_t>::max();

    std::uint32_t build(std::uint32_t begin, std::uint32_t end);
    float lower_bound(std::uint32_t node, const double* x) const;
    PointIndex find(PointIndex p);
    bool is_refused(SetId a, SetId b) const;
    static bool entry_after(const Entry& a, const Entry& b);
    void search(std::uint32_t node, float bound, Search& s);
    Search best_partner(PointIndex p);
    void rescan(PointIndex p);
    void settle();

    PointDistance distance_;
    std::size_t dims_;
    std::vector<PointIndex> order_;  // points, grouped by tree node
    std::vector<Node> nodes_;
    std::vector<double> box_;  // per node, dims_ minima then dims_ maxima
    // Union-find over points; a root carries its set's id.
    std::vector<PointIndex> parent_;
    std::vector<std::uint32_t> size_;
    std::vector<SetId> id_of_root_;
    std::vector<PointIndex> root_of_id_;
    std::vector<std::uint32_t> version_;
    // Points that, since their set was formed, skipped a refused partner that could have been
    // their best: their entries may be too high once their set merges, so they search again then.
    std::vector<char> flagged_;
    std::vector<std::vector<PointIndex>> flagged_of_root_;
    std::vector<std::uint32_t> refusals_of_id_;
    std::unordered_set<std::uint64_t> refused_;
    std::vector<Entry> heap_;
    std::optional<Candidate> top_;
    std::size_t live_count_;
};

// Over the condensed matrix of set distances, one slot per live set with its nearest partner:
// O(n^2) memory, O(n) per step.
class DenseLinkageQueue {
  public:
    using Candidate = LinkageCandidate;

    explicit DenseLinkageQueue(const PointDistance& distance);
    std::optional<Candidate> next() const;
    void merged(SetId a, SetId b, SetId merged_id);
    void refused(SetId a, SetId b);
    std::size_t live_sets() const { return live_count_; }

  private:
    using Slot = std::uint32_t;
    static constexpr Slot kNone = std::numeric_limits<Slot>::max();

    float& at(Slot i, Slot j);
    bool is_refused(SetId a, SetId b) const;
    void find_nearest(Slot s);

    std::size_t slots_;
    std::vector<float> distances_;  // condensed: (i, j), i < j, row by row
    std::vector<SetId> id_of_slot_;
    std::vector<Slot> slot_of_id_;
    std::vector<char> live_;
    // Per slot: its nearest partner not refused (kNone: none), at what distance, and how many
    // partners are at that distance (so that a merge knows when the nearest must be searched).
    std::vector<Slot> nearest_;
    std::vector<float> nearest_distance_;
    std::vector<std::uint32_t> nearest_ties_;
    std::unordered_set<std::uint64_t> refused_;
    std::size_t live_count_;
};

// The queue the learner uses: the dense one up to kDenseLinkagePoints points, the tree beyond.
class LinkageQueue {
  public:
    using Candidate = LinkageCandidate;

    explicit LinkageQueue(const PointDistance& distance);
    std::optional<Candidate> next() const {
        return std::visit([](const auto& queue) { return queue.next(); }, queue_);
    }
    void merged(SetId a, SetId b, SetId merged_id) {
        std::visit([&](auto& queue) { queue.merged(a, b, merged_id); }, queue_);
    }
    void refused(SetId a, SetId b) {
        std::visit([&](auto& queue) { queue.refused(a, b); }, queue_);
    }
    std::size_t live_sets() const {
        return std::visit([](const auto& queue) { return queue.live_sets(); }, queue_);
    }

  private:
    std::variant<DenseLinkageQueue, TreeLinkageQueue> queue_;
};

}  // namespace cocotte
