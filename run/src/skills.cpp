// Skills in words: formulas at 3 digits, domains from the skills' points, families said plainly.
#include <cocotte/run/skills.hpp>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <stdexcept>

namespace cocotte::run {
namespace {

std::string input_name(const std::vector<std::string>& names, int input) {
    const auto index = static_cast<std::size_t>(input);
    if (index < names.size()) return names[index];
    // Appending (not "x" + string) sidesteps a GCC 12 -Wrestrict false positive.
    std::string label("x");
    label.append(std::to_string(input));
    return label;
}

// What describe_skills and describe_sets share: one set as the table sees it.
struct SetToDescribe {
    SetId id = 0;
    const std::vector<PointIndex>* points = nullptr;
    const std::vector<DimensionModel>* models = nullptr;  // may be null
};

// Every input listed in a skill's domain: see describe_skills for the rule.
std::vector<InputRange> domain_of(const Dataset& data, const std::vector<PointIndex>& points,
                                  const std::vector<DimensionModel>* models) {
    std::vector<InputRange> domain;
    if (points.empty()) return domain;
    std::vector<bool> depends(data.input_count(), false);
    if (models != nullptr) {
        for (const DimensionModel& model : *models) {
            if (model.form.family.is_constant()) continue;
            for (int k : model.form.family.inputs) {
                if (k >= 0 && static_cast<std::size_t>(k) < depends.size())
                    depends[static_cast<std::size_t>(k)] = true;
            }
        }
    }
    for (std::size_t k = 0; k < data.input_count(); ++k) {
        const auto column = static_cast<Eigen::Index>(k);
        InputRange range{k, data.inputs(points.front(), column),
                         data.inputs(points.front(), column)};
        for (PointIndex p : points) {
            range.min = std::min(range.min, data.inputs(p, column));
            range.max = std::max(range.max, data.inputs(p, column));
        }
        const double spread =
            data.inputs.col(column).maxCoeff() - data.inputs.col(column).minCoeff();
        if (depends[k] || range.max - range.min < 0.9 * spread) domain.push_back(range);
    }
    return domain;
}

std::string domain_in_words(const Dataset& data, const std::vector<InputRange>& domain) {
    if (domain.empty()) return kWholeDomain;
    std::string words;
    for (const InputRange& range : domain) {
        if (!words.empty()) words += ", ";
        const std::string low = format_3_digits(range.min);
        const std::string high = format_3_digits(range.max);
        // A single point (or values equal at 3 digits) is a value, not an interval.
        words += data.input_names[range.input] +
                 (low == high ? " = " + low : " in [" + low + ", " + high + "]");
    }
    return words;
}

SkillsTable describe(std::vector<SetToDescribe> sets, const Dataset& data, std::size_t group,
                     const SkillNames* names, std::size_t limit) {
    if (group >= data.groups.size()) {
        throw std::invalid_argument("output group " + std::to_string(group) + " does not exist");
    }
    SkillsTable table;
    table.group = group;
    const auto& outputs = data.groups[group].outputs;
    for (std::size_t o : outputs) table.outputs.push_back(data.output_names[o]);
    std::stable_sort(sets.begin(), sets.end(), [](const SetToDescribe& a, const SetToDescribe& b) {
        if (a.points->size() != b.points->size()) return a.points->size() > b.points->size();
        return a.id < b.id;
    });
    const std::size_t described = std::min(limit, sets.size());
    table.left_out = sets.size() - described;
    for (std::size_t i = 0; i < described; ++i) {
        const SetToDescribe& set = sets[i];
        SkillDescription skill;
        skill.id = set.id;
        skill.name = skill_name(names, set.id);
        skill.points = set.points->size();
        if (set.models != nullptr) {
            for (std::size_t d = 0; d < set.models->size() && d < outputs.size(); ++d) {
                const DimensionModel& model = (*set.models)[d];
                skill.formulas.push_back(
                    OutputFormula{data.output_names[outputs[d]], model.complexity,
                                  model.form.family.describe(data.input_names),
                                  family_in_words(model.form.family, data.input_names),
                                  readable_formula(model.form, data.input_names)});
            }
        }
        skill.domain = domain_of(data, *set.points, set.models);
        skill.domain_words = domain_in_words(data, skill.domain);
        skill.digest = points_digest(data, *set.points);
        table.skills.push_back(std::move(skill));
    }
    return table;
}

}  // namespace

std::string format_3_digits(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

std::string join_in_words(const std::vector<std::string>& words) {
    std::string text;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0) text += i + 1 == words.size() ? " and " : ", ";
        text += words[i];
    }
    return text;
}

std::string family_in_words(const Family& family, const std::vector<std::string>& input_names) {
    if (family.is_constant()) return "constant";
    std::vector<std::string> inputs;
    for (int k : family.inputs) inputs.push_back(input_name(input_names, k));
    const std::string in = join_in_words(inputs);
    const std::string degree = std::to_string(family.degree);
    if (inputs.size() == 1) {
        return family.degree == 1 ? "straight line in " + in
                                  : "curve of degree " + degree + " in " + in;
    }
    if (family.degree == 1) {
        return inputs.size() == 2 ? "flat plane in " + in : "linear function of " + in;
    }
    return "polynomial of degree " + degree + " in " + in;
}

std::string readable_formula(const Form& form, const std::vector<std::string>& input_names) {
    return form.formula(input_names, 1e-3, 3);
}

std::string skill_name(const SkillNames* names, SetId id) {
    if (names == nullptr) return {};
    const auto it = names->find(id);
    return it == names->end() ? std::string() : it->second;
}

SkillsTable describe_skills(const Model& model, const Dataset& data, std::size_t group,
                            const SkillNames* names, std::size_t limit) {
    if (group >= model.groups.size()) {
        throw std::invalid_argument("output group " + std::to_string(group) + " does not exist");
    }
    std::vector<SetToDescribe> sets;
    for (const Skill& skill : model.groups[group].skills)
        sets.push_back({skill.id, &skill.points, &skill.models});
    SkillsTable table = describe(std::move(sets), data, group, names, limit);
    table.final = true;
    return table;
}

SkillsTable describe_sets(const TimelineGroupState& state, const Dataset& data, std::size_t group,
                          const SkillNames* names, std::size_t limit) {
    std::vector<SetToDescribe> sets;
    for (SetId id : state.grouped) {
        const TimelineSet& set = state.sets.at(id);
        sets.push_back({id, &set.points, set.models.get()});
    }
    // Rows of later batches are alone but not data yet.
    const std::size_t singletons =
        state.sets.size() - sets.size() - state.rows_to_come(data.size());
    SkillsTable table = describe(std::move(sets), data, group, names, limit);
    table.singletons = singletons;
    return table;
}

std::string points_digest(const Dataset& data, const std::vector<PointIndex>& points) {
    std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
    const auto mix = [&hash](std::uint64_t word) {
        for (int byte = 0; byte < 8; ++byte) {
            hash ^= (word >> (8 * byte)) & 0xFF;
            hash *= 1099511628211ull;
        }
    };
    mix(points.size());
    for (PointIndex p : points) {
        mix(p);
        if (p >= data.size()) continue;
        const auto row = static_cast<Eigen::Index>(p);
        for (Eigen::Index k = 0; k < data.inputs.cols(); ++k)
            mix(std::bit_cast<std::uint64_t>(data.inputs(row, k)));
        for (Eigen::Index k = 0; k < data.outputs.cols(); ++k)
            mix(std::bit_cast<std::uint64_t>(data.outputs(row, k)));
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

}  // namespace cocotte::run
