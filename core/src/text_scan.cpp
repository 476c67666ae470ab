// Scanning the text of the structure and CSV files, and quoting what was found in messages.
#include "text_scan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include <cocotte/errors.hpp>

namespace cocotte::text_scan {
namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";
// Bad fields are quoted in messages; a field of binary junk must not flood the terminal.
constexpr std::size_t kMaxQuotedChars = 40;

bool is_forbidden_control(char c) {
    const auto byte = static_cast<unsigned char>(c);
    return (byte < 0x20 && c != '\t' && c != '\r' && c != '\n') || byte == 0x7F;
}

std::string hex_byte(char c) {
    constexpr std::string_view kDigits = "0123456789ABCDEF";
    const auto byte = static_cast<unsigned char>(c);
    return std::string("0x") + kDigits[byte >> 4] + kDigits[byte & 0xF];
}

}  // namespace

std::string in_quotes(std::string_view text) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on
    // `"'" + std::string(text)` once this is compiled on its own.
    std::string quoted(1, '\'');
    quoted.append(text.substr(0, kMaxQuotedChars));
    if (text.size() > kMaxQuotedChars) quoted += "...";
    quoted += '\'';
    return quoted;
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

std::string describe_not_a_number(std::string_view text) {
    std::string_view digits = text;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
    double value = 0.0;
    const char* end = digits.data() + digits.size();
    const auto [stop, error] = std::from_chars(digits.data(), end, value);
    if (error == std::errc::result_out_of_range && stop == end) {
        return in_quotes(text) + ", beyond the range of a double (about 1e-308 to 1e308)";
    }
    return describe_found(text);
}

}  // namespace cocotte::text_scan
