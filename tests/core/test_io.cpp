// Tests of io.hpp: structure and CSV parsing, their error messages, datasets, file writing.
#include <cocotte/io.hpp>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "../support/datasets.hpp"
#include "../support/scratch.hpp"

namespace cocotte {
namespace {

namespace fs = std::filesystem;

using TempDir = test_support::ScratchDir;
using test_support::read_text;

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Runs `action`, expects an InputError with this file, line and field, and checks that its
// message shows all three.
InputError expect_input_error(const std::function<void()>& action, const std::string& file,
                              std::size_t line, const std::string& field = "") {
    try {
        action();
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_EQ(error.file(), file) << message;
        EXPECT_EQ(error.line(), line) << message;
        EXPECT_EQ(error.field(), field) << message;
        EXPECT_TRUE(message.starts_with(file + ":")) << message;
        if (line > 0) {
            EXPECT_TRUE(contains(message, ":" + std::to_string(line) + ": ")) << message;
        }
        if (!field.empty()) {
            EXPECT_TRUE(contains(message, ": " + field + ": ")) << message;
        }
        return error;
    }
    ADD_FAILURE() << "expected an InputError from " << file;
    return InputError(file, 0, "", "not thrown");
}

// ---- InputError ----

TEST(InputErrorTest, MessageWithLineAndField) {
    const InputError error("data.csv", 17, "column 'y'", "expected a number, found 'abc'");
    EXPECT_STREQ(error.what(), "data.csv:17: column 'y': expected a number, found 'abc'");
}

TEST(InputErrorTest, MessageWithLineOnly) {
    EXPECT_STREQ(InputError("data.csv", 3, "", "ragged").what(), "data.csv:3: ragged");
}

TEST(InputErrorTest, MessageWithoutLine) {
    EXPECT_STREQ(InputError("data.csv", 0, "", "cannot open file").what(),
                 "data.csv: cannot open file");
}

// ---- Structure files: accepted ----

constexpr const char* kStructureFile = "structure.txt";

Structure parse(const std::string& text) {
    return parse_structure(text, kStructureFile);
}

void expect_structure_error(const std::string& text, std::size_t line,
                            const std::string& field = "") {
    expect_input_error([&] { parse(text); }, kStructureFile, line, field);
}

TEST(StructureTest, ParsesInputsOutputsAndPrecisions) {
    const Structure structure = parse("x x_prec\ny 0.5\na\nb\n\nx y \n");
    EXPECT_EQ(structure.file, kStructureFile);
    ASSERT_EQ(structure.declarations.size(), 4u);
    EXPECT_EQ(std::get<std::string>(structure.declarations[0].precision), "x_prec");
    EXPECT_EQ(std::get<double>(structure.declarations[1].precision), 0.5);
    EXPECT_TRUE(std::holds_alternative<std::monostate>(structure.declarations[2].precision));
    EXPECT_EQ(structure.declarations[3].line, 4u);
    EXPECT_EQ(structure.input_names(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(structure.output_names(), (std::vector<std::string>{"x", "y"}));
}

TEST(StructureTest, InputsKeepDeclarationOrderAroundOutputs) {
    const Structure structure = parse("b\nx 1\na\n\nx\n");
    EXPECT_EQ(structure.input_names(), (std::vector<std::string>{"b", "a"}));
}

TEST(StructureTest, OutputsComeInGroupOrder) {
    const Structure structure = parse("y 1\nz 1\nx 1\na\n\nz x\ny\n");
    ASSERT_EQ(structure.groups.size(), 2u);
    EXPECT_EQ(structure.groups[1], (std::vector<std::string>{"y"}));
    EXPECT_EQ(structure.output_names(), (std::vector<std::string>{"z", "x", "y"}));
}

TEST(StructureTest, InputWithPrecisionIsAccepted) {
    const Structure structure = parse("a 0.01\nb b_prec\nx 1\n\nx\n");
    EXPECT_EQ(structure.input_names(), (std::vector<std::string>{"a", "b"}));
}

TEST(StructureTest, AcceptsCrlfTabsByteOrderMarkAndExtraBlankLines) {
    const Structure structure = parse(
        "\xEF\xBB\xBF"
        "a\r\nx\t0.1\r\n\r\n\r\nx\r\n\r\n");
    EXPECT_EQ(structure.input_names(), (std::vector<std::string>{"a"}));
    EXPECT_EQ(structure.output_names(), (std::vector<std::string>{"x"}));
    EXPECT_EQ(std::get<double>(structure.declarations[1].precision), 0.1);
}

TEST(StructureTest, PrecisionWithExplicitPlusSignIsANumber) {
    EXPECT_EQ(std::get<double>(parse("a\nx +2e-3\n\nx\n").declarations[1].precision), 2e-3);
}

// ---- Structure files: rejected ----

TEST(StructureTest, RejectsEmptyFile) {
    expect_structure_error("", 0);
    expect_structure_error(" \n\n", 0);
}

TEST(StructureTest, RejectsMissingGroupSection) {
    const InputError error = expect_input_error([] { parse("a\nx 1\n"); }, kStructureFile, 0);
    EXPECT_TRUE(contains(error.what(), "no output group")) << error.what();
}

TEST(StructureTest, RejectsBlankLineWithoutGroup) {
    expect_structure_error("a\nx 1\n\n\n", 0);
}

TEST(StructureTest, RejectsUndeclaredGroupName) {
    const InputError error =
        expect_input_error([] { parse("a\nx 1\n\nx w\n"); }, kStructureFile, 4, "name 'w'");
    EXPECT_TRUE(contains(error.what(), "not declared")) << error.what();
}

TEST(StructureTest, RejectsNameDeclaredTwice) {
    const InputError error =
        expect_input_error([] { parse("a\nx 1\na\n\nx\n"); }, kStructureFile, 3, "name 'a'");
    EXPECT_TRUE(contains(error.what(), "line 1")) << error.what();
}

TEST(StructureTest, RejectsNameInTwoGroups) {
    const InputError error =
        expect_input_error([] { parse("a\nx 1\ny 1\n\nx y\ny\n"); }, kStructureFile, 6, "name 'y'");
    EXPECT_TRUE(contains(error.what(), "line 5")) << error.what();
}

TEST(StructureTest, RejectsNameTwiceInOneGroup) {
    expect_structure_error("a\nx 1\n\nx x\n", 4, "name 'x'");
}

TEST(StructureTest, RejectsOutputWithoutPrecision) {
    const InputError error =
        expect_input_error([] { parse("a\nx\n\nx\n"); }, kStructureFile, 2, "name 'x'");
    EXPECT_TRUE(contains(error.what(), "no precision")) << error.what();
}

TEST(StructureTest, RejectsOutputThatIsItsOwnPrecision) {
    const InputError error =
        expect_input_error([] { parse("a\nx x\n\nx\n"); }, kStructureFile, 2, "name 'x'");
    EXPECT_TRUE(contains(error.what(), "own precision")) << error.what();
}

TEST(StructureTest, RejectsTooManyWordsOnADeclaration) {
    expect_structure_error("a\nx 1 2\n\nx\n", 2, "name 'x'");
}

TEST(StructureTest, RejectsStructureWithoutInputs) {
    const InputError error = expect_input_error([] { parse("x 1\n\nx\n"); }, kStructureFile, 0);
    EXPECT_TRUE(contains(error.what(), "no input")) << error.what();
}

TEST(StructureTest, RejectsBinaryData) {
    expect_structure_error(std::string("a\nx 1\0\n\nx\n", 10), 2);
}

class BadConstantPrecisionTest : public testing::TestWithParam<std::string> {};

TEST_P(BadConstantPrecisionTest, IsRejectedOnItsLine) {
    const InputError error = expect_input_error([this] { parse("a\nx " + GetParam() + "\n\nx\n"); },
                                                kStructureFile, 2, "name 'x'");
    EXPECT_TRUE(contains(error.what(), "'" + GetParam() + "'")) << error.what();
}

INSTANTIATE_TEST_SUITE_P(ZeroNegativeNonFiniteOrMalformed, BadConstantPrecisionTest,
                         testing::Values("0", "-0", "-0.5", "nan", "NaN", "-nan", "inf", "-inf",
                                         "Infinity", "1e999", "1.2.3", "0.1x", "-", "+", ".", "+-1",
                                         "1e"));

TEST(StructureTest, ReadsFileAndNamesMissingFile) {
    const TempDir dir;
    const fs::path file = dir.write("s.txt", "a\nx 1\n\nx\n");
    EXPECT_EQ(read_structure(file).file, file.string());
    const std::string missing = (dir.path() / "missing.txt").string();
    const InputError error = expect_input_error([&] { read_structure(missing); }, missing, 0);
    EXPECT_TRUE(contains(error.what(), "cannot open file")) << error.what();
}

// ---- CSV files: accepted ----

constexpr const char* kCsvFile = "data.csv";

CsvTable parse_table(const std::string& text, std::optional<std::size_t> max_rows = {}) {
    return parse_csv(text, kCsvFile, max_rows);
}

void expect_csv_error(const std::string& text, std::size_t line, const std::string& field = "") {
    expect_input_error([&] { parse_table(text); }, kCsvFile, line, field);
}

TEST(CsvTest, ParsesHeaderRowsAndLineNumbers) {
    const CsvTable table = parse_table("a, b\n1, 2.5\n-3e2, 0\n");
    EXPECT_EQ(table.file, kCsvFile);
    EXPECT_EQ(table.header, (std::vector<std::string>{"a", "b"}));
    ASSERT_EQ(table.rows.size(), 2u);
    EXPECT_EQ(table.rows[0], (std::vector<double>{1.0, 2.5}));
    EXPECT_EQ(table.rows[1], (std::vector<double>{-300.0, 0.0}));
    EXPECT_EQ(table.row_lines, (std::vector<std::size_t>{2, 3}));
    EXPECT_EQ(table.column("b"), 1u);
}

TEST(CsvTest, AcceptsByteOrderMark) {
    EXPECT_EQ(parse_table("\xEF\xBB\xBF"
                          "a,b\n1,2\n")
                  .header[0],
              "a");
}

TEST(CsvTest, AcceptsCrlfLineEnds) {
    const CsvTable table = parse_table("a,b\r\n1,2\r\n3,4\r\n");
    EXPECT_EQ(table.header[1], "b");
    EXPECT_EQ(table.rows[1], (std::vector<double>{3, 4}));
}

TEST(CsvTest, AcceptsMissingFinalNewline) {
    EXPECT_EQ(parse_table("a\n1\n2").rows.size(), 2u);
}

TEST(CsvTest, AcceptsTrailingBlankLines) {
    EXPECT_EQ(parse_table("a\n1\n2\n\n  \n\r\n").rows.size(), 2u);
}

TEST(CsvTest, AcceptsSpacesAroundFields) {
    const CsvTable table = parse_table("  a ,\tb  \n 1 ,  2\t\n");
    EXPECT_EQ(table.header, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(table.rows[0], (std::vector<double>{1, 2}));
}

TEST(CsvTest, AcceptsDenormalsAndExtremes) {
    const CsvTable table = parse_table("a,b,c\n4.9e-324,1.7976931348623157e308,+7\n");
    EXPECT_EQ(table.rows[0][0], std::numeric_limits<double>::denorm_min());
    EXPECT_EQ(table.rows[0][1], std::numeric_limits<double>::max());
    EXPECT_EQ(table.rows[0][2], 7.0);
}

// ---- CSV files: rejected ----

TEST(CsvTest, RejectsEmptyFile) {
    expect_csv_error("", 0);
    expect_csv_error("\n \n", 0);
    expect_csv_error("\xEF\xBB\xBF", 0);
}

TEST(CsvTest, RejectsHeaderOnly) {
    const InputError error = expect_input_error([] { parse_table("a,b\n\n"); }, kCsvFile, 0);
    EXPECT_TRUE(contains(error.what(), "no data rows")) << error.what();
}

TEST(CsvTest, RejectsEmptyColumnName) {
    expect_csv_error("a,,b\n1,2,3\n", 1, "column 2");
    expect_csv_error("a,b,\n1,2,3\n", 1, "column 3");
}

TEST(CsvTest, RejectsDuplicatedColumnName) {
    const InputError error =
        expect_input_error([] { parse_table("a,b, a\n1,2,3\n"); }, kCsvFile, 1, "column 'a'");
    EXPECT_TRUE(contains(error.what(), "columns 1 and 3")) << error.what();
}

TEST(CsvTest, RejectsRowWithTooFewFields) {
    const InputError error =
        expect_input_error([] { parse_table("a,b,c\n1,2,3\n4,5\n"); }, kCsvFile, 3);
    EXPECT_TRUE(contains(error.what(), "expected 3 fields")) << error.what();
    EXPECT_TRUE(contains(error.what(), "found 2")) << error.what();
}

TEST(CsvTest, RejectsRowWithTooManyFields) {
    expect_csv_error("a,b\n1,2\n3,4,5\n", 3);
}

TEST(CsvTest, RejectsBlankLineInTheMiddle) {
    const InputError error = expect_input_error([] { parse_table("a\n1\n\n2\n"); }, kCsvFile, 3);
    EXPECT_TRUE(contains(error.what(), "blank line")) << error.what();
}

TEST(CsvTest, RejectsBlankLineBeforeHeader) {
    expect_csv_error("\na\n1\n", 1);
}

TEST(CsvTest, RejectsNulByte) {
    const InputError error =
        expect_input_error([] { parse_table(std::string("a\n1\n2\0\n", 7)); }, kCsvFile, 3);
    EXPECT_TRUE(contains(error.what(), "0x00")) << error.what();
}

TEST(CsvTest, RejectsOtherControlCharacters) {
    expect_csv_error("a\n1\x01\n", 2);
    expect_csv_error("a\x1b\n1\n", 1);
}

class BadNumberTest : public testing::TestWithParam<std::string> {};

TEST_P(BadNumberTest, IsRejectedNamingLineAndColumn) {
    const InputError error = expect_input_error(
        [this] { parse_table("a, y\n1, 2\n3, " + GetParam() + "\n"); }, kCsvFile, 3, "column 'y'");
    const std::string found = GetParam().empty() ? "an empty field" : "'" + GetParam() + "'";
    EXPECT_TRUE(contains(error.what(), "expected a finite number, found " + found)) << error.what();
}

INSTANTIATE_TEST_SUITE_P(NotCompleteFiniteNumbers, BadNumberTest,
                         testing::Values("nan", "NaN", "-nan", "inf", "-inf", "infinity", "1.2.3",
                                         "", "abc", "1e999", "1e-400", "0x10", "1 2", "2a", "--1",
                                         "+-1", "++1", "1e"));

TEST(CsvTest, QuotesOnlyTheStartOfALongBadField) {
    const InputError error = expect_input_error(
        [] { parse_table("a\n" + std::string(1000, 'z') + "\n"); }, kCsvFile, 2, "column 'a'");
    EXPECT_LT(std::string(error.what()).size(), 200u) << error.what();
}

// Split at every comma, a quoted name kept its quotes (then "column 'x' missing from the
// header") and a quoted "1,5" made two fields (then a field count); now both say why.
TEST(CsvTest, RejectsQuotedFieldsNamingTheColumn) {
    const InputError name =
        expect_input_error([] { parse_table("\"a\", b\n1, 2\n"); }, kCsvFile, 1, "column 1");
    EXPECT_TRUE(contains(name.what(), "quoted fields are not read")) << name.what();
    expect_input_error([] { parse_table("a, b, c\n1, \"1,5\", 2\n"); }, kCsvFile, 2, "column 'b'");
}

TEST(CsvTest, ColumnLookupNamesMissingColumn) {
    const CsvTable table = parse_table("a\n1\n");
    expect_input_error([&] { table.column("b"); }, kCsvFile, 1, "column 'b'");
}

// ---- CSV files: max_rows ----

TEST(CsvTest, MaxRowsReadsOnlyTheFirstRows) {
    const CsvTable table = parse_table("a\n1\n2\n3\nnot read\n", 2);
    EXPECT_EQ(table.rows, (std::vector<std::vector<double>>{{1}, {2}}));
}

TEST(CsvTest, MaxRowsEqualToRowCountIsAccepted) {
    EXPECT_EQ(parse_table("a\n1\n2\n\n", 2).rows.size(), 2u);
}

TEST(CsvTest, MaxRowsBeyondRowCountIsRejected) {
    const InputError error = expect_input_error([] { parse_table("a\n1\n2\n", 5); }, kCsvFile, 0);
    EXPECT_TRUE(contains(error.what(), "first 5")) << error.what();
    EXPECT_TRUE(contains(error.what(), "only 2")) << error.what();
}

TEST(CsvTest, MaxRowsZeroIsRejected) {
    const InputError error = expect_input_error([] { parse_table("a\n1\n", 0); }, kCsvFile, 0);
    EXPECT_TRUE(contains(error.what(), "max_rows")) << error.what();
}

// ---- CSV files on disk ----

TEST(CsvFileTest, ReadsFileUnderItsPath) {
    const TempDir dir;
    const fs::path file = dir.write("t.csv", "a,b\n1,2\n");
    const CsvTable table = read_csv(file);
    EXPECT_EQ(table.file, file.string());
    EXPECT_EQ(table.rows[0], (std::vector<double>{1, 2}));
}

TEST(CsvFileTest, ErrorsNameTheFilePath) {
    const TempDir dir;
    const fs::path file = dir.write("t.csv", "a,b\n1,2\n3,x\n");
    expect_input_error([&] { read_csv(file); }, file.string(), 3, "column 'b'");
}

TEST(CsvFileTest, MissingFileCannotBeOpened) {
    const TempDir dir;
    const std::string missing = (dir.path() / "missing.csv").string();
    const InputError error = expect_input_error([&] { read_csv(missing); }, missing, 0);
    EXPECT_TRUE(contains(error.what(), "cannot open file")) << error.what();
}

TEST(CsvFileTest, DirectoryCannotBeOpened) {
    const TempDir dir;
    expect_input_error([&] { read_csv(dir.path()); }, dir.path().string(), 0);
}

TEST(CsvFileTest, UnreadableFileCannotBeOpened) {
    const TempDir dir;
    const fs::path file = dir.write("locked.csv", "a\n1\n");
    fs::permissions(file, fs::perms::none);
    if (std::ifstream(file)) GTEST_SKIP() << "running with permission to read any file (root)";
    const InputError error = expect_input_error([&] { read_csv(file); }, file.string(), 0);
    EXPECT_TRUE(contains(error.what(), "cannot open file")) << error.what();
}

TEST(CsvFileTest, FileLargerThanTwoGibibytesIsRefusedBeforeReading) {
    const TempDir dir;
    const fs::path file = dir.write("huge.csv", "");
    fs::resize_file(file, (std::uintmax_t{2} << 30) + 1);  // sparse: takes no disk space
    const InputError error = expect_input_error([&] { read_csv(file); }, file.string(), 0);
    EXPECT_TRUE(contains(error.what(), "2 GiB")) << error.what();
}

// ---- Datasets ----

constexpr const char* kSmallStructure = "x x_prec\ny 0.5\na\nb\n\nx y\n";
constexpr const char* kSmallCsv =
    "b, x_prec, a, y, x\n"
    "1, 0.1, 2, 3, 4\n"
    "5, 0.2, 6, 7, 8\n";

TEST(DatasetFromFilesTest, BuildsInputsOutputsAndPrecisions) {
    const Dataset dataset = make_dataset(parse(kSmallStructure), parse_table(kSmallCsv));
    EXPECT_EQ(dataset.input_names, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(dataset.output_names, (std::vector<std::string>{"x", "y"}));
    ASSERT_EQ(dataset.groups.size(), 1u);
    EXPECT_EQ(dataset.groups[0].outputs, (std::vector<std::size_t>{0, 1}));
    ASSERT_EQ(dataset.size(), 2u);
    EXPECT_EQ(dataset.inputs(1, 0), 6.0);  // a
    EXPECT_EQ(dataset.inputs(1, 1), 5.0);  // b
    EXPECT_EQ(dataset.outputs(0, 0), 4.0);
    EXPECT_EQ(dataset.outputs(0, 1), 3.0);
    EXPECT_EQ(dataset.precisions(1, 0), 0.2);
    EXPECT_EQ(dataset.precisions(1, 1), 0.5);
}

TEST(DatasetFromFilesTest, GroupIndicesFollowOutputNames) {
    const Dataset dataset =
        make_dataset(parse("a\nx 1\ny 1\nz 1\n\ny\nz x\n"), parse_table("x,y,z,a\n1,2,3,4\n"));
    EXPECT_EQ(dataset.output_names, (std::vector<std::string>{"y", "z", "x"}));
    EXPECT_EQ(dataset.groups[0].outputs, (std::vector<std::size_t>{0}));
    EXPECT_EQ(dataset.groups[1].outputs, (std::vector<std::size_t>{1, 2}));
    EXPECT_EQ(dataset.outputs(0, 2), 1.0);
}

TEST(DatasetFromFilesTest, InputPrecisionColumnIsNotRequired) {
    const Dataset dataset = make_dataset(parse("a a_prec\nx 1\n\nx\n"), parse_table("a,x\n1,2\n"));
    EXPECT_EQ(dataset.inputs(0, 0), 1.0);
}

TEST(DatasetFromFilesTest, RejectsInputMissingFromHeader) {
    const InputError error = expect_input_error(
        [] { make_dataset(parse("a\nq\nx 1\n\nx\n"), parse_table("a,x\n1,2\n")); }, kCsvFile, 1,
        "column 'q'");
    EXPECT_TRUE(contains(error.what(), "declared in the structure file structure.txt (line 2)"))
        << error.what();
}

TEST(DatasetFromFilesTest, RejectsOutputMissingFromHeader) {
    expect_input_error([] { make_dataset(parse("a\nx 1\n\nx\n"), parse_table("a\n1\n")); },
                       kCsvFile, 1, "column 'x'");
}

TEST(DatasetFromFilesTest, RejectsMissingPrecisionColumn) {
    const InputError error = expect_input_error(
        [] { make_dataset(parse("a\nx x_prec\n\nx\n"), parse_table("a,x\n1,2\n")); }, kCsvFile, 1,
        "column 'x_prec'");
    EXPECT_TRUE(contains(error.what(), "precision of output 'x'")) << error.what();
}

class BadPrecisionValueTest : public testing::TestWithParam<std::string> {};

TEST_P(BadPrecisionValueTest, IsRejectedNamingRowLineAndColumn) {
    const CsvTable table = parse_table("a, x, x_prec\n1, 2, 0.1\n3, 4, " + GetParam() + "\n");
    const InputError error = expect_input_error(
        [&] { make_dataset(parse("a\nx x_prec\n\nx\n"), table); }, kCsvFile, 3, "column 'x_prec'");
    EXPECT_TRUE(contains(error.what(), "> 0")) << error.what();
}

INSTANTIATE_TEST_SUITE_P(ZeroOrNegative, BadPrecisionValueTest, testing::Values("0", "-0", "-0.1"));

TEST(DatasetFromFilesTest, RejectsNonFinitePrecisionInHandBuiltTable) {
    CsvTable table = parse_table("a,x,x_prec\n1,2,0.1\n");
    table.rows[0][2] = std::numeric_limits<double>::infinity();
    expect_input_error([&] { make_dataset(parse("a\nx x_prec\n\nx\n"), table); }, kCsvFile, 2,
                       "column 'x_prec'");
}

// Beyond kLargestDataMagnitude a distance between points could overflow its float (learn
// crashed on 1e155). Refused on the value's line and column, inputs and outputs alike, while
// a precision column and a column nobody declared may hold anything finite.
TEST(DatasetFromFilesTest, RejectsInputsAndOutputsBeyondTheLargestMagnitude) {
    const Structure structure = parse("a\nx x_prec\n\nx\n");
    const InputError input = expect_input_error(
        [&] { make_dataset(structure, parse_table("a, x, x_prec\n1, 2, 0.1\n-1e155, 4, 0.1\n")); },
        kCsvFile, 3, "column 'a'");
    EXPECT_TRUE(contains(input.what(), "-1e+155")) << input.what();
    expect_input_error(
        [&] { make_dataset(structure, parse_table("a, x, x_prec\n1, 1.5e30, 0.1\n")); }, kCsvFile,
        2, "column 'x'");
    const Dataset edge = make_dataset(
        structure, parse_table("a, x, x_prec, z\n-1e30, 1e30, 1e300, 1e300\n0, 0, 0.1, 1\n"));
    EXPECT_EQ(edge.inputs(0, 0), -1e30);
    EXPECT_EQ(edge.precisions(0, 0), 1e300);
}

TEST(DatasetFromFilesTest, ValidateRefusesAHandBuiltValueBeyondTheLargestMagnitude) {
    Dataset data = make_dataset(parse("a\nx 0.1\n\nx\n"), parse_table("a,x\n1,2\n"));
    data.outputs(0, 0) = 2e30;
    EXPECT_THROW(data.validate(), std::invalid_argument);
}

TEST(CsvTest, ANumberBeyondADoubleIsNamedSo) {
    const InputError error =
        expect_input_error([] { parse_table("a\n1e-400\n"); }, kCsvFile, 2, "column 'a'");
    EXPECT_TRUE(contains(error.what(), "'1e-400', beyond the range of a double")) << error.what();
}

TEST(DatasetFromFilesTest, SelectColumnsInGivenOrder) {
    const Eigen::MatrixXd selected = select_columns(parse_table(kSmallCsv), {"x", "b"});
    ASSERT_EQ(selected.rows(), 2);
    ASSERT_EQ(selected.cols(), 2);
    EXPECT_EQ(selected(0, 0), 4.0);
    EXPECT_EQ(selected(1, 1), 5.0);
}

TEST(DatasetFromFilesTest, SelectColumnsRejectsMissingColumn) {
    expect_input_error(
        [] {
            select_columns(parse_table(kSmallCsv), {"a", "q"});
        },
        kCsvFile, 1, "column 'q'");
}

TEST(DatasetFromFilesTest, ReadDatasetFromFiles) {
    const TempDir dir;
    const fs::path structure = dir.write("s.txt", kSmallStructure);
    const fs::path csv = dir.write("d.csv", kSmallCsv);
    EXPECT_EQ(read_dataset(csv, structure).size(), 2u);
    EXPECT_EQ(read_dataset(csv, structure, 1).size(), 1u);
    expect_input_error([&] { read_dataset(csv, structure, 3); }, csv.string(), 0);
}

// ---- The arm-2016 data of the paper ----

class ArmDataTest : public testing::Test {
  protected:
    void SetUp() override {
        COCOTTE_SKIP_WITHOUT_ARM_DATA();
        csv_ = test_support::arm_file("training.csv");
        structure_ = test_support::arm_file("structure.txt");
    }
    fs::path csv_;
    fs::path structure_;
};

TEST_F(ArmDataTest, Reads300PointsWith14InputsAnd3Outputs) {
    const Dataset dataset = read_dataset(csv_, structure_);
    ASSERT_EQ(dataset.size(), 300u);
    ASSERT_EQ(dataset.input_count(), 14u);
    EXPECT_EQ(dataset.input_names.front(), "q0_0");
    EXPECT_EQ(dataset.input_names.back(), "q1_6");
    EXPECT_EQ(dataset.output_names, (std::vector<std::string>{"x", "y", "z"}));
    ASSERT_EQ(dataset.groups.size(), 1u);
    EXPECT_EQ(dataset.groups[0].outputs, (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(dataset.inputs(0, 0), 0.896708);
    EXPECT_EQ(dataset.inputs(0, 7), 0.278554);
    EXPECT_EQ(dataset.outputs(0, 0), -0.00398914);
    EXPECT_EQ(dataset.outputs(0, 1), 0.409391);
    EXPECT_EQ(dataset.outputs(0, 2), 0.00372924);
    EXPECT_EQ(dataset.precisions(0, 0), 0.0282817);
    EXPECT_EQ(dataset.precisions(1, 2), 0.0276508);
}

TEST_F(ArmDataTest, MaxRowsReadsTheFirstPoints) {
    const Dataset dataset = read_dataset(csv_, structure_, 10);
    ASSERT_EQ(dataset.size(), 10u);
    EXPECT_EQ(dataset.inputs(1, 0), 0.653044);
}

TEST_F(ArmDataTest, MaxRowsBeyondTheFileNamesItsRowCount) {
    const InputError error =
        expect_input_error([&] { read_dataset(csv_, structure_, 301); }, csv_.string(), 0);
    EXPECT_TRUE(contains(error.what(), "only 300")) << error.what();
}

// ---- Writing ----

TEST(WriteFileTest, WritesAndReplacesWithoutLeavingTemporaryFiles) {
    const TempDir dir;
    const fs::path file = dir.path() / "out.csv";
    write_file_atomically(file, "first\n");
    EXPECT_EQ(read_text(file), "first\n");
    write_file_atomically(file, std::string("second\0", 7));
    EXPECT_EQ(read_text(file), std::string("second\0", 7));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(WriteFileTest, MissingDirectoryThrowsNamingThePath) {
    const TempDir dir;
    const fs::path file = dir.path() / "no-such-dir" / "out.csv";
    try {
        write_file_atomically(file, "text");
        ADD_FAILURE() << "expected std::runtime_error";
    } catch (const std::runtime_error& error) {
        EXPECT_TRUE(contains(error.what(), file.string())) << error.what();
    }
}

TEST(WriteFileTest, FailedRenameRemovesTheTemporaryFile) {
    const TempDir dir;
    const fs::path target = dir.path() / "occupied";
    fs::create_directories(target / "child");  // a non-empty directory cannot be replaced
    EXPECT_THROW(write_file_atomically(target, "text"), std::runtime_error);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
    EXPECT_TRUE(fs::is_directory(target));
}

// A rename over a device or pipe would replace the device by a file (as root, `-o /dev/null`
// once turned /dev/null into a regular file): such a target is written in place. A FIFO stands
// for the device here; its reader is open first, so the write does not wait for one.
TEST(WriteFileTest, APipeIsWrittenInPlaceAndStaysAPipe) {
    const TempDir dir;
    const fs::path pipe = dir.path() / "pipe";
    ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
    const int reader = open(pipe.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    write_file_atomically(pipe, "through the pipe\n");
    char buffer[64] = {};
    const ssize_t got = read(reader, buffer, sizeof buffer - 1);
    close(reader);
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(pipe))) << "the pipe was replaced by a file";
    EXPECT_EQ(std::string(buffer, got > 0 ? static_cast<std::size_t>(got) : 0),
              "through the pipe\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(WriteFileTest, ASymlinkKeepsPointingAtTheFileItReplaces) {
    const TempDir dir;
    const fs::path target = dir.path() / "model.json";
    const fs::path link = dir.path() / "latest.json";
    write_file_atomically(target, "old\n");
    fs::create_symlink(target.filename(), link);
    write_file_atomically(link, "new\n");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link))) << "the symlink became a copy";
    EXPECT_EQ(read_text(target), "new\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

TEST(WriteFileTest, ADirectoryIsRefusedByName) {
    const TempDir dir;
    try {
        write_file_atomically(dir.path(), "text");
        ADD_FAILURE() << "expected std::runtime_error";
    } catch (const std::runtime_error& error) {
        EXPECT_TRUE(contains(error.what(), "is a directory")) << error.what();
    }
}

// ---- format_double ----

double parse_back(const std::string& text) {
    return parse_table("v\n" + text + "\n").rows.at(0).at(0);
}

class FormatDoubleTest : public testing::TestWithParam<double> {};

TEST_P(FormatDoubleTest, RoundTripsThroughTheCsvReader) {
    const double value = GetParam();
    const double back = parse_back(format_double(value));
    EXPECT_EQ(back, value) << format_double(value);
    EXPECT_EQ(std::signbit(back), std::signbit(value)) << format_double(value);
}

INSTANTIATE_TEST_SUITE_P(
    AwkwardValues, FormatDoubleTest,
    testing::Values(0.1, 0.2 + 0.1, 1.0 / 3.0, 1e-300, -0.0, 0.0, 1e300, -2.5e-8,
                    std::numeric_limits<double>::denorm_min(), 4.9406564584124654e-320,
                    -std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                    std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                    std::numeric_limits<double>::epsilon(), 123456789012345678.0));

TEST(FormatDoubleTextTest, UsesTheShortestText) {
    EXPECT_EQ(format_double(0.1), "0.1");
    EXPECT_EQ(format_double(-0.0), "-0");
    EXPECT_EQ(format_double(2.0), "2");
    EXPECT_EQ(format_double(1e-300), "1e-300");
    EXPECT_EQ(format_double(0.30000000000000004), "0.30000000000000004");
}

}  // namespace
}  // namespace cocotte
