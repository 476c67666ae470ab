// Binds a scene's plain settings struct to the Parameter list the studio and the CLI edit:
// one Field per member, with its allowed range, and the checks set_parameter promises.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <cocotte/io.hpp>
#include <cocotte/scenes/scene.hpp>

namespace cocotte::scenes {

// Seeds go through a double; beyond 2^53 two seeds would read back as one.
inline constexpr double kMaxSeed = 9007199254740992.0;

// Whole numbers as integers ("1000000", not format_double's "1e+06"), others exactly.
inline std::string format_value(double value) {
    if (std::floor(value) == value && std::abs(value) <= kMaxSeed) {
        return std::to_string(static_cast<long long>(value));
    }
    return format_double(value);
}

template <class Settings>
struct Field {
    std::string name;
    std::variant<int Settings::*, std::uint64_t Settings::*, double Settings::*> member;
    double min;
    double max;
    std::string help;
};

template <class Settings>
double field_value(const Settings& settings, const Field<Settings>& field) {
    return std::visit([&](auto member) { return static_cast<double>(settings.*member); },
                      field.member);
}

template <class Settings>
bool is_integer_field(const Field<Settings>& field) {
    return !std::holds_alternative<double Settings::*>(field.member);
}

template <class Settings>
std::vector<Parameter> describe_fields(const Settings& settings,
                                       const std::vector<Field<Settings>>& fields) {
    std::vector<Parameter> parameters;
    for (const Field<Settings>& field : fields) {
        parameters.push_back({field.name, field_value(settings, field), field.min, field.max,
                              field.help, is_integer_field(field)});
    }
    return parameters;
}

template <class Settings>
std::string field_names(const std::vector<Field<Settings>>& fields) {
    std::string names;
    for (const Field<Settings>& field : fields) names += (names.empty() ? "" : ", ") + field.name;
    return names;
}

// Sets the named member, refusing an unknown name, a value outside [min, max] and a fraction
// for a whole-number member, with a message naming the parameter and the range.
template <class Settings>
void assign_field(Settings& settings, const std::vector<Field<Settings>>& fields,
                  const std::string& name, double value) {
    for (const Field<Settings>& field : fields) {
        if (field.name != name) continue;
        const bool integer = is_integer_field(field);
        if (!(value >= field.min && value <= field.max) ||
            (integer && std::floor(value) != value)) {
            throw std::invalid_argument("parameter '" + name + "' must be " +
                                        (integer ? "a whole number " : "a number ") + "from " +
                                        format_value(field.min) + " to " + format_value(field.max) +
                                        ", got " + format_value(value));
        }
        std::visit(
            [&](auto member) {
                using Member = std::remove_reference_t<decltype(settings.*member)>;
                settings.*member = static_cast<Member>(value);
            },
            field.member);
        return;
    }
    throw std::invalid_argument("unknown parameter '" + name +
                                "' (this scene has: " + field_names(fields) + ")");
}

// The parameters every generated scene has, with the scene's own noise range and unit.
template <class Settings>
std::vector<Field<Settings>> common_fields(double max_noise, const std::string& noise_help) {
    return {
        {"points", &Settings::points, 1, 1'000'000, "number of experiments"},
        {"seed", &Settings::seed, 0, kMaxSeed, "random seed of the inputs and the noise"},
        {"noise", &Settings::noise, 0, max_noise, noise_help},
    };
}

// Throws unless lower < upper, naming both parameters.
inline void require_range(const std::string& name, double lower, double upper) {
    if (lower < upper) return;
    throw std::invalid_argument("empty range for " + name + ": " + name + "_min (" +
                                format_value(lower) + ") must be less than " + name + "_max (" +
                                format_value(upper) + ")");
}

}  // namespace cocotte::scenes
