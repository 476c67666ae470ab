// Experiments: inputs, output groups and the precision of every output value.
#pragma once

#include <Eigen/Core>
#include <cocotte/ids.hpp>
#include <cstddef>
#include <string>
#include <vector>

namespace cocotte {

// One output group: output dimensions learned together (one partition, one model per set).
struct OutputGroup {
    std::vector<std::size_t> outputs;  // indices into Dataset::output_names
};

struct Dataset {
    std::vector<std::string> input_names;
    std::vector<std::string> output_names;
    std::vector<OutputGroup> groups;
    Eigen::MatrixXd inputs;      // points x inputs
    Eigen::MatrixXd outputs;     // points x outputs
    Eigen::MatrixXd precisions;  // points x outputs, every value > 0 and finite

    std::size_t size() const { return static_cast<std::size_t>(inputs.rows()); }
    std::size_t input_count() const { return input_names.size(); }

    // Throws std::invalid_argument when shapes disagree or a value or precision is invalid.
    void validate() const;
    // The first `count` points (count <= size()).
    Dataset head(std::size_t count) const;
    // The points at the given indices, in that order.
    Dataset subset(const std::vector<PointIndex>& indices) const;
};

}  // namespace cocotte
