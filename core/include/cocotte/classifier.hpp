// The domain classifier: a seeded random forest from inputs to set id (OpenCV RTrees).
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
};

class Classifier {
  public:
    Classifier();  // no classes yet
    // Trains on `inputs` rows labelled with `labels` (set ids). One distinct label needs no
    // forest. Deterministic for a given seed, on whichever thread it runs.
    static Classifier train(const Eigen::MatrixXd& inputs, const std::vector<SetId>& labels,
                            const ForestOptions& options);
    SetId predict(const double* inputs, std::size_t count) const;
    std::vector<SetId> predict(const Eigen::MatrixXd& inputs) const;

    // Per row of `inputs`: the share of the trees voting for the most voted class minus the
    // share voting for the runner-up, in [0, 1] (1 with a single class): how sure the forest is
    // there. Active exploration (`cocotte explore --strategy frontier`) asks where it is least.
    std::vector<double> vote_margins(const Eigen::MatrixXd& inputs) const;

    const std::vector<SetId>& classes() const { return classes_; }
    int trees() const;
    // OpenCV's own serialisation of the forest (empty for a single class).
    std::string serialized_forest() const;
    // Throws std::invalid_argument when the text is not a forest for these classes over this
    // many inputs.
    static Classifier restore(std::vector<SetId> classes, const std::string& forest,
                              std::size_t input_count);

  private:
    struct Forest;
    std::vector<SetId> classes_;
    std::shared_ptr<const Forest> forest_;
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
