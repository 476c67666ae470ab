// Recording the learner's steps and reading and writing trace files.
#include <cocotte/trace.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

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

const char* outcome_name(PlusPairStep::Outcome outcome) {
    switch (outcome) {
        case PlusPairStep::Outcome::refused:
            return "refused";
        case PlusPairStep::Outcome::merge:
            return "merge";
        case PlusPairStep::Outcome::steal:
            return "steal";
    }
    return "";
}

const char* rollback_name(RollbackStep::Kind kind) {
    switch (kind) {
        case RollbackStep::Kind::opened:
            return "opened";
        case RollbackStep::Kind::kept:
            return "kept";
        case RollbackStep::Kind::validated:
            return "validated";
        case RollbackStep::Kind::rolled_back:
            return "rolled-back";
    }
    return "";
}

// A set a batch's new points never come near has no closest point: JSON has no infinity.
json finite_or_null(double value) {
    return std::isfinite(value) ? json(value) : json(nullptr);
}

json pair_to_json(const PlusPairStep& pair, const Trace& trace) {
    json nodes = json::array();
    for (const TraceNode& node : pair.nodes) {
        nodes.push_back(json{{"id", node.id},
                             {"children", node.children},
                             {"models", models_to_json(node.models, trace, pair.group)}});
    }
    json out{{"kind", "pair"},
             {"group", pair.group},
             {"outcome", outcome_name(pair.outcome)},
             {"p", pair.p},
             {"q", pair.q},
             {"distance", pair.distance},
             {"removed", pair.removed},
             {"added", pair.added},
             {"nodes", nodes},
             {"steals_tried", pair.steals_tried}};
    if (pair.outcome == PlusPairStep::Outcome::refused) return out;
    out["cost_before"] = pair.cost_before;
    out["cost_after"] = pair.cost_after;
    out["roots_before"] = pair.roots_before;
    out["roots_after"] = pair.roots_after;
    if (pair.outcome == PlusPairStep::Outcome::steal) {
        out["victim"] = pair.victim;
        out["stolen"] = pair.stolen;
        out["thief"] = pair.thief;
        out["remainder"] = remainder_name(pair.remainder);
        out["stolen_points"] = pair.stolen_points;
        out["stolen_models"] = models_to_json(pair.stolen_models, trace, pair.group);
    }
    return out;
}

// A cost the learner did not compute is null.
json known_cost(int cost) {
    return cost < 0 ? json(nullptr) : json(cost);
}

// Refused pairs and steals tried are most of a COCOTTE+ trace (arm-2016: 29 863 of its 30 160
// steps): they are written as one line each, in a `rows` step per run of them.
bool is_row(const TraceStep& step) {
    return step.kind == TraceStep::Kind::steal ||
           (step.kind == TraceStep::Kind::pair &&
            step.pair.outcome == PlusPairStep::Outcome::refused);
}

json row_of(const TraceStep& step) {
    if (step.kind == TraceStep::Kind::steal) {
        const StealTry& s = step.steal;
        return json::array({"steal", s.victim, s.stolen, s.thief, verdict_name(s.verdict), s.best,
                            known_cost(s.thief_cost), known_cost(s.remainder_cost),
                            remainder_name(s.remainder)});
    }
    const PlusPairStep& pair = step.pair;
    return json::array({"refused", pair.p, pair.q, pair.distance, pair.removed.at(0),
                        pair.removed.at(1), pair.steals_tried});
}

json outliers_to_json(const OutlierReport& report, const Trace& trace) {
    json outliers = json::array();
    for (const Outlier& outlier : report.outliers) {
        json refusals = json::array();
        for (const OutlierRefusal& refusal : outlier.refusals) {
            json errors = json::array();
            for (double error : refusal.errors) errors.push_back(finite_or_null(error));
            refusals.push_back(json{{"set", refusal.set},
                                    {"distance", refusal.distance},
                                    {"errors", errors},
                                    {"budgets", refusal.budgets},
                                    {"complexities", recorded_values(refusal.complexities)}});
        }
        outliers.push_back(
            json{{"point", outlier.point}, {"set", outlier.set}, {"refusals", refusals}});
    }
    json moves = json::array();
    for (const auto& [point, target] : report.moves) moves.push_back(json::array({point, target}));
    json updated = json::array();
    for (const auto& [id, models] : report.updated) {
        updated.push_back(
            json{{"id", id}, {"models", models_to_json(models, trace, report.group)}});
    }
    return json{{"kind", "outliers"},
                {"group", report.group},
                {"max_points", report.max_points},
                {"dropped", report.dropped},
                {"sets", report.sets},
                {"outliers", outliers},
                {"moves", moves},
                {"updated", updated}};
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
        case TraceStep::Kind::pair:
            return pair_to_json(step.pair, trace);
        case TraceStep::Kind::batch:
            return json{{"kind", "batch"},
                        {"group", step.batch.group},
                        {"batch", step.batch.batch},
                        {"batches", step.batch.batches},
                        {"first_row", step.batch.first_row},
                        {"end_row", step.batch.end_row}};
        case TraceStep::Kind::rollback: {
            const RollbackStep& r = step.rollback;
            return json{{"kind", "rollback"},
                        {"group", r.group},
                        {"step", rollback_name(r.kind)},
                        {"node", r.node},
                        {"distance", finite_or_null(r.distance)},
                        {"bound", finite_or_null(r.bound)},
                        {"child", r.child},
                        {"consumer", r.consumer}};
        }
        case TraceStep::Kind::outliers:
            return outliers_to_json(step.outliers, trace);
        case TraceStep::Kind::steal:
            return row_of(step);
        case TraceStep::Kind::pass: {
            const PlusPass& pass = step.pass;
            json out{
                {"kind", "pass"},    {"group", pass.group},   {"step", pass_step_name(pass.kind)},
                {"pass", pass.pass}, {"merges", pass.merges}, {"steals", pass.steals}};
            if (pass.kind == PlusPass::Kind::ended) out["reason"] = pass_end_name(pass.end);
            return out;
        }
    }
    return {};
}

// The steps array as dump(1) indents it inside the document, a `rows` step's rows on one line
// each: a v1 or v2 step is written as those versions wrote it.
std::string steps_text(const Trace& trace) {
    if (trace.steps.empty()) return "[]";
    std::string out = "[\n";
    const auto indented = [&out](const std::string& text) {
        out += "  ";
        for (char c : text) {
            out += c;
            if (c == '\n') out += "  ";
        }
    };
    const std::size_t n = trace.steps.size();
    for (std::size_t i = 0; i < n;) {
        if (i > 0) out += ",\n";
        const TraceStep& step = trace.steps[i];
        if (!is_row(step)) {
            indented(step_to_json(step, trace).dump(1));
            ++i;
            continue;
        }
        const std::size_t group = step.group();
        out += "  {\n   \"group\": " + std::to_string(group) +
               ",\n   \"kind\": \"rows\",\n   \"rows\": [\n";
        for (std::size_t first = i;
             i < n && is_row(trace.steps[i]) && trace.steps[i].group() == group; ++i) {
            if (i > first) out += ",\n";
            out += "    " + row_of(trace.steps[i]).dump();
        }
        out += "\n   ]\n  }";
    }
    return out + "\n ]";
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

bool read_bool(const Reader& reader, const json& object, const std::string& key,
               const std::string& path) {
    const json& value = reader.get(object, key, path);
    if (!value.is_boolean()) reader.fail(path + "." + key, "expected true or false");
    return value.get<bool>();
}

std::size_t read_count(const Reader& reader, const json& object, const std::string& key,
                       const std::string& path) {
    return static_cast<std::size_t>(
        reader.integer(reader.get(object, key, path), path + "." + key, 0, 1LL << 40));
}

std::vector<SetId> read_ids(const Reader& reader, const json& object, const std::string& key,
                            const std::string& path) {
    std::vector<SetId> out;
    const json& values = reader.array(object, key, path);
    for (std::size_t i = 0; i < values.size(); ++i) {
        out.push_back(static_cast<SetId>(reader.integer(
            values[i], path + "." + key + "[" + std::to_string(i) + "]", 0, 0xffffffffLL)));
    }
    return out;
}

PointIndex read_point(const Reader& reader, const json& value, const std::string& path,
                      const Trace& trace) {
    return static_cast<PointIndex>(
        reader.integer(value, path, 0, static_cast<long long>(trace.points) - 1));
}

// A number, or null for "none" (infinity).
double read_number_or_null(const Reader& reader, const json& object, const std::string& key,
                           const std::string& path) {
    const json& value = reader.get(object, key, path);
    if (value.is_null()) return std::numeric_limits<double>::infinity();
    return reader.number(value, path + "." + key);
}

std::vector<std::pair<PointIndex, SetId>> read_moves(const Reader& reader, const json& object,
                                                     const std::string& path, const Trace& trace) {
    std::vector<std::pair<PointIndex, SetId>> out;
    const json& moves = reader.array(object, "moves", path);
    for (std::size_t i = 0; i < moves.size(); ++i) {
        const std::string move_path = path + ".moves[" + std::to_string(i) + "]";
        if (!moves[i].is_array() || moves[i].size() != 2)
            reader.fail(move_path, "expected [point, set]");
        out.emplace_back(
            read_point(reader, moves[i][0], move_path, trace),
            static_cast<SetId>(reader.integer(moves[i][1], move_path, 0, 0xffffffffLL)));
    }
    return out;
}

std::vector<std::pair<SetId, std::vector<DimensionModel>>> read_updated(const Reader& reader,
                                                                        const json& object,
                                                                        const std::string& path,
                                                                        const Trace& trace,
                                                                        std::size_t group) {
    std::vector<std::pair<SetId, std::vector<DimensionModel>>> out;
    const json& updated = reader.array(object, "updated", path);
    for (std::size_t i = 0; i < updated.size(); ++i) {
        const std::string update_path = path + ".updated[" + std::to_string(i) + "]";
        out.emplace_back(read_id(reader, updated[i], "id", update_path),
                         read_models(reader, updated[i], update_path, trace, group));
    }
    return out;
}

template <typename Enum, std::size_t N>
Enum read_name(const Reader& reader, const json& object, const std::string& key,
               const std::string& path, const std::pair<const char*, Enum> (&names)[N]) {
    const std::string name = reader.string(reader.get(object, key, path), path + "." + key);
    std::string expected;
    for (const auto& [text, value] : names) {
        if (name == text) return value;
        expected += (expected.empty() ? "" : ", ") + std::string(text);
    }
    reader.fail(path + "." + key, "expected one of " + expected + ", found '" + name + "'");
}

PlusChange::Remainder read_remainder(const Reader& reader, const json& value,
                                     const std::string& path, bool none_allowed) {
    static constexpr std::pair<const char*, PlusChange::Remainder> kRemainders[] = {
        {"orphan", PlusChange::Remainder::orphan},
        {"refit", PlusChange::Remainder::refit},
        {"fallback", PlusChange::Remainder::fallback},
        {"none", PlusChange::Remainder::none}};
    const json holder{{"remainder", value}};
    const PlusChange::Remainder remainder =
        read_name(reader, holder, "remainder", path, kRemainders);
    if (!none_allowed && remainder == PlusChange::Remainder::none)
        reader.fail(path + ".remainder", "expected orphan, refit or fallback");
    return remainder;
}

PlusPairStep read_pair(const Reader& reader, const json& object, const std::string& path,
                       const Trace& trace, std::size_t group) {
    static constexpr std::pair<const char*, PlusPairStep::Outcome> kOutcomes[] = {
        {"refused", PlusPairStep::Outcome::refused},
        {"merge", PlusPairStep::Outcome::merge},
        {"steal", PlusPairStep::Outcome::steal}};
    PlusPairStep pair;
    pair.group = group;
    pair.outcome = read_name(reader, object, "outcome", path, kOutcomes);
    pair.p = read_point(reader, reader.get(object, "p", path), path + ".p", trace);
    pair.q = read_point(reader, reader.get(object, "q", path), path + ".q", trace);
    if (pair.p >= pair.q) reader.fail(path + ".q", "expected p < q");
    pair.distance = reader.number(reader.get(object, "distance", path), path + ".distance");
    pair.removed = read_ids(reader, object, "removed", path);
    if (pair.removed.size() != 2 || pair.removed[0] == pair.removed[1])
        reader.fail(path + ".removed", "expected the pair's two top-level models");
    pair.added = read_ids(reader, object, "added", path);
    const std::size_t added = pair.outcome == PlusPairStep::Outcome::refused ? 0
                              : pair.outcome == PlusPairStep::Outcome::merge ? 1
                                                                             : 2;
    if (pair.added.size() != added)
        reader.fail(path + ".added", "expected " + std::to_string(added) + " models");
    const json& nodes = reader.array(object, "nodes", path);
    if (pair.outcome == PlusPairStep::Outcome::refused && !nodes.empty())
        reader.fail(path + ".nodes", "a refused pair builds no node");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::string node_path = path + ".nodes[" + std::to_string(i) + "]";
        TraceNode node;
        node.id = read_id(reader, nodes[i], "id", node_path);
        node.children = read_ids(reader, nodes[i], "children", node_path);
        if (node.children.size() < 2)
            reader.fail(node_path + ".children", "a node needs two children or more");
        if (!std::is_sorted(node.children.begin(), node.children.end()) ||
            std::adjacent_find(node.children.begin(), node.children.end()) != node.children.end())
            reader.fail(node_path + ".children", "expected distinct ids in ascending order");
        node.models = read_models(reader, nodes[i], node_path, trace, group);
        pair.nodes.push_back(std::move(node));
    }
    pair.steals_tried = read_count(reader, object, "steals_tried", path);
    if (pair.outcome == PlusPairStep::Outcome::refused) return pair;
    pair.cost_before = static_cast<int>(reader.integer(reader.get(object, "cost_before", path),
                                                       path + ".cost_before", 0, 1LL << 30));
    pair.cost_after = static_cast<int>(
        reader.integer(reader.get(object, "cost_after", path), path + ".cost_after", 0, 1LL << 30));
    pair.roots_before = read_count(reader, object, "roots_before", path);
    pair.roots_after = read_count(reader, object, "roots_after", path);
    if (pair.outcome != PlusPairStep::Outcome::steal) return pair;
    pair.victim = read_id(reader, object, "victim", path);
    pair.stolen = read_id(reader, object, "stolen", path);
    pair.thief = read_id(reader, object, "thief", path);
    pair.remainder = read_remainder(reader, reader.get(object, "remainder", path), path, false);
    const json& stolen = reader.array(object, "stolen_points", path);
    for (std::size_t i = 0; i < stolen.size(); ++i) {
        pair.stolen_points.push_back(read_point(
            reader, stolen[i], path + ".stolen_points[" + std::to_string(i) + "]", trace));
    }
    if (pair.stolen_points.empty() ||
        !std::is_sorted(pair.stolen_points.begin(), pair.stolen_points.end()))
        reader.fail(path + ".stolen_points", "expected the stolen points in ascending order");
    const json stolen_models{{"models", reader.get(object, "stolen_models", path)}};
    pair.stolen_models = read_models(reader, stolen_models, path + ".stolen_", trace, group);
    return pair;
}

RollbackStep read_rollback(const Reader& reader, const json& object, const std::string& path,
                           std::size_t group) {
    static constexpr std::pair<const char*, RollbackStep::Kind> kKinds[] = {
        {"opened", RollbackStep::Kind::opened},
        {"kept", RollbackStep::Kind::kept},
        {"validated", RollbackStep::Kind::validated},
        {"rolled-back", RollbackStep::Kind::rolled_back}};
    RollbackStep step;
    step.group = group;
    step.kind = read_name(reader, object, "step", path, kKinds);
    step.node = read_id(reader, object, "node", path);
    step.distance = read_number_or_null(reader, object, "distance", path);
    step.bound = read_number_or_null(reader, object, "bound", path);
    step.child = read_id(reader, object, "child", path);
    step.consumer = read_id(reader, object, "consumer", path);
    return step;
}

BatchAdded read_batch(const Reader& reader, const json& object, const std::string& path,
                      const Trace& trace, std::size_t group) {
    BatchAdded batch;
    batch.group = group;
    batch.batches = read_count(reader, object, "batches", path);
    batch.batch = static_cast<std::size_t>(
        reader.integer(reader.get(object, "batch", path), path + ".batch", 1,
                       static_cast<long long>(std::max<std::size_t>(batch.batches, 1))));
    const auto points = static_cast<long long>(trace.points);
    batch.first_row = static_cast<std::size_t>(
        reader.integer(reader.get(object, "first_row", path), path + ".first_row", 0, points));
    batch.end_row = static_cast<std::size_t>(
        reader.integer(reader.get(object, "end_row", path), path + ".end_row",
                       static_cast<long long>(batch.first_row), points));
    return batch;
}

// A `pass` step (version 4): what each field says is checked here, the order of the passes by
// the timeline.
PlusPass read_pass(const Reader& reader, const json& object, const std::string& path,
                   std::size_t group) {
    static constexpr std::pair<const char*, PlusPass::Kind> kSteps[] = {
        {"started", PlusPass::Kind::started}, {"ended", PlusPass::Kind::ended}};
    static constexpr std::pair<const char*, PlusPass::End> kEnds[] = {
        {"once", PlusPass::End::once}, {"stable", PlusPass::End::stable}};
    PlusPass pass;
    pass.group = group;
    pass.kind = read_name(reader, object, "step", path, kSteps);
    pass.pass = static_cast<std::size_t>(
        reader.integer(reader.get(object, "pass", path), path + ".pass", 1, 1LL << 40));
    pass.merges = read_count(reader, object, "merges", path);
    pass.steals = read_count(reader, object, "steals", path);
    const bool changed = pass.merges > 0 || pass.steals > 0;
    if (pass.kind == PlusPass::Kind::started) {
        if (pass.pass == 1 && changed)
            reader.fail(path + ".merges", "the first pass has no previous pass to count");
        if (pass.pass > 1 && !changed)
            reader.fail(path + ".merges",
                        "a pass after one that changed nothing: expected merges or steals");
        return pass;
    }
    pass.end = read_name(reader, object, "reason", path, kEnds);
    if (pass.end == PlusPass::End::stable && changed)
        reader.fail(path + ".reason",
                    "'stable' ends with a pass that changed nothing, this one "
                    "counts merges or steals");
    if (pass.end == PlusPass::End::once && pass.pass != 1)
        reader.fail(path + ".reason",
                    "'once' ends after pass 1, this is pass " + std::to_string(pass.pass));
    return pass;
}

int read_known_cost(const Reader& reader, const json& value, const std::string& path) {
    if (value.is_null()) return -1;
    return static_cast<int>(reader.integer(value, path, 0, 1LL << 30));
}

// A `rows` step (version 3): each row a refused pair or a steal tried, appended to `steps`.
void read_rows(const Reader& reader, const json& object, const std::string& path,
               const Trace& trace, int version, std::vector<TraceStep>& steps) {
    if (version < 3) {
        reader.fail(path + ".kind",
                    "'rows' steps need trace version 3, the file says " + std::to_string(version));
    }
    const auto group = static_cast<std::size_t>(
        reader.integer(reader.get(object, "group", path), path + ".group", 0,
                       static_cast<long long>(trace.groups.size()) - 1));
    const json& rows = reader.array(object, "rows", path);
    if (rows.empty()) reader.fail(path + ".rows", "expected at least one row");
    static constexpr std::pair<const char*, StealTry::Verdict> kVerdicts[] = {
        {"bound", StealTry::Verdict::bound},
        {"thief-refused", StealTry::Verdict::thief_refused},
        {"not-cheaper", StealTry::Verdict::not_cheaper},
        {"cheaper", StealTry::Verdict::cheaper}};
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string row_path = path + ".rows[" + std::to_string(r) + "]";
        const json& row = rows[r];
        const auto at = [&](std::size_t k) { return row_path + "[" + std::to_string(k) + "]"; };
        if (!row.is_array() || row.empty() || !row[0].is_string())
            reader.fail(row_path, "expected a row: [\"refused\", ...] or [\"steal\", ...]");
        const std::string kind = row[0].get<std::string>();
        const auto id = [&](std::size_t k) {
            return static_cast<SetId>(reader.integer(row[k], at(k), 0, 0xffffffffLL));
        };
        TraceStep step;
        if (kind == "refused") {
            if (row.size() != 7)
                reader.fail(row_path,
                            "expected [\"refused\", p, q, distance, t_p, t_q, "
                            "steals_tried]");
            step.kind = TraceStep::Kind::pair;
            PlusPairStep& pair = step.pair;
            pair.group = group;
            pair.p = read_point(reader, row[1], at(1), trace);
            pair.q = read_point(reader, row[2], at(2), trace);
            if (pair.p >= pair.q) reader.fail(at(2), "expected p < q");
            pair.distance = reader.number(row[3], at(3));
            pair.removed = {id(4), id(5)};
            if (pair.removed[0] == pair.removed[1])
                reader.fail(at(5), "expected the pair's two top-level models");
            pair.steals_tried =
                static_cast<std::size_t>(reader.integer(row[6], at(6), 0, 1LL << 40));
        } else if (kind == "steal") {
            if (row.size() != 9)
                reader.fail(row_path,
                            "expected [\"steal\", victim, stolen, thief, verdict, "
                            "best, thief_cost, remainder_cost, remainder]");
            step.kind = TraceStep::Kind::steal;
            StealTry& s = step.steal;
            s.group = group;
            s.victim = id(1);
            s.stolen = id(2);
            s.thief = id(3);
            if (s.victim == s.thief) reader.fail(at(3), "the thief is the victim");
            if (s.stolen == s.victim) reader.fail(at(2), "a steal takes a proper submodel");
            const json verdict{{"verdict", row[4]}};
            s.verdict = read_name(reader, verdict, "verdict", at(4), kVerdicts);
            s.best = static_cast<int>(reader.integer(row[5], at(5), 0, 1LL << 30));
            s.thief_cost = read_known_cost(reader, row[6], at(6));
            s.remainder_cost = read_known_cost(reader, row[7], at(7));
            s.remainder = read_remainder(reader, row[8], at(8), true);
        } else {
            reader.fail(at(0), "expected refused or steal, found '" + kind + "'");
        }
        steps.push_back(std::move(step));
    }
}

OutlierReport read_outliers(const Reader& reader, const json& object, const std::string& path,
                            const Trace& trace, std::size_t group) {
    const std::size_t dims = trace.groups[group].outputs.size();
    OutlierReport report;
    report.group = group;
    report.max_points = static_cast<std::size_t>(
        reader.integer(reader.get(object, "max_points", path), path + ".max_points", 1, 1LL << 40));
    report.dropped = read_bool(reader, object, "dropped", path);
    report.sets = read_ids(reader, object, "sets", path);
    const json& outliers = reader.array(object, "outliers", path);
    for (std::size_t i = 0; i < outliers.size(); ++i) {
        const std::string outlier_path = path + ".outliers[" + std::to_string(i) + "]";
        Outlier outlier;
        outlier.point = read_point(reader, reader.get(outliers[i], "point", outlier_path),
                                   outlier_path + ".point", trace);
        outlier.set = read_id(reader, outliers[i], "set", outlier_path);
        const json& refusals = reader.array(outliers[i], "refusals", outlier_path);
        for (std::size_t r = 0; r < refusals.size(); ++r) {
            const std::string refusal_path = outlier_path + ".refusals[" + std::to_string(r) + "]";
            OutlierRefusal refusal;
            refusal.set = read_id(reader, refusals[r], "set", refusal_path);
            refusal.distance = reader.number(reader.get(refusals[r], "distance", refusal_path),
                                             refusal_path + ".distance");
            const json& errors = reader.array(refusals[r], "errors", refusal_path);
            for (std::size_t e = 0; e < errors.size(); ++e) {
                refusal.errors.push_back(
                    errors[e].is_null() ? std::numeric_limits<double>::infinity()
                                        : reader.number(errors[e], refusal_path + ".errors[" +
                                                                       std::to_string(e) + "]"));
            }
            refusal.budgets = read_ints(reader, refusals[r], "budgets", refusal_path);
            for (int value : read_ints(reader, refusals[r], "complexities", refusal_path)) {
                refusal.complexities.push_back(UnionComplexity::from_recorded_value(value));
            }
            if (refusal.errors.size() != dims || refusal.budgets.size() != dims ||
                refusal.complexities.size() != dims)
                reader.fail(refusal_path, "expected one value per output of the group");
            outlier.refusals.push_back(std::move(refusal));
        }
        report.outliers.push_back(std::move(outlier));
    }
    report.moves = read_moves(reader, object, path, trace);
    report.updated = read_updated(reader, object, path, trace, group);
    return report;
}

TraceStep read_step(const Reader& reader, const json& object, const std::string& path,
                    const Trace& trace, int version) {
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
        a.dissolved = read_bool(reader, object, "dissolved", path);
        a.moves = read_moves(reader, object, path, trace);
        a.updated = read_updated(reader, object, path, trace, group);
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
    } else if (version < 2 &&
               (kind == "pair" || kind == "batch" || kind == "rollback" || kind == "outliers")) {
        reader.fail(path + ".kind", "'" + kind + "' steps need trace version 2, the file says " +
                                        std::to_string(version));
    } else if (kind == "pass") {
        if (version < kPassTraceVersion)
            reader.fail(path + ".kind", "'pass' steps need trace version " +
                                            std::to_string(kPassTraceVersion) + ", the file says " +
                                            std::to_string(version));
        step.kind = TraceStep::Kind::pass;
        step.pass = read_pass(reader, object, path, group);
    } else if (kind == "pair") {
        step.kind = TraceStep::Kind::pair;
        step.pair = read_pair(reader, object, path, trace, group);
    } else if (kind == "batch") {
        step.kind = TraceStep::Kind::batch;
        step.batch = read_batch(reader, object, path, trace, group);
    } else if (kind == "rollback") {
        step.kind = TraceStep::Kind::rollback;
        step.rollback = read_rollback(reader, object, path, group);
    } else if (kind == "outliers") {
        step.kind = TraceStep::Kind::outliers;
        step.outliers = read_outliers(reader, object, path, trace, group);
    } else {
        reader.fail(path + ".kind",
                    "expected merge, artifact, classifier, pair, batch, rollback, outliers, pass "
                    "or rows, found '" +
                        kind + "'");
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
        case Kind::pair:
            return pair.group;
        case Kind::batch:
            return batch.group;
        case Kind::rollback:
            return rollback.group;
        case Kind::outliers:
            return outliers.group;
        case Kind::steal:
            return steal.group;
        case Kind::pass:
            return pass.group;
    }
    return 0;
}

bool TraceStep::counts_as_learner_step() const {
    switch (kind) {
        case Kind::merge:
        case Kind::artifact:
        case Kind::classifier:
        case Kind::pair:
            return true;
        case Kind::rollback:
            return rollback.kind == RollbackStep::Kind::validated;
        case Kind::batch:
        case Kind::outliers:
        case Kind::steal:
        case Kind::pass:
            return false;
    }
    return false;
}

TraceRecorder::TraceRecorder(const Dataset& data, StealDetail steals)
    : steals_(steals), next_node_(data.groups.size(), static_cast<SetId>(data.size())) {
    trace_.points = data.size();
    trace_.input_names = data.input_names;
    trace_.output_names = data.output_names;
    trace_.groups = data.groups;
}

namespace {

TraceStep step_of(TraceStep::Kind kind) {
    TraceStep step;
    step.kind = kind;
    return step;
}

PlusPairStep pair_of(const PlusChange& change) {
    PlusPairStep pair;
    pair.group = change.group;
    pair.p = change.p;
    pair.q = change.q;
    pair.distance = change.distance;
    pair.removed = change.removed;
    pair.steals_tried = change.steals_tried;
    return pair;
}

}  // namespace

void TraceRecorder::plus_changed(const PlusChange& change) {
    TraceStep step = step_of(TraceStep::Kind::pair);
    PlusPairStep& pair = step.pair;
    pair = pair_of(change);
    pair.outcome = change.kind == PlusChange::Kind::merge ? PlusPairStep::Outcome::merge
                                                          : PlusPairStep::Outcome::steal;
    pair.added = change.added;
    pair.cost_before = change.cost_before;
    pair.cost_after = change.cost_after;
    pair.roots_before = change.roots_before;
    pair.roots_after = change.roots_after;
    const PlusForest& forest = *change.forest;
    SetId& next = next_node_.at(change.group);
    // Ids grow with every node built: the ones from `next` on are this step's.
    for (SetId id = next; id < forest.next_id(); ++id) {
        const PlusNode& node = forest.node(id);
        pair.nodes.push_back(TraceNode{id, node.children, node.models});
    }
    next = forest.next_id();
    if (change.kind == PlusChange::Kind::steal) {
        pair.victim = change.victim;
        pair.stolen = change.stolen;
        pair.thief = change.thief;
        pair.remainder = change.remainder;
        pair.stolen_points = forest.node(change.stolen).points;
        pair.stolen_models = forest.node(change.stolen).models;
    }
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::plus_refused(const PlusChange& change) {
    TraceStep step = step_of(TraceStep::Kind::pair);
    step.pair = pair_of(change);
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::steal_tried(const StealTry& tried) {
    if (steals_ != StealDetail::recorded) return;
    TraceStep step = step_of(TraceStep::Kind::steal);
    step.steal = tried;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::plus_pass(const PlusPass& pass) {
    TraceStep step = step_of(TraceStep::Kind::pass);
    step.pass = pass;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::batch_added(const BatchAdded& added) {
    TraceStep step = step_of(TraceStep::Kind::batch);
    step.batch = added;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::rollback_step(const RollbackStep& rollback) {
    TraceStep step = step_of(TraceStep::Kind::rollback);
    step.rollback = rollback;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::outliers_found(const OutlierReport& report) {
    TraceStep step = step_of(TraceStep::Kind::outliers);
    step.outliers = report;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::merge_accepted(const MergeAttempt& attempt) {
    TraceStep step = step_of(TraceStep::Kind::merge);
    step.merge = attempt;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::merge_refused(const MergeAttempt& attempt) {
    TraceStep step = step_of(TraceStep::Kind::merge);
    step.merge = attempt;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::artifact_dissolved(const ArtifactAttempt& attempt) {
    TraceStep step = step_of(TraceStep::Kind::artifact);
    step.artifact = attempt;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::artifact_kept(const ArtifactAttempt& attempt) {
    TraceStep step = step_of(TraceStep::Kind::artifact);
    step.artifact = attempt;
    trace_.steps.push_back(std::move(step));
}

void TraceRecorder::classifier_trained(const ClassifierTrained& trained) {
    TraceStep step = step_of(TraceStep::Kind::classifier);
    step.classifier = trained;
    trace_.steps.push_back(std::move(step));
}

int trace_version(const Trace& trace) {
    const bool passes = std::any_of(trace.steps.begin(), trace.steps.end(), [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::pass;
    });
    return passes ? kPassTraceVersion : 3;
}

std::string trace_to_json(const Trace& trace) {
    json groups = json::array();
    for (std::size_t g = 0; g < trace.groups.size(); ++g) {
        groups.push_back(json{{"outputs", group_output_names(trace, g)}});
    }
    json document{{"format", kTraceFormat},        {"version", trace_version(trace)},
                  {"points", trace.points},        {"inputs", trace.input_names},
                  {"outputs", trace.output_names}, {"groups", groups},
                  {"steps", json::array()}};
    if (trace.learned_with) document[kLearnedWith] = learn_record_to_json(*trace.learned_with);
    std::string text = document.dump(1) + "\n";
    // A top-level key is the only one at one space of indent, and no string holds a raw newline.
    const std::string key = "\n \"steps\": ";
    const std::size_t at = text.find(key);
    text.replace(at + key.size(), 2, steps_text(trace));
    return text;
}

Trace trace_from_json(const std::string& text, const std::string& file_name) {
    const json document = parse_document(text, file_name);
    const Reader reader(file_name);
    const int version =
        check_format(reader, document, kTraceFormat, kOldestTraceVersion, kTraceVersion);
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
        const std::string path = "steps[" + std::to_string(i) + "]";
        if (steps[i].is_object()) {
            const auto kind = steps[i].find("kind");
            if (kind != steps[i].end() && kind->is_string() && kind->get<std::string>() == "rows") {
                read_rows(reader, steps[i], path, trace, version, trace.steps);
                continue;
            }
        }
        trace.steps.push_back(read_step(reader, steps[i], path, trace, version));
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
