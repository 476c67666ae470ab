// The empty shape of a dataset with one output in one group, for a scene to fill row by row.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <cocotte/dataset.hpp>

namespace cocotte::scenes {

inline Dataset one_output_dataset(std::vector<std::string> input_names, std::string output_name,
                                  std::size_t points) {
    Dataset dataset;
    const auto rows = static_cast<Eigen::Index>(points);
    dataset.inputs.resize(rows, static_cast<Eigen::Index>(input_names.size()));
    dataset.outputs.resize(rows, 1);
    dataset.precisions.resize(rows, 1);
    dataset.input_names = std::move(input_names);
    dataset.output_names = {std::move(output_name)};
    dataset.groups = {OutputGroup{{0}}};
    return dataset;
}

}  // namespace cocotte::scenes
