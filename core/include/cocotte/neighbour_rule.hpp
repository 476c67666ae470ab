// The neighbour rule (README, "Neighbour rule"): where the forest is unsure which skill a query
// belongs to, the skill whose model explains most of the query's nearest training points.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <cocotte/classifier.hpp>
#include <cocotte/ids.hpp>
#include <cocotte/nearest_points.hpp>

namespace cocotte {

struct Dataset;
struct OutputGroup;
struct Skill;

// The largest neighbour count `--neighbours` accepts: a rule over more points than this is a
// vote of the whole training set, not of the query's neighbourhood.
inline constexpr std::size_t kMaxNeighbours = 1000;

class NeighbourRule {
  public:
    // The rule over the points the skills hold (the classifier's training points): their inputs
    // and, per point, the skills whose models explain every output of `group` there within the
    // data's precision. `neighbours` >= 1; the rule overrides the forest only where its vote
    // margin (Classifier::vote_margins) is at most `margin`, in [0, 1].
    static NeighbourRule build(const Dataset& data, const OutputGroup& group,
                               const std::vector<Skill>& skills, std::size_t neighbours,
                               double margin);

    // A rule as a model file holds it. Throws std::invalid_argument when the counts disagree
    // (rows against explained_by, a row's width against `input_count`), a value is not finite,
    // `neighbours` is 0 or above the rows, `margin` is outside [0, 1], or an id in explained_by
    // is not one of `skills` or a row's ids are not increasing.
    static NeighbourRule restore(std::size_t neighbours, double margin, Eigen::MatrixXd inputs,
                                 std::vector<std::vector<SetId>> explained_by,
                                 const std::vector<SetId>& skills, std::size_t input_count);

    // The forest's choice, or where its margin is at most margin(): the skill that explains
    // the most of the query's neighbours() nearest training points, the forest's choice when
    // it explains as many as any other (of other skills with as many, the smallest id).
    // Distances are Euclidean over the raw inputs, as the learner's own distance takes them
    // (scaled by their ranges, the arm's and pusher-table's held-out errors were higher:
    // QUALITY.md); of points at the same distance the first in training order is nearer. The
    // neighbours come from a k-d tree over the training points (NearestPoints).
    SetId choose(const double* inputs, SetId forest_choice, double vote_margin) const;
    // The same choice with the neighbours found by measuring every training point: the
    // reference the tree's answers are tested against.
    SetId choose_by_scan(const double* inputs, SetId forest_choice, double vote_margin) const;
    // Every row of `inputs`: the classifier's choice, overridden by the rule where it applies.
    std::vector<SetId> predict(const Classifier& classifier, const Eigen::MatrixXd& inputs) const;

    std::size_t neighbours() const { return neighbours_; }
    double margin() const { return margin_; }
    const Eigen::MatrixXd& inputs() const { return inputs_; }  // points x inputs
    const std::vector<std::vector<SetId>>& explained_by() const { return explained_by_; }

  private:
    NeighbourRule(std::size_t neighbours, double margin, Eigen::MatrixXd inputs,
                  std::vector<std::vector<SetId>> explained_by);
    // The rule's answer once the query's nearest training points are known.
    SetId vote(const std::vector<std::size_t>& nearest, SetId forest_choice,
               double vote_margin) const;

    std::size_t neighbours_ = 1;
    double margin_ = 1.0;
    Eigen::MatrixXd inputs_;
    std::vector<std::vector<SetId>> explained_by_;  // per point of inputs_, increasing ids
    NearestPoints tree_;                            // over inputs_
};

}  // namespace cocotte
