// The structure file: `name [precision]` declarations, a blank line, one line per output group.
#include <cocotte/io.hpp>

#include <algorithm>
#include <cctype>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "text_scan.hpp"

namespace cocotte {

using text_scan::in_quotes;
using text_scan::is_blank;
using text_scan::Line;
using text_scan::LineCursor;
using text_scan::name_field;
using text_scan::parse_finite_number;
using text_scan::reject_binary;
using text_scan::split_words;
using text_scan::without_byte_order_mark;

namespace {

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
    const std::string* column = std::get_if<std::string>(&declaration.precision);
    if (column && *column == declaration.name) {
        // Every value would be its own precision: any model within 100 % explains it.
        throw InputError(file, line.number, name_field(declaration.name),
                         "is its own precision column: name the column of its precisions, or "
                         "give a number");
    }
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

}  // namespace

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
    return parse_structure(read_text_file(path), path.string());
}

}  // namespace cocotte
