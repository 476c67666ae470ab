// A sweep folder's runs file: writing rows, reading them back on resume, and the summary.
// Only core's error type and number format: the fuzz target builds this file alone.
#include <cocotte/errors.hpp>
#include <cocotte/io.hpp>
#include <cocotte/run/sweep.hpp>

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace cocotte::run {
namespace {

// The columns before and after the per-output pairs.
const std::vector<std::string> kLeadingColumns = {"variant", "n", "repeat", "seed", "models"};
const std::vector<std::string> kTrailingColumns = {"lp_solves", "wall_seconds"};

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(line.substr(start, comma - start));
        if (comma == std::string::npos) return fields;
        start = comma + 1;
    }
}

class RowReader {
  public:
    RowReader(const std::string& file, std::size_t line, const std::vector<std::string>& header,
              const std::vector<std::string>& fields)
        : file_(file), line_(line), header_(header), fields_(fields) {}

    const std::string& text(std::size_t column) const { return fields_[column]; }

    template <typename Unsigned>
    Unsigned whole(std::size_t column, Unsigned low) const {
        const std::string& text = fields_[column];
        Unsigned value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end || value < low) {
            fail(column,
                 "must be a whole number from " + std::to_string(low) + ", got '" + text + "'");
        }
        return value;
    }

    double number(std::size_t column, double low, double high) const {
        const std::string& text = fields_[column];
        double value = 0.0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value) ||
            value < low || value > high) {
            fail(column, "must be a number from " + format_double(low) + " to " +
                             format_double(high) + ", got '" + text + "'");
        }
        return value;
    }

    [[noreturn]] void fail(std::size_t column, const std::string& what) const {
        throw InputError(file_, line_, header_[column], what);
    }

  private:
    const std::string& file_;
    std::size_t line_;
    const std::vector<std::string>& header_;
    const std::vector<std::string>& fields_;
};

}  // namespace

std::pair<double, double> mean_and_sd(const std::vector<double>& values) {
    double sum = 0.0;
    for (double value : values) sum += value;
    const double mean = sum / static_cast<double>(values.size());
    if (values.size() < 2) return {mean, 0.0};
    double squares = 0.0;
    for (double value : values) squares += (value - mean) * (value - mean);
    return {mean, std::sqrt(squares / static_cast<double>(values.size() - 1))};
}

std::string runs_header(const std::vector<std::string>& outputs) {
    std::string header;
    for (const std::string& column : kLeadingColumns) header += column + ",";
    for (const std::string& output : outputs) {
        header += output + "_complexity," + output + "_error_rate,";
    }
    return header + kTrailingColumns[0] + "," + kTrailingColumns[1] + "\n";
}

std::string format_run_row(const RunRow& row) {
    std::string line = row.variant + "," + std::to_string(row.n) + "," +
                       std::to_string(row.repeat) + "," + std::to_string(row.seed) + "," +
                       std::to_string(row.models) + ",";
    for (std::size_t k = 0; k < row.complexity.size(); ++k) {
        line += std::to_string(row.complexity[k]) + "," + format_double(row.error_rate[k]) + ",";
    }
    return line + std::to_string(row.lp_solves) + "," + format_double(row.wall_seconds) + "\n";
}

RunsTable parse_runs_file(const std::string& text, const std::string& file_name) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        if (end == std::string::npos) break;  // cut short by a kill: that run is not finished
        std::string line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(std::move(line));
        start = end + 1;
    }
    if (lines.empty()) throw InputError(file_name, 1, "header", "the file has no header line");
    const std::vector<std::string> header = split_fields(lines[0]);
    const std::size_t fixed = kLeadingColumns.size() + kTrailingColumns.size();
    RunsTable table;
    if (header.size() >= fixed && (header.size() - fixed) % 2 == 0) {
        for (std::size_t c = kLeadingColumns.size(); c + kTrailingColumns.size() < header.size();
             c += 2) {
            const std::string& column = header[c];
            const std::string suffix = "_complexity";
            if (column.size() > suffix.size() && column.ends_with(suffix)) {
                table.outputs.push_back(column.substr(0, column.size() - suffix.size()));
            } else {
                table.outputs.push_back("");  // not a runs header: refused just below
            }
        }
    }
    if (lines[0] + "\n" != runs_header(table.outputs) || table.outputs.empty()) {
        throw InputError(file_name, 1, "header",
                         "expected variant,n,repeat,seed,models, then <output>_complexity,"
                         "<output>_error_rate per output, then lp_solves,wall_seconds");
    }
    std::set<std::tuple<std::string, std::size_t, std::size_t>> seen;
    for (std::size_t k = 1; k < lines.size(); ++k) {
        const std::size_t line = k + 1;
        const std::vector<std::string> fields = split_fields(lines[k]);
        if (fields.size() != header.size()) {
            throw InputError(
                file_name, line,
                fields.size() < header.size() ? header[fields.size()] : "after " + header.back(),
                "expected " + std::to_string(header.size()) + " fields, found " +
                    std::to_string(fields.size()));
        }
        const RowReader reader(file_name, line, header, fields);
        RunRow row;
        row.variant = reader.text(0);
        if (row.variant.empty()) reader.fail(0, "is empty");
        row.n = reader.whole<std::size_t>(1, 1);
        row.repeat = reader.whole<std::size_t>(2, 1);
        row.seed = reader.whole<std::uint64_t>(3, 0);
        row.models = reader.whole<std::size_t>(4, 0);
        std::size_t column = kLeadingColumns.size();
        for (std::size_t t = 0; t < table.outputs.size(); ++t) {
            row.complexity.push_back(
                static_cast<std::int64_t>(reader.whole<std::uint32_t>(column++, 0)));
            row.error_rate.push_back(reader.number(column++, 0.0, 1.0));
        }
        row.lp_solves = reader.whole<std::uint64_t>(column++, 0);
        row.wall_seconds = reader.number(column, 0.0, 1e9);
        if (!seen.insert({row.variant, row.n, row.repeat}).second) {
            reader.fail(0, "run " + row.variant + " n=" + std::to_string(row.n) +
                               " repeat=" + std::to_string(row.repeat) + " is listed twice");
        }
        table.rows.push_back(std::move(row));
    }
    return table;
}

std::string format_summary(const RunsTable& runs) {
    std::string text = "variant,n,runs,models_mean,models_sd,";
    for (const std::string& output : runs.outputs) {
        text += output + "_complexity_mean," + output + "_complexity_sd," + output +
                "_error_rate_mean," + output + "_error_rate_sd,";
    }
    text += "lp_solves_mean,lp_solves_sd,wall_seconds_mean,wall_seconds_sd\n";
    // Groups in the order of their first row.
    std::vector<std::pair<std::string, std::size_t>> order;
    std::map<std::pair<std::string, std::size_t>, std::vector<const RunRow*>> groups;
    for (const RunRow& row : runs.rows) {
        auto& members = groups[{row.variant, row.n}];
        if (members.empty()) order.emplace_back(row.variant, row.n);
        members.push_back(&row);
    }
    for (const auto& key : order) {
        const std::vector<const RunRow*>& members = groups[key];
        text += key.first + "," + std::to_string(key.second) + "," + std::to_string(members.size());
        const auto add = [&](auto value_of) {
            std::vector<double> values;
            for (const RunRow* row : members) values.push_back(static_cast<double>(value_of(*row)));
            const auto [mean, sd] = mean_and_sd(values);
            // Appended piece by piece: GCC 12 warns (-Wrestrict) wrongly on "," + std::string.
            text += ',';
            text += format_double(mean);
            text += ',';
            text += format_double(sd);
        };
        add([](const RunRow& row) { return row.models; });
        for (std::size_t t = 0; t < runs.outputs.size(); ++t) {
            add([t](const RunRow& row) { return row.complexity.at(t); });
            add([t](const RunRow& row) { return row.error_rate.at(t); });
        }
        add([](const RunRow& row) { return row.lp_solves; });
        add([](const RunRow& row) { return row.wall_seconds; });
        text += "\n";
    }
    return text;
}

}  // namespace cocotte::run
