// libFuzzer target: cocotte::parse_csv on arbitrary bytes.
// Bad input must end in InputError only; a table that is read must be consistent, read the same
// again with max_rows, and every value must survive format_double.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

#include <cocotte/io.hpp>

#include "fuzz_check.hpp"

namespace {

void check_table(const cocotte::CsvTable& table, const std::string& text) {
    FUZZ_CHECK(!table.header.empty());
    FUZZ_CHECK(!table.rows.empty());
    FUZZ_CHECK(table.rows.size() == table.row_lines.size());
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
        FUZZ_CHECK(table.rows[row].size() == table.header.size());
        FUZZ_CHECK(table.row_lines[row] >= 2);
        if (row > 0) FUZZ_CHECK(table.row_lines[row] > table.row_lines[row - 1]);
        for (const double value : table.rows[row]) {
            FUZZ_CHECK(std::isfinite(value));
            const std::string printed = cocotte::format_double(value);
            double back = 0.0;
            const auto [end, error] =
                std::from_chars(printed.data(), printed.data() + printed.size(), back);
            FUZZ_CHECK(error == std::errc() && end == printed.data() + printed.size());
            FUZZ_CHECK(back == value);
        }
    }
    for (std::size_t i = 0; i < table.header.size(); ++i) {
        FUZZ_CHECK(!table.header[i].empty());
        FUZZ_CHECK(table.header[i].front() != '"');  // quoted fields are refused, not kept
        FUZZ_CHECK(table.column(table.header[i]) == i);
    }
    // Exactly the rows read: the same table. One more: refused.
    const cocotte::CsvTable again = cocotte::parse_csv(text, "fuzz.csv", table.rows.size());
    FUZZ_CHECK(again.header == table.header && again.rows == table.rows);
    bool refused = false;
    try {
        cocotte::parse_csv(text, "fuzz.csv", table.rows.size() + 1);
    } catch (const cocotte::InputError&) {
        refused = true;
    }
    FUZZ_CHECK(refused);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = cocotte::fuzz::as_text(data, size);
    cocotte::CsvTable table;
    try {
        table = cocotte::parse_csv(text, "fuzz.csv");
    } catch (const cocotte::InputError& error) {
        FUZZ_CHECK(error.file() == "fuzz.csv");
        return 0;
    }
    check_table(table, text);
    return 0;
}
