// The k-d tree the neighbour rule searches answers exactly as the scan over every point: the
// same rows in the same order, ties at equal distance to the earlier row included.
#include <cocotte/nearest_points.hpp>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace cocotte {
namespace {

// `rows` points of `columns` small whole coordinates: many points at equal distances from a
// whole query, and repeated points.
Eigen::MatrixXd whole_points(Eigen::Index rows, Eigen::Index columns, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    Eigen::MatrixXd points(rows, columns);
    for (Eigen::Index r = 0; r < rows; ++r) {
        for (Eigen::Index c = 0; c < columns; ++c) {
            points(r, c) = static_cast<double>(random() % 4);
        }
    }
    return points;
}

TEST(NearestPoints, ScanRanksByDistanceThenByRow) {
    Eigen::MatrixXd points(5, 1);
    points << 2.0, -1.0, 1.0, 3.0, 1.0;  // from 1: rows 2 and 4 at 0, row 0 at 1, rows 1, 3 at 4
    const double query = 1.0;
    EXPECT_EQ(nearest_by_scan(points, &query, 4), (std::vector<std::size_t>{2, 4, 0, 1}));
    EXPECT_EQ(nearest_by_scan(points, &query, 9).size(), 5u);
    EXPECT_TRUE(nearest_by_scan(points, &query, 0).empty());
}

TEST(NearestPoints, TheTreeFindsTheScansRowsOnTiesAndRepeatedPoints) {
    for (Eigen::Index columns : {1, 2, 3, 6}) {
        // 200 points over 4^columns places: at one column 50 copies of each value.
        const Eigen::MatrixXd points = whole_points(200, columns, 7 + columns);
        const NearestPoints tree(points);
        ASSERT_EQ(tree.size(), 200u);
        std::mt19937_64 random(3);
        for (int q = 0; q < 200; ++q) {
            std::vector<double> query(static_cast<std::size_t>(columns));
            for (double& value : query) {
                // Whole values tie many distances; halves and outside values test the bounds.
                value = static_cast<double>(static_cast<int>(random() % 11) - 3) * 0.5;
            }
            for (std::size_t k : {1u, 5u, 37u, 200u, 250u}) {
                ASSERT_EQ(tree.nearest(query.data(), k), nearest_by_scan(points, query.data(), k))
                    << columns << " columns, query " << q << ", k " << k;
            }
        }
    }
}

TEST(NearestPoints, TheTreeFindsTheScansRowsOnSpreadPoints) {
    std::mt19937_64 random(11);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd points(3000, 4);
    for (Eigen::Index r = 0; r < points.rows(); ++r) {
        for (Eigen::Index c = 0; c < points.cols(); ++c) points(r, c) = normal(random) * (c + 1);
    }
    points.col(3).setConstant(0.25);  // a column that never splits
    const NearestPoints tree(points);
    for (int q = 0; q < 300; ++q) {
        std::vector<double> query(4);
        for (double& value : query) value = normal(random) * 3.0;
        ASSERT_EQ(tree.nearest(query.data(), 5), nearest_by_scan(points, query.data(), 5)) << q;
    }
}

TEST(NearestPoints, AnEmptyTreeFindsNothing) {
    const NearestPoints tree{Eigen::MatrixXd(0, 2)};
    const double query[2] = {0.0, 0.0};
    EXPECT_TRUE(tree.nearest(query, 3).empty());
}

}  // namespace
}  // namespace cocotte
