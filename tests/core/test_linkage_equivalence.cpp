// The kd-tree linkage queue against the dense one, the learner's LinkageQueue against both, and
// all of them against brute force: identical candidates at every step under random merge and
// refuse decisions.
#include <cocotte/linkage.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <unordered_set>
#include <vector>

namespace cocotte {
namespace {

// The definition itself, recomputed at every step: only for small point counts.
class BruteForceLinkage {
  public:
    explicit BruteForceLinkage(const PointDistance& distance) : distance_(distance) {
        for (PointIndex p = 0; p < distance.size(); ++p) sets_.push_back({p, {p}});
    }

    std::optional<LinkageQueue::Candidate> next() const {
        std::optional<LinkageQueue::Candidate> best;
        float best_distance = 0.0f;
        for (std::size_t i = 0; i < sets_.size(); ++i) {
            for (std::size_t j = i + 1; j < sets_.size(); ++j) {
                const SetId a = std::min(sets_[i].id, sets_[j].id);
                const SetId b = std::max(sets_[i].id, sets_[j].id);
                if (refused_.count((std::uint64_t{a} << 32) | b)) continue;
                float d = std::numeric_limits<float>::infinity();
                for (PointIndex p : sets_[i].points) {
                    for (PointIndex q : sets_[j].points) {
                        d = std::min(d, static_cast<float>(distance_(p, q)));
                    }
                }
                if (!best || d < best_distance ||
                    (d == best_distance && (a < best->a || (a == best->a && b < best->b)))) {
                    best = LinkageQueue::Candidate{a, b, static_cast<double>(d)};
                    best_distance = d;
                }
            }
        }
        return best;
    }

    void merged(SetId a, SetId b, SetId merged_id) {
        auto ia = std::find_if(sets_.begin(), sets_.end(), [&](const Set& s) { return s.id == a; });
        auto ib = std::find_if(sets_.begin(), sets_.end(), [&](const Set& s) { return s.id == b; });
        ia->id = merged_id;
        ia->points.insert(ia->points.end(), ib->points.begin(), ib->points.end());
        sets_.erase(ib);
    }

    void refused(SetId a, SetId b) {
        if (a > b) std::swap(a, b);
        refused_.insert((std::uint64_t{a} << 32) | b);
    }

  private:
    struct Set {
        SetId id;
        std::vector<PointIndex> points;
    };
    const PointDistance& distance_;
    std::vector<Set> sets_;
    std::unordered_set<std::uint64_t> refused_;
};

struct Scenario {
    std::size_t points;
    std::size_t dims;  // inputs; one output more when use_outputs
    bool use_outputs;
    Metric metric;
    int grid;  // coordinates in {0..grid}; 0 for continuous ones
    double merge_probability;
};

Dataset random_dataset(const Scenario& scenario, std::mt19937_64& random) {
    Dataset data;
    const char* const names[] = {"a", "b", "c", "d", "e", "f"};
    for (std::size_t k = 0; k < scenario.dims; ++k) data.input_names.push_back(names[k]);
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    const auto n = static_cast<Eigen::Index>(scenario.points);
    data.inputs.resize(n, static_cast<Eigen::Index>(scenario.dims));
    data.outputs.resize(n, 1);
    data.precisions = Eigen::MatrixXd::Constant(n, 1, 0.1);
    std::uniform_int_distribution<int> cell(0, std::max(scenario.grid, 1));
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const auto value = [&] {
        return scenario.grid > 0 ? static_cast<double>(cell(random)) : uniform(random);
    };
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index k = 0; k < data.inputs.cols(); ++k) data.inputs(i, k) = value();
        data.outputs(i, 0) = value();
    }
    return data;
}

std::string describe(const Scenario& s, std::size_t step) {
    std::ostringstream out;
    out << s.points << " points, " << s.dims << " inputs" << (s.use_outputs ? " + output" : "")
        << ", " << to_string(s.metric) << ", grid " << s.grid << ", merge " << s.merge_probability
        << ", step " << step;
    return out.str();
}

void expect_same(const std::optional<LinkageQueue::Candidate>& expected,
                 const std::optional<LinkageQueue::Candidate>& actual, const std::string& where) {
    ASSERT_EQ(expected.has_value(), actual.has_value()) << where;
    if (!expected) return;
    ASSERT_EQ(expected->a, actual->a) << where;
    ASSERT_EQ(expected->b, actual->b) << where;
    ASSERT_EQ(expected->distance, actual->distance) << where;
}

// Drives every queue through the same decisions; the brute force only for small counts.
void run_scenario(const Scenario& scenario, std::uint64_t seed, std::size_t max_steps) {
    std::mt19937_64 random(seed);
    const Dataset data = random_dataset(scenario, random);
    const PointDistance distance(data, data.groups[0],
                                 DistanceOptions{scenario.metric, scenario.use_outputs});
    DenseLinkageQueue dense(distance);
    TreeLinkageQueue tree(distance);
    LinkageQueue queue(distance);
    std::optional<BruteForceLinkage> brute;
    if (scenario.points <= 40) brute.emplace(distance);
    std::bernoulli_distribution merge(scenario.merge_probability);
    SetId next_id = static_cast<SetId>(scenario.points);
    for (std::size_t step = 0; step < max_steps; ++step) {
        const auto expected = dense.next();
        const std::string where = describe(scenario, step);
        expect_same(expected, tree.next(), where + " (tree)");
        expect_same(expected, queue.next(), where + " (LinkageQueue)");
        if (brute) expect_same(brute->next(), expected, where + " (brute force)");
        ASSERT_EQ(dense.live_sets(), tree.live_sets()) << where;
        ASSERT_EQ(dense.live_sets(), queue.live_sets()) << where;
        if (::testing::Test::HasFatalFailure() || !expected) return;
        if (merge(random)) {
            dense.merged(expected->a, expected->b, next_id);
            tree.merged(expected->a, expected->b, next_id);
            queue.merged(expected->a, expected->b, next_id);
            if (brute) brute->merged(expected->a, expected->b, next_id);
            ++next_id;
        } else {
            // Either order, as the caller may give it.
            const bool swap = merge(random);
            const SetId a = swap ? expected->b : expected->a;
            const SetId b = swap ? expected->a : expected->b;
            dense.refused(a, b);
            tree.refused(a, b);
            queue.refused(a, b);
            if (brute) brute->refused(a, b);
        }
    }
}

TEST(LinkageEquivalence, SameCandidatesAsTheDenseQueueOnRandomData) {
    std::mt19937_64 random(20240605);
    const std::vector<double> merges = {0.0, 0.2, 0.5, 0.8, 1.0};
    for (int round = 0; round < 240; ++round) {
        Scenario s;
        // Mostly small counts, where ties and exhausted queues are common; some up to 400.
        s.points = round % 8 == 0 ? 200 + random() % 201 : 2 + random() % 60;
        s.dims = 1 + random() % 5;
        s.use_outputs = random() % 2 == 0;
        s.metric = random() % 2 == 0 ? Metric::manhattan : Metric::euclidean;
        const int grids[] = {1, 2, 3, 5, 0};
        s.grid = grids[random() % 5];
        s.merge_probability = merges[random() % merges.size()];
        // Few merges on many points would try almost every pair: keep those runs bounded.
        if (s.points > 100) s.merge_probability = std::max(s.merge_probability, 0.5);
        run_scenario(s, random(), 40000);
        if (HasFatalFailure()) return;
    }
}

TEST(LinkageEquivalence, EveryPairRefusedOnAGrid) {
    // Many exact ties at every distance, and the queue runs dry.
    for (const Metric metric : {Metric::manhattan, Metric::euclidean}) {
        run_scenario(Scenario{30, 2, false, metric, 3, 0.0}, 7, 100000);
        if (HasFatalFailure()) return;
    }
}

TEST(LinkageEquivalence, DuplicatePointsTie) {
    // Coordinates 0 or 1 only: many duplicate points at distance 0, few distinct distances.
    for (const Metric metric : {Metric::manhattan, Metric::euclidean}) {
        for (const double merge : {0.0, 0.3, 0.7, 1.0}) {
            run_scenario(Scenario{60, 3, false, metric, 1, merge}, 11, 100000);
            if (HasFatalFailure()) return;
        }
    }
}

TEST(LinkageEquivalence, ThousandsOfPointsMostlyMerged) {
    // Like a learning run: most candidates merge, sets grow large, few refusals.
    run_scenario(Scenario{3000, 3, true, Metric::manhattan, 0, 0.95}, 3, 100000);
    if (HasFatalFailure()) return;
    run_scenario(Scenario{2000, 4, false, Metric::euclidean, 0, 0.8}, 5, 100000);
    if (HasFatalFailure()) return;
    run_scenario(Scenario{2000, 2, false, Metric::manhattan, 6, 0.7}, 9, 100000);
}

}  // namespace
}  // namespace cocotte
