// A Dataset from a structure and a CSV table: inputs, outputs and every output's precision.
#include <cocotte/io.hpp>

#include <algorithm>
#include <cmath>

#include "text_scan.hpp"

namespace cocotte {

using text_scan::column_field;
using text_scan::in_quotes;

namespace {

std::size_t row_line(const CsvTable& table, std::size_t row) {
    return row < table.row_lines.size() ? table.row_lines[row] : 0;
}

// A hand-built table could be ragged; reading it would then run past a row's end.
void require_rectangular(const CsvTable& table) {
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
        if (table.rows[row].size() != table.header.size()) {
            throw std::invalid_argument("CSV table " + table.file + ": row " + std::to_string(row) +
                                        " has " + std::to_string(table.rows[row].size()) +
                                        " values for " + std::to_string(table.header.size()) +
                                        " columns");
        }
    }
}

// Inputs and outputs within kLargestDataMagnitude, checked against the CSV line; the parser
// accepts any finite number, and predict reads inputs beyond it.
void require_magnitudes(const CsvTable& table, const std::vector<std::size_t>& columns) {
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
        for (const std::size_t column : columns) {
            const double value = table.rows[row][column];
            if (std::abs(value) > kLargestDataMagnitude) {
                throw InputError(
                    table.file, row_line(table, row), column_field(table.header.at(column)),
                    format_double(value) + " is beyond +-" + format_double(kLargestDataMagnitude) +
                        ", the largest value learning takes (distances between "
                        "points are single-precision floats); rescale the column");
            }
        }
    }
}

Eigen::MatrixXd gather_columns(const CsvTable& table, const std::vector<std::size_t>& columns) {
    Eigen::MatrixXd values(static_cast<Eigen::Index>(table.rows.size()),
                           static_cast<Eigen::Index>(columns.size()));
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
        for (std::size_t j = 0; j < columns.size(); ++j) {
            values(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(j)) =
                table.rows[row][columns[j]];
        }
    }
    return values;
}

const Structure::Declaration& declaration_of(const Structure& structure, const std::string& name) {
    const auto found =
        std::find_if(structure.declarations.begin(), structure.declarations.end(),
                     [&](const Structure::Declaration& d) { return d.name == name; });
    if (found == structure.declarations.end()) {
        throw std::invalid_argument("structure " + structure.file + ": '" + name +
                                    "' is in a group but not declared");
    }
    return *found;
}

std::string structure_place(const Structure& structure, const Structure::Declaration& declaration) {
    return "the structure file " + structure.file + " (line " + std::to_string(declaration.line) +
           ")";
}

std::vector<std::size_t> declared_columns(const Structure& structure, const CsvTable& table,
                                          const std::vector<std::string>& names) {
    std::vector<std::size_t> columns;
    for (const std::string& name : names) {
        const std::optional<std::size_t> column = table.find_column(name);
        if (!column) {
            throw InputError(table.file, 1, column_field(name),
                             "missing from the header, but declared in " +
                                 structure_place(structure, declaration_of(structure, name)));
        }
        columns.push_back(*column);
    }
    return columns;
}

std::vector<OutputGroup> group_indices(const std::vector<std::vector<std::string>>& groups) {
    std::vector<OutputGroup> indexed;
    std::size_t next_output = 0;  // outputs are numbered in group order
    for (const std::vector<std::string>& group : groups) {
        OutputGroup& outputs = indexed.emplace_back();
        for (std::size_t k = 0; k < group.size(); ++k) outputs.outputs.push_back(next_output++);
    }
    return indexed;
}

// The precision column of one output, each value checked (> 0) against its CSV line.
Eigen::VectorXd precision_column(const Structure& structure, const CsvTable& table,
                                 const std::string& output) {
    const Structure::Declaration& declaration = declaration_of(structure, output);
    const auto rows = static_cast<Eigen::Index>(table.rows.size());
    if (const double* constant = std::get_if<double>(&declaration.precision)) {
        return Eigen::VectorXd::Constant(rows, *constant);
    }
    const std::string* column_name = std::get_if<std::string>(&declaration.precision);
    if (!column_name) {
        throw std::invalid_argument("structure " + structure.file + ": output '" + output +
                                    "' has no precision");
    }
    const std::optional<std::size_t> column = table.find_column(*column_name);
    if (!column) {
        throw InputError(table.file, 1, column_field(*column_name),
                         "missing from the header, but named as the precision of output " +
                             in_quotes(output) + " in " + structure_place(structure, declaration));
    }
    Eigen::VectorXd precisions(rows);
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
        const double value = table.rows[row][*column];
        if (!(value > 0.0) || !std::isfinite(value)) {
            throw InputError(table.file, row_line(table, row), column_field(*column_name),
                             "the precision of output " + in_quotes(output) +
                                 " must be a finite number > 0, found " + format_double(value));
        }
        precisions(static_cast<Eigen::Index>(row)) = value;
    }
    return precisions;
}

}  // namespace

Dataset make_dataset(const Structure& structure, const CsvTable& table) {
    require_rectangular(table);
    Dataset dataset;
    dataset.input_names = structure.input_names();
    dataset.output_names = structure.output_names();
    dataset.groups = group_indices(structure.groups);
    const std::vector<std::size_t> input_columns =
        declared_columns(structure, table, dataset.input_names);
    const std::vector<std::size_t> output_columns =
        declared_columns(structure, table, dataset.output_names);
    std::vector<std::size_t> learned_columns = input_columns;
    learned_columns.insert(learned_columns.end(), output_columns.begin(), output_columns.end());
    require_magnitudes(table, learned_columns);
    dataset.inputs = gather_columns(table, input_columns);
    dataset.outputs = gather_columns(table, output_columns);
    dataset.precisions.resize(dataset.outputs.rows(), dataset.outputs.cols());
    for (std::size_t j = 0; j < dataset.output_names.size(); ++j) {
        dataset.precisions.col(static_cast<Eigen::Index>(j)) =
            precision_column(structure, table, dataset.output_names[j]);
    }
    dataset.validate();
    return dataset;
}

Eigen::MatrixXd select_columns(const CsvTable& table, const std::vector<std::string>& names) {
    require_rectangular(table);
    std::vector<std::size_t> columns;
    for (const std::string& name : names) columns.push_back(table.column(name));
    return gather_columns(table, columns);
}

Dataset read_dataset(const std::filesystem::path& csv, const std::filesystem::path& structure,
                     std::optional<std::size_t> max_rows) {
    const Structure parsed_structure = read_structure(structure);
    return make_dataset(parsed_structure, read_csv(csv, max_rows));
}

}  // namespace cocotte
