// Single-linkage ties broken by set ids (smaller first, then the larger), in cases where the
// expected pair is found from one of its points only, so a tie broken the other way shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <vector>

#include <cocotte/linkage.hpp>

namespace cocotte {
namespace {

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

const DistanceOptions kInputsOnly{Metric::euclidean, false};

template <class Queue>
std::vector<std::pair<SetId, SetId>> refuse_all(const Dataset& data, std::size_t count) {
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    Queue queue(distance);
    std::vector<std::pair<SetId, SetId>> order;
    for (std::size_t k = 0; k < count; ++k) {
        const auto candidate = queue.next();
        if (!candidate) break;
        order.emplace_back(candidate->a, candidate->b);
        queue.refused(candidate->a, candidate->b);
    }
    return order;
}

// Every queue: the learner's, and the dense and tree ones it picks from by the point count.
template <class Queue>
class RuleLinkageTies : public ::testing::Test {};
using Queues = ::testing::Types<LinkageQueue, DenseLinkageQueue, TreeLinkageQueue>;
TYPED_TEST_SUITE(RuleLinkageTies, Queues);

TYPED_TEST(RuleLinkageTies, APairReachableFromOneSideOnly) {
    // Ids along the line: 3 1 0 2 4, one apart. Point 0 ties between 1 and 2; point 1 ties
    // between 0 and 3, point 2 between 0 and 4: only the smaller-id choice at both 0 and 1
    // yields (0, 1) first.
    const Dataset data = on_a_line({0.0, -1.0, 1.0, -2.0, 2.0});
    EXPECT_EQ(refuse_all<TypeParam>(data, 4),
              (std::vector<std::pair<SetId, SetId>>{{0, 1}, {0, 2}, {1, 3}, {2, 4}}));
}

TYPED_TEST(RuleLinkageTies, EqualGapsAcrossTheTreeComeInIdOrder) {
    // 40 points one apart, ids shuffled along the line (more than a kd-tree leaf holds): every
    // neighbouring pair is at distance 1, so they must come exactly in (smaller, larger) order.
    const std::size_t n = 40;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>((i * 17) % n);
    const Dataset data = on_a_line(x);
    std::vector<std::pair<SetId, SetId>> expected;
    for (SetId a = 0; a < n; ++a) {
        for (SetId b = a + 1; b < n; ++b) {
            if (std::abs(x[a] - x[b]) == 1.0) expected.emplace_back(a, b);
        }
    }
    std::sort(expected.begin(), expected.end());
    ASSERT_EQ(expected.size(), n - 1);
    EXPECT_EQ(refuse_all<TypeParam>(data, n - 1), expected);
}

TYPED_TEST(RuleLinkageTies, AMergedSetKeepsItsNewIdInTies) {
    // x: 0 -> 0, 1 -> 10, 2 -> 11, 3 -> 21. After 1 and 2 merge into 4, point 0 and point 3
    // are both 10 from the union: (0, 4) before (3, 4), and nothing else at that distance.
    const Dataset data = on_a_line({0.0, 10.0, 11.0, 21.0});
    const PointDistance distance(data, data.groups[0], kInputsOnly);
    TypeParam queue(distance);
    auto candidate = queue.next();
    ASSERT_TRUE(candidate);
    EXPECT_EQ(candidate->a, 1u);
    EXPECT_EQ(candidate->b, 2u);
    queue.merged(1, 2, 4);
    candidate = queue.next();
    ASSERT_TRUE(candidate);
    EXPECT_EQ(candidate->a, 0u);
    EXPECT_EQ(candidate->b, 4u);
    EXPECT_EQ(candidate->distance, 10.0);
    queue.refused(0, 4);
    candidate = queue.next();
    ASSERT_TRUE(candidate);
    EXPECT_EQ(candidate->a, 3u);
    EXPECT_EQ(candidate->b, 4u);
}

}  // namespace
}  // namespace cocotte
