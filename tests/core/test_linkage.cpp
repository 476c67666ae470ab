// Tests of point distances and the closest-first single-linkage queue.
#include <cocotte/linkage.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace cocotte {
namespace {

// Explicit, so that the tests do not depend on the library's default.
const DistanceOptions kInputsOnly{Metric::euclidean, false};

// Points on a line: one input "x" with the given values, one output "y" = 0.
Dataset on_a_line(const std::vector<double>& x) {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    const auto n = static_cast<Eigen::Index>(x.size());
    data.inputs.resize(n, 1);
    for (Eigen::Index i = 0; i < n; ++i) data.inputs(i, 0) = x[i];
    data.outputs = Eigen::MatrixXd::Zero(n, 1);
    data.precisions = Eigen::MatrixXd::Constant(n, 1, 0.1);
    return data;
}

// Two points with inputs (0, 0) and (3, 4); outputs u (100, 200) and v (1, 5).
Dataset two_points() {
    Dataset data;
    data.input_names = {"a", "b"};
    data.output_names = {"u", "v"};
    data.groups = {OutputGroup{{1}}, OutputGroup{{0, 1}}};
    data.inputs.resize(2, 2);
    data.inputs << 0, 0, 3, 4;
    data.outputs.resize(2, 2);
    data.outputs << 100, 1, 200, 5;
    data.precisions = Eigen::MatrixXd::Constant(2, 2, 0.1);
    return data;
}

void expect_candidate(const std::optional<LinkageQueue::Candidate>& candidate, SetId a, SetId b,
                      double distance) {
    ASSERT_TRUE(candidate.has_value()) << "expected (" << a << ", " << b << ")";
    EXPECT_EQ(candidate->a, a);
    EXPECT_EQ(candidate->b, b);
    EXPECT_NEAR(candidate->distance, distance, 1e-6);
}

TEST(MetricTest, NamesRoundTrip) {
    EXPECT_EQ(to_string(Metric::euclidean), "euclidean");
    EXPECT_EQ(to_string(Metric::manhattan), "manhattan");
    EXPECT_EQ(parse_metric("euclidean"), Metric::euclidean);
    EXPECT_EQ(parse_metric("l2"), Metric::euclidean);
    EXPECT_EQ(parse_metric("manhattan"), Metric::manhattan);
    EXPECT_EQ(parse_metric("l1"), Metric::manhattan);
    EXPECT_EQ(parse_metric("chebyshev"), std::nullopt);
    EXPECT_EQ(parse_metric(""), std::nullopt);
}

TEST(PointDistanceTest, EuclideanOverInputs) {
    const Dataset data = two_points();
    const PointDistance distance(data, data.groups[0], DistanceOptions{Metric::euclidean, false});
    EXPECT_EQ(distance.size(), 2u);
    EXPECT_DOUBLE_EQ(distance(0, 1), 5.0);
    EXPECT_DOUBLE_EQ(distance(1, 0), 5.0);
    EXPECT_DOUBLE_EQ(distance(1, 1), 0.0);
}

TEST(PointDistanceTest, ManhattanOverInputs) {
    const Dataset data = two_points();
    const PointDistance distance(data, data.groups[0], DistanceOptions{Metric::manhattan, false});
    EXPECT_DOUBLE_EQ(distance(0, 1), 7.0);
    EXPECT_DOUBLE_EQ(distance(0, 0), 0.0);
}

TEST(PointDistanceTest, EuclideanWithTheGroupsOutputs) {
    const Dataset data = two_points();
    // Group 0 holds only v (difference 4); u (difference 100) must not count.
    const PointDistance distance(data, data.groups[0], DistanceOptions{Metric::euclidean, true});
    EXPECT_DOUBLE_EQ(distance(0, 1), std::sqrt(9.0 + 16.0 + 16.0));
    // Group 1 holds both.
    const PointDistance both(data, data.groups[1], DistanceOptions{Metric::euclidean, true});
    EXPECT_DOUBLE_EQ(both(0, 1), std::sqrt(9.0 + 16.0 + 10000.0 + 16.0));
}

TEST(PointDistanceTest, ManhattanWithTheGroupsOutputs) {
    const Dataset data = two_points();
    const PointDistance distance(data, data.groups[0], DistanceOptions{Metric::manhattan, true});
    EXPECT_DOUBLE_EQ(distance(0, 1), 3.0 + 4.0 + 4.0);
    const PointDistance both(data, data.groups[1], DistanceOptions{Metric::manhattan, true});
    EXPECT_DOUBLE_EQ(both(1, 0), 3.0 + 4.0 + 100.0 + 4.0);
}

// Points 4e38 apart: a distance rounded to float would be infinite, which no queue can order
// (the dense one read outside its slots). Refused where the distances are made.
TEST(PointDistanceTest, CoordinatesSpanningBeyondTheFloatRangeAreRefused) {
    const Dataset data = on_a_line({-2e38, 0.0, 2e38});
    EXPECT_THROW(PointDistance(data, data.groups[0], kInputsOnly), std::invalid_argument);
    const Dataset within = on_a_line({-1e30, 0.0, 1e30});
    const PointDistance distance(within, within.groups[0], kInputsOnly);
    EXPECT_DOUBLE_EQ(distance(0, 2), 2e30);
}

TEST(PointDistanceTest, DistancesFromAreTheSameFloatsAsOneByOne) {
    // Random points in 14 inputs and 3 outputs, as the arm: every metric, with and without the
    // outputs; the batch must round exactly as the single distance does.
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> uniform(-2.0, 2.0);
    Dataset data;
    for (char k = 0; k < 14; ++k) data.input_names.emplace_back(1, static_cast<char>('a' + k));
    data.output_names = {"x", "y", "z"};
    data.groups = {OutputGroup{{0, 1, 2}}};
    const Eigen::Index n = 61;
    data.inputs.resize(n, 14);
    data.outputs.resize(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index k = 0; k < 14; ++k) data.inputs(i, k) = uniform(random);
        for (Eigen::Index k = 0; k < 3; ++k) data.outputs(i, k) = uniform(random);
    }
    data.precisions = Eigen::MatrixXd::Constant(n, 3, 0.1);
    std::vector<double> sums;
    for (const Metric metric : {Metric::euclidean, Metric::manhattan}) {
        for (const bool outputs : {false, true}) {
            const PointDistance distance(data, data.groups[0], DistanceOptions{metric, outputs});
            for (PointIndex a = 0; a < n; a += 7) {
                const PointIndex first = a / 2;
                const std::size_t count = static_cast<std::size_t>(n) - first;
                std::vector<float> out(count);
                distance.distances_from(a, first, count, out.data(), sums);
                for (std::size_t j = 0; j < count; ++j) {
                    EXPECT_EQ(out[j], static_cast<float>(distance(a, first + j)))
                        << to_string(metric) << (outputs ? " with outputs" : "") << " from " << a
                        << " to " << first + j;
                }
            }
        }
    }
}

// Every queue: the learner's, and the dense and tree ones it picks from by the point count.
template <class Queue>
class LinkageQueueTest : public ::testing::Test {};
using Queues = ::testing::Types<LinkageQueue, DenseLinkageQueue, TreeLinkageQueue>;
TYPED_TEST_SUITE(LinkageQueueTest, Queues);

TYPED_TEST(LinkageQueueTest, ClosestPairFirst) {
    const Dataset data = on_a_line({0.0, 10.0, 3.0, 4.5});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    EXPECT_EQ(queue.live_sets(), 4u);
    expect_candidate(queue.next(), 2, 3, 1.5);
    // next() does not consume: the same pair until it is merged or refused.
    expect_candidate(queue.next(), 2, 3, 1.5);
    queue.refused(2, 3);
    expect_candidate(queue.next(), 0, 2, 3.0);
    queue.refused(0, 2);
    expect_candidate(queue.next(), 0, 3, 4.5);
    queue.refused(3, 0);  // either order
    expect_candidate(queue.next(), 1, 3, 5.5);
    queue.refused(1, 3);
    expect_candidate(queue.next(), 1, 2, 7.0);
    queue.refused(1, 2);
    expect_candidate(queue.next(), 0, 1, 10.0);
    queue.refused(0, 1);
    EXPECT_FALSE(queue.next().has_value());
    EXPECT_EQ(queue.live_sets(), 4u);
}

TYPED_TEST(LinkageQueueTest, TiesBySmallerIdThenLargerId) {
    // Point 0 at 0, point 1 at -1, point 2 at 1: (0, 1) and (0, 2) both at 1, (1, 2) at 2.
    const Dataset data = on_a_line({0.0, -1.0, 1.0});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    expect_candidate(queue.next(), 0, 1, 1.0);
    queue.refused(0, 1);
    expect_candidate(queue.next(), 0, 2, 1.0);
    queue.refused(0, 2);
    expect_candidate(queue.next(), 1, 2, 2.0);
    queue.refused(1, 2);
    EXPECT_FALSE(queue.next().has_value());
}

TYPED_TEST(LinkageQueueTest, TiesPreferTheSmallerFirstIdOverTheSmallerSecond) {
    // (1, 3) and (0, 2) both at distance 1: (0, 2) first; then (1, 3).
    const Dataset data = on_a_line({0.0, 5.0, 1.0, 6.0});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    expect_candidate(queue.next(), 0, 2, 1.0);
    queue.refused(0, 2);
    expect_candidate(queue.next(), 1, 3, 1.0);
}

TYPED_TEST(LinkageQueueTest, TiesHoldAmongManyEqualDistances) {
    // Four points at the corners of a unit square: four pairs at 1, two at sqrt(2).
    Dataset data;
    data.input_names = {"a", "b"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(4, 2);
    data.inputs << 0, 0, 1, 1, 1, 0, 0, 1;
    data.outputs = Eigen::MatrixXd::Zero(4, 1);
    data.precisions = Eigen::MatrixXd::Constant(4, 1, 0.1);
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    const std::vector<std::pair<SetId, SetId>> expected = {{0, 2}, {0, 3}, {1, 2},
                                                           {1, 3}, {0, 1}, {2, 3}};
    for (const auto& [a, b] : expected) {
        const auto candidate = queue.next();
        ASSERT_TRUE(candidate.has_value());
        EXPECT_EQ(candidate->a, a);
        EXPECT_EQ(candidate->b, b);
        queue.refused(a, b);
    }
    EXPECT_FALSE(queue.next().has_value());
}

TYPED_TEST(LinkageQueueTest, MergedSetTakesTheSmallerDistanceOfItsParts) {
    // x = 0, 1, 5, 7.
    const Dataset data = on_a_line({0.0, 1.0, 5.0, 7.0});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    expect_candidate(queue.next(), 0, 1, 1.0);
    queue.merged(0, 1, 4);
    EXPECT_EQ(queue.live_sets(), 3u);
    expect_candidate(queue.next(), 2, 3, 2.0);
    queue.refused(2, 3);
    // {0, 1} to 5 is min(5, 4) = 4; to 7 is min(7, 6) = 6.
    expect_candidate(queue.next(), 2, 4, 4.0);
    queue.refused(2, 4);
    expect_candidate(queue.next(), 3, 4, 6.0);
    queue.refused(3, 4);
    EXPECT_FALSE(queue.next().has_value());
}

TYPED_TEST(LinkageQueueTest, UnionIsOfferedEvenWhereAPartWasRefused) {
    // x = 0, 1, 3: (0, 1) refused, then 1 and 2 merge; {1, 2} is 1 from 0 and must be offered.
    const Dataset data = on_a_line({0.0, 1.0, 3.0});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    expect_candidate(queue.next(), 0, 1, 1.0);
    queue.refused(0, 1);
    expect_candidate(queue.next(), 1, 2, 2.0);
    queue.merged(1, 2, 3);
    EXPECT_EQ(queue.live_sets(), 2u);
    expect_candidate(queue.next(), 0, 3, 1.0);
    queue.refused(0, 3);
    EXPECT_FALSE(queue.next().has_value());
}

TYPED_TEST(LinkageQueueTest, MergedPartsAreNeverOfferedAgain) {
    const Dataset data = on_a_line({0.0, 1.0, 3.0, 6.0, 10.0});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    // Single linkage along a line with growing gaps: each step adds the next point.
    const std::vector<std::tuple<SetId, SetId, double>> expected = {
        {0, 1, 1.0}, {2, 5, 2.0}, {3, 6, 3.0}, {4, 7, 4.0}};
    SetId next_id = 5;
    for (const auto& [a, b, d] : expected) {
        const auto candidate = queue.next();
        expect_candidate(candidate, a, b, d);
        if (!candidate) return;
        queue.merged(candidate->a, candidate->b, next_id++);
    }
    EXPECT_EQ(queue.live_sets(), 1u);
    EXPECT_FALSE(queue.next().has_value());
}

TYPED_TEST(LinkageQueueTest, MergedIdsKeepTheirOrderInTies) {
    // x = 0, 2, 10, 12, 20: 0-1 merge into 5, 2-3 into 6; {0,1}-{2,3} at 8 ties with {2,3}-4 at 8.
    const Dataset data = on_a_line({0.0, 2.0, 10.0, 12.0, 20.0});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    expect_candidate(queue.next(), 0, 1, 2.0);
    queue.merged(0, 1, 5);
    expect_candidate(queue.next(), 2, 3, 2.0);
    queue.merged(2, 3, 6);
    // Pairs (5, 6) and (4, 6) are both at 8: the smaller id pair (4, 6) first.
    expect_candidate(queue.next(), 4, 6, 8.0);
    queue.refused(4, 6);
    expect_candidate(queue.next(), 5, 6, 8.0);
    queue.merged(5, 6, 7);
    expect_candidate(queue.next(), 4, 7, 8.0);
}

TYPED_TEST(LinkageQueueTest, SinglePointHasNoPair) {
    const Dataset data = on_a_line({3.0});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    EXPECT_EQ(queue.live_sets(), 1u);
    EXPECT_FALSE(queue.next().has_value());
}

}  // namespace
}  // namespace cocotte
