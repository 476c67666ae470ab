// Reading the authors' structure + CSV format and writing CSV, and core's file access
// (structure_reader, csv_reader, dataset_reader, dataset_writer and files.cpp).
#pragma once

#include <cocotte/dataset.hpp>
#include <cocotte/errors.hpp>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace cocotte {

// A structure file: `name [precision]` lines, a blank line, then one line per output group.
struct Structure {
    struct Declaration {
        std::string name;
        // A constant precision, the name of a precision column, or none.
        std::variant<std::monostate, double, std::string> precision;
        std::size_t line = 0;
    };
    std::vector<Declaration> declarations;
    std::vector<std::vector<std::string>> groups;
    std::string file;  // for messages

    std::vector<std::string> input_names() const;   // declared names in no group, in order
    std::vector<std::string> output_names() const;  // outputs in group order
};

Structure parse_structure(const std::string& text, const std::string& file_name);
Structure read_structure(const std::filesystem::path& path);

// A CSV table of numbers: header names and rows, each row with its 1-based line number.
struct CsvTable {
    std::string file;
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    std::vector<std::size_t> row_lines;

    // Index of the column named `name`; throws InputError (naming `context_line`) if absent.
    std::size_t column(const std::string& name) const;
    std::optional<std::size_t> find_column(const std::string& name) const;  // none if absent
};

// Reads at most `max_rows` data rows when given (and refuses a file with fewer).
CsvTable parse_csv(const std::string& text, const std::string& file_name,
                   std::optional<std::size_t> max_rows = std::nullopt);
CsvTable read_csv(const std::filesystem::path& path,
                  std::optional<std::size_t> max_rows = std::nullopt);

// Builds a dataset from a structure and a table: inputs in declaration order, outputs in
// group order; every output's precision from its column or constant.
Dataset make_dataset(const Structure& structure, const CsvTable& table);

// Reads the named input columns only (for prediction files without outputs).
Eigen::MatrixXd select_columns(const CsvTable& table, const std::vector<std::string>& names);

Dataset read_dataset(const std::filesystem::path& csv, const std::filesystem::path& structure,
                     std::optional<std::size_t> max_rows = std::nullopt);

// The whole file; throws InputError naming it when it cannot be read or exceeds 2 GiB.
std::string read_text_file(const std::filesystem::path& path);

// Writes `text` to `path` through a temporary file and a rename, so a failed write never
// leaves a partial file or destroys the previous one. A symlink's target is the file replaced;
// a device or pipe (/dev/null, /dev/stdout) is written in place; a directory is refused.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// Formats a double so that reading it back gives the same value.
std::string format_double(double value);

// The dataset as CSV: inputs, then each output followed by its precision column
// `<output>_prec`, comma + space separated, values by format_double. Throws
// std::invalid_argument when a precision column name collides with another column.
std::string format_csv(const Dataset& dataset);

// The structure file that reads `format_csv`'s text back: `name` per input, `name name_prec`
// per output, a blank line, one line per group. Outputs come back in group order, so a dataset
// whose groups list its outputs in index order (as make_dataset builds them) round-trips exactly.
std::string format_structure(const Dataset& dataset);

}  // namespace cocotte
