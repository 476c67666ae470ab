// format_csv and format_structure: what they write reads back (read_structure, parse_csv,
// make_dataset) as the same dataset, value for value.
#include <cocotte/io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace cocotte {
namespace {

Dataset two_group_dataset() {
    Dataset data;
    data.input_names = {"a", "b"};
    data.output_names = {"y", "z", "w"};
    data.groups = {OutputGroup{{0, 1}}, OutputGroup{{2}}};
    data.inputs.resize(3, 2);
    data.inputs << 0.1, -2.5, 1.0 / 3.0, 1e-300, std::nextafter(1.0, 2.0), -0.0;
    data.outputs.resize(3, 3);
    data.outputs << 1, 2, 3, 0.30000000000000004, -7.25e12, 5e-324, 4, 5, 6;
    data.precisions.resize(3, 3);
    data.precisions << 0.05, 0.1, 1, 0.05, 0.2, 2, 0.015, 0.3, 3;
    return data;
}

TEST(SceneIo, CsvAndStructureRoundTripExactly) {
    const Dataset data = two_group_dataset();
    const std::string csv = format_csv(data);
    const std::string structure = format_structure(data);
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "a, b, y, y_prec, z, z_prec, w, w_prec");
    EXPECT_EQ(structure, "a\nb\ny y_prec\nz z_prec\nw w_prec\n\ny z\nw\n");

    const Dataset back =
        make_dataset(parse_structure(structure, "structure.txt"), parse_csv(csv, "data.csv"));
    EXPECT_EQ(back.input_names, data.input_names);
    EXPECT_EQ(back.output_names, data.output_names);
    ASSERT_EQ(back.groups.size(), 2u);
    EXPECT_EQ(back.groups[0].outputs, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(back.groups[1].outputs, (std::vector<std::size_t>{2}));
    EXPECT_EQ(back.inputs, data.inputs);
    EXPECT_EQ(back.outputs, data.outputs);
    EXPECT_EQ(back.precisions, data.precisions);
    EXPECT_EQ(format_csv(back), csv);
}

TEST(SceneIo, ACollidingPrecisionColumnIsRefused) {
    Dataset data = two_group_dataset();
    data.input_names[1] = "y_prec";
    EXPECT_THROW(format_csv(data), std::invalid_argument);
}

TEST(SceneIo, AnInvalidDatasetIsRefused) {
    Dataset data = two_group_dataset();
    data.precisions(0, 0) = 0.0;
    EXPECT_THROW(format_csv(data), std::invalid_argument);
    EXPECT_THROW(format_structure(data), std::invalid_argument);
}

}  // namespace
}  // namespace cocotte
