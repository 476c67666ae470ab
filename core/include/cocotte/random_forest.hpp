// Random forests of CART trees, ours: the classifier's trees (Gini impurity) and the regression
// baseline's (variance), grown on bootstrap samples, kept as flat arrays of nodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace cocotte {

// Trees stored in preorder, one after the other: a split node is followed by its first
// subtree (the points whose input is <= the threshold), then its second.
struct DecisionForest {
    struct Node {
        std::int32_t input = -1;  // the split's input; -1 for a leaf
        std::int32_t second = 0;  // a split's second child (its first is the next node)
        double value = 0.0;       // a split's threshold; a leaf's class position or value
        bool operator==(const Node&) const = default;
    };
    std::vector<Node> nodes;
    std::vector<std::int32_t> roots;  // where each tree starts in `nodes`, increasing
    bool operator==(const DecisionForest&) const = default;

    std::size_t tree_count() const { return roots.size(); }
    // The nodes of tree `tree`: [begin, end) in `nodes`.
    std::size_t tree_begin(std::size_t tree) const { return static_cast<std::size_t>(roots[tree]); }
    std::size_t tree_end(std::size_t tree) const {
        return tree + 1 < roots.size() ? static_cast<std::size_t>(roots[tree + 1]) : nodes.size();
    }
    // The leaf of tree `tree` that `inputs` reach.
    const Node& leaf(std::size_t tree, const double* inputs) const {
        std::size_t at = tree_begin(tree);
        while (nodes[at].input >= 0) {
            const Node& split = nodes[at];
            at = inputs[split.input] <= split.value ? at + 1
                                                    : static_cast<std::size_t>(split.second);
        }
        return nodes[at];
    }

    // Appends one tree given in preorder as each node's input (-1 for a leaf) and value.
    // Throws std::invalid_argument (saying which node) when the nodes are not one whole binary
    // tree, an input is outside [0, input_count), a threshold is not finite, or a leaf's value
    // is not a whole number below `class_count` (when class_count > 0).
    void add_tree(const std::vector<std::int32_t>& inputs, const std::vector<double>& values,
                  std::size_t input_count, std::size_t class_count);
};

struct ForestGrowth {
    int trees = 100;
    int max_depth = 1;         // a tree's deepest node is at this depth (the root at 0)
    int min_sample_count = 2;  // a node of at most this many bootstrap samples is a leaf
    std::uint64_t seed = 1;
    int parts = 1;         // trees grown as this many ranges of trees, on up to `threads`
    unsigned threads = 1;  // (0: the hardware's); the forest does not depend on either
};

// A classifier forest over `inputs` rows labelled with class positions below `class_count`.
// Tree t draws its bootstrap sample from its own generator, seeded from `seed` and t; each split
// takes, over every input, the midpoint between neighbouring values that most lowers the Gini
// impurity (ties: the smaller input, then the smaller threshold); a leaf holds its samples' most
// frequent class (ties: the smaller position). Throws std::invalid_argument for a non-finite
// input.
DecisionForest grow_classifier_forest(const Eigen::MatrixXd& inputs,
                                      const std::vector<std::int32_t>& classes,
                                      std::size_t class_count, const ForestGrowth& growth);
// The same with the squared error around a node's mean for the impurity; a leaf holds its
// samples' mean.
DecisionForest grow_regression_forest(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& values,
                                      const ForestGrowth& growth);

// A forest that OpenCV's RTrees wrote as JSON text (model files of versions 1 and 2), read into
// our nodes so that they predict what OpenCV predicted: OpenCV compared the inputs as floats,
// and a split written with "gt" sent a value <= its threshold to the second child. Throws
// std::invalid_argument when the text is not such a forest for `class_count` classes over
// `input_count` inputs. The trees are appended to `forest`.
void read_opencv_forest(const std::string& text, std::size_t class_count, std::size_t input_count,
                        DecisionForest& forest);

// The largest double x for which float(x) <= threshold: comparing a double with it says what
// comparing the double rounded to a float with `threshold` says.
double float_threshold_as_double(float threshold);

}  // namespace cocotte
