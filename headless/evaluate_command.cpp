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

#include <cocotte/run/evaluation.hpp>
#include "arguments.hpp"
#include "commands.hpp"
#include "file_roles.hpp"

namespace cocotte::cli {
namespace {

using run::GroupScore;
using run::MissedValue;

struct EvaluateArguments {
    std::string model;
    std::string data;
    std::string structure;
    std::string points;  // empty: all rows
    bool json = false;
    std::string list_errors;  // CSV of the missed values, when given
};

// Per output of the model, in the model's order: its classifier misses and model misses.
struct MissCounts {
    std::string output;
    std::size_t classifier = 0;
    std::size_t model = 0;
};

std::vector<MissCounts> count_misses(const Model& model, const std::vector<MissedValue>& missed) {
    std::vector<MissCounts> counts;
    for (const GroupModel& group : model.groups) {
        for (std::size_t output : group.outputs) counts.push_back({model.output_names[output]});
    }
    for (const MissedValue& miss : missed) {
        for (MissCounts& count : counts) {
            if (count.output != miss.output) continue;
            ++(miss.classifier_miss() ? count.classifier : count.model);
        }
    }
    return counts;
}

// line: the value's line in the test CSV; point: its 0-based row; miss: "classifier" when
// another skill explains the value, else "model".
std::string format_missed_values(const std::vector<MissedValue>& missed,
                                 const std::vector<std::size_t>& lines) {
    std::string text =
        "line,point,output,skill,prediction,value,precision,normalised_error,explained_by,miss\n";
    for (const MissedValue& miss : missed) {
        text += std::to_string(lines.at(miss.point)) + "," + std::to_string(miss.point) + "," +
                miss.output + "," + std::to_string(miss.skill) + "," +
                format_double(miss.prediction) + "," + format_double(miss.value) + "," +
                format_double(miss.precision) + "," +
                format_double(normalised_error(miss.prediction, miss.value, miss.precision)) + "," +
                (miss.explained_by ? std::to_string(*miss.explained_by) : "") + "," +
                (miss.classifier_miss() ? "classifier" : "model") + "\n";
    }
    return text;
}

void print_json(const std::vector<GroupScore>& groups, const std::vector<MissCounts>& misses) {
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
            for (const MissCounts& count : misses) {
                if (count.output != d.name) continue;
                dimension["classifier_misses"] = count.classifier;
                dimension["model_misses"] = count.model;
            }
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
    refuse_overwriting({{"--model", arguments.model},
                        {"--data", arguments.data},
                        {"--structure", arguments.structure}},
                       {{"--list-errors", arguments.list_errors}});
    const Model model = load_model(arguments.model);
    const Structure structure = read_structure(arguments.structure);
    const std::optional<std::size_t> rows = parse_row_count(arguments.points);
    const CsvTable table = read_csv(arguments.data, rows);
    const Dataset data = make_dataset(structure, table);
    const Eigen::MatrixXd inputs = select_columns(table, model.input_names);
    const auto groups = run::score_model(model, data, inputs, structure.file);
    std::vector<MissCounts> misses;
    if (!arguments.list_errors.empty()) {
        const std::vector<MissedValue> missed =
            run::list_missed_values(model, data, inputs, structure.file);
        write_file_atomically(arguments.list_errors, format_missed_values(missed, table.row_lines));
        misses = count_misses(model, missed);
    }
    if (arguments.json) {
        print_json(groups, misses);
        return kExitSuccess;
    }
    print_table(groups);
    for (const MissCounts& count : misses) {
        std::printf("misses of %s: %zu classifier, %zu model (written to %s)\n",
                    count.output.c_str(), count.classifier, count.model,
                    arguments.list_errors.c_str());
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
    app.add_option("--list-errors", arguments->list_errors,
                   "write every test value outside its precision to this CSV, with the skill "
                   "chosen and whether another skill explains it (a classifier miss)");
    return [arguments] { return run_evaluate(*arguments); };
}

}  // namespace cocotte::cli
