// `cocotte evaluate`: per output dimension, total complexity and the share of test points
// predicted outside their precision.
#include <algorithm>
#include <cmath>
#include <cocotte/explained.hpp>
#include <cocotte/io.hpp>
#include <cocotte/model_file.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"

namespace cocotte::cli {
namespace {

struct EvaluateArguments {
    std::string model;
    std::string data;
    std::string structure;
    std::string points;  // empty: all rows
    bool json = false;
};

struct DimensionScore {
    std::string name;
    int total_complexity = 0;
    std::size_t errors = 0;
    std::size_t points = 0;
    double error_rate() const { return points ? static_cast<double>(errors) / points : 0.0; }
};

struct GroupScore {
    std::vector<std::string> outputs;
    std::size_t models = 0;
    std::vector<DimensionScore> dimensions;
};

std::vector<GroupScore> score(const Model& model, const Dataset& data,
                              const Eigen::MatrixXd& inputs, const std::string& structure_file) {
    const Prediction prediction = model.predict(inputs);
    std::vector<GroupScore> groups;
    for (const auto& group : model.groups) {
        GroupScore result;
        result.models = group.skills.size();
        for (std::size_t t = 0; t < group.outputs.size(); ++t) {
            const std::size_t model_output = group.outputs[t];
            const std::string& name = model.output_names[model_output];
            const auto found = std::find(data.output_names.begin(), data.output_names.end(), name);
            if (found == data.output_names.end()) {
                throw InputError(structure_file, 0, "output '" + name + "'",
                                 "the model predicts it but the structure file does not declare "
                                 "it in an output group");
            }
            const auto column = static_cast<Eigen::Index>(found - data.output_names.begin());
            DimensionScore dimension{name, group.total_complexity(t), 0, data.size()};
            // The learner's own rule, so a training point it called explained is no error here.
            for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
                const double error =
                    normalised_error(prediction.outputs(i, static_cast<Eigen::Index>(model_output)),
                                     data.outputs(i, column), data.precisions(i, column));
                if (!explains(error)) ++dimension.errors;
            }
            result.outputs.push_back(name);
            result.dimensions.push_back(dimension);
        }
        groups.push_back(std::move(result));
    }
    return groups;
}

void print_json(const std::vector<GroupScore>& groups) {
    nlohmann::ordered_json document;
    document["groups"] = nlohmann::ordered_json::array();
    for (const auto& group : groups) {
        nlohmann::ordered_json entry;
        entry["outputs"] = group.outputs;
        entry["models"] = group.models;
        entry["dimensions"] = nlohmann::ordered_json::array();
        for (const auto& d : group.dimensions) {
            nlohmann::ordered_json dimension;
            dimension["name"] = d.name;
            dimension["total_complexity"] = d.total_complexity;
            dimension["errors"] = d.errors;
            dimension["points"] = d.points;
            dimension["error_rate"] = d.error_rate();
            entry["dimensions"].push_back(dimension);
        }
        document["groups"].push_back(entry);
    }
    std::cout << document.dump() << "\n";
}

void print_table(const std::vector<GroupScore>& groups) {
    for (const auto& group : groups) {
        std::string outputs;
        for (const auto& name : group.outputs) outputs += " " + name;
        std::printf("group%s: %zu models\n", outputs.c_str(), group.models);
        std::printf("  %-12s %16s %8s %8s %10s\n", "output", "total complexity", "errors", "points",
                    "error rate");
        for (const auto& d : group.dimensions) {
            std::printf("  %-12s %16d %8zu %8zu %9.2f%%\n", d.name.c_str(), d.total_complexity,
                        d.errors, d.points, 100.0 * d.error_rate());
        }
    }
}

int run_evaluate(const EvaluateArguments& arguments) {
    const Model model = load_model(arguments.model);
    const Structure structure = read_structure(arguments.structure);
    const std::optional<std::size_t> rows = parse_row_count(arguments.points);
    const CsvTable table = read_csv(arguments.data, rows);
    const Dataset data = make_dataset(structure, table);
    const Eigen::MatrixXd inputs = select_columns(table, model.input_names);
    const auto groups = score(model, data, inputs, structure.file);
    if (arguments.json) {
        print_json(groups);
    } else {
        print_table(groups);
    }
    return kExitSuccess;
}

}  // namespace

Command add_evaluate_command(CLI::App& app) {
    auto arguments = std::make_shared<EvaluateArguments>();
    app.add_option("--model", arguments->model, "model file written by `cocotte learn`")
        ->required();
    app.add_option("--data", arguments->data, "test CSV with inputs and outputs")->required();
    app.add_option("--structure", arguments->structure,
                   "structure file of the test CSV (precisions as columns or constants)")
        ->required();
    app.add_option("--points", arguments->points, "use the first N data rows");
    app.add_flag("--json", arguments->json, "print the result as one JSON object");
    return [arguments] { return run_evaluate(*arguments); };
}

}  // namespace cocotte::cli
