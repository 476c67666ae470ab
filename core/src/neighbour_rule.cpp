// The neighbour rule: the skill that explains the query's nearest training points, where the
// forest's vote is close.
#include <cocotte/neighbour_rule.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <cocotte/dataset.hpp>
#include <cocotte/explained.hpp>
#include <cocotte/model.hpp>

namespace cocotte {

NeighbourRule::NeighbourRule(std::size_t neighbours, double margin, Eigen::MatrixXd inputs,
                             std::vector<std::vector<SetId>> explained_by)
    : neighbours_(neighbours),
      margin_(margin),
      inputs_(std::move(inputs)),
      explained_by_(std::move(explained_by)),
      tree_(inputs_) {}

NeighbourRule NeighbourRule::build(const Dataset& data, const OutputGroup& group,
                                   const std::vector<Skill>& skills, std::size_t neighbours,
                                   double margin) {
    std::vector<PointIndex> points;
    for (const Skill& skill : skills) {
        points.insert(points.end(), skill.points.begin(), skill.points.end());
    }
    std::sort(points.begin(), points.end());
    Eigen::MatrixXd inputs(static_cast<Eigen::Index>(points.size()), data.inputs.cols());
    std::vector<std::vector<SetId>> explained_by(points.size());
    std::vector<double> row;
    for (std::size_t r = 0; r < points.size(); ++r) {
        const PointIndex p = points[r];
        inputs.row(static_cast<Eigen::Index>(r)) = data.inputs.row(p);
        data.input_row(p, row);
        for (const Skill& skill : skills) {  // in id order, so the ids are increasing
            bool all = true;
            for (std::size_t t = 0; t < group.outputs.size() && all; ++t) {
                const auto output = static_cast<Eigen::Index>(group.outputs[t]);
                all =
                    explains(normalised_error(skill.models[t].form.evaluate(row.data()),
                                              data.outputs(p, output), data.precisions(p, output)));
            }
            if (all) explained_by[r].push_back(skill.id);
        }
    }
    std::vector<SetId> ids;
    for (const Skill& skill : skills) ids.push_back(skill.id);
    return restore(neighbours, margin, std::move(inputs), std::move(explained_by), ids,
                   static_cast<std::size_t>(data.inputs.cols()));
}

NeighbourRule NeighbourRule::restore(std::size_t neighbours, double margin, Eigen::MatrixXd inputs,
                                     std::vector<std::vector<SetId>> explained_by,
                                     const std::vector<SetId>& skills, std::size_t input_count) {
    const auto rows = static_cast<std::size_t>(inputs.rows());
    if (rows == 0) throw std::invalid_argument("the neighbour rule needs training points");
    if (static_cast<std::size_t>(inputs.cols()) != input_count) {
        throw std::invalid_argument("the neighbour rule's points have " +
                                    std::to_string(inputs.cols()) + " inputs, the model " +
                                    std::to_string(input_count));
    }
    if (explained_by.size() != rows) {
        throw std::invalid_argument("the neighbour rule has " + std::to_string(rows) +
                                    " points but " + std::to_string(explained_by.size()) +
                                    " lists of explaining skills");
    }
    if (!inputs.allFinite()) {
        throw std::invalid_argument("the neighbour rule's points must be finite");
    }
    if (neighbours < 1 || neighbours > std::min(rows, kMaxNeighbours)) {
        throw std::invalid_argument("the neighbour count must be from 1 to " +
                                    std::to_string(std::min(rows, kMaxNeighbours)) + ", got " +
                                    std::to_string(neighbours));
    }
    if (!(margin >= 0.0 && margin <= 1.0)) {
        throw std::invalid_argument("the neighbour rule's margin must be from 0 to 1");
    }
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t i = 0; i < explained_by[r].size(); ++i) {
            const SetId id = explained_by[r][i];
            if (!std::binary_search(skills.begin(), skills.end(), id)) {
                throw std::invalid_argument("point " + std::to_string(r) +
                                            " of the neighbour rule names skill " +
                                            std::to_string(id) + ", which the group does not have");
            }
            if (i > 0 && id <= explained_by[r][i - 1]) {
                throw std::invalid_argument("point " + std::to_string(r) +
                                            " of the neighbour rule: skill ids must be increasing");
            }
        }
    }
    return NeighbourRule(neighbours, margin, std::move(inputs), std::move(explained_by));
}

SetId NeighbourRule::choose(const double* inputs, SetId forest_choice, double vote_margin) const {
    return vote(tree_.nearest(inputs, neighbours_), forest_choice, vote_margin);
}

SetId NeighbourRule::choose_by_scan(const double* inputs, SetId forest_choice,
                                    double vote_margin) const {
    return vote(nearest_by_scan(inputs_, inputs, neighbours_), forest_choice, vote_margin);
}

SetId NeighbourRule::vote(const std::vector<std::size_t>& nearest, SetId forest_choice,
                          double vote_margin) const {
    std::vector<std::pair<SetId, std::size_t>> counts;  // skill, neighbours it explains
    for (std::size_t point : nearest) {
        for (SetId id : explained_by_[point]) {
            const auto found = std::find_if(counts.begin(), counts.end(),
                                            [id](const auto& count) { return count.first == id; });
            if (found == counts.end()) {
                counts.emplace_back(id, 1);
            } else {
                ++found->second;
            }
        }
    }
    SetId best = forest_choice;
    std::size_t best_count = 0;
    for (const auto& [id, count] : counts) {
        if (id == forest_choice) best_count = count;
    }
    if (vote_margin > margin_ && best_count > 0) return forest_choice;
    std::sort(counts.begin(), counts.end());
    for (const auto& [id, count] : counts) {
        if (count > best_count) {
            best = id;
            best_count = count;
        }
    }
    return best;
}

std::vector<SetId> NeighbourRule::predict(const Classifier& classifier,
                                          const Eigen::MatrixXd& inputs) const {
    std::vector<SetId> chosen = classifier.predict(inputs);
    const std::vector<double> margins = classifier.vote_margins(inputs);
    std::vector<double> row;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        const auto r = static_cast<std::size_t>(i);
        copy_row(inputs, i, row);
        chosen[r] = choose(row.data(), chosen[r], margins[r]);
    }
    return chosen;
}

}  // namespace cocotte
