// Scoring predictions: the error count, the per-group scores and the missed values.
#include <cocotte/run/evaluation.hpp>

#include <algorithm>
#include <cocotte/errors.hpp>
#include <cocotte/explained.hpp>

namespace cocotte::run {

std::size_t count_errors(const Eigen::VectorXd& predicted, const Dataset& data,
                         Eigen::Index column) {
    std::size_t errors = 0;
    // The learner's own rule, so a training point it called explained is no error here.
    for (Eigen::Index i = 0; i < predicted.size(); ++i) {
        const double error =
            normalised_error(predicted[i], data.outputs(i, column), data.precisions(i, column));
        if (!explains(error)) ++errors;
    }
    return errors;
}

Eigen::Index output_column(const Dataset& data, const std::string& name,
                           const std::string& structure_file) {
    const auto found = std::find(data.output_names.begin(), data.output_names.end(), name);
    if (found == data.output_names.end()) {
        throw InputError(structure_file, 0, "output '" + name + "'",
                         "the model predicts it but the structure file does not declare "
                         "it in an output group");
    }
    return static_cast<Eigen::Index>(found - data.output_names.begin());
}

std::vector<GroupScore> score_model(const Model& model, const Dataset& data,
                                    const Eigen::MatrixXd& inputs,
                                    const std::string& structure_file) {
    const Prediction prediction = model.predict(inputs);
    std::vector<GroupScore> groups;
    for (const auto& group : model.groups) {
        GroupScore result;
        result.models = group.skills.size();
        for (std::size_t t = 0; t < group.outputs.size(); ++t) {
            const std::size_t model_output = group.outputs[t];
            const std::string& name = model.output_names[model_output];
            const Eigen::Index column = output_column(data, name, structure_file);
            DimensionScore dimension{name, group.total_complexity(t), 0, data.size()};
            dimension.errors = count_errors(
                prediction.outputs.col(static_cast<Eigen::Index>(model_output)), data, column);
            result.outputs.push_back(name);
            result.dimensions.push_back(dimension);
        }
        groups.push_back(std::move(result));
    }
    return groups;
}

std::vector<MissedValue> list_missed_values(const Model& model, const Dataset& data,
                                            const Eigen::MatrixXd& inputs,
                                            const std::string& structure_file) {
    const Prediction prediction = model.predict(inputs);
    std::vector<MissedValue> missed;
    std::vector<double> row;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        copy_row(inputs, i, row);
        for (std::size_t g = 0; g < model.groups.size(); ++g) {
            const GroupModel& group = model.groups[g];
            const SetId chosen = prediction.skills[g][static_cast<std::size_t>(i)];
            for (std::size_t t = 0; t < group.outputs.size(); ++t) {
                const std::size_t model_output = group.outputs[t];
                const std::string& name = model.output_names[model_output];
                const Eigen::Index column = output_column(data, name, structure_file);
                const double value = data.outputs(i, column);
                const double precision = data.precisions(i, column);
                const double predicted =
                    prediction.outputs(i, static_cast<Eigen::Index>(model_output));
                if (explains(normalised_error(predicted, value, precision))) continue;
                MissedValue miss{static_cast<std::size_t>(i),
                                 name,
                                 chosen,
                                 predicted,
                                 value,
                                 precision,
                                 std::nullopt};
                // Skills are ordered by id: the first that explains it is the smallest id.
                for (const Skill& skill : group.skills) {
                    if (skill.id == chosen) continue;
                    const double other = skill.models[t].form.evaluate(row.data());
                    if (explains(normalised_error(other, value, precision))) {
                        miss.explained_by = skill.id;
                        break;
                    }
                }
                missed.push_back(std::move(miss));
            }
        }
    }
    return missed;
}

}  // namespace cocotte::run
