// Writing a Dataset back as CSV and structure text, every value read back exactly.
#include <cocotte/io.hpp>

#include <array>
#include <charconv>
#include <system_error>
#include <unordered_set>

namespace cocotte {

std::string format_double(double value) {
    // The longest shortest form, "-2.2250738585072014e-308", has 24 characters.
    std::array<char, 32> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (error != std::errc()) throw std::logic_error("format_double: buffer too small");
    return std::string(buffer.data(), end);
}

std::string format_csv(const Dataset& dataset) {
    dataset.validate();
    std::vector<std::string> header = dataset.input_names;
    for (const std::string& output : dataset.output_names) {
        header.push_back(output);
        header.push_back(output + "_prec");
    }
    // A reader would refuse the duplicate header, so refuse to write it.
    std::unordered_set<std::string> seen;
    for (const std::string& name : header) {
        if (!seen.insert(name).second) {
            throw std::invalid_argument("format_csv: column '" + name +
                                        "' would appear twice in the header");
        }
    }
    std::string text;
    for (std::size_t c = 0; c < header.size(); ++c) text += (c == 0 ? "" : ", ") + header[c];
    text += "\n";
    for (Eigen::Index row = 0; row < dataset.inputs.rows(); ++row) {
        for (Eigen::Index c = 0; c < dataset.inputs.cols(); ++c) {
            text += (c == 0 ? "" : ", ") + format_double(dataset.inputs(row, c));
        }
        for (Eigen::Index c = 0; c < dataset.outputs.cols(); ++c) {
            text += ", " + format_double(dataset.outputs(row, c));
            text += ", " + format_double(dataset.precisions(row, c));
        }
        text += "\n";
    }
    return text;
}

std::string format_structure(const Dataset& dataset) {
    dataset.validate();
    std::string text;
    for (const std::string& input : dataset.input_names) text += input + "\n";
    for (const std::string& output : dataset.output_names) {
        text += output + " " + output + "_prec\n";
    }
    text += "\n";
    for (const OutputGroup& group : dataset.groups) {
        for (std::size_t k = 0; k < group.outputs.size(); ++k) {
            text += (k == 0 ? "" : " ") + dataset.output_names.at(group.outputs[k]);
        }
        text += "\n";
    }
    return text;
}

}  // namespace cocotte
