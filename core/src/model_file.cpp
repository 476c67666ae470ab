// Reading and writing model files, checking every field on the way in.
#include <cocotte/model_file.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include <cocotte/io.hpp>

#include "json_io.hpp"

namespace cocotte {
namespace {

using namespace json_io;

// A tree in a file: its nodes in preorder as two arrays, "inputs" (the split's input, -1 for a
// leaf) and "values" (a split's threshold, a leaf's position in the group's skills).
json tree_to_json(const DecisionForest& forest, std::size_t tree) {
    json inputs = json::array(), values = json::array();
    for (std::size_t at = forest.tree_begin(tree); at < forest.tree_end(tree); ++at) {
        inputs.push_back(forest.nodes[at].input);
        values.push_back(forest.nodes[at].value);
    }
    return json{{"inputs", std::move(inputs)}, {"values", std::move(values)}};
}

Classifier read_trees(const Reader& reader, const json& object, const std::string& path,
                      const std::vector<SetId>& classes, std::size_t input_count) {
    const json& trees = reader.array(object, "trees", path);
    DecisionForest forest;
    std::vector<std::int32_t> inputs;
    std::vector<double> values;
    for (std::size_t t = 0; t < trees.size(); ++t) {
        const std::string tree_path = path + ".trees[" + std::to_string(t) + "]";
        const json& input_array = reader.array(trees[t], "inputs", tree_path);
        const json& value_array = reader.array(trees[t], "values", tree_path);
        if (value_array.size() != input_array.size()) {
            reader.fail(tree_path + ".values", "expected one value per node of 'inputs'");
        }
        inputs.clear();
        values.clear();
        for (std::size_t k = 0; k < input_array.size(); ++k) {
            const json& input = input_array[k];
            if (!input.is_number_integer() || input.get<long long>() < -1 ||
                input.get<long long>() >= static_cast<long long>(input_count)) {
                reader.integer(input, tree_path + ".inputs[" + std::to_string(k) + "]", -1,
                               static_cast<long long>(input_count) - 1);
            }
            inputs.push_back(static_cast<std::int32_t>(input.get<long long>()));
            const json& value = value_array[k];
            if (!value.is_number() || !std::isfinite(value.get<double>())) {
                reader.number(value, tree_path + ".values[" + std::to_string(k) + "]");
            }
            values.push_back(value.get<double>());
        }
        try {
            forest.add_tree(inputs, values, input_count, classes.size());
        } catch (const std::invalid_argument& error) {
            reader.fail(tree_path, error.what());
        }
    }
    try {
        return Classifier::restore(classes, std::move(forest), input_count);
    } catch (const std::invalid_argument& error) {
        reader.fail(path + ".trees", error.what());
    }
}

GroupModel read_group(const Reader& reader, const json& object, const std::string& path,
                      const Model& model, int version) {
    GroupModel group;
    for (const std::string& name : reader.strings(object, "outputs", path)) {
        const std::size_t index = index_of(model.output_names, name);
        if (index == model.output_names.size()) {
            reader.fail(path + ".outputs", "unknown output '" + name + "'");
        }
        group.outputs.push_back(index);
    }
    if (group.outputs.empty()) reader.fail(path + ".outputs", "a group needs an output");
    const json& skills = reader.array(object, "skills", path);
    if (skills.empty()) reader.fail(path + ".skills", "a group needs a skill");
    std::unordered_map<PointIndex, SetId> skill_of_point;
    for (std::size_t s = 0; s < skills.size(); ++s) {
        const std::string skill_path = path + ".skills[" + std::to_string(s) + "]";
        Skill skill;
        skill.id = static_cast<SetId>(reader.integer(reader.get(skills[s], "id", skill_path),
                                                     skill_path + ".id", 0, 0xffffffffLL));
        if (!group.skills.empty() && skill.id <= group.skills.back().id) {
            reader.fail(skill_path + ".id", "skill ids must be increasing");
        }
        const json& points = reader.array(skills[s], "points", skill_path);
        if (points.empty()) reader.fail(skill_path + ".points", "a skill needs a point");
        // A point index is 32 bits whatever training_points claims: no larger one may wrap.
        const long long last_point =
            std::min(static_cast<long long>(model.training_points) - 1, 0xffffffffLL);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const std::string point_path = skill_path + ".points[" + std::to_string(i) + "]";
            const auto point =
                static_cast<PointIndex>(reader.integer(points[i], point_path, 0, last_point));
            const auto [first, inserted] = skill_of_point.emplace(point, skill.id);
            if (!inserted) {
                reader.fail(point_path, "point " + std::to_string(point) + " is already in skill " +
                                            std::to_string(first->second) +
                                            "; a point belongs to one skill of its group");
            }
            skill.points.push_back(point);
        }
        const json& models = reader.array(skills[s], "models", skill_path);
        if (models.size() != group.outputs.size()) {
            reader.fail(skill_path + ".models", "expected one model per output of the group");
        }
        for (std::size_t t = 0; t < models.size(); ++t) {
            skill.models.push_back(read_form(reader, models[t],
                                             skill_path + ".models[" + std::to_string(t) + "]",
                                             model.input_names, model.training_points));
        }
        group.skills.push_back(std::move(skill));
    }
    std::vector<SetId> classes;
    for (const auto& skill : group.skills) classes.push_back(skill.id);
    if (version <= 2) {
        // OpenCV's text: one forest in version 1, a list of sub-forests in version 2.
        std::vector<std::string> forests;
        std::string field = path + ".forests";
        if (version == 1) {
            field = path + ".forest";
            std::string forest = reader.string(reader.get(object, "forest", path), field);
            // A single class has no forest: its empty text is no forest at all.
            if (!(classes.size() == 1 && forest.empty())) forests.push_back(std::move(forest));
        } else {
            const json& forest_texts = reader.array(object, "forests", path);
            for (std::size_t f = 0; f < forest_texts.size(); ++f) {
                forests.push_back(
                    reader.string(forest_texts[f], path + ".forests[" + std::to_string(f) + "]"));
            }
        }
        try {
            group.classifier =
                Classifier::restore_opencv(classes, forests, model.input_names.size());
        } catch (const std::invalid_argument& error) {
            reader.fail(field, error.what());
        }
        return group;
    }
    group.neighbour_rule = read_neighbour_rule(reader, object, path, classes, model.input_names);
    group.classifier = read_trees(reader, object, path, classes, model.input_names.size());
    return group;
}

}  // namespace

std::string model_to_json(const Model& model) {
    json groups = json::array();
    for (const auto& group : model.groups) {
        json outputs = json::array();
        for (std::size_t index : group.outputs) outputs.push_back(model.output_names.at(index));
        json skills = json::array();
        for (const auto& skill : group.skills) {
            json models = json::array();
            for (std::size_t t = 0; t < skill.models.size(); ++t) {
                models.push_back(form_to_json(
                    skill.models[t], model.output_names.at(group.outputs[t]), model.input_names));
            }
            skills.push_back(json{{"id", skill.id}, {"points", skill.points}, {"models", models}});
        }
        json trees = json::array();
        const DecisionForest& forest = group.classifier.forest();
        for (std::size_t t = 0; t < forest.tree_count(); ++t)
            trees.push_back(tree_to_json(forest, t));
        groups.push_back(
            json{{"outputs", outputs}, {"skills", skills}, {"trees", std::move(trees)}});
        if (group.neighbour_rule) {
            groups.back()[kNeighbourRule] = neighbour_rule_to_json(*group.neighbour_rule);
        }
    }
    json document{{"format", kModelFormat},
                  {"version", kModelVersion},
                  {"inputs", model.input_names},
                  {"outputs", model.output_names},
                  {"training_points", model.training_points},
                  {"options", model.options},
                  {"groups", groups}};
    if (model.learned_with) document[kLearnedWith] = learn_record_to_json(*model.learned_with);
    return document.dump(1) + "\n";
}

Model model_from_json(const std::string& text, const std::string& file_name) {
    const json document = parse_document(text, file_name);
    const Reader reader(file_name);
    const int version =
        check_format(reader, document, kModelFormat, kOldestModelVersion, kModelVersion);
    Model model;
    model.input_names = reader.strings(document, "inputs", "");
    model.output_names = reader.strings(document, "outputs", "");
    if (model.input_names.empty()) reader.fail("inputs", "a model needs inputs");
    model.training_points = static_cast<std::size_t>(reader.integer(
        reader.get(document, "training_points", ""), "training_points", 1, 1LL << 40));
    model.options = reader.string(reader.get(document, "options", ""), "options");
    const json& groups = reader.array(document, "groups", "");
    if (groups.empty()) reader.fail("groups", "a model needs a group");
    for (std::size_t g = 0; g < groups.size(); ++g) {
        model.groups.push_back(
            read_group(reader, groups[g], "groups[" + std::to_string(g) + "]", model, version));
    }
    model.learned_with = read_learn_record(reader, document);
    return model;
}

void save_model(const Model& model, const std::filesystem::path& path) {
    write_file_atomically(path, model_to_json(model));
}

Model load_model(const std::filesystem::path& path) {
    return model_from_json(read_text_file(path), path.string());
}

}  // namespace cocotte
