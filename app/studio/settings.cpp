// The settings file: JSON via nlohmann_json, written atomically, damaged files kept as .bad.
#include "settings.hpp"

#include <algorithm>
#include <cmath>
#include <cocotte/io.hpp>
#include <cocotte/neighbour_rule.hpp>
#include <cocotte/run/options.hpp>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <system_error>
#include <type_traits>

namespace cocotte::studio {
namespace {

constexpr const char* kFormat = "cocotte-studio-settings";
constexpr int kVersion = 1;

// A section of the file and its name, so that a message names the field ("window.width").
struct Section {
    const nlohmann::json& object;
    std::string name;
    std::string field(const char* key) const { return name.empty() ? key : name + "." + key; }
};

[[noreturn]] void damaged(const std::string& field, const std::string& what) {
    throw std::runtime_error(field + ": " + what);
}

// A number the field's type cannot hold: converting it would be undefined behaviour (a double
// beyond an int) or a silent wrap (-1 as a seed), so it counts as damage.
template <class T>
void check_number_fits(const nlohmann::json& number, const std::string& field) {
    bool fits = true;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
        // 2^digits is exact as a double; a double below it truncates into T.
        const double limit = std::ldexp(1.0, std::numeric_limits<T>::digits);
        if (number.is_number_float()) {
            const double value = number.get<double>();
            fits = value < limit && (std::is_signed_v<T> ? value >= -limit : value > -1.0);
        } else if (number.is_number_unsigned()) {
            fits = number.get<std::uint64_t>() <=
                   static_cast<std::uint64_t>(std::numeric_limits<T>::max());
        } else {
            const std::int64_t value = number.get<std::int64_t>();
            fits =
                std::is_signed_v<T>
                    ? value >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
                          value <= static_cast<std::int64_t>(std::numeric_limits<T>::max())
                    : value >= 0 && static_cast<std::uint64_t>(value) <=
                                        static_cast<std::uint64_t>(std::numeric_limits<T>::max());
        }
    } else if constexpr (std::is_floating_point_v<T>) {
        fits = std::abs(number.get<double>()) <= static_cast<double>(std::numeric_limits<T>::max());
    }
    if (!fits) damaged(field, "the number " + number.dump() + " is out of range");
}

// Reads `key` into `value` when present; a wrong type throws (the file counts as damaged).
template <class T>
void read(const Section& section, const char* key, T& value) {
    const auto found = section.object.find(key);
    if (found == section.object.end()) return;
    try {
        if (found->is_number()) check_number_fits<T>(*found, section.field(key));
        value = found->template get<T>();
    } catch (const nlohmann::json::exception& error) {
        damaged(section.field(key), error.what());
    }
}

nlohmann::json learner_to_json(const LearnOptions& o) {
    return {{"mode", to_string(o.mode)},
            {"plus_passes", to_string(o.plus_passes)},
            {"metric", to_string(o.distance.metric)},
            {"distance_outputs", o.distance.use_outputs},
            {"trees", o.trees},
            {"forest_depth", o.forest_depth},
            {"artifact_filter", o.artifact_filter},
            {"reference_fit", o.reference_fit},
            {"precision_scale", o.precision_scale},
            {"batches", {{"count", o.batches.count}, {"every", o.batches.every}}},
            {"neighbours", o.neighbours},
            {"neighbour_margin", o.neighbour_margin},
            {"drop_outliers", o.drop_outliers},
            {"outlier_max_points", o.outlier_max_points},
            {"forest_seed", o.forest_seed}};
}

// A name the command line spells (`parse` gives none for another): a wrong one is damage.
template <class T, class Parse>
void read_name(const Section& section, const char* key, T& value, Parse parse) {
    std::string name = to_string(value);
    read(section, key, name);
    const auto parsed = parse(name);
    if (!parsed) damaged(section.field(key), std::string("unknown ") + key + " '" + name + "'");
    value = *parsed;
}

// A count, read as signed so that a negative one is clamped to `low` rather than wrapping
// around to a huge unsigned value.
void read_count(const Section& section, const char* key, std::size_t& value, std::int64_t low,
                std::int64_t high) {
    auto count = static_cast<std::int64_t>(value);
    read(section, key, count);
    value = static_cast<std::size_t>(std::clamp(count, low, high));
}

// Missing fields keep LearnOptions' defaults; a wrong type or an unknown name counts as damage;
// a number out of the command line's range is clamped into it.
void read_learner(const Section& object, LearnOptions& o) {
    read_name(object, "mode", o.mode, parse_learn_mode);
    read_name(object, "plus_passes", o.plus_passes, parse_plus_passes);
    read_name(object, "metric", o.distance.metric, parse_metric);
    read(object, "distance_outputs", o.distance.use_outputs);
    read(object, "trees", o.trees);
    read(object, "forest_depth", o.forest_depth);
    read(object, "artifact_filter", o.artifact_filter);
    read(object, "reference_fit", o.reference_fit);
    read(object, "precision_scale", o.precision_scale);
    if (const auto found = object.object.find("batches"); found != object.object.end()) {
        if (!found->is_object()) damaged(object.field("batches"), "not an object");
        const Section batches{*found, object.field("batches")};
        read_count(batches, "count", o.batches.count, 1, run::kMaxRows);
        read_count(batches, "every", o.batches.every, 0, run::kMaxRows);
    }
    read_count(object, "neighbours", o.neighbours, 0, static_cast<std::int64_t>(kMaxNeighbours));
    read(object, "neighbour_margin", o.neighbour_margin);
    read(object, "drop_outliers", o.drop_outliers);
    read_count(object, "outlier_max_points", o.outlier_max_points, 1, run::kMaxOutlierSetPoints);
    read(object, "forest_seed", o.forest_seed);
}

nlohmann::json skill_names_to_json(const std::vector<SkillNameEntry>& names) {
    nlohmann::json list = nlohmann::json::array();
    for (const SkillNameEntry& entry : names) {
        list.push_back({{"source", entry.source},
                        {"skill", entry.skill},
                        {"digest", entry.digest},
                        {"name", entry.name}});
    }
    return list;
}

// Entries that are not what save_settings writes are skipped and described, not fatal.
std::vector<SkillNameEntry> read_skill_names(const nlohmann::json& json, std::string* skipped) {
    std::vector<SkillNameEntry> names;
    const auto found = json.find("skill_names");
    if (found == json.end()) return names;
    if (!found->is_array()) damaged("skill_names", "skill_names is not a list");
    std::vector<std::string> problems;
    for (std::size_t i = 0; i < found->size(); ++i) {
        const nlohmann::json& item = (*found)[i];
        const auto string_field = [&](const char* key) {
            return item.contains(key) && item.at(key).is_string();
        };
        std::string problem;
        if (!item.is_object()) {
            problem = "not an object";
        } else if (!string_field("source") || !string_field("digest") || !string_field("name")) {
            problem = "\"source\", \"digest\" and \"name\" must be strings";
        } else if (!item.contains("skill") || !item.at("skill").is_number_unsigned() ||
                   item.at("skill").get<std::uint64_t>() > std::numeric_limits<SetId>::max()) {
            problem = "\"skill\" must be a set id (a whole number >= 0)";
        }
        if (!problem.empty()) {
            problems.push_back("entry " + std::to_string(i + 1) + ": " + problem);
            continue;
        }
        names.push_back(SkillNameEntry{
            item.at("source").get<std::string>(), item.at("skill").get<SetId>(),
            item.at("digest").get<std::string>(), item.at("name").get<std::string>()});
    }
    if (skipped != nullptr && !problems.empty()) {
        *skipped = std::to_string(problems.size()) +
                   (problems.size() == 1 ? " skill name was" : " skill names were") + " left out (";
        for (std::size_t i = 0; i < problems.size(); ++i)
            *skipped += (i > 0 ? "; " : "") + problems[i];
        *skipped += ") and will not be saved again";
    }
    return names;
}

void clamp_ranges(StudioSettings& s) {
    s.window_width = std::clamp(s.window_width, 320, 16384);
    s.window_height = std::clamp(s.window_height, 240, 16384);
    s.ui_scale = std::clamp(s.ui_scale, 0.5f, 3.0f);
    s.panel_width = std::clamp(s.panel_width, 200.0f, 1200.0f);
    s.speed = std::clamp(s.speed, 0.25, 500.0);
    // A speed the studio does not offer (a hand-edited file) would show in no combo entry.
    if (!views::is_replay_speed(s.replay_speed)) s.replay_speed = views::kDefaultReplaySpeed;
    s.input_x = std::clamp(s.input_x, 0, 1000);
    s.input_y = std::clamp(s.input_y, 0, 1000);
    LearnOptions& learner = s.learner;
    learner.trees = std::clamp(learner.trees, 1, run::kMaxTrees);
    learner.forest_depth = std::clamp(learner.forest_depth, 0, kMaxForestDepth);
    learner.precision_scale =
        std::clamp(learner.precision_scale, kMinPrecisionScale, kMaxPrecisionScale);
    learner.neighbour_margin =
        std::clamp(learner.neighbour_margin, run::kMinNeighbourMargin, run::kMaxNeighbourMargin);
}

}  // namespace

std::filesystem::path default_settings_path() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    if (xdg != nullptr && *xdg != '\0') {
        return std::filesystem::path(xdg) / "cocotte-studio" / "settings.json";
    }
    const char* home = std::getenv("HOME");
    if (home != nullptr && *home != '\0') {
        return std::filesystem::path(home) / ".config" / "cocotte-studio" / "settings.json";
    }
    return "settings.json";
}

std::string settings_to_json(const StudioSettings& s) {
    nlohmann::json parameters = nlohmann::json::object();
    for (const auto& [name, value] : s.parameters) parameters[name] = value;
    const nlohmann::json json = {
        {"format", kFormat},
        {"version", kVersion},
        {"window", {{"width", s.window_width}, {"height", s.window_height}}},
        {"layout",
         {{"name", s.layout},
          {"panels_visible", s.panels_visible},
          {"ui_scale", s.ui_scale},
          {"panel_width", s.panel_width},
          {"explanation", views::explanation_name(s.explanation)}}},
        {"playback", {{"speed", s.speed}, {"replay_speed", s.replay_speed}}},
        {"session",
         {{"scene", s.scene},
          {"parameters", parameters},
          {"imported", s.imported},
          {"import_csv", s.import_csv},
          {"import_structure", s.import_structure}}},
        {"learner", learner_to_json(s.learner)},
        {"data_view",
         {{"two_inputs", s.two_inputs}, {"input_x", s.input_x}, {"input_y", s.input_y}}},
        {"skill_names", skill_names_to_json(s.skill_names)},
    };
    return json.dump(2) + "\n";
}

namespace {

// The document, or a message naming the line: nlohmann's parse errors do; a number beyond a
// double ("number overflow parsing '1e400'") comes without a position, so the quoted token is
// looked up in the text.
nlohmann::json parse_settings_text(const std::string& text) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& error) {
        throw std::runtime_error(std::string("not valid JSON: ") + error.what());
    } catch (const nlohmann::json::out_of_range& error) {
        const std::string message = error.what();
        const std::size_t open = message.find('\'');
        const std::size_t close = open == std::string::npos ? open : message.find('\'', open + 1);
        const std::string token =
            close == std::string::npos ? "" : message.substr(open + 1, close - open - 1);
        const std::size_t at = token.empty() ? std::string::npos : text.find(token);
        if (at == std::string::npos) throw std::runtime_error("not valid JSON: " + message);
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
        throw std::runtime_error("line " + std::to_string(line) +
                                 ": a number beyond the range of a double (" + token + ")");
    }
}

}  // namespace

StudioSettings settings_from_json(const std::string& text, std::string* skipped) {
    const nlohmann::json json = parse_settings_text(text);
    if (!json.is_object()) throw std::runtime_error("the settings are not a JSON object");
    const auto format = json.find("format");
    if (format == json.end() || !format->is_string() || format->get<std::string>() != kFormat) {
        damaged("format", "not a cocotte-studio settings file");
    }
    StudioSettings s;
    const nlohmann::json empty = nlohmann::json::object();
    const auto section = [&](const char* key) -> Section {
        const auto found = json.find(key);
        if (found == json.end()) return {empty, key};
        if (!found->is_object()) damaged(key, std::string(key) + " is not an object");
        return {*found, key};
    };
    const Section window = section("window");
    read(window, "width", s.window_width);
    read(window, "height", s.window_height);
    const Section layout = section("layout");
    read(layout, "name", s.layout);
    read(layout, "panels_visible", s.panels_visible);
    read(layout, "ui_scale", s.ui_scale);
    read(layout, "panel_width", s.panel_width);
    std::string explanation = views::explanation_name(s.explanation);
    read(layout, "explanation", explanation);
    const auto parsed = views::parse_explanation(explanation);
    if (!parsed) damaged(layout.field("explanation"), "unknown explanation '" + explanation + "'");
    s.explanation = *parsed;
    const Section playback = section("playback");
    read(playback, "speed", s.speed);
    read(playback, "replay_speed", s.replay_speed);
    const Section session = section("session");
    read(session, "scene", s.scene);
    read(session, "parameters", s.parameters);
    // Before the learner section existed, session.seed was the forest's seed.
    read(session, "seed", s.learner.forest_seed);
    read(session, "imported", s.imported);
    read(session, "import_csv", s.import_csv);
    read(session, "import_structure", s.import_structure);
    read_learner(section("learner"), s.learner);
    const Section data_view = section("data_view");
    read(data_view, "two_inputs", s.two_inputs);
    read(data_view, "input_x", s.input_x);
    read(data_view, "input_y", s.input_y);
    s.skill_names = read_skill_names(json, skipped);
    clamp_ranges(s);
    return s;
}

LoadedSettings load_settings(const std::filesystem::path& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return {};
    try {
        std::string skipped;
        StudioSettings settings = settings_from_json(read_text_file(path), &skipped);
        return {std::move(settings),
                skipped.empty() ? "" : "The settings file " + path.string() + ": " + skipped + "."};
    } catch (const std::exception& damage) {
        std::filesystem::path aside = path;
        aside += ".bad";
        std::error_code rename_error;
        std::filesystem::rename(path, aside, rename_error);
        std::string notice = "The settings file " + path.string() + " was damaged (" +
                             damage.what() + "); the studio started with its defaults. ";
        notice += rename_error ? "It could not be moved aside (" + rename_error.message() +
                                     ") and is left untouched."
                               : "The damaged file was kept as " + aside.string() + ".";
        return {StudioSettings{}, notice, !rename_error};
    }
}

void save_settings(const std::filesystem::path& path, const StudioSettings& settings) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    write_file_atomically(path, settings_to_json(settings));
}

}  // namespace cocotte::studio
