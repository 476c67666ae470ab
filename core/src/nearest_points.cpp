// Exact k nearest points: the scan and the k-d tree that gives the same rows.
#include <cocotte/nearest_points.hpp>

#include <algorithm>
#include <numeric>
#include <utility>

namespace cocotte {
namespace {

// A leaf this small is scanned faster than it is split further.
constexpr std::size_t kLeafPoints = 8;

using Candidate = std::pair<double, std::size_t>;  // squared distance, row: a total order

// The best `k` candidates seen so far, the worst on top of a max-heap.
class Best {
  public:
    explicit Best(std::size_t k) : k_(k) { heap_.reserve(k); }
    bool full() const { return heap_.size() == k_; }
    double worst() const { return heap_.front().first; }
    void offer(const Candidate& candidate) {
        if (!full()) {
            heap_.push_back(candidate);
            std::push_heap(heap_.begin(), heap_.end());
        } else if (candidate < heap_.front()) {
            std::pop_heap(heap_.begin(), heap_.end());
            heap_.back() = candidate;
            std::push_heap(heap_.begin(), heap_.end());
        }
    }
    std::vector<std::size_t> rows() {
        std::sort_heap(heap_.begin(), heap_.end());
        std::vector<std::size_t> out;
        out.reserve(heap_.size());
        for (const Candidate& candidate : heap_) out.push_back(candidate.second);
        return out;
    }

  private:
    std::size_t k_;
    std::vector<Candidate> heap_;
};

// The sum of squared differences over `columns` values, in column order.
double row_distance(const double* row, const double* query, Eigen::Index columns) {
    double sum = 0.0;
    for (Eigen::Index c = 0; c < columns; ++c) {
        const double difference = row[c] - query[c];
        sum += difference * difference;
    }
    return sum;
}

}  // namespace

double squared_distance(const Eigen::MatrixXd& points, Eigen::Index row, const double* query) {
    double sum = 0.0;
    for (Eigen::Index c = 0; c < points.cols(); ++c) {
        const double difference = points(row, c) - query[c];
        sum += difference * difference;
    }
    return sum;
}

std::vector<std::size_t> nearest_by_scan(const Eigen::MatrixXd& points, const double* query,
                                         std::size_t k) {
    std::vector<Candidate> all(static_cast<std::size_t>(points.rows()));
    for (Eigen::Index r = 0; r < points.rows(); ++r) {
        all[static_cast<std::size_t>(r)] = {squared_distance(points, r, query),
                                            static_cast<std::size_t>(r)};
    }
    const std::size_t count = std::min(k, all.size());
    std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(count), all.end());
    std::vector<std::size_t> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) out.push_back(all[i].second);
    return out;
}

NearestPoints::NearestPoints(const Eigen::MatrixXd& points) {
    order_.resize(static_cast<std::size_t>(points.rows()));
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    if (order_.empty()) return;
    nodes_.reserve(2 * (order_.size() / kLeafPoints + 1));
    build(points, 0, order_.size());
    const Eigen::Index columns = points.cols();
    points_.resize(points.rows(), columns);
    for (std::size_t i = 0; i < order_.size(); ++i) {
        points_.row(static_cast<Eigen::Index>(i)) =
            points.row(static_cast<Eigen::Index>(order_[i]));
    }
    low_.resize(static_cast<Eigen::Index>(nodes_.size()), columns);
    high_.resize(static_cast<Eigen::Index>(nodes_.size()), columns);
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
        const auto node = static_cast<Eigen::Index>(n);
        const auto begin = static_cast<Eigen::Index>(nodes_[n].begin);
        const auto count = static_cast<Eigen::Index>(nodes_[n].end - nodes_[n].begin);
        low_.row(node) = points_.middleRows(begin, count).colwise().minCoeff();
        high_.row(node) = points_.middleRows(begin, count).colwise().maxCoeff();
    }
}

std::size_t NearestPoints::build(const Eigen::MatrixXd& points, std::size_t begin,
                                 std::size_t end) {
    const std::size_t index = nodes_.size();
    nodes_.push_back(Node{begin, end, 0, 0});
    if (end - begin <= kLeafPoints) return index;
    // Split the widest column at its median; (value, row) orders equal values, so the tree is
    // the same on every run.
    Eigen::Index widest = 0;
    double widest_span = 0.0;
    for (Eigen::Index c = 0; c < points.cols(); ++c) {
        double low = points(static_cast<Eigen::Index>(order_[begin]), c), high = low;
        for (std::size_t i = begin; i < end; ++i) {
            const double value = points(static_cast<Eigen::Index>(order_[i]), c);
            low = std::min(low, value);
            high = std::max(high, value);
        }
        if (high - low > widest_span) {
            widest_span = high - low;
            widest = c;
        }
    }
    if (widest_span == 0.0) return index;  // every point the same: a leaf, however many
    const std::size_t middle = begin + (end - begin) / 2;
    const auto first = order_.begin();
    std::nth_element(first + static_cast<std::ptrdiff_t>(begin),
                     first + static_cast<std::ptrdiff_t>(middle),
                     first + static_cast<std::ptrdiff_t>(end), [&](std::size_t a, std::size_t b) {
                         const double va = points(static_cast<Eigen::Index>(a), widest);
                         const double vb = points(static_cast<Eigen::Index>(b), widest);
                         return va < vb || (va == vb && a < b);
                     });
    const std::size_t left = build(points, begin, middle);
    const std::size_t right = build(points, middle, end);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

double NearestPoints::box_distance(std::size_t node, const double* query) const {
    const auto n = static_cast<Eigen::Index>(node);
    double sum = 0.0;
    for (Eigen::Index c = 0; c < points_.cols(); ++c) {
        const double low = low_(n, c), high = high_(n, c);
        // Rounding is monotone: a point inside the box is at least this far on every column.
        const double gap =
            query[c] < low ? low - query[c] : (query[c] > high ? query[c] - high : 0.0);
        sum += gap * gap;
    }
    return sum;
}

std::vector<std::size_t> NearestPoints::nearest(const double* query, std::size_t k) const {
    Best best(std::min(k, size()));
    if (k == 0 || nodes_.empty()) return best.rows();
    // Depth-first, the nearer child first; a box strictly farther than the k-th found cannot
    // hold a better point (one at the same distance may have an earlier row: it is visited).
    std::vector<std::pair<double, std::size_t>> stack{{0.0, 0}};
    while (!stack.empty()) {
        const auto [bound, index] = stack.back();
        stack.pop_back();
        if (best.full() && bound > best.worst()) continue;
        const Node& node = nodes_[index];
        if (node.left == 0) {
            for (std::size_t i = node.begin; i < node.end; ++i) {
                best.offer({row_distance(points_.row(static_cast<Eigen::Index>(i)).data(), query,
                                         points_.cols()),
                            order_[i]});
            }
            continue;
        }
        const double to_left = box_distance(node.left, query);
        const double to_right = box_distance(node.right, query);
        // The nearer child goes on top of the stack.
        if (to_left <= to_right) {
            stack.emplace_back(to_right, node.right);
            stack.emplace_back(to_left, node.left);
        } else {
            stack.emplace_back(to_left, node.left);
            stack.emplace_back(to_right, node.right);
        }
    }
    return best.rows();
}

}  // namespace cocotte
