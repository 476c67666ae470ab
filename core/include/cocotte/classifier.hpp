// The domain classifier: seeded random forests from inputs to set id (OpenCV RTrees), trained
// as sub-forests that may run in parallel and vote together.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <cocotte/ids.hpp>

namespace cocotte {

struct ForestOptions {
    int trees = 100;
    int max_depth = 0;  // 0: twice the number of inputs
    int min_sample_count = 2;
    std::uint64_t seed = 1;
    // The classifier's trees are trained as this many sub-forests, each with its own seed drawn
    // from `seed`, on as many threads as train() may use: the split and the seeds depend on this
    // number and `trees` only, never on the threads. Fewer trees than this make one sub-forest
    // per tree. The regression forest is one forest.
    int sub_forests = 2;
};

class Classifier {
  public:
    Classifier();  // no classes yet
    // Trains on `inputs` rows labelled with `labels` (set ids). One distinct label needs no
    // forest. The sub-forests train on up to `threads` threads at once (0: as many as the
    // hardware has); the forests are the same for a given seed whatever `threads` is and on
    // whichever thread it runs.
    static Classifier train(const Eigen::MatrixXd& inputs, const std::vector<SetId>& labels,
                            const ForestOptions& options, unsigned threads);
    // The class with the most votes summed over the trees of every sub-forest; of classes with
    // as many votes, the first in classes().
    SetId predict(const double* inputs, std::size_t count) const;
    std::vector<SetId> predict(const Eigen::MatrixXd& inputs) const;

    // Per row of `inputs`: the share of the trees voting for the most voted class minus the
    // share voting for the runner-up, in [0, 1] (1 with a single class): how sure the forest is
    // there. Active exploration (`cocotte explore --strategy frontier`) asks where it is least.
    std::vector<double> vote_margins(const Eigen::MatrixXd& inputs) const;

    const std::vector<SetId>& classes() const { return classes_; }
    int trees() const;  // summed over the sub-forests
    // OpenCV's own serialisation of each sub-forest, in order (none for a single class).
    std::vector<std::string> serialized_forests() const;
    // Throws std::invalid_argument when a text is not a forest for these classes over this
    // many inputs, or a single class comes with forests, or several classes with none.
    static Classifier restore(std::vector<SetId> classes, const std::vector<std::string>& forests,
                              std::size_t input_count);
    // One forest, as a version 1 model file holds it (empty text for a single class).
    static Classifier restore(std::vector<SetId> classes, const std::string& forest,
                              std::size_t input_count);

  private:
    struct Forest;
    // Per class of classes(), the trees voting for it at `inputs`, over every sub-forest.
    std::vector<int> votes(const double* inputs, std::size_t count) const;
    std::vector<SetId> classes_;
    std::vector<std::shared_ptr<const Forest>> forests_;  // empty for a single class
};

// A random forest regressor of one output (OpenCV RTrees in regression mode) with the
// classifier's settings and seeding: the `forest-regression` baseline of `cocotte sweep`.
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
    struct Forest;
    std::shared_ptr<const Forest> forest_;
};

}  // namespace cocotte
