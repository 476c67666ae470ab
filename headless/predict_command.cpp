// `cocotte predict`: the skill and the predicted outputs for every row of a CSV.
#include <cocotte/io.hpp>
#include <cocotte/model_file.hpp>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "file_roles.hpp"

namespace cocotte::cli {
namespace {

struct PredictArguments {
    std::string model;
    std::string data;
    std::string structure;
    std::string output;
};

// The skill column of each group: model_<its outputs>, e.g. model_y. A name already taken in the
// file (an input called model_y, an output, an earlier group's column: outputs a_b and a, b) gets
// the first free suffix _2, _3, ..., so the header never names a column twice (our own CSV
// reader refuses such a file), and the renaming is said on stdout.
std::vector<std::string> skill_columns(const Model& model) {
    std::set<std::string> taken(model.input_names.begin(), model.input_names.end());
    taken.insert(model.output_names.begin(), model.output_names.end());
    std::vector<std::string> columns;
    for (const auto& group : model.groups) {
        std::string name = "model";
        for (std::size_t index : group.outputs) name += "_" + model.output_names[index];
        std::string column = name;
        for (int suffix = 2; taken.count(column) > 0; ++suffix) {
            column = name + "_" + std::to_string(suffix);
        }
        if (column != name) {
            std::cout << "the skill column " << name << " is named " << column << ": " << name
                      << " is already a column\n";
        }
        taken.insert(column);
        columns.push_back(column);
    }
    return columns;
}

void check_structure_inputs(const Structure& structure, const Model& model) {
    const auto inputs = structure.input_names();
    if (inputs != model.input_names) {
        std::string expected;
        for (const auto& name : model.input_names) expected += (expected.empty() ? "" : " ") + name;
        throw InputError(structure.file, 0, "",
                         "its inputs differ from the model's (expected: " + expected + ")");
    }
}

int run_predict(const PredictArguments& arguments) {
    refuse_overwriting({{"--model", arguments.model},
                        {"--data", arguments.data},
                        {"--structure", arguments.structure}},
                       {{"-o", arguments.output}});
    const Model model = load_model(arguments.model);
    if (!arguments.structure.empty()) {
        check_structure_inputs(read_structure(arguments.structure), model);
    }
    const CsvTable table = read_csv(arguments.data);
    const Eigen::MatrixXd inputs = select_columns(table, model.input_names);
    const Prediction prediction = model.predict(inputs);

    std::ostringstream csv;
    std::string header;
    for (const auto& name : model.input_names) header += (header.empty() ? "" : ", ") + name;
    for (const auto& name : model.output_names) header += ", " + name;
    for (const auto& column : skill_columns(model)) header += ", " + column;
    csv << header << "\n";
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        for (Eigen::Index c = 0; c < inputs.cols(); ++c) {
            csv << (c == 0 ? "" : ", ") << format_double(inputs(i, c));
        }
        for (Eigen::Index c = 0; c < prediction.outputs.cols(); ++c) {
            csv << ", " << format_double(prediction.outputs(i, c));
        }
        for (const auto& skills : prediction.skills) csv << ", " << skills[i];
        csv << "\n";
    }
    write_file_atomically(arguments.output, csv.str());
    std::cout << "predicted " << inputs.rows() << " rows into " << arguments.output << "\n";
    return kExitSuccess;
}

}  // namespace

Command add_predict_command(CLI::App& app) {
    auto arguments = std::make_shared<PredictArguments>();
    app.add_option("--model", arguments->model, "model file written by `cocotte learn`")
        ->required();
    app.add_option("--data", arguments->data, "CSV with the model's input columns")->required();
    app.add_option("--structure", arguments->structure,
                   "structure file; when given, its inputs must be the model's");
    app.add_option("-o,--output", arguments->output, "CSV to write")->required();
    return [arguments] { return run_predict(*arguments); };
}

}  // namespace cocotte::cli
