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

// Row `row` of `matrix` into `values` (resized to the columns): the one row copy for the
// column-major points x columns matrices of core.
void copy_row(const Eigen::MatrixXd& matrix, Eigen::Index row, std::vector<double>& values);

// The largest |value| of an input or output. Point distances are summed over the columns and
// kept as single-precision floats (at most 3.4e38): within this bound every distance is finite
// up to 10^8 columns, and beyond it a distance could overflow to infinity, which the linkage
// queues cannot order.
inline constexpr double kLargestDataMagnitude = 1e30;

struct Dataset {
    std::vector<std::string> input_names;
    std::vector<std::string> output_names;
    std::vector<OutputGroup> groups;
    Eigen::MatrixXd inputs;      // points x inputs, every |value| <= kLargestDataMagnitude
    Eigen::MatrixXd outputs;     // points x outputs, every |value| <= kLargestDataMagnitude
    Eigen::MatrixXd precisions;  // points x outputs, every value > 0 and finite

    std::size_t size() const { return static_cast<std::size_t>(inputs.rows()); }
    std::size_t input_count() const { return input_names.size(); }
    // The inputs of one point, in input order (a copy: the matrix is column-major, so a row
    // is strided). The second form reuses `row`'s storage, for loops over many points.
    std::vector<double> input_row(PointIndex point) const;
    void input_row(PointIndex point, std::vector<double>& row) const;

    // Throws std::invalid_argument when shapes disagree or a value or precision is invalid.
    void validate() const;
    // The first `count` points (count <= size()).
    Dataset head(std::size_t count) const;
    // The points at the given indices, in that order.
    Dataset subset(const std::vector<PointIndex>& indices) const;
};

}  // namespace cocotte
