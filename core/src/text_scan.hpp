// Scanning the text of the structure and CSV files: lines, words, fields, numbers, and the
// quoting of what was found in messages. Private to core/src.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cocotte::text_scan {

// ---- Messages ----

// `text` in single quotes, cut short so that a field of binary junk cannot flood a terminal.
std::string in_quotes(std::string_view text);
std::string column_field(std::string_view name);    // "column 'name'"
std::string name_field(std::string_view name);      // "name 'name'"
std::string describe_found(std::string_view text);  // "an empty field" or the quoted text

// ---- Lines, words and fields ----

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

bool is_space(char c);
bool is_blank(std::string_view text);
std::string_view trim(std::string_view text);
std::string_view without_byte_order_mark(std::string_view text);
std::vector<std::string_view> split_words(std::string_view text);   // on white space
std::vector<std::string_view> split_fields(std::string_view text);  // on commas, trimmed

// Throws InputError naming the line of the first control byte that no text file holds.
void reject_binary(std::string_view text, const std::string& file);

// The whole of `text` as a finite double; a leading '+' is allowed.
std::optional<double> parse_finite_number(std::string_view text);
// What parse_finite_number refused, for a message: the quoted text, and when it is a number
// too large or too small for a double (1e400, 1e-400), that it is.
std::string describe_not_a_number(std::string_view text);

}  // namespace cocotte::text_scan
