// Reading the authors' structure and CSV files into a Dataset, and writing files atomically.
#include <cocotte/io.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

#ifdef _WIN32
#include <process.h>
#else
#include <unistd.h>
#endif

namespace cocotte {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";
// Files are read in one buffer; beyond this size that buffer is not worth the risk.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{2} << 30;
// Bad fields are quoted in messages; a field of binary junk must not flood the terminal.
constexpr std::size_t kMaxQuotedChars = 40;

// ---- Messages ----

std::string format_message(const std::string& file, std::size_t line, const std::string& field,
                           const std::string& what) {
    std::string message = file;
    if (line > 0) message += ":" + std::to_string(line);
    message += ": ";
    if (!field.empty()) message += field + ": ";
    return message + what;
}

std::string in_quotes(std::string_view text) {
    if (text.size() <= kMaxQuotedChars) return "'" + std::string(text) + "'";
    return "'" + std::string(text.substr(0, kMaxQuotedChars)) + "...'";
}

std::string column_field(std::string_view name) {
    return "column " + in_quotes(name);
}
std::string name_field(std::string_view name) {
    return "name " + in_quotes(name);
}

std::string describe_found(std::string_view text) {
    return text.empty() ? "an empty field" : in_quotes(text);
}

// ---- Text scanning ----

struct Line {
    std::size_t number = 0;  // 1-based
    std::string_view text;   // without its "\n" or "\r\n"
};

// Walks a text line by line without copying it; a final line ending does not start a new line.
class LineCursor {
  public:
    explicit LineCursor(std::string_view text) : rest_(text) {}

    bool done() const { return rest_.empty(); }

    Line next() {
        const std::size_t end = rest_.find('\n');
        Line line{++number_, rest_.substr(0, end)};
        rest_ = end == std::string_view::npos ? std::string_view() : rest_.substr(end + 1);
        if (!line.text.empty() && line.text.back() == '\r') line.text.remove_suffix(1);
        return line;
    }

  private:
    std::string_view rest_;
    std::size_t number_ = 0;
};

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

bool is_blank(std::string_view text) {
    return std::all_of(text.begin(), text.end(), is_space);
}

std::string_view trim(std::string_view text) {
    while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
    while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
    return text;
}

std::string_view without_byte_order_mark(std::string_view text) {
    if (text.substr(0, kUtf8ByteOrderMark.size()) == kUtf8ByteOrderMark) {
        text.remove_prefix(kUtf8ByteOrderMark.size());
    }
    return text;
}

std::vector<std::string_view> split_words(std::string_view text) {
    std::vector<std::string_view> words;
    while (true) {
        text = trim(text);
        if (text.empty()) return words;
        const auto end = static_cast<std::size_t>(std::find_if(text.begin(), text.end(), is_space) -
                                                  text.begin());
        words.push_back(text.substr(0, end));
        text.remove_prefix(end);
    }
}

std::vector<std::string_view> split_fields(std::string_view text) {
    std::vector<std::string_view> fields;
    while (true) {
        const std::size_t comma = text.find(',');
        fields.push_back(trim(text.substr(0, comma)));
        if (comma == std::string_view::npos) return fields;
        text.remove_prefix(comma + 1);
    }
}

bool is_forbidden_control(char c) {
    const auto byte = static_cast<unsigned char>(c);
    return (byte < 0x20 && c != '\t' && c != '\r' && c != '\n') || byte == 0x7F;
}

std::string hex_byte(char c) {
    constexpr std::string_view kDigits = "0123456789ABCDEF";
    const auto byte = static_cast<unsigned char>(c);
    return std::string("0x") + kDigits[byte >> 4] + kDigits[byte & 0xF];
}

// Without this, a NUL or other control byte would end up inside a name or a number.
void reject_binary(std::string_view text, const std::string& file) {
    const auto bad = std::find_if(text.begin(), text.end(), is_forbidden_control);
    if (bad == text.end()) return;
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), bad, '\n'));
    throw InputError(file, line, "",
                     "binary data (control byte " + hex_byte(*bad) + "): this is not a text file");
}

// The whole of `text` as a finite double. std::from_chars refuses a leading '+', which any
// reader would call a number, so one is skipped (but not "+-1").
std::optional<double> parse_finite_number(std::string_view text) {
    if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

// ---- Files ----

std::string read_whole_file(const fs::path& path) {
    const std::string file = path.string();
    std::error_code error;
    const std::uintmax_t size = fs::file_size(path, error);
    if (error) throw InputError(file, 0, "", "cannot open file: " + error.message());
    if (size > kMaxFileBytes) {
        throw InputError(
            file, 0, "",
            "the file has " + std::to_string(size) + " bytes; files larger than 2 GiB are refused");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(file, 0, "", "cannot open file");
    std::string buffer(size, '\0');
    in.read(buffer.data(), static_cast<std::streamsize>(size));
    if (in.gcount() != static_cast<std::streamsize>(size)) {
        throw InputError(file, 0, "",
                         "cannot read the file: got " + std::to_string(in.gcount()) + " of " +
                             std::to_string(size) + " bytes");
    }
    return buffer;
}

bool write_whole_file(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) return false;
    out.close();
    return !out.fail();
}

long process_id() {
#ifdef _WIN32
    return static_cast<long>(_getpid());
#else
    return static_cast<long>(getpid());
#endif
}

// ---- Structure files ----

struct StructureSections {
    std::vector<Line> declarations;
    std::vector<Line> groups;
};

// Declarations run up to the first blank line after them; every later non-blank line is a group.
StructureSections split_sections(std::string_view text) {
    StructureSections sections;
    bool in_groups = false;
    for (LineCursor lines(text); !lines.done();) {
        const Line line = lines.next();
        if (is_blank(line.text)) {
            in_groups = !sections.declarations.empty();
        } else {
            (in_groups ? sections.groups : sections.declarations).push_back(line);
        }
    }
    return sections;
}

bool names_non_finite_value(std::string_view token) {
    std::string lower(token);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower == "nan" || lower == "inf" || lower == "infinity";
}

// A token that starts like a number must be one; "nan" and "inf" are refused rather than
// taken for column names, since nobody names a precision column that way.
std::variant<std::monostate, double, std::string> parse_precision(std::string_view token,
                                                                  const Line& line,
                                                                  std::string_view name,
                                                                  const std::string& file) {
    const char first = token.front();
    const bool looks_numeric = std::isdigit(static_cast<unsigned char>(first)) || first == '-' ||
                               first == '+' || first == '.';
    if (!looks_numeric && !names_non_finite_value(token)) return std::string(token);
    const std::optional<double> value = parse_finite_number(token);
    if (!value || *value <= 0.0) {
        throw InputError(
            file, line.number, name_field(name),
            "the precision must be a finite number > 0 or the name of a column, found " +
                in_quotes(token));
    }
    return *value;
}

Structure::Declaration parse_declaration(const Line& line, const std::string& file) {
    const std::vector<std::string_view> words = split_words(line.text);
    Structure::Declaration declaration;
    declaration.name = std::string(words.front());
    declaration.line = line.number;
    if (words.size() > 2) {
        throw InputError(
            file, line.number, name_field(declaration.name),
            "expected `name [precision]`, found " + std::to_string(words.size()) + " words");
    }
    if (words.size() == 2) declaration.precision = parse_precision(words[1], line, words[0], file);
    return declaration;
}

// Declaration line of every name, refusing a name declared twice.
std::unordered_map<std::string, std::size_t> index_declarations(const Structure& structure) {
    std::unordered_map<std::string, std::size_t> declared_line;
    for (const Structure::Declaration& declaration : structure.declarations) {
        const auto [first, inserted] = declared_line.emplace(declaration.name, declaration.line);
        if (!inserted) {
            throw InputError(structure.file, declaration.line, name_field(declaration.name),
                             "already declared on line " + std::to_string(first->second));
        }
    }
    return declared_line;
}

// One group line; `group_line` (output name -> its group's line) refuses an output seen twice.
std::vector<std::string> parse_group(
    const Line& line, const std::string& file,
    const std::unordered_map<std::string, std::size_t>& declared_line,
    std::unordered_map<std::string, std::size_t>& group_line) {
    std::vector<std::string> group;
    for (const std::string_view word : split_words(line.text)) {
        const std::string name(word);
        if (!declared_line.contains(name)) {
            throw InputError(file, line.number, name_field(name),
                             "is in an output group but is not declared before the blank line");
        }
        const auto [first, inserted] = group_line.emplace(name, line.number);
        if (!inserted) {
            throw InputError(file, line.number, name_field(name),
                             first->second == line.number
                                 ? "appears twice in this output group"
                                 : "is already in the output group on line " +
                                       std::to_string(first->second) +
                                       "; an output belongs to one group only");
        }
        group.push_back(name);
    }
    return group;
}

void require_output_precisions(const Structure& structure,
                               const std::unordered_map<std::string, std::size_t>& group_line) {
    for (const Structure::Declaration& declaration : structure.declarations) {
        const auto group = group_line.find(declaration.name);
        if (group == group_line.end()) continue;
        if (std::holds_alternative<std::monostate>(declaration.precision)) {
            throw InputError(structure.file, declaration.line, name_field(declaration.name),
                             "is an output (output group on line " + std::to_string(group->second) +
                                 ") but has no precision: write `" + declaration.name +
                                 " <number or precision column>`");
        }
    }
}

// ---- CSV files ----

std::vector<std::string> parse_header(const Line& line, const std::string& file) {
    std::vector<std::string> header;
    std::unordered_map<std::string_view, std::size_t> position;  // 1-based, for messages
    for (const std::string_view name : split_fields(line.text)) {
        const std::size_t column = header.size() + 1;
        if (name.empty()) {
            throw InputError(file, line.number, "column " + std::to_string(column),
                             "empty column name in the header");
        }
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
            throw InputError(file, line.number, column_field(header[column]),
                             "expected a finite number, found " + describe_found(fields[column]));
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

std::optional<std::size_t> find_column(const CsvTable& table, const std::string& name) {
    const auto found = std::find(table.header.begin(), table.header.end(), name);
    if (found == table.header.end()) return std::nullopt;
    return static_cast<std::size_t>(found - table.header.begin());
}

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

// ---- Structure + CSV -> Dataset ----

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
        const std::optional<std::size_t> column = find_column(table, name);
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
    const std::optional<std::size_t> column = find_column(table, *column_name);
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

std::string read_text_file(const std::filesystem::path& path) {
    return read_whole_file(path);
}

InputError::InputError(std::string file, std::size_t line, std::string field,
                       const std::string& what)
    : std::runtime_error(format_message(file, line, field, what)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

std::vector<std::string> Structure::input_names() const {
    std::unordered_set<std::string> outputs;
    for (const std::vector<std::string>& group : groups) outputs.insert(group.begin(), group.end());
    std::vector<std::string> inputs;
    for (const Declaration& declaration : declarations) {
        if (!outputs.contains(declaration.name)) inputs.push_back(declaration.name);
    }
    return inputs;
}

std::vector<std::string> Structure::output_names() const {
    std::vector<std::string> outputs;
    for (const std::vector<std::string>& group : groups) {
        outputs.insert(outputs.end(), group.begin(), group.end());
    }
    return outputs;
}

Structure parse_structure(const std::string& text, const std::string& file_name) {
    reject_binary(text, file_name);
    const std::string_view body = without_byte_order_mark(text);
    if (is_blank(body)) {
        throw InputError(file_name, 0, "",
                         "the file is empty: expected `name [precision]` lines, a blank line, "
                         "then one line per output group");
    }
    const StructureSections sections = split_sections(body);
    Structure structure;
    structure.file = file_name;
    for (const Line& line : sections.declarations) {
        structure.declarations.push_back(parse_declaration(line, file_name));
    }
    const auto declared_line = index_declarations(structure);
    if (sections.groups.empty()) {
        throw InputError(file_name, 0, "",
                         "no output group: after the declarations, expected a blank line and then "
                         "one line per output group");
    }
    std::unordered_map<std::string, std::size_t> group_line;
    for (const Line& line : sections.groups) {
        structure.groups.push_back(parse_group(line, file_name, declared_line, group_line));
    }
    require_output_precisions(structure, group_line);
    if (structure.input_names().empty()) {
        throw InputError(file_name, 0, "", "no input: every declared name is in an output group");
    }
    return structure;
}

Structure read_structure(const std::filesystem::path& path) {
    return parse_structure(read_whole_file(path), path.string());
}

std::size_t CsvTable::column(const std::string& name) const {
    const std::optional<std::size_t> index = find_column(*this, name);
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
    return parse_csv(read_whole_file(path), path.string(), max_rows);
}

Dataset make_dataset(const Structure& structure, const CsvTable& table) {
    require_rectangular(table);
    Dataset dataset;
    dataset.input_names = structure.input_names();
    dataset.output_names = structure.output_names();
    dataset.groups = group_indices(structure.groups);
    dataset.inputs = gather_columns(table, declared_columns(structure, table, dataset.input_names));
    dataset.outputs =
        gather_columns(table, declared_columns(structure, table, dataset.output_names));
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

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
    fs::path temporary = path;
    temporary += ".tmp-" + std::to_string(process_id());
    std::error_code ignored;
    if (!write_whole_file(temporary, text)) {
        fs::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + path.string() + ": writing the temporary file " +
                                 temporary.string() + " failed");
    }
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error) {
        fs::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + path.string() + ": " + error.message());
    }
}

std::string format_double(double value) {
    // The longest shortest form, "-2.2250738585072014e-308", has 24 characters.
    std::array<char, 32> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (error != std::errc()) throw std::logic_error("format_double: buffer too small");
    return std::string(buffer.data(), end);
}

std::string format_csv(const Dataset& dataset) {
    dataset.validate();
    std::vector<std::string> header = dataset.input_names;
    for (const std::string& output : dataset.output_names) {
        header.push_back(output);
        header.push_back(output + "_prec");
    }
    // A reader would refuse the duplicate header, so refuse to write it.
    std::unordered_set<std::string> seen;
    for (const std::string& name : header) {
        if (!seen.insert(name).second) {
            throw std::invalid_argument("format_csv: column '" + name +
                                        "' would appear twice in the header");
        }
    }
    std::string text;
    for (std::size_t c = 0; c < header.size(); ++c) text += (c == 0 ? "" : ", ") + header[c];
    text += "\n";
    for (Eigen::Index row = 0; row < dataset.inputs.rows(); ++row) {
        for (Eigen::Index c = 0; c < dataset.inputs.cols(); ++c) {
            text += (c == 0 ? "" : ", ") + format_double(dataset.inputs(row, c));
        }
        for (Eigen::Index c = 0; c < dataset.outputs.cols(); ++c) {
            text += ", " + format_double(dataset.outputs(row, c));
            text += ", " + format_double(dataset.precisions(row, c));
        }
        text += "\n";
    }
    return text;
}

std::string format_structure(const Dataset& dataset) {
    dataset.validate();
    std::string text;
    for (const std::string& input : dataset.input_names) text += input + "\n";
    for (const std::string& output : dataset.output_names) {
        text += output + " " + output + "_prec\n";
    }
    text += "\n";
    for (const OutputGroup& group : dataset.groups) {
        for (std::size_t k = 0; k < group.outputs.size(); ++k) {
            text += (k == 0 ? "" : " ") + dataset.output_names.at(group.outputs[k]);
        }
        text += "\n";
    }
    return text;
}

}  // namespace cocotte
