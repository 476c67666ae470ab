// Distances between points and the closest-first queue of candidate pairs (single linkage).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <cocotte/dataset.hpp>

namespace cocotte {

using SetId = std::uint32_t;

enum class Metric { euclidean, manhattan };

// The default, L1 over the inputs and the group's outputs (the authors' choice), gave the
// paper's four models on arm-2016 where the other settings left artifacts (README, "Distance").
struct DistanceOptions {
    Metric metric = Metric::manhattan;
    bool use_outputs = true;  // also count the group's output values
};

std::string to_string(Metric metric);
std::optional<Metric> parse_metric(const std::string& text);

// Distance between two points over the inputs (and the group's outputs when asked), on raw
// values.
class PointDistance {
  public:
    PointDistance(const Dataset& data, const OutputGroup& group, DistanceOptions options);
    double operator()(PointIndex a, PointIndex b) const;
    std::size_t size() const { return static_cast<std::size_t>(coordinates_.cols()); }

  private:
    Eigen::MatrixXd coordinates_;  // coordinates x points
    Metric metric_;
};

// The pairwise distance matrix of this many points is 3.2 GB: refused beyond, before allocating.
inline constexpr std::size_t kMaxLinkagePoints = 40000;

// Candidate pairs of live sets, closest first. Starts with one set per point (set id =
// point index). A refused pair is not offered again until one of its sides changes; ties are
// broken by the smaller set id, then the larger.
class LinkageQueue {
  public:
    struct Candidate {
        SetId a = 0;  // a < b
        SetId b = 0;
        double distance = 0.0;
    };

    explicit LinkageQueue(const PointDistance& distance);
    std::optional<Candidate> next() const;
    // `merged_id` replaces both `a` and `b`; its distance to a set is the smaller of theirs.
    void merged(SetId a, SetId b, SetId merged_id);
    void refused(SetId a, SetId b);
    std::size_t live_sets() const { return live_count_; }

  private:
    using Slot = std::uint32_t;
    static constexpr Slot kNone = std::numeric_limits<Slot>::max();

    float& at(Slot i, Slot j);
    float at(Slot i, Slot j) const;
    bool is_refused(SetId a, SetId b) const;
    bool better(float d1, SetId a1, SetId b1, float d2, SetId a2, SetId b2) const;
    void find_nearest(Slot s);
    void update_initial_nearest(Slot s, Slot partner, float d);

    std::size_t slots_;
    std::vector<float> distances_;  // condensed upper triangle over slots
    std::vector<SetId> id_of_slot_;
    std::vector<Slot> slot_of_id_;
    std::vector<char> live_;
    std::vector<Slot> nearest_;
    std::vector<float> nearest_distance_;
    // How many untried partners share the nearest distance: a merge can then tell whether the
    // union is the unique nearest without rescanning the row.
    std::vector<std::uint32_t> nearest_ties_;
    std::unordered_set<std::uint64_t> refused_;
    std::size_t live_count_;
};

}  // namespace cocotte
