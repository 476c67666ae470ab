// `cocotte predict`: the skill and the predicted outputs for every row of a CSV.
#include <cocotte/io.hpp>
#include <cocotte/model_file.hpp>
#include <iostream>
#include <memory>
#include <sstream>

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

std::string skill_column(const Model& model, const GroupModel& group) {
    std::string name = "model";
    for (std::size_t index : group.outputs) name += "_" + model.output_names[index];
    return name;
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
    for (const auto& group : model.groups) header += ", " + skill_column(model, group);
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
