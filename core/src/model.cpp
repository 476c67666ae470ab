// Prediction with a learned model: the classifier picks a skill, the skill's forms predict.
#include <cocotte/model.hpp>

#include <cocotte/dataset.hpp>

#include <algorithm>
#include <stdexcept>

namespace cocotte {

const Skill& GroupModel::skill(SetId id) const {
    const auto it = std::lower_bound(skills.begin(), skills.end(), id,
                                     [](const Skill& s, SetId value) { return s.id < value; });
    if (it == skills.end() || it->id != id) {
        throw std::out_of_range("no skill with id " + std::to_string(id));
    }
    return *it;
}

std::vector<SetId> GroupModel::choose_skills(const Eigen::MatrixXd& inputs) const {
    return neighbour_rule ? neighbour_rule->predict(classifier, inputs)
                          : classifier.predict(inputs);
}

int GroupModel::total_complexity(std::size_t dimension) const {
    int total = 0;
    for (const auto& skill : skills) total += skill.models.at(dimension).complexity;
    return total;
}

Prediction Model::predict(const Eigen::MatrixXd& inputs) const {
    if (static_cast<std::size_t>(inputs.cols()) != input_names.size()) {
        throw std::invalid_argument("predict: expected " + std::to_string(input_names.size()) +
                                    " inputs, got " + std::to_string(inputs.cols()));
    }
    Prediction prediction;
    prediction.outputs =
        Eigen::MatrixXd::Zero(inputs.rows(), static_cast<Eigen::Index>(output_names.size()));
    std::vector<double> row;
    for (const auto& group : groups) {
        std::vector<SetId> chosen = group.choose_skills(inputs);
        for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
            copy_row(inputs, i, row);
            const Skill& skill = group.skill(chosen[static_cast<std::size_t>(i)]);
            for (std::size_t t = 0; t < group.outputs.size(); ++t) {
                prediction.outputs(i, static_cast<Eigen::Index>(group.outputs[t])) =
                    skill.models[t].form.evaluate(row.data());
            }
        }
        prediction.skills.push_back(std::move(chosen));
    }
    return prediction;
}

}  // namespace cocotte
