// Tests of Dataset: validate's shape and value checks, head and subset, the row copy.
#include <cocotte/dataset.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace cocotte {
namespace {

// Three points, inputs (a, b), outputs (x, y) in one group; values encode their position.
Dataset three_points() {
    Dataset dataset;
    dataset.input_names = {"a", "b"};
    dataset.output_names = {"x", "y"};
    dataset.groups = {OutputGroup{{0, 1}}};
    dataset.inputs.resize(3, 2);
    dataset.inputs << 0, 1, 10, 11, 20, 21;
    dataset.outputs.resize(3, 2);
    dataset.outputs << 100, 101, 110, 111, 120, 121;
    dataset.precisions.resize(3, 2);
    dataset.precisions << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
    return dataset;
}

// Expects validate() to refuse `dataset` with a message that contains `part`.
void expect_invalid(const Dataset& dataset, const std::string& part) {
    try {
        dataset.validate();
        ADD_FAILURE() << "expected std::invalid_argument mentioning \"" << part << "\"";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
    }
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

TEST(DatasetValidateTest, AcceptsConsistentDataset) {
    EXPECT_NO_THROW(three_points().validate());
    EXPECT_EQ(three_points().size(), 3u);
    EXPECT_EQ(three_points().input_count(), 2u);
}

TEST(DatasetValidateTest, AcceptsEmptyDatasetWithColumns) {
    EXPECT_NO_THROW(three_points().head(0).validate());
}

TEST(DatasetValidateTest, RejectsOutputRowsDifferentFromInputRows) {
    Dataset dataset = three_points();
    dataset.outputs.conservativeResize(2, 2);
    expect_invalid(dataset, "output rows");
}

TEST(DatasetValidateTest, RejectsPrecisionRowsDifferentFromInputRows) {
    Dataset dataset = three_points();
    dataset.precisions.conservativeResize(4, 2);
    expect_invalid(dataset, "precision rows");
}

TEST(DatasetValidateTest, RejectsPrecisionColumnsDifferentFromOutputColumns) {
    Dataset dataset = three_points();
    dataset.precisions.conservativeResize(3, 1);
    expect_invalid(dataset, "precision columns");
}

TEST(DatasetValidateTest, RejectsInputNamesDifferentFromInputColumns) {
    Dataset dataset = three_points();
    dataset.input_names.push_back("c");
    expect_invalid(dataset, "input names");
}

TEST(DatasetValidateTest, RejectsOutputNamesDifferentFromOutputColumns) {
    Dataset dataset = three_points();
    dataset.output_names.pop_back();
    expect_invalid(dataset, "output names");
}

TEST(DatasetValidateTest, RejectsEmptyGroup) {
    Dataset dataset = three_points();
    dataset.groups.push_back(OutputGroup{});
    expect_invalid(dataset, "output group 1 is empty");
}

TEST(DatasetValidateTest, RejectsGroupIndexOutOfRange) {
    Dataset dataset = three_points();
    dataset.groups = {OutputGroup{{0}}, OutputGroup{{2}}};
    expect_invalid(dataset, "refers to output 2");
}

TEST(DatasetValidateTest, RejectsOutputInTwoGroups) {
    Dataset dataset = three_points();
    dataset.groups = {OutputGroup{{0, 1}}, OutputGroup{{1}}};
    expect_invalid(dataset, "output 'y' is in output groups 0 and 1");
}

TEST(DatasetValidateTest, RejectsOutputTwiceInOneGroup) {
    Dataset dataset = three_points();
    dataset.groups = {OutputGroup{{0, 0}}};
    expect_invalid(dataset, "output 'x'");
}

TEST(DatasetValidateTest, RejectsNonFiniteInput) {
    Dataset dataset = three_points();
    dataset.inputs(2, 1) = kNaN;
    expect_invalid(dataset, "input 'b' of point 2 is not finite");
}

TEST(DatasetValidateTest, RejectsNonFiniteOutput) {
    Dataset dataset = three_points();
    dataset.outputs(1, 0) = -kInfinity;
    expect_invalid(dataset, "output 'x' of point 1 is not finite");
}

TEST(DatasetValidateTest, RejectsZeroPrecision) {
    Dataset dataset = three_points();
    dataset.precisions(0, 1) = 0.0;
    expect_invalid(dataset, "precision of output 'y' of point 0");
}

TEST(DatasetValidateTest, RejectsNegativePrecision) {
    Dataset dataset = three_points();
    dataset.precisions(1, 0) = -0.1;
    expect_invalid(dataset, "precision of output 'x' of point 1");
}

TEST(DatasetValidateTest, RejectsNonFinitePrecision) {
    Dataset dataset = three_points();
    dataset.precisions(2, 0) = kNaN;
    expect_invalid(dataset, "precision of output 'x' of point 2");
    dataset.precisions(2, 0) = kInfinity;
    expect_invalid(dataset, "precision of output 'x' of point 2");
}

TEST(DatasetHeadTest, KeepsTheFirstPointsAndTheColumns) {
    const Dataset first = three_points().head(2);
    ASSERT_EQ(first.size(), 2u);
    EXPECT_EQ(first.input_names, three_points().input_names);
    EXPECT_EQ(first.output_names, three_points().output_names);
    EXPECT_EQ(first.groups[0].outputs, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(first.inputs(1, 1), 11.0);
    EXPECT_EQ(first.outputs(1, 0), 110.0);
    EXPECT_EQ(first.precisions(1, 1), 0.4);
    EXPECT_NO_THROW(first.validate());
}

TEST(DatasetHeadTest, WholeDatasetAndNoPoints) {
    EXPECT_EQ(three_points().head(3).size(), 3u);
    EXPECT_EQ(three_points().head(0).size(), 0u);
    EXPECT_EQ(three_points().head(0).outputs.cols(), 2);
}

TEST(DatasetHeadTest, RejectsMorePointsThanTheDatasetHas) {
    EXPECT_THROW(three_points().head(4), std::out_of_range);
}

TEST(DatasetSubsetTest, TakesPointsInTheGivenOrder) {
    const Dataset selected = three_points().subset({2, 0, 2});
    ASSERT_EQ(selected.size(), 3u);
    EXPECT_EQ(selected.inputs(0, 0), 20.0);
    EXPECT_EQ(selected.inputs(1, 0), 0.0);
    EXPECT_EQ(selected.outputs(2, 1), 121.0);
    EXPECT_EQ(selected.precisions(0, 1), 0.6);
    EXPECT_EQ(selected.output_names, three_points().output_names);
    EXPECT_NO_THROW(selected.validate());
}

TEST(DatasetSubsetTest, EmptySelection) {
    const Dataset selected = three_points().subset({});
    EXPECT_EQ(selected.size(), 0u);
    EXPECT_EQ(selected.inputs.cols(), 2);
}

TEST(DatasetSubsetTest, RejectsIndexOutOfRange) {
    EXPECT_THROW(three_points().subset({0, 3}), std::out_of_range);
}

TEST(Dataset, InputRowCopiesOnePointsInputsInOrder) {
    const Dataset dataset = three_points();
    EXPECT_EQ(dataset.input_row(1), (std::vector<double>{10, 11}));
    std::vector<double> reused{9, 9, 9};
    dataset.input_row(2, reused);
    EXPECT_EQ(reused, (std::vector<double>{20, 21}));
}

}  // namespace
}  // namespace cocotte
