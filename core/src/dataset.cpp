// Dataset checks (validate), point selection (head, subset) and the copy of a point's row.
#include <cocotte/dataset.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cocotte {
namespace {

[[noreturn]] void fail(const std::string& what) {
    throw std::invalid_argument("invalid dataset: " + what);
}

std::string to_text(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

std::string count_text(Eigen::Index count) {
    return std::to_string(count);
}

void require_equal(Eigen::Index actual, Eigen::Index expected, const std::string& what_actual,
                   const std::string& what_expected) {
    if (actual != expected) {
        fail(what_actual + " is " + count_text(actual) + " but " + what_expected + " is " +
             count_text(expected));
    }
}

// Checked first: the value checks below index the matrices by these shapes.
void check_shapes(const Dataset& dataset) {
    const Eigen::Index points = dataset.inputs.rows();
    require_equal(dataset.outputs.rows(), points, "the number of output rows",
                  "the number of input rows");
    require_equal(dataset.precisions.rows(), points, "the number of precision rows",
                  "the number of input rows");
    require_equal(static_cast<Eigen::Index>(dataset.input_names.size()), dataset.inputs.cols(),
                  "the number of input names", "the number of input columns");
    require_equal(static_cast<Eigen::Index>(dataset.output_names.size()), dataset.outputs.cols(),
                  "the number of output names", "the number of output columns");
    require_equal(dataset.precisions.cols(), dataset.outputs.cols(),
                  "the number of precision columns", "the number of output columns");
}

// Every group non-empty, every index an output, and no output learned by two groups.
void check_groups(const Dataset& dataset) {
    constexpr std::size_t kNoGroup = static_cast<std::size_t>(-1);
    std::vector<std::size_t> group_of(dataset.output_names.size(), kNoGroup);
    for (std::size_t group = 0; group < dataset.groups.size(); ++group) {
        const std::vector<std::size_t>& outputs = dataset.groups[group].outputs;
        if (outputs.empty()) fail("output group " + std::to_string(group) + " is empty");
        for (const std::size_t output : outputs) {
            if (output >= group_of.size()) {
                fail("output group " + std::to_string(group) + " refers to output " +
                     std::to_string(output) + ", but there are only " +
                     std::to_string(group_of.size()) + " outputs");
            }
            if (group_of[output] != kNoGroup) {
                fail("output '" + dataset.output_names[output] + "' is in output groups " +
                     std::to_string(group_of[output]) + " and " + std::to_string(group));
            }
            group_of[output] = group;
        }
    }
}

void check_finite(const Eigen::MatrixXd& values, const std::vector<std::string>& names,
                  const std::string& kind) {
    for (Eigen::Index point = 0; point < values.rows(); ++point) {
        for (Eigen::Index column = 0; column < values.cols(); ++column) {
            const double value = values(point, column);
            if (!std::isfinite(value)) {
                fail(kind + " '" + names[static_cast<std::size_t>(column)] + "' of point " +
                     count_text(point) + " is not finite (" + to_text(value) + ")");
            }
            if (std::abs(value) > kLargestDataMagnitude) {
                fail(kind + " '" + names[static_cast<std::size_t>(column)] + "' of point " +
                     count_text(point) + " is " + to_text(value) + ", beyond +-" +
                     to_text(kLargestDataMagnitude));
            }
        }
    }
}

void check_precisions(const Dataset& dataset) {
    const Eigen::MatrixXd& precisions = dataset.precisions;
    for (Eigen::Index point = 0; point < precisions.rows(); ++point) {
        for (Eigen::Index column = 0; column < precisions.cols(); ++column) {
            const double value = precisions(point, column);
            if (!(value > 0.0) || !std::isfinite(value)) {
                fail("the precision of output '" +
                     dataset.output_names[static_cast<std::size_t>(column)] + "' of point " +
                     count_text(point) + " must be a finite number > 0, found " + to_text(value));
            }
        }
    }
}

// A dataset with the same names and groups and no points yet.
Dataset same_columns(const Dataset& dataset) {
    Dataset copy;
    copy.input_names = dataset.input_names;
    copy.output_names = dataset.output_names;
    copy.groups = dataset.groups;
    return copy;
}

Eigen::MatrixXd select_rows(const Eigen::MatrixXd& values, const std::vector<PointIndex>& rows) {
    Eigen::MatrixXd selected(static_cast<Eigen::Index>(rows.size()), values.cols());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        selected.row(static_cast<Eigen::Index>(i)) = values.row(rows[i]);
    }
    return selected;
}

}  // namespace

void Dataset::validate() const {
    check_shapes(*this);
    check_groups(*this);
    check_finite(inputs, input_names, "input");
    check_finite(outputs, output_names, "output");
    check_precisions(*this);
}

void copy_row(const Eigen::MatrixXd& matrix, Eigen::Index row, std::vector<double>& values) {
    values.resize(static_cast<std::size_t>(matrix.cols()));
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) {
        values[static_cast<std::size_t>(c)] = matrix(row, c);
    }
}

std::vector<double> Dataset::input_row(PointIndex point) const {
    std::vector<double> row;
    input_row(point, row);
    return row;
}

void Dataset::input_row(PointIndex point, std::vector<double>& row) const {
    copy_row(inputs, static_cast<Eigen::Index>(point), row);
}

Dataset Dataset::head(std::size_t count) const {
    if (count > size()) {
        throw std::out_of_range("Dataset::head: asked for " + std::to_string(count) +
                                " points, but the dataset has only " + std::to_string(size()));
    }
    const auto rows = static_cast<Eigen::Index>(count);
    Dataset first = same_columns(*this);
    first.inputs = inputs.topRows(rows);
    first.outputs = outputs.topRows(rows);
    first.precisions = precisions.topRows(rows);
    return first;
}

Dataset Dataset::subset(const std::vector<PointIndex>& indices) const {
    for (const PointIndex index : indices) {
        if (index >= size()) {
            throw std::out_of_range("Dataset::subset: point " + std::to_string(index) +
                                    " is out of range (the dataset has " + std::to_string(size()) +
                                    " points)");
        }
    }
    Dataset selected = same_columns(*this);
    selected.inputs = select_rows(inputs, indices);
    selected.outputs = select_rows(outputs, indices);
    selected.precisions = select_rows(precisions, indices);
    return selected;
}

}  // namespace cocotte
