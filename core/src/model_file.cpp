// Reading and writing model files, checking every field on the way in.
#include <cocotte/model_file.hpp>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include <cocotte/io.hpp>

namespace cocotte {
namespace {

using nlohmann::json;

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

json form_to_json(const DimensionModel& model, const std::string& output,
                  const std::vector<std::string>& input_names) {
    const Form& form = model.form;
    json dims = json::array();
    for (int dim : form.family.dims) dims.push_back(input_names.at(static_cast<std::size_t>(dim)));
    return json{{"output", output},
                {"complexity", model.complexity},
                {"max_error", model.max_error},
                {"degree", form.family.degree},
                {"dims", dims},
                {"center", form.center},
                {"half_range", form.half_range},
                {"exponents", form.exponents},
                {"coefficients", form.coefficients},
                {"active", model.active},
                {"formula", form.formula(input_names)}};
}

// Field access that names the field and the file in every complaint.
class Reader {
  public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw InputError(file_, 0, "field '" + field + "'", what);
    }

    const json& get(const json& object, const std::string& key, const std::string& path) const {
        if (!object.is_object()) fail(path, "expected an object");
        const auto it = object.find(key);
        if (it == object.end()) fail(join(path, key), "missing");
        return *it;
    }

    const json& array(const json& object, const std::string& key, const std::string& path) const {
        const json& value = get(object, key, path);
        if (!value.is_array()) fail(join(path, key), "expected an array");
        return value;
    }

    std::string string(const json& value, const std::string& path) const {
        if (!value.is_string()) fail(path, "expected a string");
        return value.get<std::string>();
    }

    double number(const json& value, const std::string& path) const {
        if (!value.is_number()) fail(path, "expected a number");
        const double x = value.get<double>();
        if (!std::isfinite(x)) fail(path, "expected a finite number");
        return x;
    }

    long long integer(const json& value, const std::string& path, long long low,
                      long long high) const {
        if (!value.is_number_integer()) fail(path, "expected an integer");
        const long long x = value.get<long long>();
        if (x < low || x > high) {
            fail(path, "expected an integer in [" + std::to_string(low) + ", " +
                           std::to_string(high) + "], found " + std::to_string(x));
        }
        return x;
    }

    std::vector<double> numbers(const json& object, const std::string& key,
                                const std::string& path) const {
        std::vector<double> out;
        const json& values = array(object, key, path);
        for (std::size_t i = 0; i < values.size(); ++i) {
            out.push_back(number(values[i], join(path, key) + "[" + std::to_string(i) + "]"));
        }
        return out;
    }

    std::vector<std::string> strings(const json& object, const std::string& key,
                                     const std::string& path) const {
        std::vector<std::string> out;
        const json& values = array(object, key, path);
        for (std::size_t i = 0; i < values.size(); ++i) {
            out.push_back(string(values[i], join(path, key) + "[" + std::to_string(i) + "]"));
        }
        return out;
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }

  private:
    std::string file_;
};

DimensionModel read_form(const Reader& reader, const json& object, const std::string& path,
                         const std::vector<std::string>& input_names, std::size_t point_count) {
    DimensionModel model;
    model.complexity = static_cast<int>(
        reader.integer(reader.get(object, "complexity", path), path + ".complexity", 1, 1 << 20));
    model.max_error = reader.number(reader.get(object, "max_error", path), path + ".max_error");
    Form& form = model.form;
    form.family.degree = static_cast<int>(
        reader.integer(reader.get(object, "degree", path), path + ".degree", 0, 1 << 16));
    for (const std::string& name : reader.strings(object, "dims", path)) {
        const std::size_t dim = index_of(input_names, name);
        if (dim == input_names.size()) reader.fail(path + ".dims", "unknown input '" + name + "'");
        form.family.dims.push_back(static_cast<int>(dim));
    }
    if (!std::is_sorted(form.family.dims.begin(), form.family.dims.end()) ||
        std::adjacent_find(form.family.dims.begin(), form.family.dims.end()) !=
            form.family.dims.end()) {
        reader.fail(path + ".dims", "inputs must be unique and in input order");
    }
    const std::size_t d = form.family.is_constant() ? 0 : form.family.dims.size();
    if (d == 0 && !form.family.dims.empty())
        reader.fail(path + ".dims", "a constant uses no inputs");
    if (model.complexity != form.family.complexity()) {
        reader.fail(path + ".complexity", "does not match degree and dims");
    }
    form.center = reader.numbers(object, "center", path);
    form.half_range = reader.numbers(object, "half_range", path);
    if (form.center.size() != d || form.half_range.size() != d) {
        reader.fail(path + ".center", "expected one value per input in dims");
    }
    for (double h : form.half_range) {
        if (!(h > 0.0)) reader.fail(path + ".half_range", "expected positive values");
    }
    form.exponents = exponent_tuples(form.family.degree, d);
    const json& exponents = reader.array(object, "exponents", path);
    if (exponents != json(form.exponents)) {
        reader.fail(path + ".exponents", "not the exponent tuples of the family");
    }
    form.coefficients = reader.numbers(object, "coefficients", path);
    if (form.coefficients.size() != form.exponents.size()) {
        reader.fail(path + ".coefficients",
                    "expected " + std::to_string(form.exponents.size()) + " coefficients");
    }
    const json& active = reader.array(object, "active", path);
    for (std::size_t i = 0; i < active.size(); ++i) {
        model.active.push_back(static_cast<PointIndex>(
            reader.integer(active[i], path + ".active[" + std::to_string(i) + "]", 0,
                           static_cast<long long>(point_count) - 1)));
    }
    return model;
}

GroupModel read_group(const Reader& reader, const json& object, const std::string& path,
                      const Model& model) {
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
    for (std::size_t s = 0; s < skills.size(); ++s) {
        const std::string skill_path = path + ".skills[" + std::to_string(s) + "]";
        Skill skill;
        skill.id = static_cast<SetId>(reader.integer(reader.get(skills[s], "id", skill_path),
                                                     skill_path + ".id", 0, 0xffffffffLL));
        if (!group.skills.empty() && skill.id <= group.skills.back().id) {
            reader.fail(skill_path + ".id", "skill ids must be increasing");
        }
        const json& points = reader.array(skills[s], "points", skill_path);
        for (std::size_t i = 0; i < points.size(); ++i) {
            skill.points.push_back(static_cast<PointIndex>(
                reader.integer(points[i], skill_path + ".points[" + std::to_string(i) + "]", 0,
                               static_cast<long long>(model.training_points) - 1)));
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
    const std::string forest = reader.string(reader.get(object, "forest", path), path + ".forest");
    try {
        group.classifier = Classifier::restore(classes, forest);
    } catch (const std::invalid_argument& error) {
        reader.fail(path + ".forest", error.what());
    }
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
        groups.push_back(json{{"outputs", outputs},
                              {"skills", skills},
                              {"forest", group.classifier.serialized_forest()}});
    }
    const json document{{"format", kModelFormat},
                        {"version", kModelVersion},
                        {"inputs", model.input_names},
                        {"outputs", model.output_names},
                        {"training_points", model.training_points},
                        {"options", model.options},
                        {"groups", groups}};
    return document.dump(1) + "\n";
}

Model model_from_json(const std::string& text, const std::string& file_name) {
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& error) {
        const std::size_t byte = std::min<std::size_t>(error.byte, text.size());
        const std::size_t line =
            1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + byte, '\n'));
        throw InputError(file_name, line, "", "not valid JSON (truncated or damaged file?)");
    }
    const Reader reader(file_name);
    if (!document.is_object()) reader.fail("format", "expected a JSON object");
    const std::string format = reader.string(reader.get(document, "format", ""), "format");
    if (format != kModelFormat) {
        reader.fail("format",
                    "expected '" + std::string(kModelFormat) + "', found '" + format + "'");
    }
    const json& version = reader.get(document, "version", "");
    if (!version.is_number_integer() || version.get<long long>() != kModelVersion) {
        reader.fail("version", "unsupported version " + version.dump() + " (this program reads " +
                                   std::to_string(kModelVersion) + ")");
    }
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
            read_group(reader, groups[g], "groups[" + std::to_string(g) + "]", model));
    }
    return model;
}

void save_model(const Model& model, const std::filesystem::path& path) {
    write_file_atomically(path, model_to_json(model));
}

Model load_model(const std::filesystem::path& path) {
    return model_from_json(read_text_file(path), path.string());
}

}  // namespace cocotte
