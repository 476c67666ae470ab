// Scoring predictions against a test file, the one place `cocotte evaluate` and `cocotte sweep`
// count errors: per output dimension the points predicted outside their precision (the
// learner's own rule, cocotte/explained.hpp), and the list of those points with why they miss.
#pragma once

#include <Eigen/Core>
#include <cocotte/dataset.hpp>
#include <cocotte/ids.hpp>
#include <cocotte/model.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cocotte::run {

struct DimensionScore {
    std::string name;
    int total_complexity = 0;
    std::size_t errors = 0;
    std::size_t points = 0;
    double error_rate() const { return points ? static_cast<double>(errors) / points : 0.0; }
};

struct GroupScore {
    std::vector<std::string> outputs;
    std::size_t models = 0;
    std::vector<DimensionScore> dimensions;
};

// The points of `data`'s output column `column` that `predicted` (one value per point) puts
// outside their precision.
std::size_t count_errors(const Eigen::VectorXd& predicted, const Dataset& data,
                         Eigen::Index column);

// The column of `data`'s outputs named `name`; throws InputError naming `structure_file` when
// the structure file does not declare it in an output group.
Eigen::Index output_column(const Dataset& data, const std::string& name,
                           const std::string& structure_file);

// Per output group of `model`: its models and, per output dimension, the total complexity and
// the errors on `data` (whose inputs, in the model's input order, are `inputs`).
std::vector<GroupScore> score_model(const Model& model, const Dataset& data,
                                    const Eigen::MatrixXd& inputs,
                                    const std::string& structure_file);

// A test value predicted outside its precision.
struct MissedValue {
    std::size_t point = 0;  // 0-based row of the test data
    std::string output;
    SetId skill = 0;  // the skill the classifier chose
    double prediction = 0.0;
    double value = 0.0;
    double precision = 0.0;
    // The first other skill of the group (by id) whose model on this output explains the value:
    // set, the classifier missed (the right skill exists); empty, no skill explains it (a miss of
    // the models).
    std::optional<SetId> explained_by;

    bool classifier_miss() const { return explained_by.has_value(); }
};

// Every value of `data` that `model` predicts outside its precision, by point then output.
std::vector<MissedValue> list_missed_values(const Model& model, const Dataset& data,
                                            const Eigen::MatrixXd& inputs,
                                            const std::string& structure_file);

}  // namespace cocotte::run
