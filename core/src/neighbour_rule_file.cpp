// The neighbour rule's part of the model file: its settings, its training points' inputs and the
// skills that explain each.
#include <stdexcept>

#include "json_io.hpp"

namespace cocotte::json_io {

json neighbour_rule_to_json(const NeighbourRule& rule) {
    json points = json::array();
    const Eigen::MatrixXd& inputs = rule.inputs();
    for (Eigen::Index r = 0; r < inputs.rows(); ++r) {
        json row = json::array();
        for (Eigen::Index c = 0; c < inputs.cols(); ++c) row.push_back(inputs(r, c));
        points.push_back(std::move(row));
    }
    return json{{"neighbours", rule.neighbours()},
                {"margin", rule.margin()},
                {"inputs", points},
                {"explained_by", rule.explained_by()}};
}

std::optional<NeighbourRule> read_neighbour_rule(const Reader& reader, const json& group,
                                                 const std::string& path,
                                                 const std::vector<SetId>& skills,
                                                 const std::vector<std::string>& input_names) {
    const auto found = group.find(kNeighbourRule);
    if (found == group.end()) return std::nullopt;
    const std::string rule_path = Reader::join(path, kNeighbourRule);
    const json& rule = *found;
    const auto neighbours = static_cast<std::size_t>(
        reader.integer(reader.get(rule, "neighbours", rule_path), rule_path + ".neighbours", 1,
                       static_cast<long long>(kMaxNeighbours)));
    const double margin =
        reader.number(reader.get(rule, "margin", rule_path), rule_path + ".margin");
    const json& rows = reader.array(rule, "inputs", rule_path);
    const json& lists = reader.array(rule, "explained_by", rule_path);
    if (lists.size() != rows.size()) {
        reader.fail(rule_path + ".explained_by", "expected one list per row of inputs");
    }
    Eigen::MatrixXd inputs(static_cast<Eigen::Index>(rows.size()),
                           static_cast<Eigen::Index>(input_names.size()));
    std::vector<std::vector<SetId>> explained_by(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string row_path = rule_path + ".inputs[" + std::to_string(r) + "]";
        if (!rows[r].is_array()) reader.fail(row_path, "expected an array");
        if (rows[r].size() != input_names.size()) {
            reader.fail(row_path, "expected " + std::to_string(input_names.size()) + " inputs");
        }
        for (std::size_t c = 0; c < input_names.size(); ++c) {
            inputs(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
                reader.number(rows[r][c], row_path + "[" + std::to_string(c) + "]");
        }
        const std::string list_path = rule_path + ".explained_by[" + std::to_string(r) + "]";
        if (!lists[r].is_array()) reader.fail(list_path, "expected an array");
        for (std::size_t i = 0; i < lists[r].size(); ++i) {
            explained_by[r].push_back(static_cast<SetId>(reader.integer(
                lists[r][i], list_path + "[" + std::to_string(i) + "]", 0, 0xffffffffLL)));
        }
    }
    try {
        return NeighbourRule::restore(neighbours, margin, std::move(inputs),
                                      std::move(explained_by), skills, input_names.size());
    } catch (const std::invalid_argument& error) {
        reader.fail(rule_path, error.what());
    }
}

}  // namespace cocotte::json_io
