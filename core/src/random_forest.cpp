// Growing the forests: every input presorted once for the whole forest, each tree's bootstrap
// points kept sorted by every input through the splits (stable partitions), so that a node costs
// one pass per input over its points and allocates nothing.
#include <cocotte/random_forest.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>

namespace cocotte {
namespace {

std::uint64_t splitmix64_mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// splitmix64: small, fast, and the same numbers on every platform and standard library.
class Generator {
  public:
    explicit Generator(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() { return splitmix64_mix(state_ += 0x9e3779b97f4a7c15ULL); }
    // Uniform in [0, bound) by Lemire's multiply-shift (its bias, below 2^-32 here, is the same
    // on every run).
    std::uint32_t below(std::uint32_t bound) {
        return static_cast<std::uint32_t>((static_cast<unsigned __int128>(next()) * bound) >> 64);
    }

  private:
    std::uint64_t state_;
};

// Tree `tree`'s seed: its own stream, whatever part or thread grows it.
std::uint64_t tree_seed(std::uint64_t forest_seed, std::size_t tree) {
    return splitmix64_mix(forest_seed ^ splitmix64_mix(0x6a09e667f3bcc909ULL + tree));
}

// Runs task(0) .. task(count - 1), each once, on up to `threads` threads (0: the hardware's),
// the calling thread among them. Each task writes only its own results.
void run_on_threads(int count, unsigned threads, const std::function<void(int)>& task) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    const auto workers =
        static_cast<int>(std::min<unsigned>(threads, static_cast<unsigned>(count)));
    std::atomic<int> next{0};
    const auto work = [&] {
        for (int index = next++; index < count; index = next++) task(index);
    };
    std::vector<std::jthread> helpers;
    for (int w = 1; w < workers; ++w) helpers.emplace_back(work);
    work();
}

// What every tree reads: the inputs by column and, per input, the points by value (ties by
// index).
struct Presorted {
    std::size_t points = 0;
    std::size_t inputs = 0;
    const double* columns = nullptr;  // input j's values at columns + j * points
    std::vector<std::int32_t> order;  // input j's points at order + j * points

    explicit Presorted(const Eigen::MatrixXd& data)
        : points(static_cast<std::size_t>(data.rows())),
          inputs(static_cast<std::size_t>(data.cols())),
          columns(data.data()),
          order(points * inputs) {
        if (points >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
            throw std::invalid_argument("random forest: too many points");
        }
        for (std::size_t j = 0; j < inputs; ++j) {
            const double* x = columns + j * points;
            for (std::size_t i = 0; i < points; ++i) {
                if (!std::isfinite(x[i])) {
                    throw std::invalid_argument("random forest: input " + std::to_string(j) +
                                                " of point " + std::to_string(i) +
                                                " is not a finite number");
                }
            }
            std::int32_t* sorted = order.data() + j * points;
            std::iota(sorted, sorted + points, 0);
            std::sort(sorted, sorted + points, [x](std::int32_t a, std::int32_t b) {
                return x[a] < x[b] || (x[a] == x[b] && a < b);
            });
        }
    }
};

// The Gini criterion: a split maximises sum_k left_k^2 / L + sum_k right_k^2 / R, the same as
// minimising the weighted Gini impurity of the two sides. Counts are whole numbers, so equal
// splits score exactly equal.
class GiniImpurity {
  public:
    GiniImpurity(const std::vector<std::int32_t>& classes, std::size_t class_count)
        : classes_(classes.data()), node_(class_count), left_(class_count) {}

    void start_node(const std::int32_t* points, std::size_t count, const std::uint32_t* weight) {
        std::fill(node_.begin(), node_.end(), 0);
        total_ = 0;
        for (std::size_t p = 0; p < count; ++p) {
            node_[static_cast<std::size_t>(classes_[points[p]])] += weight[points[p]];
            total_ += weight[points[p]];
        }
    }
    std::int64_t total() const { return total_; }
    bool pure() const {
        return std::count_if(node_.begin(), node_.end(), [](std::int64_t c) { return c > 0; }) <= 1;
    }
    // The most frequent class; of equal counts, the smaller position.
    double leaf_value() const {
        return static_cast<double>(std::max_element(node_.begin(), node_.end()) - node_.begin());
    }
    // The running sums of one input's scan, as a value of its own: kept in registers while
    // the scan writes the left counts.
    class Scan {
      public:
        Scan(const std::int32_t* classes, const std::int64_t* node, std::int64_t* left,
             std::int64_t total, std::int64_t right_squares)
            : classes_(classes),
              node_(node),
              left_(left),
              total_(total),
              right_squares_(right_squares) {}
        void move_left(std::int32_t point, std::uint32_t weight) {
            const auto k = static_cast<std::size_t>(classes_[point]);
            const std::int64_t w = weight;
            const std::int64_t left = left_[k], right = node_[k] - left;
            left_squares_ += 2 * left * w + w * w;
            right_squares_ -= 2 * right * w - w * w;
            left_[k] = left + w;
            left_total_ += w;
        }
        double score() const {
            return static_cast<double>(left_squares_) / static_cast<double>(left_total_) +
                   static_cast<double>(right_squares_) / static_cast<double>(total_ - left_total_);
        }

      private:
        const std::int32_t* classes_;
        const std::int64_t* node_;
        std::int64_t* left_;
        std::int64_t total_, left_total_ = 0, left_squares_ = 0, right_squares_;
    };
    Scan start_scan() {
        std::fill(left_.begin(), left_.end(), 0);
        std::int64_t right_squares = 0;
        for (std::int64_t c : node_) right_squares += c * c;
        return Scan(classes_, node_.data(), left_.data(), total_, right_squares);
    }

  private:
    const std::int32_t* classes_;
    std::vector<std::int64_t> node_, left_;
    std::int64_t total_ = 0;
};

// The squared-error criterion: a split maximises S_left^2 / L + S_right^2 / R (S the sums of
// the values), the same as minimising the two sides' squared errors around their means.
class SquaredError {
  public:
    explicit SquaredError(const Eigen::VectorXd& values) : values_(values.data()) {}

    void start_node(const std::int32_t* points, std::size_t count, const std::uint32_t* weight) {
        sum_ = 0.0;
        total_ = 0;
        low_ = std::numeric_limits<double>::infinity();
        high_ = -low_;
        for (std::size_t p = 0; p < count; ++p) {
            const double y = values_[points[p]];
            sum_ += weight[points[p]] * y;
            total_ += weight[points[p]];
            low_ = std::min(low_, y);
            high_ = std::max(high_, y);
        }
    }
    std::int64_t total() const { return total_; }
    bool pure() const { return low_ == high_; }
    double leaf_value() const { return sum_ / static_cast<double>(total_); }
    // The running sums of one input's scan (see GiniImpurity::Scan).
    class Scan {
      public:
        Scan(const double* values, double sum, std::int64_t total)
            : values_(values), sum_(sum), total_(total) {}
        void move_left(std::int32_t point, std::uint32_t weight) {
            left_sum_ += weight * values_[point];
            left_total_ += weight;
        }
        double score() const {
            const double right_sum = sum_ - left_sum_;
            return left_sum_ * left_sum_ / static_cast<double>(left_total_) +
                   right_sum * right_sum / static_cast<double>(total_ - left_total_);
        }

      private:
        const double* values_;
        double sum_, left_sum_ = 0.0;
        std::int64_t total_, left_total_ = 0;
    };
    Scan start_scan() const { return Scan(values_, sum_, total_); }

  private:
    const double* values_;
    double sum_ = 0.0, low_ = 0.0, high_ = 0.0;
    std::int64_t total_ = 0;
};

// Grows trees one after another, reusing its buffers: one per part of the forest.
template <class Impurity>
class TreeGrower {
  public:
    TreeGrower(const Presorted& data, Impurity impurity, const ForestGrowth& growth)
        : data_(data),
          impurity_(std::move(impurity)),
          growth_(growth),
          weight_(data.points),
          sorted_(data.points * data.inputs),
          scratch_(data.points),
          first_side_(data.points) {}

    // Appends tree `tree`'s nodes to `nodes`, their children indices counted from the front of
    // `nodes`.
    void grow(std::size_t tree, std::vector<DecisionForest::Node>& nodes) {
        Generator generator(tree_seed(growth_.seed, tree));
        const std::size_t n = data_.points;
        std::fill(weight_.begin(), weight_.end(), 0u);
        for (std::size_t draw = 0; draw < n; ++draw) {
            ++weight_[generator.below(static_cast<std::uint32_t>(n))];
        }
        std::size_t drawn = 0;
        for (std::size_t j = 0; j < data_.inputs; ++j) {
            const std::int32_t* order = data_.order.data() + j * n;
            std::int32_t* sorted = sorted_.data() + j * n;
            std::size_t m = 0;
            // Written always, kept when drawn: a third of the points are not, at random.
            for (std::size_t p = 0; p < n; ++p) {
                sorted[m] = order[p];
                m += weight_[static_cast<std::size_t>(order[p])] > 0 ? 1 : 0;
            }
            drawn = m;
        }
        grow_node(0, drawn, 0, nodes);
    }

  private:
    void grow_node(std::size_t begin, std::size_t end, int depth,
                   std::vector<DecisionForest::Node>& nodes) {
        const std::size_t n = data_.points;
        impurity_.start_node(sorted_.data() + begin, end - begin, weight_.data());
        const std::size_t at = nodes.size();
        nodes.push_back(DecisionForest::Node{-1, 0, impurity_.leaf_value()});
        if (impurity_.total() <= growth_.min_sample_count || depth >= growth_.max_depth ||
            impurity_.pure()) {
            return;
        }
        // The best split: strictly better replaces, so ties keep the smaller input and then
        // the smaller threshold.
        double best = -std::numeric_limits<double>::infinity();
        std::size_t best_input = data_.inputs, best_last = 0;
        for (std::size_t j = 0; j < data_.inputs; ++j) {
            const std::int32_t* sorted = sorted_.data() + j * n;
            const double* x = data_.columns + j * n;
            auto scan = impurity_.start_scan();
            for (std::size_t p = begin; p + 1 < end; ++p) {
                scan.move_left(sorted[p], weight_[static_cast<std::size_t>(sorted[p])]);
                if (!(x[sorted[p]] < x[sorted[p + 1]])) continue;
                const double score = scan.score();
                if (score > best) {
                    best = score;
                    best_input = j;
                    best_last = p;
                }
            }
        }
        if (best_input == data_.inputs) return;  // every input constant on these points

        const std::int32_t* chosen = sorted_.data() + best_input * n;
        const double* x = data_.columns + best_input * n;
        const double below = x[chosen[best_last]], above = x[chosen[best_last + 1]];
        double threshold = 0.5 * below + 0.5 * above;
        // Neighbouring doubles have no midpoint between them: the lower one separates as well.
        if (!(below < threshold && threshold < above)) threshold = below;
        for (std::size_t p = begin; p < end; ++p) {
            first_side_[static_cast<std::size_t>(chosen[p])] = p <= best_last ? 1 : 0;
        }
        for (std::size_t j = 0; j < data_.inputs; ++j) {
            if (j == best_input) continue;
            std::int32_t* sorted = sorted_.data() + j * n;
            std::size_t first = begin, second = 0;
            // Both writes, one kept: the side of a point is a coin toss to the branch predictor.
            for (std::size_t p = begin; p < end; ++p) {
                const std::int32_t point = sorted[p];
                const std::size_t side = first_side_[static_cast<std::size_t>(point)];
                sorted[first] = point;
                scratch_[second] = point;
                first += side;
                second += 1 - side;
            }
            std::copy(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(second),
                      sorted + first);
        }
        nodes[at].input = static_cast<std::int32_t>(best_input);
        nodes[at].value = threshold;
        const std::size_t middle = best_last + 1;
        grow_node(begin, middle, depth + 1, nodes);
        nodes[at].second = static_cast<std::int32_t>(nodes.size());
        grow_node(middle, end, depth + 1, nodes);
    }

    const Presorted& data_;
    Impurity impurity_;
    ForestGrowth growth_;
    std::vector<std::uint32_t> weight_;  // per point, how many times the bootstrap drew it
    std::vector<std::int32_t> sorted_;   // per input, the drawn points by value, node by node
    std::vector<std::int32_t> scratch_;
    std::vector<std::uint8_t> first_side_;
};

template <class Impurity>
DecisionForest grow_forest(const Eigen::MatrixXd& inputs, const Impurity& impurity,
                           const ForestGrowth& growth) {
    if (growth.trees < 1) throw std::invalid_argument("random forest: at least one tree is needed");
    if (growth.parts < 1) throw std::invalid_argument("random forest: at least one part is needed");
    if (inputs.rows() == 0 || inputs.cols() == 0) {
        throw std::invalid_argument("random forest: no points or no inputs");
    }
    const Presorted data(inputs);
    const int parts = std::min(growth.parts, growth.trees);
    std::vector<std::vector<DecisionForest::Node>> part_nodes(static_cast<std::size_t>(parts));
    std::vector<std::vector<std::int32_t>> part_roots(static_cast<std::size_t>(parts));
    std::vector<std::exception_ptr> failures(static_cast<std::size_t>(parts));
    run_on_threads(parts, growth.threads, [&](int part) {
        try {
            const int first = part * (growth.trees / parts) + std::min(part, growth.trees % parts);
            const int count = growth.trees / parts + (part < growth.trees % parts ? 1 : 0);
            TreeGrower<Impurity> grower(data, impurity, growth);
            auto& nodes = part_nodes[static_cast<std::size_t>(part)];
            for (int tree = first; tree < first + count; ++tree) {
                part_roots[static_cast<std::size_t>(part)].push_back(
                    static_cast<std::int32_t>(nodes.size()));
                grower.grow(static_cast<std::size_t>(tree), nodes);
            }
        } catch (...) {
            failures[static_cast<std::size_t>(part)] = std::current_exception();
        }
    });
    for (const std::exception_ptr& failure : failures) {
        if (failure) std::rethrow_exception(failure);
    }
    DecisionForest forest;
    for (std::size_t part = 0; part < part_nodes.size(); ++part) {
        const auto offset = static_cast<std::int32_t>(forest.nodes.size());
        for (std::int32_t root : part_roots[part]) forest.roots.push_back(root + offset);
        for (DecisionForest::Node node : part_nodes[part]) {
            if (node.input >= 0) node.second += offset;
            forest.nodes.push_back(node);
        }
    }
    return forest;
}

}  // namespace

void DecisionForest::add_tree(const std::vector<std::int32_t>& inputs,
                              const std::vector<double>& values, std::size_t input_count,
                              std::size_t class_count) {
    if (inputs.size() != values.size()) {
        throw std::invalid_argument("a tree needs one value per node");
    }
    if (inputs.empty()) throw std::invalid_argument("a tree needs a node");
    if (nodes.size() + inputs.size() >=
        static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        throw std::invalid_argument("a forest of too many nodes");
    }
    const std::size_t base = nodes.size();
    std::vector<DecisionForest::Node> tree;
    tree.reserve(inputs.size());
    // Splits whose first subtree is being read: the node after a leaf is the second child of
    // the latest of them.
    std::vector<std::size_t> waiting;
    bool after_leaf = false;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        const auto where = [k] { return "node " + std::to_string(k); };
        if (after_leaf) {
            if (waiting.empty())
                throw std::invalid_argument(where() + " comes after the tree's last leaf");
            tree[waiting.back()].second = static_cast<std::int32_t>(base + k);
            waiting.pop_back();
        }
        Node node{inputs[k], 0, values[k]};
        if (node.input >= 0) {
            if (static_cast<std::size_t>(node.input) >= input_count) {
                throw std::invalid_argument(where() + " splits on input " +
                                            std::to_string(node.input) + " of " +
                                            std::to_string(input_count));
            }
            if (!std::isfinite(node.value)) {
                throw std::invalid_argument(where() + "'s threshold is not a finite number");
            }
            waiting.push_back(k);
            after_leaf = false;
        } else if (node.input == -1) {
            if (class_count > 0 &&
                !(node.value >= 0.0 && node.value < static_cast<double>(class_count) &&
                  node.value == std::floor(node.value))) {
                throw std::invalid_argument(where() + " is a leaf of class " +
                                            std::to_string(node.value) + ", not one of the " +
                                            std::to_string(class_count) + " classes");
            }
            if (!std::isfinite(node.value)) {
                throw std::invalid_argument(where() + "'s value is not a finite number");
            }
            after_leaf = true;
        } else {
            throw std::invalid_argument(where() + " has input " + std::to_string(node.input) +
                                        ": an input, or -1 for a leaf");
        }
        tree.push_back(node);
    }
    if (!waiting.empty()) {
        throw std::invalid_argument("the tree ends before node " + std::to_string(waiting.back()) +
                                    " has its second child");
    }
    roots.push_back(static_cast<std::int32_t>(base));
    nodes.insert(nodes.end(), tree.begin(), tree.end());
}

DecisionForest grow_classifier_forest(const Eigen::MatrixXd& inputs,
                                      const std::vector<std::int32_t>& classes,
                                      std::size_t class_count, const ForestGrowth& growth) {
    if (static_cast<std::size_t>(inputs.rows()) != classes.size()) {
        throw std::invalid_argument("random forest: one class per point is needed");
    }
    for (std::int32_t k : classes) {
        if (k < 0 || static_cast<std::size_t>(k) >= class_count) {
            throw std::invalid_argument("random forest: a class position outside the classes");
        }
    }
    return grow_forest(inputs, GiniImpurity(classes, class_count), growth);
}

DecisionForest grow_regression_forest(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& values,
                                      const ForestGrowth& growth) {
    if (inputs.rows() != values.size()) {
        throw std::invalid_argument("random forest: one value per point is needed");
    }
    for (Eigen::Index i = 0; i < values.size(); ++i) {
        if (!std::isfinite(values[i])) {
            throw std::invalid_argument("random forest: the value of point " + std::to_string(i) +
                                        " is not a finite number");
        }
    }
    return grow_forest(inputs, SquaredError(values), growth);
}

double float_threshold_as_double(float threshold) {
    // float(x) rounds to nearest: the doubles that become `threshold` or less reach up to the
    // midpoint between it and the next float, which itself rounds to whichever is even.
    const float next = std::nextafter(threshold, std::numeric_limits<float>::infinity());
    const double half_gap =
        std::isinf(next) ? (static_cast<double>(threshold) -
                            static_cast<double>(std::nextafter(
                                threshold, -std::numeric_limits<float>::infinity()))) /
                               2.0
                         : (static_cast<double>(next) - static_cast<double>(threshold)) / 2.0;
    const double midpoint = static_cast<double>(threshold) + half_gap;
    return static_cast<float>(midpoint) <= threshold
               ? midpoint
               : std::nextafter(midpoint, -std::numeric_limits<double>::infinity());
}

}  // namespace cocotte
