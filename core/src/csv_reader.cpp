// CSV files of numbers: a header of unique names, then rows of finite numbers, comma separated.
#include <cocotte/io.hpp>

#include <algorithm>
#include <string_view>
#include <unordered_map>

#include "text_scan.hpp"

namespace cocotte {

using text_scan::column_field;
using text_scan::describe_not_a_number;
using text_scan::is_blank;
using text_scan::Line;
using text_scan::LineCursor;
using text_scan::parse_finite_number;
using text_scan::reject_binary;
using text_scan::split_fields;
using text_scan::without_byte_order_mark;

namespace {

// Fields are split at every comma: a quoted one ("x", "1,5") would be read with its quotes or
// cut in two, and then be reported as a missing column or a wrong field count.
void refuse_quotes(std::string_view field, std::string field_name, const Line& line,
                   const std::string& file) {
    if (field.empty() || field.front() != '"') return;
    throw InputError(file, line.number, std::move(field_name),
                     "quoted fields are not read, found " + text_scan::in_quotes(field) +
                         ": write names and numbers without quotes (and numbers with a '.')");
}

std::vector<std::string> parse_header(const Line& line, const std::string& file) {
    std::vector<std::string> header;
    std::unordered_map<std::string_view, std::size_t> position;  // 1-based, for messages
    for (const std::string_view name : split_fields(line.text)) {
        const std::size_t column = header.size() + 1;
        if (name.empty()) {
            throw InputError(file, line.number, "column " + std::to_string(column),
                             "empty column name in the header");
        }
        refuse_quotes(name, "column " + std::to_string(column), line, file);
        const auto [first, inserted] = position.emplace(name, column);
        if (!inserted) {
            throw InputError(file, line.number, column_field(name),
                             "appears twice in the header (columns " +
                                 std::to_string(first->second) + " and " + std::to_string(column) +
                                 ")");
        }
        header.emplace_back(name);
    }
    return header;
}

std::vector<double> parse_row(const Line& line, const std::vector<std::string>& header,
                              const std::string& file) {
    const std::vector<std::string_view> fields = split_fields(line.text);
    for (std::size_t column = 0; column < fields.size(); ++column) {
        refuse_quotes(fields[column],
                      column < header.size() ? column_field(header[column])
                                             : "column " + std::to_string(column + 1),
                      line, file);
    }
    if (fields.size() != header.size()) {
        throw InputError(file, line.number, "",
                         "expected " + std::to_string(header.size()) +
                             " fields as in the header, found " + std::to_string(fields.size()));
    }
    std::vector<double> row;
    row.reserve(fields.size());
    for (std::size_t column = 0; column < fields.size(); ++column) {
        const std::optional<double> value = parse_finite_number(fields[column]);
        if (!value) {
            throw InputError(
                file, line.number, column_field(header[column]),
                "expected a finite number, found " + describe_not_a_number(fields[column]));
        }
        row.push_back(*value);
    }
    return row;
}

// Reads data rows until the end or `max_rows`; blank lines are only allowed at the end.
void parse_rows(LineCursor& lines, std::optional<std::size_t> max_rows, CsvTable& table) {
    std::optional<std::size_t> blank_line;
    while (!lines.done() && !(max_rows && table.rows.size() == *max_rows)) {
        const Line line = lines.next();
        if (is_blank(line.text)) {
            if (!blank_line) blank_line = line.number;
            continue;
        }
        if (blank_line) {
            throw InputError(table.file, *blank_line, "",
                             "blank line in the middle of the data (data follows on line " +
                                 std::to_string(line.number) +
                                 "); blank lines are only allowed at the end of the file");
        }
        table.rows.push_back(parse_row(line, table.header, table.file));
        table.row_lines.push_back(line.number);
    }
}

}  // namespace

std::optional<std::size_t> CsvTable::find_column(const std::string& name) const {
    const auto found = std::find(header.begin(), header.end(), name);
    if (found == header.end()) return std::nullopt;
    return static_cast<std::size_t>(found - header.begin());
}

std::size_t CsvTable::column(const std::string& name) const {
    const std::optional<std::size_t> index = find_column(name);
    if (!index) throw InputError(file, 1, column_field(name), "missing from the header");
    return *index;
}

CsvTable parse_csv(const std::string& text, const std::string& file_name,
                   std::optional<std::size_t> max_rows) {
    if (max_rows && *max_rows == 0) {
        throw InputError(file_name, 0, "", "max_rows is 0: at least one data row must be read");
    }
    reject_binary(text, file_name);
    const std::string_view body = without_byte_order_mark(text);
    if (is_blank(body)) {
        throw InputError(file_name, 0, "",
                         "the file is empty: expected a header row of column names");
    }
    CsvTable table;
    table.file = file_name;
    LineCursor lines(body);
    const Line header = lines.next();
    if (is_blank(header.text)) {
        throw InputError(file_name, header.number, "",
                         "blank line before the header; blank lines are only allowed at the end "
                         "of the file");
    }
    table.header = parse_header(header, file_name);
    parse_rows(lines, max_rows, table);
    if (table.rows.empty()) {
        throw InputError(file_name, 0, "", "no data rows: the file has only a header");
    }
    if (max_rows && table.rows.size() < *max_rows) {
        throw InputError(file_name, 0, "",
                         "asked for the first " + std::to_string(*max_rows) +
                             " data rows, but the file has only " +
                             std::to_string(table.rows.size()));
    }
    return table;
}

CsvTable read_csv(const std::filesystem::path& path, std::optional<std::size_t> max_rows) {
    return parse_csv(read_text_file(path), path.string(), max_rows);
}

}  // namespace cocotte
