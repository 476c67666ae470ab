// The k nearest of a fixed set of points to a query, exactly: a k-d tree, and the scan over every
// point it must agree with.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace cocotte {

// The squared Euclidean distance between row `row` of `points` and `query`, summed over the
// columns in order: the one number both searches compare, so that they rank alike bit for bit.
double squared_distance(const Eigen::MatrixXd& points, Eigen::Index row, const double* query);

// The `k` rows of `points` nearest to `query` (as many values as `points` has columns), nearest
// first: by squared_distance, then by row index, so equal distances go to the earlier row. At
// most points.rows() of them. Every row is measured: the reference the tree is tested against.
std::vector<std::size_t> nearest_by_scan(const Eigen::MatrixXd& points, const double* query,
                                         std::size_t k);

// A k-d tree over the rows of a matrix. Its answers are nearest_by_scan's, row for row: a subtree
// is skipped only when the least distance its box allows is above the k-th found, so a point at
// the k-th distance with an earlier row is still reached.
class NearestPoints {
  public:
    NearestPoints() = default;
    explicit NearestPoints(const Eigen::MatrixXd& points);

    std::vector<std::size_t> nearest(const double* query, std::size_t k) const;

    std::size_t size() const { return order_.size(); }

  private:
    struct Node {
        std::size_t begin = 0, end = 0;   // the node's points: order_[begin, end)
        std::size_t left = 0, right = 0;  // children; 0 for a leaf (the root is never a child)
    };
    // Splits order_[begin, end) (rows of `points`) into nodes; the index of its node.
    std::size_t build(const Eigen::MatrixXd& points, std::size_t begin, std::size_t end);
    // The least squared distance from `query` to node `node`'s box, summed as squared_distance
    // sums: never above the distance of a point inside it.
    double box_distance(std::size_t node, const double* query) const;

    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    RowMajor points_;                 // the rows in tree order: each node's are contiguous
    std::vector<std::size_t> order_;  // per row of points_, its row in the given matrix
    std::vector<Node> nodes_;         // nodes_[0] is the root
    Eigen::MatrixXd low_, high_;      // per node, its points' least and largest value per column
};

}  // namespace cocotte
