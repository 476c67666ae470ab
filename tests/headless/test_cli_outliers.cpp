// `cocotte learn --outliers OUT.csv` and `--drop-outliers`: the CSV's columns and rows on two
// planes with four injected outliers, the printed counts, and clear errors for bad values.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <cocotte/io.hpp>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

using test_support::piecewise_with_outliers;

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> pieces;
    std::istringstream in(text);
    for (std::string piece; std::getline(in, piece, separator);) pieces.push_back(piece);
    return pieces;
}

// The piecewise data as files in `scratch`: data.csv and structure.txt.
struct PiecewiseFiles {
    explicit PiecewiseFiles(const ScratchDir& scratch)
        : dirty(piecewise_with_outliers()),
          data(scratch.write("data.csv", format_csv(dirty.data)).string()),
          structure(scratch.write("structure.txt", format_structure(dirty.data)).string()) {}
    test_support::PiecewiseWithOutliers dirty;
    std::string data;
    std::string structure;
};

CliResult learn(const ScratchDir& scratch, const PiecewiseFiles& files,
                const std::string& options) {
    return run_cli("learn --data " + quote(files.data) + " --structure " + quote(files.structure) +
                       " --trees 10 -o " + quote(scratch / "model.json") + " " + options,
                   scratch);
}

TEST(CliOutliers, TheCsvNamesEachInjectedPointItsLineItsSetAndWhyEveryLargerSetRefused) {
    const ScratchDir scratch;
    const PiecewiseFiles files(scratch);
    const CliResult result = learn(scratch, files, "--outliers " + quote(scratch / "out.csv"));
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.out.find("outliers of group y: 4 in "), std::string::npos) << result.out;
    EXPECT_NE(result.out.find(" of at most 5 points, kept"), std::string::npos) << result.out;
    const std::vector<std::string> lines = split(read_text(scratch / "out.csv"), '\n');
    ASSERT_EQ(lines.size(), 1 + files.dirty.outliers.size());
    EXPECT_EQ(lines[0], "group,point,line,set,nearest_sets,refusals");
    for (std::size_t row = 0; row < files.dirty.outliers.size(); ++row) {
        const std::vector<std::string> fields = split(lines[row + 1], ',');
        ASSERT_EQ(fields.size(), 6u) << lines[row + 1];
        const PointIndex point = files.dirty.outliers[row];
        EXPECT_EQ(fields[0], "0");
        EXPECT_EQ(fields[1], std::to_string(point));
        // The header is line 1 and format_csv writes no blank lines: row i is on line i + 2.
        EXPECT_EQ(fields[2], std::to_string(point + 2));
        EXPECT_FALSE(fields[3].empty());  // the small set's id
        const std::vector<std::string> sets = split(fields[4], ' ');
        EXPECT_FALSE(sets.empty());
        const std::vector<std::string> reasons = split(fields[5], ';');
        ASSERT_EQ(reasons.size(), sets.size()) << fields[5];
        for (std::size_t s = 0; s < sets.size(); ++s) {
            const std::string& reason = reasons[s];
            std::string expected_start = s == 0 ? "" : " ";
            expected_start.append(sets[s]).append(" at ");
            EXPECT_EQ(reason.rfind(expected_start, 0), 0u) << reason;
            EXPECT_NE(reason.find(": y error "), std::string::npos) << reason;
            EXPECT_NE(reason.find(" and none within "), std::string::npos) << reason;
        }
    }
}

TEST(CliOutliers, DroppedTheyAreNoSkillAndTheRecordSaysSo) {
    const ScratchDir scratch;
    const PiecewiseFiles files(scratch);
    std::vector<PointIndex> kept;
    for (PointIndex p = 0; p < files.dirty.data.size(); ++p) {
        if (!std::binary_search(files.dirty.outliers.begin(), files.dirty.outliers.end(), p)) {
            kept.push_back(p);
        }
    }
    const std::string clean_data =
        scratch.write("clean.csv", format_csv(files.dirty.data.subset(kept))).string();
    const CliResult clean =
        run_cli("learn --data " + quote(clean_data) + " --structure " + quote(files.structure) +
                    " --trees 10 -o " + quote(scratch / "clean.json"),
                scratch);
    ASSERT_EQ(clean.exit_code, 0) << clean.err;
    const CliResult dropped = learn(scratch, files, "--drop-outliers");
    ASSERT_EQ(dropped.exit_code, 0) << dropped.err;
    EXPECT_NE(dropped.out.find("outliers of group y: 4 in "), std::string::npos) << dropped.out;
    EXPECT_NE(dropped.out.find(" of at most 5 points, dropped"), std::string::npos) << dropped.out;
    const std::string model = read_text(scratch / "model.json");
    EXPECT_NE(model.find("\"drop_outliers\": true"), std::string::npos);
    // "group y: N skills from 300 points": as many as from the 296 points without them.
    const auto skills = [](const std::string& out) {
        const std::size_t at = out.find("group y: ");
        return at == std::string::npos ? -1 : std::stoi(out.substr(at + 9));
    };
    EXPECT_EQ(skills(dropped.out), skills(clean.out)) << dropped.out << clean.out;
    EXPECT_NE(dropped.out.find("from 300 points"), std::string::npos);
}

TEST(CliOutliers, BadValuesAreRefusedClearlyAndDroppedOutliersAreTraced) {
    const ScratchDir scratch;
    const PiecewiseFiles files(scratch);
    for (const std::string value : {"0", "-1", "two", "1001"}) {
        const CliResult result =
            learn(scratch, files, "--drop-outliers --outlier-max-points " + value);
        EXPECT_EQ(result.exit_code, 1) << value << ": " << result.err;
        EXPECT_NE(result.err.find("--outlier-max-points must be a whole number from 1 to 1000, "
                                  "got '" +
                                  value + "'"),
                  std::string::npos)
            << result.err;
    }
    const CliResult traced =
        learn(scratch, files, "--drop-outliers --trace " + quote(scratch / "trace.json"));
    ASSERT_EQ(traced.exit_code, 0) << traced.err;
    const std::string trace = read_text(scratch / "trace.json");
    EXPECT_NE(trace.find("\"kind\": \"outliers\""), std::string::npos);
    EXPECT_NE(trace.find("\"dropped\": true"), std::string::npos);
    const CliResult unwritable =
        learn(scratch, files, "--outliers " + quote(scratch / "no-such-folder/out.csv"));
    EXPECT_NE(unwritable.exit_code, 0);
    EXPECT_NE(unwritable.err.find("no-such-folder"), std::string::npos) << unwritable.err;
}

}  // namespace
}  // namespace cocotte::testing
