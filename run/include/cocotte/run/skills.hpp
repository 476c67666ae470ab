// The skills of a learned model, or the sets of one step, described for people: per skill its
// points, its formula per output and its domain in words, and a family in plain words. The one
// owner of these words for `cocotte learn`'s table, the views' skills table, the studio's Skills
// panel and the captions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <cocotte/dataset.hpp>
#include <cocotte/ids.hpp>
#include <cocotte/model.hpp>
#include <cocotte/polynomial.hpp>
#include <cocotte/timeline.hpp>

namespace cocotte::run {

// A value for prose: 3 significant digits ("0.031", "12.5", "1.2e+04").
std::string format_3_digits(double value);

// "a", "a and b", "a, b and c".
std::string join_in_words(const std::vector<std::string>& words);

// A family in plain words, without an article, so a caller can say "a" or "one": "constant",
// "straight line in x_actuator", "curve of degree 2 in q1_4", "flat plane in a and b", "linear
// function of a, b and c", "polynomial of degree 2 in a and b".
std::string family_in_words(const Family& family, const std::vector<std::string>& input_names);

// A form's formula for reading (tables, the inspector): 3 significant digits, and terms below
// 1e-3 of the largest coefficient left out, as they would not show at 3 digits beside it.
std::string readable_formula(const Form& form, const std::vector<std::string>& input_names);

// The names people gave skills (in the studio), by set id, for the run they were given for.
using SkillNames = std::map<SetId, std::string>;

// The name of `id` in `names`, or empty.
std::string skill_name(const SkillNames* names, SetId id);

// One input's range over a skill's own points.
struct InputRange {
    std::size_t input = 0;  // index into Dataset::input_names
    double min = 0.0;
    double max = 0.0;
};

struct OutputFormula {
    std::string output;  // the output's name
    int complexity = 0;
    std::string family;   // Family::describe: "degree 1 in x_actuator"
    std::string words;    // family_in_words: "straight line in x_actuator"
    std::string formula;  // in the raw inputs, 3 significant digits: "0.766 + 0.999*x_actuator"
};

// Where the domains in words come from, said once by every table.
inline constexpr const char* kDomainSource = "from its points";
// The domain in words of a skill no input narrows and no model depends on.
inline constexpr const char* kWholeDomain = "every input over its whole range";

struct SkillDescription {
    SetId id = 0;
    std::string name;  // the user's, empty when none
    std::size_t points = 0;
    std::vector<OutputFormula> formulas;  // one per output of the group, in the group's order
    // The inputs that say where the skill applies (see describe_skills), in input order.
    std::vector<InputRange> domain;
    std::string domain_words;  // "x_actuator in [1.01, 4.99]", or kWholeDomain
    std::string digest;        // points_digest of its points: a name sticks to this very set
};

struct SkillsTable {
    std::size_t group = 0;
    std::vector<std::string> outputs;  // the group's output names
    // True for a final model's skills; false for the sets of a step before the classifier.
    bool final = false;
    // By points, most first; ties by id. At most the `limit` asked for.
    std::vector<SkillDescription> skills;
    std::size_t left_out = 0;    // listed sets beyond the limit
    std::size_t singletons = 0;  // a step's points still alone, counted but not listed
};

inline constexpr std::size_t kEverySkill = std::numeric_limits<std::size_t>::max();

// Every skill of the final model's output group `group` (singletons too: they are skills).
// A skill's domain in words names, from the skill's own points (kDomainSource), each input a
// model of the skill depends on (the range the formula was fitted over) and each input its
// points cover less than 90% of the data's range of (the skill lives in part of it: how a
// constant's domain shows); inputs the skill spans add nothing and are left out. Throws
// std::invalid_argument when the group does not exist.
SkillsTable describe_skills(const Model& model, const Dataset& data, std::size_t group,
                            const SkillNames* names = nullptr, std::size_t limit = kEverySkill);

// The sets of a step that have grown (more than one point), described as skills would be;
// the singletons are only counted. Before the classifier they are not skills yet (final false).
SkillsTable describe_sets(const TimelineGroupState& state, const Dataset& data, std::size_t group,
                          const SkillNames* names = nullptr, std::size_t limit = kEverySkill);

// A fingerprint (16 hex digits, FNV-1a) of the points' indices and values: the same set of the
// same data gives the same digest, another set or other data almost surely another.
std::string points_digest(const Dataset& data, const std::vector<PointIndex>& points);

}  // namespace cocotte::run
