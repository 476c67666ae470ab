// libFuzzer target: cocotte::run::parse_runs_file (a sweep folder's runs.csv, read on resume)
// on arbitrary bytes. Bad input must end in InputError naming the file, a line and a field; a
// file that is read must be consistent and read the same once written again.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <tuple>

#include <cocotte/errors.hpp>
#include <cocotte/run/sweep.hpp>

#include "fuzz_check.hpp"

namespace {

void check_runs(const cocotte::run::RunsTable& table) {
    FUZZ_CHECK(!table.outputs.empty());
    std::set<std::tuple<std::string, std::size_t, std::size_t>> runs;
    std::string written = cocotte::run::runs_header(table.outputs);
    for (const auto& row : table.rows) {
        FUZZ_CHECK(!row.variant.empty());
        FUZZ_CHECK(row.n >= 1 && row.repeat >= 1);
        FUZZ_CHECK(row.complexity.size() == table.outputs.size());
        FUZZ_CHECK(row.error_rate.size() == table.outputs.size());
        for (double rate : row.error_rate) FUZZ_CHECK(rate >= 0.0 && rate <= 1.0);
        FUZZ_CHECK(std::isfinite(row.wall_seconds) && row.wall_seconds >= 0.0);
        FUZZ_CHECK(runs.insert({row.variant, row.n, row.repeat}).second);
        written += cocotte::run::format_run_row(row);
    }
    const auto again = cocotte::run::parse_runs_file(written, "again.csv");
    FUZZ_CHECK(again.outputs == table.outputs);
    FUZZ_CHECK(again.rows.size() == table.rows.size());
    std::string rewritten = cocotte::run::runs_header(again.outputs);
    for (const auto& row : again.rows) rewritten += cocotte::run::format_run_row(row);
    FUZZ_CHECK(rewritten == written);
    (void)cocotte::run::format_summary(table);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = cocotte::fuzz::as_text(data, size);
    cocotte::run::RunsTable table;
    try {
        table = cocotte::run::parse_runs_file(text, "fuzz.runs");
    } catch (const cocotte::InputError& error) {
        FUZZ_CHECK(error.file() == "fuzz.runs");
        FUZZ_CHECK(error.line() >= 1);
        FUZZ_CHECK(!error.field().empty());
        return 0;
    }
    check_runs(table);
    return 0;
}
