// Numeric command-line values checked by range, so that "-1" or an overflowing count is
// refused with the option's name instead of wrapping around.
#pragma once

#include <charconv>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace cocotte::cli {

inline std::int64_t parse_integer(const std::string& option, const std::string& text,
                                  std::int64_t low, std::int64_t high) {
    std::int64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc() || stop != end || value < low || value > high) {
        throw std::invalid_argument(option + " must be a whole number from " + std::to_string(low) +
                                    " to " + std::to_string(high) + ", got '" + text + "'");
    }
    return value;
}

// The `--points N` convention: the first N data rows; empty text means all of them.
inline std::optional<std::size_t> parse_row_count(const std::string& text) {
    if (text.empty()) return std::nullopt;
    return static_cast<std::size_t>(parse_integer("--points", text, 1, 1'000'000'000));
}

}  // namespace cocotte::cli
