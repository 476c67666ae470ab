// Recording the learner's steps and reading and writing trace files.
#include <cocotte/trace.hpp>

#include <cocotte/io.hpp>

#include "json_io.hpp"

namespace cocotte {
namespace {

using namespace json_io;

std::vector<std::string> group_output_names(const Trace& trace, std::size_t group) {
    std::vector<std::string> names;
    for (std::size_t index : trace.groups.at(group).outputs)
        names.push_back(trace.output_names.at(index));
    return names;
}

json models_to_json(const std::vector<DimensionModel>& models, const Trace& trace,
                    std::size_t group) {
    const auto outputs = group_output_names(trace, group);
    json out = json::array();
    for (std::size_t t = 0; t < models.size(); ++t) {
        out.push_back(form_to_json(models[t], outputs.at(t), trace.input_names));
    }
    return out;
}

std::vector<int> recorded_values(const std::vector<UnionComplexity>& complexities) {
    std::vector<int> values;
    for (const UnionComplexity& complexity : complexities) {
        values.push_back(complexity.recorded_value());
    }
    return values;
}

json step_to_json(const TraceStep& step, const Trace& trace) {
    switch (step.kind) {
        case TraceStep::Kind::merge: {
            const MergeAttempt& m = step.merge;
            json out{{"kind", "merge"},
                     {"group", m.candidate.group},
                     {"a", m.candidate.a},
                     {"b", m.candidate.b},
                     {"distance", m.candidate.distance},
                     {"accepted", m.accepted},
                     {"complexity_a", m.complexity_a},
                     {"complexity_b", m.complexity_b},
                     {"complexity_union", recorded_values(m.complexity_union)},
                     {"budgets", m.budgets},
                     {"failed_fits", m.failed_fits}};
            if (m.accepted) {
                out["merged"] = m.merged;
                out["models"] = models_to_json(m.models, trace, m.candidate.group);
            }
            return out;
        }
        case TraceStep::Kind::artifact: {
            const ArtifactAttempt& a = step.artifact;
            json moves = json::array();
            for (const auto& [point, target] : a.moves)
                moves.push_back(json::array({point, target}));
            json updated = json::array();
            for (const auto& [id, models] : a.updated) {
                updated.push_back(
                    json{{"id", id}, {"models", models_to_json(models, trace, a.group)}});
            }
            return json{{"kind", "artifact"}, {"group", a.group},         {"set", a.set},
                        {"points", a.points}, {"dissolved", a.dissolved}, {"moves", moves},
                        {"updated", updated}, {"reason", a.reason}};
        }
        case TraceStep::Kind::classifier:
            return json{{"kind", "classifier"},
                        {"group", step.classifier.group},
                        {"sets", step.classifier.sets},
                        {"trees", step.classifier.trees}};
    }
    return {};
}

std::vector<int> read_ints(const Reader& reader, const json& object, const std::string& key,
                           const std::string& path) {
    std::vector<int> out;
    const json& values = reader.array(object, key, path);
    for (std::size_t i = 0; i < values.size(); ++i) {
        out.push_back(static_cast<int>(reader.integer(
            values[i], path + "." + key + "[" + std::to_string(i) + "]", -1, 1 << 20)));
    }
    return out;
}

SetId read_id(const Reader& reader, const json& object, const std::string& key,
              const std::string& path) {
    return static_cast<SetId>(
        reader.integer(reader.get(object, key, path), path + "." + key, 0, 0xffffffffLL));
}

std::vector<DimensionModel> read_models(const Reader& reader, const json& object,
                                        const std::string& path, const Trace& trace,
                                        std::size_t group) {
    const json& models = reader.array(object, "models", path);
    if (models.size() != trace.groups[group].outputs.size()) {
        reader.fail(path + ".models", "expected one model per output of the group");
    }
    std::vector<DimensionModel> out;
    for (std::size_t t = 0; t < models.size(); ++t) {
        out.push_back(read_form(reader, models[t], path + ".models[" + std::to_string(t) + "]",
                                trace.input_names, trace.points));
    }
    return out;
}

TraceStep read_step(const Reader& reader, const json& object, const std::string& path,
                    const Trace& trace) {
    TraceStep step;
    const std::string kind = reader.string(reader.get(object, "kind", path), path + ".kind");
    const auto group = static_cast<std::size_t>(
        reader.integer(reader.get(object, "group", path), path + ".group", 0,
                       static_cast<long long>(trace.groups.size()) - 1));
    const std::size_t dims = trace.groups[group].outputs.size();
    if (kind == "merge") {
        step.kind = TraceStep::Kind::merge;
        MergeAttempt& m = step.merge;
        m.candidate = MergeCandidate{
            group, read_id(reader, object, "a", path), read_id(reader, object, "b", path),
            reader.number(reader.get(object, "distance", path), path + ".distance")};
        const json& accepted = reader.get(object, "accepted", path);
        if (!accepted.is_boolean()) reader.fail(path + ".accepted", "expected true or false");
        m.accepted = accepted.get<bool>();
        m.complexity_a = read_ints(reader, object, "complexity_a", path);
        m.complexity_b = read_ints(reader, object, "complexity_b", path);
        // read_ints keeps to [-1, 2^20]: every number there is a recorded value.
        std::vector<int> union_values = read_ints(reader, object, "complexity_union", path);
        m.budgets = read_ints(reader, object, "budgets", path);
        for (const auto* values : {&m.complexity_a, &m.complexity_b, &union_values, &m.budgets}) {
            if (values->size() != dims)
                reader.fail(path, "expected one complexity per output of the group");
        }
        for (int value : union_values) {
            m.complexity_union.push_back(UnionComplexity::from_recorded_value(value));
        }
        m.failed_fits = static_cast<std::size_t>(reader.integer(
            reader.get(object, "failed_fits", path), path + ".failed_fits", 0, 1LL << 40));
        if (m.accepted) {
            m.merged = read_id(reader, object, "merged", path);
            m.models = read_models(reader, object, path, trace, group);
        }
    } else if (kind == "artifact") {
        step.kind = TraceStep::Kind::artifact;
        ArtifactAttempt& a = step.artifact;
        a.group = group;
        a.set = read_id(reader, object, "set", path);
        a.points = static_cast<std::size_t>(
            reader.integer(reader.get(object, "points", path), path + ".points", 0, 1LL << 40));
        const json& dissolved = reader.get(object, "dissolved", path);
        if (!dissolved.is_boolean()) reader.fail(path + ".dissolved", "expected true or false");
        a.dissolved = dissolved.get<bool>();
        const json& moves = reader.array(object, "moves", path);
        for (std::size_t i = 0; i < moves.size(); ++i) {
            const std::string move_path = path + ".moves[" + std::to_string(i) + "]";
            if (!moves[i].is_array() || moves[i].size() != 2)
                reader.fail(move_path, "expected [point, set]");
            a.moves.emplace_back(
                static_cast<PointIndex>(reader.integer(moves[i][0], move_path, 0,
                                                       static_cast<long long>(trace.points) - 1)),
                static_cast<SetId>(reader.integer(moves[i][1], move_path, 0, 0xffffffffLL)));
        }
        const json& updated = reader.array(object, "updated", path);
        for (std::size_t i = 0; i < updated.size(); ++i) {
            const std::string update_path = path + ".updated[" + std::to_string(i) + "]";
            a.updated.emplace_back(read_id(reader, updated[i], "id", update_path),
                                   read_models(reader, updated[i], update_path, trace, group));
        }
        a.reason = reader.string(reader.get(object, "reason", path), path + ".reason");
    } else if (kind == "classifier") {
        step.kind = TraceStep::Kind::classifier;
        step.classifier.group = group;
        const json& sets = reader.array(object, "sets", path);
        for (std::size_t i = 0; i < sets.size(); ++i) {
            step.classifier.sets.push_back(static_cast<SetId>(reader.integer(
                sets[i], path + ".sets[" + std::to_string(i) + "]", 0, 0xffffffffLL)));
        }
        step.classifier.trees = static_cast<int>(
            reader.integer(reader.get(object, "trees", path), path + ".trees", 0, 1 << 20));
    } else {
        reader.fail(path + ".kind", "expected merge, artifact or classifier, found '" + kind + "'");
    }
    return step;
}

}  // namespace

std::size_t TraceStep::group() const {
    switch (kind) {
        case Kind::merge:
            return merge.candidate.group;
        case Kind::artifact:
            return artifact.group;
        case Kind::classifier:
            return classifier.group;
    }
    return 0;
}

TraceRecorder::TraceRecorder(const Dataset& data) {
    trace_.points = data.size();
    trace_.input_names = data.input_names;
    trace_.output_names = data.output_names;
    trace_.groups = data.groups;
}

void TraceRecorder::merge_accepted(const MergeAttempt& attempt) {
    trace_.steps.push_back(TraceStep{TraceStep::Kind::merge, attempt, {}, {}});
}

void TraceRecorder::merge_refused(const MergeAttempt& attempt) {
    trace_.steps.push_back(TraceStep{TraceStep::Kind::merge, attempt, {}, {}});
}

void TraceRecorder::artifact_dissolved(const ArtifactAttempt& attempt) {
    trace_.steps.push_back(TraceStep{TraceStep::Kind::artifact, {}, attempt, {}});
}

void TraceRecorder::artifact_kept(const ArtifactAttempt& attempt) {
    trace_.steps.push_back(TraceStep{TraceStep::Kind::artifact, {}, attempt, {}});
}

void TraceRecorder::classifier_trained(const ClassifierTrained& trained) {
    trace_.steps.push_back(TraceStep{TraceStep::Kind::classifier, {}, {}, trained});
}

std::string trace_to_json(const Trace& trace) {
    json groups = json::array();
    for (std::size_t g = 0; g < trace.groups.size(); ++g) {
        groups.push_back(json{{"outputs", group_output_names(trace, g)}});
    }
    json steps = json::array();
    for (const TraceStep& step : trace.steps) steps.push_back(step_to_json(step, trace));
    json document{{"format", kTraceFormat},
                  {"version", kTraceVersion},
                  {"points", trace.points},
                  {"inputs", trace.input_names},
                  {"outputs", trace.output_names},
                  {"groups", groups},
                  {"steps", steps}};
    if (trace.learned_with) document[kLearnedWith] = learn_record_to_json(*trace.learned_with);
    return document.dump(1) + "\n";
}

Trace trace_from_json(const std::string& text, const std::string& file_name) {
    const json document = parse_document(text, file_name);
    const Reader reader(file_name);
    check_format(reader, document, kTraceFormat, kTraceVersion);
    Trace trace;
    trace.points = static_cast<std::size_t>(
        reader.integer(reader.get(document, "points", ""), "points", 1, 1LL << 40));
    trace.input_names = reader.strings(document, "inputs", "");
    trace.output_names = reader.strings(document, "outputs", "");
    const json& groups = reader.array(document, "groups", "");
    for (std::size_t g = 0; g < groups.size(); ++g) {
        OutputGroup group;
        const std::string path = "groups[" + std::to_string(g) + "]";
        for (const std::string& name : reader.strings(groups[g], "outputs", path)) {
            const std::size_t index = index_of(trace.output_names, name);
            if (index == trace.output_names.size())
                reader.fail(path + ".outputs", "unknown output '" + name + "'");
            group.outputs.push_back(index);
        }
        if (group.outputs.empty()) reader.fail(path + ".outputs", "a group needs an output");
        trace.groups.push_back(std::move(group));
    }
    if (trace.groups.empty()) reader.fail("groups", "a trace needs a group");
    const json& steps = reader.array(document, "steps", "");
    for (std::size_t i = 0; i < steps.size(); ++i) {
        trace.steps.push_back(
            read_step(reader, steps[i], "steps[" + std::to_string(i) + "]", trace));
    }
    trace.learned_with = read_learn_record(reader, document);
    return trace;
}

void save_trace(const Trace& trace, const std::filesystem::path& path) {
    write_file_atomically(path, trace_to_json(trace));
}

Trace load_trace(const std::filesystem::path& path) {
    return trace_from_json(read_text_file(path), path.string());
}

}  // namespace cocotte
