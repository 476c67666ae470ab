// The domain classifier and the regression baseline over our random forests
// (random_forest.cpp): labels as class positions, votes counted over the trees.
#include <cocotte/classifier.hpp>

#include <cocotte/dataset.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace cocotte {

namespace {

ForestGrowth growth_for(const ForestOptions& options, Eigen::Index inputs, unsigned threads) {
    ForestGrowth growth;
    growth.trees = options.trees;
    growth.max_depth =
        options.max_depth > 0 ? options.max_depth : std::max(2, 2 * static_cast<int>(inputs));
    growth.min_sample_count = options.min_sample_count;
    growth.seed = options.seed;
    growth.parts = options.sub_forests;
    growth.threads = threads;
    return growth;
}

const DecisionForest& no_trees() {
    static const DecisionForest empty;
    return empty;
}

// What restore() promises of a forest built elsewhere: every tree's nodes stay inside it, a
// split's second child after its first, inputs and leaf classes in range.
void check_forest(const DecisionForest& forest, std::size_t input_count, std::size_t class_count) {
    const auto fail = [](std::size_t tree, const std::string& what) {
        throw std::invalid_argument("classifier: tree " + std::to_string(tree) + ": " + what);
    };
    for (std::size_t t = 0; t < forest.tree_count(); ++t) {
        const std::size_t begin = forest.tree_begin(t), end = forest.tree_end(t);
        if (begin >= end || end > forest.nodes.size()) fail(t, "no nodes");
        // A preorder tree: each split opens one more slot than it fills.
        std::size_t open = 1;
        for (std::size_t at = begin; at < end; ++at) {
            if (open == 0) fail(t, "nodes after its last leaf");
            const DecisionForest::Node& node = forest.nodes[at];
            if (node.input >= 0) {
                if (static_cast<std::size_t>(node.input) >= input_count)
                    fail(t, "a split on no input");
                if (node.second <= static_cast<std::int32_t>(at + 1) ||
                    static_cast<std::size_t>(node.second) >= end) {
                    fail(t, "a split without two children");
                }
                if (!std::isfinite(node.value)) fail(t, "a threshold that is not finite");
                ++open;
            } else {
                if (node.input != -1 || !(node.value >= 0.0) ||
                    !(node.value < static_cast<double>(class_count)) ||
                    node.value != std::floor(node.value)) {
                    fail(t, "a leaf that is not one of the " + std::to_string(class_count) +
                                " classes");
                }
                --open;
            }
        }
        if (open != 0) fail(t, "a split without two children");
    }
}

}  // namespace

Classifier::Classifier() = default;

Classifier Classifier::train(const Eigen::MatrixXd& inputs, const std::vector<SetId>& labels,
                             const ForestOptions& options, unsigned threads) {
    if (static_cast<std::size_t>(inputs.rows()) != labels.size() || labels.empty()) {
        throw std::invalid_argument("classifier: one label per training point is needed");
    }
    if (options.trees < 1) throw std::invalid_argument("classifier: at least one tree is needed");
    if (options.sub_forests < 1) {
        throw std::invalid_argument("classifier: at least one sub-forest is needed");
    }
    Classifier classifier;
    classifier.input_count_ = static_cast<std::size_t>(inputs.cols());
    classifier.classes_ = labels;
    std::sort(classifier.classes_.begin(), classifier.classes_.end());
    classifier.classes_.erase(std::unique(classifier.classes_.begin(), classifier.classes_.end()),
                              classifier.classes_.end());
    if (classifier.classes_.size() == 1) return classifier;

    std::vector<std::int32_t> positions(labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i) {
        positions[i] = static_cast<std::int32_t>(
            std::lower_bound(classifier.classes_.begin(), classifier.classes_.end(), labels[i]) -
            classifier.classes_.begin());
    }
    classifier.forest_ = std::make_shared<const DecisionForest>(
        grow_classifier_forest(inputs, positions, classifier.classes_.size(),
                               growth_for(options, inputs.cols(), threads)));
    return classifier;
}

std::vector<int> Classifier::votes(const double* inputs, std::size_t count) const {
    if (count != input_count_) {
        throw std::invalid_argument("classifier: " + std::to_string(count) +
                                    " inputs for a forest over " + std::to_string(input_count_));
    }
    std::vector<int> counts(classes_.size(), 0);
    for (std::size_t t = 0; t < forest_->tree_count(); ++t) {
        ++counts[static_cast<std::size_t>(forest_->leaf(t, inputs).value)];
    }
    return counts;
}

SetId Classifier::predict(const double* inputs, std::size_t count) const {
    if (classes_.empty()) throw std::logic_error("classifier: not trained");
    if (!forest_) return classes_.front();
    const std::vector<int> counts = votes(inputs, count);
    // max_element keeps the first of equal counts: the smallest set id.
    const auto best = std::max_element(counts.begin(), counts.end());
    return classes_[static_cast<std::size_t>(best - counts.begin())];
}

std::vector<SetId> Classifier::predict(const Eigen::MatrixXd& inputs) const {
    std::vector<SetId> out(static_cast<std::size_t>(inputs.rows()));
    std::vector<double> row;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        copy_row(inputs, i, row);
        out[i] = predict(row.data(), row.size());
    }
    return out;
}

std::vector<double> Classifier::vote_margins(const Eigen::MatrixXd& inputs) const {
    if (classes_.empty()) throw std::logic_error("classifier: not trained");
    std::vector<double> margins(static_cast<std::size_t>(inputs.rows()), 1.0);
    if (!forest_) return margins;
    std::vector<double> row;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        copy_row(inputs, i, row);
        std::vector<int> counts = votes(row.data(), row.size());
        std::partial_sort(counts.begin(), counts.begin() + 2, counts.end(), std::greater<>());
        const int total = std::accumulate(counts.begin(), counts.end(), 0);
        margins[static_cast<std::size_t>(i)] =
            total > 0 ? static_cast<double>(counts[0] - counts[1]) / total : 0.0;
    }
    return margins;
}

int Classifier::trees() const {
    return forest_ ? static_cast<int>(forest_->tree_count()) : 0;
}

const DecisionForest& Classifier::forest() const {
    return forest_ ? *forest_ : no_trees();
}

Classifier Classifier::restore(std::vector<SetId> classes, DecisionForest forest,
                               std::size_t input_count) {
    Classifier classifier;
    classifier.classes_ = std::move(classes);
    classifier.input_count_ = input_count;
    if (classifier.classes_.empty()) throw std::invalid_argument("classifier: no classes");
    if (!std::is_sorted(classifier.classes_.begin(), classifier.classes_.end())) {
        throw std::invalid_argument("classifier: classes must be sorted");
    }
    if (classifier.classes_.size() == 1) {
        if (forest.tree_count() > 0)
            throw std::invalid_argument("classifier: a forest for one class");
        return classifier;
    }
    if (forest.tree_count() == 0) {
        throw std::invalid_argument("classifier: no forest for several classes");
    }
    if (input_count == 0) throw std::invalid_argument("classifier: a forest over no inputs");
    check_forest(forest, input_count, classifier.classes_.size());
    classifier.forest_ = std::make_shared<const DecisionForest>(std::move(forest));
    return classifier;
}

Classifier Classifier::restore_opencv(std::vector<SetId> classes,
                                      const std::vector<std::string>& forests,
                                      std::size_t input_count) {
    DecisionForest forest;
    if (classes.size() > 1 && input_count > 0) {
        for (std::size_t f = 0; f < forests.size(); ++f) {
            try {
                read_opencv_forest(forests[f], classes.size(), input_count, forest);
            } catch (const std::invalid_argument& error) {
                if (forests.size() == 1) throw;
                throw std::invalid_argument("sub-forest " + std::to_string(f) + ": " +
                                            error.what());
            }
        }
    } else if (classes.size() == 1 && !forests.empty()) {
        throw std::invalid_argument("classifier: a forest for one class");
    }
    return restore(std::move(classes), std::move(forest), input_count);
}

RegressionForest RegressionForest::train(const Eigen::MatrixXd& inputs,
                                         const Eigen::VectorXd& values,
                                         const ForestOptions& options) {
    if (inputs.rows() != values.size() || values.size() == 0 || inputs.cols() == 0) {
        throw std::invalid_argument("regression forest: one value per training point is needed");
    }
    if (options.trees < 1) {
        throw std::invalid_argument("regression forest: at least one tree is needed");
    }
    ForestGrowth growth = growth_for(options, inputs.cols(), 1);
    growth.parts = 1;
    RegressionForest forest;
    forest.forest_ =
        std::make_shared<const DecisionForest>(grow_regression_forest(inputs, values, growth));
    return forest;
}

Eigen::VectorXd RegressionForest::predict(const Eigen::MatrixXd& inputs) const {
    if (!forest_) throw std::logic_error("regression forest: not trained");
    Eigen::VectorXd out(inputs.rows());
    std::vector<double> row;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        copy_row(inputs, i, row);
        double sum = 0.0;
        for (std::size_t t = 0; t < forest_->tree_count(); ++t) {
            sum += forest_->leaf(t, row.data()).value;
        }
        out[i] = sum / static_cast<double>(forest_->tree_count());
    }
    return out;
}

std::size_t RegressionForest::leaves() const {
    if (!forest_) return 0;
    return static_cast<std::size_t>(
        std::count_if(forest_->nodes.begin(), forest_->nodes.end(),
                      [](const DecisionForest::Node& node) { return node.input < 0; }));
}

int RegressionForest::trees() const {
    return forest_ ? static_cast<int>(forest_->tree_count()) : 0;
}

}  // namespace cocotte
