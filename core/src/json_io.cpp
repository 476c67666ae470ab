// The JSON form of per-dimension models, checked field by field on the way in.
#include "json_io.hpp"

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace cocotte::json_io {

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

json form_to_json(const DimensionModel& model, const std::string& output,
                  const std::vector<std::string>& input_names) {
    const Form& form = model.form;
    json dims = json::array();
    for (int dim : form.family.inputs)
        dims.push_back(input_names.at(static_cast<std::size_t>(dim)));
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

namespace {

// C(degree + variables, variables), or `limit` + 1 as soon as the count passes `limit`.
std::size_t tuple_count(int degree, std::size_t variables, std::size_t limit) {
    // C(degree + k, k) = C(degree + k - 1, k - 1) * (degree + k) / k, exact at every k; count
    // stays <= limit (a file's array size) before each product, so it cannot overflow.
    std::size_t count = 1;
    for (std::size_t k = 1; k <= variables; ++k) {
        const std::size_t factor = static_cast<std::size_t>(degree) + k;
        count = count * factor / k;
        if (count > limit) return limit + 1;
    }
    return count;
}

// The 1-based line of the byte at `offset` (the last line past the end).
std::size_t line_at(const std::string& text, std::size_t offset) {
    const auto end = text.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text.size()));
    return 1 + static_cast<std::size_t>(std::count(text.begin(), end, '\n'));
}

}  // namespace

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
        form.family.inputs.push_back(static_cast<int>(dim));
    }
    if (!std::is_sorted(form.family.inputs.begin(), form.family.inputs.end()) ||
        std::adjacent_find(form.family.inputs.begin(), form.family.inputs.end()) !=
            form.family.inputs.end()) {
        reader.fail(path + ".dims", "inputs must be unique and in input order");
    }
    const std::size_t d = form.family.is_constant() ? 0 : form.family.inputs.size();
    if (d == 0 && !form.family.inputs.empty())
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
    // The family has C(degree + d, d) exponent tuples; checking the file's count first bounds
    // the enumeration by the size of the file (degree 65536 in two inputs is 2^31 tuples).
    const json& exponents = reader.array(object, "exponents", path);
    const std::size_t expected = tuple_count(form.family.degree, d, exponents.size());
    if (exponents.size() != expected) {
        reader.fail(path + ".exponents", "expected " + std::to_string(expected) +
                                             " exponent tuples for the family, found " +
                                             std::to_string(exponents.size()));
    }
    form.exponents = exponent_tuples(form.family.degree, d);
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
                           std::min(static_cast<long long>(point_count) - 1, 0xffffffffLL))));
    }
    return model;
}

namespace {

// A key given twice in one object: JSON leaves it undefined, nlohmann keeps the last, so a
// damaged or hand-merged file would be read as something it does not say.
struct DuplicateKey {
    std::string key;
    std::size_t occurrence;  // of this key text among all the keys of the file, from 1
};

// The line of the `occurrence`-th `"key"` followed by a colon; 0 when not found (escapes).
std::size_t line_of_key(const std::string& text, const std::string& key, std::size_t occurrence) {
    const std::string quoted = "\"" + key + "\"";
    std::size_t seen = 0;
    for (std::size_t at = text.find(quoted); at != std::string::npos;
         at = text.find(quoted, at + 1)) {
        std::size_t next = at + quoted.size();
        while (next < text.size() && (text[next] == ' ' || text[next] == '\t' ||
                                      text[next] == '\n' || text[next] == '\r')) {
            ++next;
        }
        if (next < text.size() && text[next] == ':' && ++seen == occurrence) {
            return line_at(text, at);
        }
    }
    return 0;
}

}  // namespace

json parse_document(const std::string& text, const std::string& file_name) {
    std::vector<std::unordered_set<std::string>> open_objects;
    std::unordered_map<std::string, std::size_t> key_count;
    const json::parser_callback_t refuse_duplicate_keys = [&](int, json::parse_event_t event,
                                                              json& parsed) {
        if (event == json::parse_event_t::object_start) {
            open_objects.emplace_back();
        } else if (event == json::parse_event_t::object_end) {
            open_objects.pop_back();
        } else if (event == json::parse_event_t::key) {
            const std::string& key = parsed.get_ref<const std::string&>();
            const std::size_t occurrence = ++key_count[key];
            if (!open_objects.back().insert(key).second) throw DuplicateKey{key, occurrence};
        }
        return true;
    };
    try {
        return json::parse(text, refuse_duplicate_keys);
    } catch (const DuplicateKey& duplicate) {
        throw InputError(file_name, line_of_key(text, duplicate.key, duplicate.occurrence),
                         "key '" + duplicate.key + "'",
                         "appears twice in one object (truncated or hand-edited file?)");
    } catch (const json::parse_error& error) {
        throw InputError(file_name, line_at(text, error.byte), "",
                         "not valid JSON (truncated or damaged file?)");
    } catch (const json::out_of_range& error) {
        // nlohmann reports a number beyond a double ("number overflow parsing '1e400'") without
        // its position: the quoted token, found in the text, gives the line.
        const std::string message = error.what();
        const std::size_t open = message.find('\'');
        const std::size_t close = open == std::string::npos ? open : message.find('\'', open + 1);
        std::size_t line = 0;
        std::string token;
        if (close != std::string::npos) {
            token = message.substr(open + 1, close - open - 1);
            const std::size_t at = token.empty() ? std::string::npos : text.find(token);
            if (at != std::string::npos) line = line_at(text, at);
        }
        throw InputError(file_name, line, "",
                         "a number beyond the range of a double" +
                             (token.empty() ? std::string() : " (" + token + ")"));
    } catch (const json::exception& error) {
        throw InputError(file_name, 0, "", std::string("not valid JSON: ") + error.what());
    }
}

void check_format(const Reader& reader, const json& document, const std::string& format,
                  int version) {
    check_format(reader, document, format, version, version);
}

int check_format(const Reader& reader, const json& document, const std::string& format, int oldest,
                 int newest) {
    if (!document.is_object()) reader.fail("format", "expected a JSON object");
    const std::string found = reader.string(reader.get(document, "format", ""), "format");
    if (found != format) reader.fail("format", "expected '" + format + "', found '" + found + "'");
    const json& found_version = reader.get(document, "version", "");
    if (!found_version.is_number_integer() || found_version.get<long long>() < oldest ||
        found_version.get<long long>() > newest) {
        const std::string readable = oldest == newest
                                         ? std::to_string(newest)
                                         : std::to_string(oldest) + " to " + std::to_string(newest);
        reader.fail("version", "unsupported version " + found_version.dump() +
                                   " (this program reads " + readable + ")");
    }
    return static_cast<int>(found_version.get<long long>());
}

}  // namespace cocotte::json_io
