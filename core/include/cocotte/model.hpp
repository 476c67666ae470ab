// A learned model: per output group, the skills (sets with explicit forms) and the classifier.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <cocotte/classifier.hpp>
#include <cocotte/complexity.hpp>
#include <cocotte/ids.hpp>
#include <cocotte/learn_options.hpp>
#include <cocotte/neighbour_rule.hpp>

namespace cocotte {

struct Skill {
    SetId id = 0;
    std::vector<PointIndex> points;      // training points of the set
    std::vector<DimensionModel> models;  // one per output of the group
};

struct GroupModel {
    std::vector<std::size_t> outputs;  // indices into Model::output_names
    std::vector<Skill> skills;         // ordered by id
    Classifier classifier;
    // When learned with `--neighbours`: overrides the classifier where its vote is close.
    std::optional<NeighbourRule> neighbour_rule;

    const Skill& skill(SetId id) const;  // throws std::out_of_range
    // The skill of every row of `inputs`: the classifier's, or the neighbour rule's.
    std::vector<SetId> choose_skills(const Eigen::MatrixXd& inputs) const;
    int total_complexity(std::size_t dimension) const;
};

struct Prediction {
    Eigen::MatrixXd outputs;                 // points x outputs
    std::vector<std::vector<SetId>> skills;  // per group, per point
};

struct Model {
    std::vector<std::string> input_names;
    std::vector<std::string> output_names;
    std::vector<GroupModel> groups;
    std::size_t training_points = 0;
    std::string options;                      // how it was learned, for the record
    std::optional<LearnRecord> learned_with;  // the options and source, when they were recorded

    Prediction predict(const Eigen::MatrixXd& inputs) const;
};

}  // namespace cocotte
