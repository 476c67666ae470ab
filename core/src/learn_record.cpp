// The learned_with record of model and trace files: the learner's options and the data's scene.
#include <limits>
#include <nlohmann/json.hpp>

#include <cocotte/neighbour_rule.hpp>

#include "json_io.hpp"

namespace cocotte::json_io {
namespace {

bool read_bool(const Reader& reader, const json& object, const std::string& key,
               const std::string& path) {
    const json& value = reader.get(object, key, path);
    if (!value.is_boolean()) reader.fail(path + "." + key, "expected true or false");
    return value.get<bool>();
}

}  // namespace

json learn_record_to_json(const LearnRecord& record) {
    const LearnOptions& o = record.options;
    json out{{"options",
              {{"mode", to_string(o.mode)},
               {"metric", to_string(o.distance.metric)},
               {"distance_outputs", o.distance.use_outputs},
               {"trees", o.trees},
               {"artifact_filter", o.artifact_filter},
               {"reference_fit", o.reference_fit},
               {"forest_seed", o.forest_seed}}}};
    // Written only when set: files of the authors' single COCOTTE+ pass stay as they were.
    if (o.plus_passes != PlusPasses::once) out["options"]["plus_passes"] = to_string(o.plus_passes);
    // Written only when set, so that files learned with the authors' depth stay as they were.
    if (o.forest_depth != 0) out["options"]["forest_depth"] = o.forest_depth;
    // Written only when set: files learned at the data's own precision stay as they were.
    if (o.precision_scale != 1.0) out["options"]["precision_scale"] = o.precision_scale;
    // Written only when the rule predicts: files predicting with the forest alone (the paper's,
    // `--paper`) stay as they were, and read back without the rule.
    if (o.neighbours != 0) {
        out["options"]["neighbours"] = o.neighbours;
        out["options"]["neighbour_margin"] = o.neighbour_margin;
    }
    // Written only for batches: a file learned in one go reads as before.
    if (o.batches.every > 0) {
        out["options"]["batches_every"] = o.batches.every;
    } else if (o.batches.count > 1) {
        out["options"]["batches"] = o.batches.count;
    }
    // Written only when dropping: files of runs that keep their outliers stay as they were.
    if (o.drop_outliers) {
        out["options"]["drop_outliers"] = true;
        out["options"]["outlier_max_points"] = o.outlier_max_points;
    }
    if (record.scene) {
        out["scene"] = json{{"name", record.scene->name}, {"parameters", record.scene->parameters}};
    }
    return out;
}

std::optional<LearnRecord> read_learn_record(const Reader& reader, const json& document) {
    const auto found = document.find(kLearnedWith);
    if (found == document.end()) return std::nullopt;
    const std::string path = kLearnedWith;
    if (!found->is_object()) reader.fail(path, "expected an object");
    LearnRecord record;
    const std::string options_path = path + ".options";
    const json& options = reader.get(*found, "options", path);
    const std::string metric =
        reader.string(reader.get(options, "metric", options_path), options_path + ".metric");
    const auto parsed = parse_metric(metric);
    if (!parsed) reader.fail(options_path + ".metric", "unknown metric '" + metric + "'");
    LearnOptions& o = record.options;
    // The optional keys are written only where a run left the paper's settings (and the
    // neighbour rule's only when it predicts), so a key that is missing is the paper's value,
    // whatever LearnOptions' defaults are now.
    o = paper_options(o);
    // Files written before COCOTTE+ existed have no mode: they were learned with COCOTTE.
    const auto mode = options.find("mode");
    if (mode != options.end()) {
        const std::string text = reader.string(*mode, options_path + ".mode");
        const auto parsed_mode = parse_learn_mode(text);
        if (!parsed_mode) {
            reader.fail(options_path + ".mode",
                        "unknown mode '" + text + "' (cocotte or cocotte-plus)");
        }
        o.mode = *parsed_mode;
    }
    // Files without it were learned with the authors' single pass.
    const auto passes = options.find("plus_passes");
    if (passes != options.end()) {
        const std::string text = reader.string(*passes, options_path + ".plus_passes");
        const auto parsed_passes = parse_plus_passes(text);
        if (!parsed_passes) {
            reader.fail(options_path + ".plus_passes",
                        "unknown passes '" + text + "' (once or until-stable)");
        }
        o.plus_passes = *parsed_passes;
    }
    o.distance.metric = *parsed;
    o.distance.use_outputs = read_bool(reader, options, "distance_outputs", options_path);
    o.trees = static_cast<int>(reader.integer(reader.get(options, "trees", options_path),
                                              options_path + ".trees", 1,
                                              std::numeric_limits<int>::max()));
    o.artifact_filter = read_bool(reader, options, "artifact_filter", options_path);
    o.reference_fit = read_bool(reader, options, "reference_fit", options_path);
    const auto drop = options.find("drop_outliers");
    if (drop != options.end()) {
        o.drop_outliers = read_bool(reader, options, "drop_outliers", options_path);
        o.outlier_max_points = static_cast<std::size_t>(
            reader.integer(reader.get(options, "outlier_max_points", options_path),
                           options_path + ".outlier_max_points", 1, 1LL << 40));
    }
    const json& seed = reader.get(options, "forest_seed", options_path);
    if (!seed.is_number_unsigned()) {
        reader.fail(options_path + ".forest_seed", "expected a whole number from 0");
    }
    o.forest_seed = seed.get<std::uint64_t>();
    // Files without it were learned with the authors' depth.
    const auto depth = options.find("forest_depth");
    if (depth != options.end()) {
        o.forest_depth = static_cast<int>(
            reader.integer(*depth, options_path + ".forest_depth", 1, kMaxForestDepth));
    }
    const auto has = [&](const char* key) { return options.find(key) != options.end(); };
    // Files without it were learned at the data's own precision.
    if (has("precision_scale")) {
        const std::string scale_path = options_path + ".precision_scale";
        o.precision_scale = reader.number(options.at("precision_scale"), scale_path);
        if (!(o.precision_scale >= kMinPrecisionScale && o.precision_scale <= kMaxPrecisionScale)) {
            reader.fail(scale_path, "expected a number from 0.001 to 10");
        }
    }
    // Files without it predict with the forest alone (files from before the rule, and --paper).
    if (has("neighbours")) {
        o.neighbours = static_cast<std::size_t>(
            reader.integer(options.at("neighbours"), options_path + ".neighbours", 1,
                           static_cast<long long>(kMaxNeighbours)));
        const std::string margin_path = options_path + ".neighbour_margin";
        o.neighbour_margin =
            reader.number(reader.get(options, "neighbour_margin", options_path), margin_path);
        if (!(o.neighbour_margin >= 0.0 && o.neighbour_margin <= 1.0)) {
            reader.fail(margin_path, "expected a number from 0 to 1");
        }
    }
    if (has("batches") && has("batches_every")) {
        reader.fail(options_path, "batches and batches_every exclude each other");
    }
    if (has("batches")) {
        o.batches.count = static_cast<std::size_t>(
            reader.integer(options.at("batches"), options_path + ".batches", 1,
                           std::numeric_limits<std::int64_t>::max()));
    }
    if (has("batches_every")) {
        o.batches.every = static_cast<std::size_t>(
            reader.integer(options.at("batches_every"), options_path + ".batches_every", 1,
                           std::numeric_limits<std::int64_t>::max()));
    }
    const auto scene = found->find("scene");
    if (scene != found->end()) {
        const std::string scene_path = path + ".scene";
        SceneRecord source;
        source.name = reader.string(reader.get(*scene, "name", scene_path), scene_path + ".name");
        const json& parameters = reader.get(*scene, "parameters", scene_path);
        if (!parameters.is_object()) reader.fail(scene_path + ".parameters", "expected an object");
        for (const auto& [name, value] : parameters.items()) {
            source.parameters[name] = reader.number(value, scene_path + ".parameters." + name);
        }
        record.scene = std::move(source);
    }
    return record;
}

}  // namespace cocotte::json_io
