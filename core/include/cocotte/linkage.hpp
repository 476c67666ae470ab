// Distances between points and the closest-first queue of candidate pairs (single linkage).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_set>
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

// Candidate pairs of live sets, closest first. Starts with one set per point (set id =
// point index). A refused pair is not offered again until one of its sides changes; ties are
// broken by the smaller set id, then the larger. Set distances are single linkage over the
// point distances rounded to float.
class LinkageQueue {
  public:
    struct Candidate {
        SetId a = 0;  // a < b
        SetId b = 0;
        double distance = 0.0;
    };

    explicit LinkageQueue(const PointDistance& distance);
    std::optional<Candidate> next() const { return top_; }
    // `merged_id` replaces both `a` and `b`; its distance to a set is the smaller of theirs.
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

}  // namespace cocotte
