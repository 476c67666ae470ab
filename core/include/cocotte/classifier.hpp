// The domain classifier: a seeded random forest from inputs to set id (random_forest.hpp), its
// trees grown in parts that may run in parallel.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <cocotte/ids.hpp>
#include <cocotte/random_forest.hpp>

namespace cocotte {

struct ForestOptions {
    int trees = 100;
    int max_depth = 0;  // 0: twice the number of inputs
    int min_sample_count = 2;
    std::uint64_t seed = 1;
    // The classifier's trees are grown as this many ranges of trees, on as many threads as
    // train() may use. Each tree's randomness comes from `seed` and the tree's index only, so
    // the forest is the same for any count here and any number of threads. The regression
    // forest grows on one thread.
    int sub_forests = 2;
};

class Classifier {
  public:
    Classifier();  // no classes yet
    // Trains on `inputs` rows labelled with `labels` (set ids). One distinct label needs no
    // forest. The trees grow on up to `threads` threads at once (0: as many as the hardware
    // has); the forest is the same for a given seed whatever `threads` is.
    static Classifier train(const Eigen::MatrixXd& inputs, const std::vector<SetId>& labels,
                            const ForestOptions& options, unsigned threads);
    // The class with the most votes of the trees; of classes with as many votes, the first in
    // classes().
    SetId predict(const double* inputs, std::size_t count) const;
    std::vector<SetId> predict(const Eigen::MatrixXd& inputs) const;

    // Per row of `inputs`: the share of the trees voting for the most voted class minus the
    // share voting for the runner-up, in [0, 1] (1 with a single class): how sure the forest is
    // there. Active exploration (`cocotte explore --strategy frontier`) asks where it is least.
    std::vector<double> vote_margins(const Eigen::MatrixXd& inputs) const;

    const std::vector<SetId>& classes() const { return classes_; }
    int trees() const;
    // The trees (none for a single class); a leaf's value is a position in classes().
    const DecisionForest& forest() const;
    // Throws std::invalid_argument when the forest is not one over `input_count` inputs whose
    // leaves are positions in `classes`, or a single class comes with trees, or several with
    // none, or the classes are not sorted.
    static Classifier restore(std::vector<SetId> classes, DecisionForest forest,
                              std::size_t input_count);
    // The forests OpenCV's RTrees wrote as text (model files of versions 1 and 2), which then
    // predict as OpenCV predicted; none for a single class. Throws std::invalid_argument as
    // restore() does, or when a text is not such a forest.
    static Classifier restore_opencv(std::vector<SetId> classes,
                                     const std::vector<std::string>& forests,
                                     std::size_t input_count);

  private:
    // Per class of classes(), the trees voting for it at `inputs`.
    std::vector<int> votes(const double* inputs, std::size_t count) const;
    std::vector<SetId> classes_;
    std::shared_ptr<const DecisionForest> forest_;  // no trees for a single class
    std::size_t input_count_ = 0;
};

// A random forest regressor of one output with the classifier's settings and seeding, its trees
// split on squared error: the `forest-regression` baseline of `cocotte sweep`.
class RegressionForest {
  public:
    // Deterministic for a given seed, on whichever thread it runs.
    static RegressionForest train(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& values,
                                  const ForestOptions& options);
    Eigen::VectorXd predict(const Eigen::MatrixXd& inputs) const;
    // The leaves of every tree, summed: the forest's size as a number of constant pieces.
    std::size_t leaves() const;
    int trees() const;

  private:
    std::shared_ptr<const DecisionForest> forest_;
};

}  // namespace cocotte
