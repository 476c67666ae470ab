// The command line on bad input: exit code 1, a message naming the file, the line and the
// field, and no output file written (an existing one left untouched).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <cocotte/model_file.hpp>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

const std::string kStepData = test_support::step_data_file();
const std::string kStepStructure = test_support::step_structure_file();

// The lines of the step example without their line endings: [0] is the header "x, y, y_prec",
// [k] is the data row on line k + 1 of the file.
std::vector<std::string> step_lines() {
    std::istringstream in(read_text(kStepData));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!line.empty()) lines.push_back(line);
    }
    return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& line : lines) text += line + "\n";
    return text;
}

// The step example with the field `column` (0: x, 1: y, 2: y_prec) of file line `line`
// replaced by `value`.
std::string step_with_field(std::size_t line, std::size_t column, const std::string& value) {
    std::vector<std::string> lines = step_lines();
    std::string& text = lines.at(line - 1);
    std::vector<std::string> fields;
    std::istringstream in(text);
    for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
    fields.at(column) = (column == 0 ? "" : " ") + value;
    text.clear();
    for (std::size_t c = 0; c < fields.size(); ++c) text += (c == 0 ? "" : ",") + fields[c];
    return join_lines(lines);
}

std::string step_with_header(const std::string& header) {
    std::vector<std::string> lines = step_lines();
    lines.at(0) = header;
    return join_lines(lines);
}

// The step example reduced to the columns x and y (no precision column).
std::string step_without_precisions() {
    std::vector<std::string> lines = step_lines();
    for (auto& line : lines) line = line.substr(0, line.rfind(','));
    return join_lines(lines);
}

// A scratch folder with the step structure file as s.txt.
struct Case {
    explicit Case(const std::string& name) : scratch(name) {
        write_text(structure, read_text(kStepStructure));
    }
    ScratchDir scratch;
    std::string structure = scratch / "s.txt";
    std::string output = scratch / "out.json";

    CliResult learn(const std::string& data, const std::string& options = "") const {
        return run_cli("learn --data " + quote(data) + " --structure " + quote(structure) + " -o " +
                           quote(output) + (options.empty() ? "" : " " + options),
                       scratch);
    }

    // A valid model of the step example, learned into the scratch folder.
    std::string valid_model() const {
        const std::string model = scratch / "model.json";
        const auto result = run_cli("learn --data " + quote(kStepData) + " --structure " +
                                        quote(kStepStructure) + " -o " + quote(model),
                                    scratch);
        EXPECT_EQ(result.exit_code, 0) << result.err;
        return model;
    }

    CliResult predict(const std::string& model, const std::string& data) const {
        return run_cli(
            "predict --model " + quote(model) + " --data " + quote(data) + " -o " + quote(output),
            scratch);
    }

    CliResult evaluate(const std::string& model, const std::string& data,
                       const std::string& structure_file) const {
        return run_cli("evaluate --model " + quote(model) + " --data " + quote(data) +
                           " --structure " + quote(structure_file),
                       scratch);
    }

    // No output file, and no temporary file left behind by an aborted write.
    void expect_no_output() const {
        EXPECT_FALSE(std::filesystem::exists(output)) << output << " was written on failure";
        for (const auto& entry : std::filesystem::directory_iterator(scratch.path())) {
            const std::string name = entry.path().filename().string();
            EXPECT_EQ(name.find("out.json."), std::string::npos) << "left behind: " << name;
        }
    }
};

// Exit code 1 and every piece of `expected` in the message on stderr.
void expect_error(const CliResult& result, std::initializer_list<std::string> expected) {
    EXPECT_EQ(result.exit_code, 1) << "stderr: " << result.err;
    EXPECT_NE(result.err.find("error"), std::string::npos) << result.err;
    for (const std::string& piece : expected) {
        EXPECT_NE(result.err.find(piece), std::string::npos)
            << "stderr does not contain \"" << piece << "\": " << result.err;
    }
}

// `file:line:` as the reader writes it.
std::string at(const std::string& file, std::size_t line) {
    return file + ":" + std::to_string(line) + ":";
}

// ---- learn ----

TEST(CliErrors, LearnNonNumberField) {
    Case c("err-nonnumber");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_field(3, 1, "abc"));
    expect_error(c.learn(data), {at(data, 3), "column 'y'", "'abc'"});
    c.expect_no_output();
}

TEST(CliErrors, LearnNaNField) {
    Case c("err-nan");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_field(3, 1, "nan"));
    expect_error(c.learn(data), {at(data, 3), "column 'y'", "'nan'"});
    c.expect_no_output();
}

TEST(CliErrors, LearnInfField) {
    Case c("err-inf");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_field(7, 0, "inf"));
    expect_error(c.learn(data), {at(data, 7), "column 'x'", "'inf'"});
    c.expect_no_output();
}

// A value this large made a point distance infinite in its float: learn crashed (SIGSEGV).
TEST(CliErrors, LearnValueBeyondTheFloatRangeIsRefusedNotACrash) {
    Case c("err-huge-value");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_field(5, 0, "1e155"));
    expect_error(c.learn(data), {at(data, 5), "column 'x'", "1e+155", "1e+30"});
    write_text(data, step_with_field(9, 1, "-4e38"));
    expect_error(c.learn(data), {at(data, 9), "column 'y'", "-4e+38"});
    c.expect_no_output();
}

TEST(CliErrors, LearnNumberBeyondADouble) {
    Case c("err-beyond-double");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_field(3, 1, "1e-400"));
    expect_error(c.learn(data), {at(data, 3), "column 'y'", "beyond the range of a double"});
    c.expect_no_output();
}

TEST(CliErrors, LearnOutputThatIsItsOwnPrecision) {
    Case c("err-own-precision");
    write_text(c.structure, "x\ny y\n\ny\n");
    expect_error(c.learn(kStepData), {at(c.structure, 2), "name 'y'", "own precision"});
    c.expect_no_output();
}

TEST(CliErrors, LearnQuotedFields) {
    Case c("err-quoted");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_header("\"x\", \"y\", \"y_prec\""));
    expect_error(c.learn(data), {at(data, 1), "column 1", "quoted fields are not read"});
    write_text(data, step_with_field(6, 1, "\"0,17\""));
    expect_error(c.learn(data), {at(data, 6), "column 'y'", "quoted fields are not read"});
    c.expect_no_output();
}

TEST(CliErrors, LearnMissingDeclaredColumn) {
    Case c("err-missing-column");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_header("xx, y, y_prec"));
    // The header line of the data file, the column, and where the structure declares it.
    expect_error(c.learn(data), {at(data, 1), "column 'x'", c.structure, "line 1"});
    c.expect_no_output();
}

TEST(CliErrors, LearnMissingPrecisionColumn) {
    Case c("err-missing-precision-column");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_header("x, y, yp"));
    expect_error(c.learn(data), {at(data, 1), "column 'y_prec'", "'y'", c.structure, "line 2"});
    c.expect_no_output();
}

TEST(CliErrors, LearnZeroPrecision) {
    Case c("err-zero-precision");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_field(4, 2, "0"));
    expect_error(c.learn(data), {at(data, 4), "column 'y_prec'", "> 0"});
    c.expect_no_output();
}

TEST(CliErrors, LearnNegativePrecisionKeepsAnExistingOutputFile) {
    Case c("err-negative-precision");
    const std::string data = c.scratch / "bad.csv";
    write_text(data, step_with_field(4, 2, "-0.05"));
    const std::string previous = "{\"a previous model\": true}\n";
    write_text(c.output, previous);
    expect_error(c.learn(data), {at(data, 4), "column 'y_prec'", "-0.05"});
    ASSERT_TRUE(std::filesystem::exists(c.output)) << "a failed learn deleted the output file";
    EXPECT_EQ(read_text(c.output), previous) << "a failed learn overwrote the output file";
}

TEST(CliErrors, LearnRaggedRow) {
    Case c("err-ragged");
    const std::string data = c.scratch / "bad.csv";
    std::vector<std::string> lines = step_lines();
    lines.at(4) = lines.at(4).substr(0, lines.at(4).rfind(','));  // file line 5: two fields
    write_text(data, join_lines(lines));
    expect_error(c.learn(data), {at(data, 5), "expected 3 fields", "found 2"});
    c.expect_no_output();
}

TEST(CliErrors, LearnEmptyCsv) {
    Case c("err-empty");
    const std::string data = c.scratch / "empty.csv";
    write_text(data, "");
    expect_error(c.learn(data), {data + ":", "empty"});
    c.expect_no_output();
}

TEST(CliErrors, LearnHeaderOnlyCsv) {
    Case c("err-header-only");
    const std::string data = c.scratch / "header.csv";
    write_text(data, step_lines().at(0) + "\n");
    expect_error(c.learn(data), {data + ":", "only a header"});
    c.expect_no_output();
}

TEST(CliErrors, LearnBinaryFile) {
    Case c("err-binary");
    const std::string data = c.scratch / "binary.csv";
    std::string junk = "x, y, y_prec\n0.5, 0.1, 0.05\n";
    for (int byte = 0; byte < 256; ++byte) junk += static_cast<char>(byte);
    write_text(data, junk);
    expect_error(c.learn(data), {at(data, 3), "binary"});
    c.expect_no_output();
}

TEST(CliErrors, LearnMissingDataFile) {
    Case c("err-no-data");
    const std::string data = c.scratch / "absent.csv";
    expect_error(c.learn(data), {data + ":", "cannot open"});
    c.expect_no_output();
}

TEST(CliErrors, LearnMissingStructureFile) {
    Case c("err-no-structure");
    std::filesystem::remove(c.structure);
    expect_error(c.learn(kStepData), {c.structure + ":", "cannot open"});
    c.expect_no_output();
}

TEST(CliErrors, LearnStructureNamesAnUndeclaredOutput) {
    Case c("err-undeclared-output");
    write_text(c.structure, "x\ny y_prec\n\nz\n");
    expect_error(c.learn(kStepData), {at(c.structure, 4), "name 'z'", "not declared"});
    c.expect_no_output();
}

TEST(CliErrors, LearnOutputWithoutPrecision) {
    Case c("err-no-precision");
    write_text(c.structure, "x\ny\n\ny\n");
    expect_error(c.learn(kStepData), {at(c.structure, 2), "name 'y'", "no precision"});
    c.expect_no_output();
}

TEST(CliErrors, LearnMorePointsThanRows) {
    Case c("err-points-beyond");
    expect_error(c.learn(kStepData, "--points 300"), {kStepData + ":", "300", "40"});
    c.expect_no_output();
}

TEST(CliErrors, LearnNegativePoints) {
    Case c("err-points-negative");
    expect_error(c.learn(kStepData, "--points -5"), {"--points", "-5"});
    c.expect_no_output();
}

TEST(CliErrors, LearnZeroTrees) {
    Case c("err-trees-zero");
    expect_error(c.learn(kStepData, "--trees 0"), {"--trees", "got '0'"});
    c.expect_no_output();
}

TEST(CliErrors, LearnPrecisionScaleOutOfRange) {
    Case c("err-precision-scale");
    expect_error(c.learn(kStepData, "--precision-scale 0"),
                 {"--precision-scale", "from 0.001 to 10", "got '0'"});
    expect_error(c.learn(kStepData, "--precision-scale half"),
                 {"--precision-scale", "a number", "got 'half'"});
    c.expect_no_output();
}

TEST(CliErrors, LearnForestDepthOutOfRange) {
    Case c("err-forest-depth");
    expect_error(c.learn(kStepData, "--forest-depth 0"),
                 {"--forest-depth", "from 1 to 64", "got '0'"});
    expect_error(c.learn(kStepData, "--forest-depth 65"), {"--forest-depth", "got '65'"});
    c.expect_no_output();
}

TEST(CliErrors, LearnUnknownMetric) {
    Case c("err-metric");
    expect_error(c.learn(kStepData, "--metric bogus"), {"--metric", "'bogus'"});
    c.expect_no_output();
}

// ---- outputs that are inputs ----

// Exit 2 (bad usage) naming both options, before anything is read or written.
void expect_overwrite_refused(const CliResult& result, const std::string& output_option,
                              const std::string& other_option) {
    EXPECT_EQ(result.exit_code, 2) << "stderr: " << result.err;
    EXPECT_NE(result.err.find(output_option + " "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(other_option + " "), std::string::npos) << result.err;
}

TEST(CliErrors, LearnOutputThatIsTheDataFileLeavesTheDataIntact) {
    Case c("err-output-is-data");
    const std::string data = c.scratch / "data.csv";
    const std::string text = read_text(kStepData);
    write_text(data, text);
    // Another spelling of the same file: the check is on the file, not the text of the path.
    std::filesystem::create_directories(c.scratch / "sub");
    const auto result =
        run_cli("learn --data data.csv --structure s.txt -o ./sub/../data.csv", c.scratch);
    expect_overwrite_refused(result, "-o", "--data");
    EXPECT_EQ(read_text(data), text) << "learn overwrote its own data file";
}

TEST(CliErrors, LearnTraceOnTheModelFileIsRefused) {
    Case c("err-trace-is-model");
    expect_overwrite_refused(c.learn(kStepData, "--trace " + quote(c.output)), "--trace", "-o");
    c.expect_no_output();
}

TEST(CliErrors, LearnOutliersOnTheStructureFileLeaveItIntact) {
    Case c("err-outliers-is-structure");
    const std::string before = read_text(c.structure);
    expect_overwrite_refused(c.learn(kStepData, "--outliers " + quote(c.structure)), "--outliers",
                             "--structure");
    EXPECT_EQ(read_text(c.structure), before);
    c.expect_no_output();
}

TEST(CliErrors, PredictOutputThatIsTheModelFileLeavesTheModelIntact) {
    Case c("err-predict-output-is-model");
    const std::string model = c.valid_model();
    const std::string before = read_text(model);
    const auto result = run_cli(
        "predict --model " + quote(model) + " --data " + quote(kStepData) + " -o " + quote(model),
        c.scratch);
    expect_overwrite_refused(result, "-o", "--model");
    EXPECT_EQ(read_text(model), before);
}

TEST(CliErrors, EvaluateErrorListThatIsTheDataFileLeavesTheDataIntact) {
    Case c("err-evaluate-list-is-data");
    const std::string model = c.valid_model();
    const std::string data = c.scratch / "test.csv";
    write_text(data, read_text(kStepData));
    const auto result =
        run_cli("evaluate --model " + quote(model) + " --data " + quote(data) + " --structure " +
                    quote(c.structure) + " --list-errors " + quote(data),
                c.scratch);
    expect_overwrite_refused(result, "--list-errors", "--data");
    EXPECT_EQ(read_text(data), read_text(kStepData));
}

// ---- predict ----

TEST(CliErrors, PredictMissingModelFile) {
    Case c("err-predict-no-model");
    const std::string model = c.scratch / "absent.json";
    expect_error(c.predict(model, kStepData), {model + ":", "cannot open"});
    c.expect_no_output();
}

TEST(CliErrors, PredictTruncatedModelFile) {
    Case c("err-predict-truncated");
    const std::string whole = read_text(c.valid_model());
    ASSERT_GT(whole.size(), 100u);
    const std::string half = whole.substr(0, whole.size() / 2);
    const std::string model = c.scratch / "truncated.json";
    write_text(model, half);
    // The JSON ends in the middle: the error is on the file's last line.
    const auto last_line = 1 + static_cast<std::size_t>(std::count(half.begin(), half.end(), '\n'));
    expect_error(c.predict(model, kStepData), {at(model, last_line), "JSON"});
    c.expect_no_output();
}

TEST(CliErrors, PredictModelOfAnotherVersionKeepsAnExistingOutputFile) {
    Case c("err-predict-version");
    std::string text = read_text(c.valid_model());
    const std::string version = "\"version\": " + std::to_string(kModelVersion);
    const auto found = text.find(version);
    ASSERT_NE(found, std::string::npos) << text;
    text.replace(found, version.size(), "\"version\": 99");
    const std::string model = c.scratch / "v99.json";
    write_text(model, text);
    const std::string previous = "x, y, model_y\n1, 2, 3\n";
    write_text(c.output, previous);
    expect_error(c.predict(model, kStepData), {model + ":", "field 'version'", "99"});
    ASSERT_TRUE(std::filesystem::exists(c.output)) << "a failed predict deleted the output file";
    EXPECT_EQ(read_text(c.output), previous) << "a failed predict overwrote the output file";
}

TEST(CliErrors, PredictModelOfAnotherFormat) {
    Case c("err-predict-format");
    std::string text = read_text(c.valid_model());
    const std::string format = "\"format\": \"cocotte-model\"";
    const auto found = text.find(format);
    ASSERT_NE(found, std::string::npos) << text;
    text.replace(found, format.size(), "\"format\": \"someone-elses-model\"");
    const std::string model = c.scratch / "other.json";
    write_text(model, text);
    expect_error(c.predict(model, kStepData),
                 {model + ":", "field 'format'", "someone-elses-model"});
    c.expect_no_output();
}

// The step model with `edit` applied to its text (which must change it).
std::string edited_model(const Case& c, const std::string& from, const std::string& to) {
    std::string text = read_text(c.valid_model());
    const auto found = text.find(from);
    EXPECT_NE(found, std::string::npos) << from;
    if (found != std::string::npos) text.replace(found, from.size(), to);
    const std::string model = c.scratch / "edited.json";
    write_text(model, text);
    return model;
}

// JSON leaves a repeated key undefined; read as the last, the file said "version 1" and the
// message was about a missing v1 field.
TEST(CliErrors, PredictModelWithAKeyTwice) {
    Case c("err-predict-key-twice");
    const std::string version = "\"version\": " + std::to_string(kModelVersion);
    const std::string model = edited_model(c, version, version + ",\n \"version\": 1");
    const std::string text = read_text(model);
    const auto line = 1 + static_cast<std::size_t>(std::count(
                              text.begin(), text.begin() + text.rfind("\"version\""), '\n'));
    expect_error(c.predict(model, kStepData), {at(model, line), "key 'version'", "twice"});
    c.expect_no_output();
}

TEST(CliErrors, PredictModelWithASkillWithoutPoints) {
    Case c("err-predict-empty-skill");
    std::string text = read_text(c.valid_model());
    const std::string model = c.scratch / "empty-skill.json";
    const auto points = text.find("\"points\": [");
    ASSERT_NE(points, std::string::npos);
    const auto close = text.find(']', points);
    text.replace(points, close + 1 - points, "\"points\": []");
    write_text(model, text);
    expect_error(c.predict(model, kStepData),
                 {model + ":", "field 'groups[0].skills[0].points'", "a skill needs a point"});
    c.expect_no_output();
}

TEST(CliErrors, PredictDataMissingAnInputColumn) {
    Case c("err-predict-no-input");
    const std::string model = c.valid_model();
    const std::string data = c.scratch / "no-x.csv";
    std::vector<std::string> lines = step_lines();
    for (auto& line : lines) line = line.substr(line.find(',') + 2);  // drop column x
    write_text(data, join_lines(lines));
    expect_error(c.predict(model, data), {at(data, 1), "column 'x'"});
    c.expect_no_output();
}

// ---- evaluate ----

TEST(CliErrors, EvaluateMissingModelFile) {
    Case c("err-evaluate-no-model");
    const std::string model = c.scratch / "absent.json";
    expect_error(c.evaluate(model, kStepData, c.structure), {model + ":", "cannot open"});
}

TEST(CliErrors, EvaluateConstantPrecisionsNeedNoPrecisionColumn) {
    Case c("err-evaluate-constant");
    const std::string model = c.valid_model();
    const std::string data = c.scratch / "test.csv";
    write_text(data, step_without_precisions());
    const std::string structure = c.scratch / "constant.txt";
    write_text(structure, "x\ny 0.05\n\ny\n");
    const auto result = c.evaluate(model, data, structure);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.out.find("group y"), std::string::npos) << result.out;
}

TEST(CliErrors, EvaluateAbsentPrecisionColumn) {
    Case c("err-evaluate-no-precision");
    const std::string model = c.valid_model();
    const std::string data = c.scratch / "test.csv";
    write_text(data, step_without_precisions());
    expect_error(c.evaluate(model, data, c.structure),
                 {at(data, 1), "column 'y_prec'", c.structure});
}

}  // namespace
}  // namespace cocotte::testing
