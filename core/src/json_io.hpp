// JSON field access with messages naming the file and the field path, and the JSON form of a
// set's per-dimension model; shared by the model file and the trace file.
#pragma once

#include <cmath>
#include <cocotte/complexity.hpp>
#include <cocotte/errors.hpp>
#include <cocotte/learn_options.hpp>
#include <cocotte/neighbour_rule.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cocotte::json_io {

using nlohmann::json;

std::size_t index_of(const std::vector<std::string>& names, const std::string& name);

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

// Parses a whole file; a syntax error names the line (a truncated file ends mid-way).
json parse_document(const std::string& text, const std::string& file_name);
// The document is an object whose "format" and "version" are the expected ones.
void check_format(const Reader& reader, const json& document, const std::string& format,
                  int version);
// The same for a reader of versions `oldest` to `newest`: returns the document's version.
int check_format(const Reader& reader, const json& document, const std::string& format, int oldest,
                 int newest);

json form_to_json(const DimensionModel& model, const std::string& output,
                  const std::vector<std::string>& input_names);
DimensionModel read_form(const Reader& reader, const json& object, const std::string& path,
                         const std::vector<std::string>& input_names, std::size_t point_count);

// The member holding the learner's options (and the data's scene) in model and trace files
// (learn_record.cpp); not "options", which a model file already uses for the learner's summary
// line. A file without it reads as empty; a malformed one is refused.
inline constexpr const char* kLearnedWith = "learned_with";
json learn_record_to_json(const LearnRecord& record);
std::optional<LearnRecord> read_learn_record(const Reader& reader, const json& document);

// A group's neighbour rule in the model file (neighbour_rule_file.cpp): absent for a model that
// predicts with the forest alone, so that such files stay as they were.
inline constexpr const char* kNeighbourRule = "neighbour_rule";
json neighbour_rule_to_json(const NeighbourRule& rule);
std::optional<NeighbourRule> read_neighbour_rule(const Reader& reader, const json& group,
                                                 const std::string& path,
                                                 const std::vector<SetId>& skills,
                                                 const std::vector<std::string>& input_names);

}  // namespace cocotte::json_io
