// The explanation line: the current step in words (plain for a class, or in detail), and the
// strip that shows it.
#include <algorithm>
#include <map>
#include <sstream>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"

namespace cocotte::views {
namespace {

std::string output_name(const Trace& trace, std::size_t group, std::size_t dimension) {
    if (group < trace.groups.size() && dimension < trace.groups[group].outputs.size()) {
        const std::size_t o = trace.groups[group].outputs[dimension];
        if (o < trace.output_names.size()) return trace.output_names[o];
    }
    return "output " + std::to_string(dimension);
}

// "set 21", or "set 21 (pushed)" when the user named it.
std::string set_label(SetId id, const run::SkillNames* names) {
    const std::string name = run::skill_name(names, id);
    return std::to_string(id) + (name.empty() ? std::string() : " (" + name + ")");
}

std::string join_ids(const std::vector<SetId>& ids, const run::SkillNames* names) {
    std::vector<std::string> labels;
    for (SetId id : ids) labels.push_back(set_label(id, names));
    return run::join_in_words(labels);
}

std::vector<SetId> artifact_targets(const ArtifactAttempt& a) {
    std::vector<SetId> targets;
    for (const auto& [id, models] : a.updated) targets.push_back(id);
    return targets;
}

// ---- detail: the numbers the learner compared --------------------------------------------

std::string family_words(const Family& family, const std::vector<std::string>& inputs) {
    if (family.is_constant()) return "is constant";
    return "needs " + family.describe(inputs);
}

std::string detail_merge(const Trace& trace, const MergeAttempt& m, const run::SkillNames* names) {
    std::ostringstream text;
    text << "sets " << m.candidate.a << " and " << m.candidate.b << " (distance "
         << detail::format_3_digits(m.candidate.distance) << "): ";
    bool first = true;
    for (std::size_t j = 0; j < m.budgets.size(); ++j) {
        const UnionComplexity c =
            j < m.complexity_union.size() ? m.complexity_union[j] : UnionComplexity{};
        if (c.outcome == UnionComplexity::Outcome::not_searched)
            continue;  // an earlier one said no
        if (!first) text << "; ";
        first = false;
        const int a = j < m.complexity_a.size() ? m.complexity_a[j] : 0;
        const int b = j < m.complexity_b.size() ? m.complexity_b[j] : 0;
        text << output_name(trace, m.candidate.group, j) << " ";
        if (c.outcome == UnionComplexity::Outcome::unexplained_within_budget) {
            text << "fits no polynomial of complexity <= " << a << " + " << b;
        } else {
            if (m.accepted && j < m.models.size()) {
                text << family_words(m.models[j].form.family, trace.input_names) << ", ";
            }
            text << "complexity " << c.complexity << " <= " << a << " + " << b;
        }
    }
    if (m.accepted)
        text << " \u2014 merged into set " << set_label(m.merged, names);
    else
        text << " \u2014 refused";
    return text.str();
}

std::string detail_artifact(const ArtifactAttempt& a, const run::SkillNames* names) {
    std::ostringstream text;
    text << "set " << a.set << " (" << a.points << (a.points == 1 ? " point" : " points") << ") ";
    if (a.dissolved) {
        const std::vector<SetId> targets = artifact_targets(a);
        text << "is an artifact: its points join set" << (targets.size() == 1 ? " " : "s ")
             << join_ids(targets, names) << " without raising their complexity \u2014 dissolved";
    } else {
        text << "stays";
        if (!a.reason.empty()) text << ": " << a.reason;
        text << " \u2014 kept";
    }
    return text.str();
}

std::string detail_classifier(const ClassifierTrained& c, const run::SkillNames* names) {
    std::ostringstream text;
    text << "classifier trained: ";
    if (c.sets.size() <= 1) {
        text << "one set covers every input, no forest needed";
    } else {
        text << c.trees << " trees tell the domains of sets " << join_ids(c.sets, names)
             << " apart";
    }
    return text.str();
}

// ---- plain: words for a class --------------------------------------------------------------

// The number of points of every set of `group` before step `steps` (counted from 1), from the
// trace alone: singletons are points, a union holds its parents', a dissolved artifact's
// points go to their new sets. A merge's step no longer holds its parents' sizes.
std::map<SetId, std::size_t> set_sizes_before(const Trace& trace, std::size_t group,
                                              std::size_t steps) {
    std::map<SetId, std::size_t> sizes;
    for (std::size_t p = 0; p < trace.points; ++p) sizes[static_cast<SetId>(p)] = 1;
    for (std::size_t i = 0; i + 1 < steps && i < trace.steps.size(); ++i) {
        const TraceStep& step = trace.steps[i];
        if (step.group() != group) continue;
        if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            const std::size_t size = sizes[step.merge.candidate.a] + sizes[step.merge.candidate.b];
            sizes.erase(step.merge.candidate.a);
            sizes.erase(step.merge.candidate.b);
            sizes[step.merge.merged] = size;
        } else if (step.kind == TraceStep::Kind::artifact && step.artifact.dissolved) {
            for (const auto& [point, target] : step.artifact.moves) {
                (void)point;
                ++sizes[target];
            }
            sizes.erase(step.artifact.set);
        }
    }
    return sizes;
}

// "Sets of 5 and 3 points", "A set of 5 points and a single point", "Two single points".
std::string pair_in_words(std::size_t a, std::size_t b) {
    if (a == 0 || b == 0) return "Two sets";  // a hand-made trace may name unknown sets
    if (a == 1 && b == 1) return "Two single points";
    if (a == 1 || b == 1) {
        const std::size_t n = a == 1 ? b : a;
        return "A set of " + std::to_string(n) + " points and a single point";
    }
    return "Sets of " + std::to_string(a) + " and " + std::to_string(b) + " points";
}

// "A set of 2 points", "A single point".
std::string set_in_words(std::size_t points) {
    return points == 1 ? "A single point" : "A set of " + std::to_string(points) + " points";
}

// What the union's models are, outputs with the same words said together: "one straight line
// in x_actuator" (one output), or "y: one curve of degree 2 in q1_4; x and z: one constant".
std::string union_models_in_words(const Trace& trace, const MergeAttempt& m) {
    std::vector<std::pair<std::string, std::vector<std::string>>> said;  // words, outputs
    for (std::size_t j = 0; j < m.models.size(); ++j) {
        const std::string words = run::family_in_words(m.models[j].form.family, trace.input_names);
        auto it = std::find_if(said.begin(), said.end(),
                               [&](const auto& entry) { return entry.first == words; });
        if (it == said.end()) it = said.insert(said.end(), {words, {}});
        it->second.push_back(output_name(trace, m.candidate.group, j));
    }
    if (said.size() == 1 && m.models.size() == 1) return "one " + said.front().first;
    std::string text;
    for (const auto& [words, outputs] : said) {
        if (!text.empty()) text += "; ";
        text += run::join_in_words(outputs) + ": one " + words;
    }
    return text;
}

std::string plain_merge(const Trace& trace, const MergeAttempt& m, std::size_t step,
                        const run::SkillNames* names) {
    const std::map<SetId, std::size_t> sizes = set_sizes_before(trace, m.candidate.group, step);
    const auto size_of = [&](SetId id) {
        const auto it = sizes.find(id);
        return it == sizes.end() ? std::size_t{0} : it->second;
    };
    const std::string pair = pair_in_words(size_of(m.candidate.a), size_of(m.candidate.b));
    const bool one_output = m.budgets.size() <= 1;
    if (m.accepted) {
        const std::string name = run::skill_name(names, m.merged);
        const std::string into = name.empty() ? std::string() : " into \"" + name + "\"";
        if (m.models.empty()) return pair + " still fit together, so they merge" + into;
        if (one_output) {
            return pair + " still fit " + union_models_in_words(trace, m) +
                   " together, so they merge" + into;
        }
        return pair + " still fit together (" + union_models_in_words(trace, m) +
               "), so they merge" + into;
    }
    // The output that said no: the first the search found unexplained.
    std::string refusing;
    for (std::size_t j = 0; j < m.complexity_union.size(); ++j) {
        if (m.complexity_union[j].outcome == UnionComplexity::Outcome::unexplained_within_budget) {
            refusing = output_name(trace, m.candidate.group, j);
            break;
        }
    }
    const std::string for_output =
        one_output || refusing.empty() ? std::string() : " for " + refusing;
    return pair + " cannot share a polynomial" + for_output +
           " as simple as their two together, so they stay apart";
}

std::string plain_artifact(const ArtifactAttempt& a, const run::SkillNames* names) {
    if (a.dissolved) {
        const std::vector<SetId> targets = artifact_targets(a);
        return set_in_words(a.points) +
               " was an artifact: " + (a.points == 1 ? "it joins set" : "its points join set") +
               (targets.size() == 1 ? " " : "s ") + join_ids(targets, names) + " without making " +
               (targets.size() == 1 ? "it" : "them") + " more complex, so it dissolves";
    }
    return set_in_words(a.points) + " stays on its own" +
           (a.reason.empty() ? std::string(": it is no artifact") : ": " + a.reason);
}

std::string plain_classifier(const ClassifierTrained& c, const run::SkillNames* names) {
    if (c.sets.size() <= 1) {
        return "One skill explains every point, so nothing is left to choose: no forest is "
               "needed";
    }
    bool named = false;
    for (SetId id : c.sets) named |= !run::skill_name(names, id).empty();
    std::vector<std::string> labels;
    for (SetId id : c.sets) {
        const std::string name = run::skill_name(names, id);
        labels.push_back(name.empty() ? "set " + std::to_string(id) : name);
    }
    return "A random forest of " + std::to_string(c.trees) + " trees learns where each of the " +
           std::to_string(c.sets.size()) + " skills" +
           (named ? " (" + run::join_in_words(labels) + ")" : std::string()) +
           " applies, from their points";
}

std::string group_prefix(const Trace& trace, std::size_t group) {
    if (trace.groups.size() <= 1 || group >= trace.groups.size()) return {};
    std::string prefix = "group";
    for (std::size_t o : trace.groups[group].outputs) prefix += " " + trace.output_names[o];
    return prefix + ": ";
}

}  // namespace

const std::vector<std::string>& explanation_names() {
    static const std::vector<std::string> names = {"class", "detail"};
    return names;
}

std::optional<Explanation> parse_explanation(std::string_view name) {
    if (name == "class") return Explanation::plain;
    if (name == "detail") return Explanation::detail;
    return std::nullopt;
}

const std::string& explanation_name(Explanation explanation) {
    return explanation_names()[explanation == Explanation::plain ? 0 : 1];
}

std::string explain_step(const Trace& trace, std::size_t step, Explanation explanation,
                         const run::SkillNames* names) {
    const bool plain = explanation == Explanation::plain;
    if (step == 0 || trace.steps.empty()) {
        const std::string points = std::to_string(trace.points);
        return plain ? "At the start each of the " + points +
                           " points is a set of its own: one point is always explained by a "
                           "constant"
                     : "the start: each of the " + points +
                           " points is a set of its own, with a constant model";
    }
    step = std::min(step, trace.steps.size());
    const TraceStep& s = trace.steps[step - 1];
    const std::string prefix = group_prefix(trace, s.group());
    switch (s.kind) {
        case TraceStep::Kind::merge:
            return prefix + (plain ? plain_merge(trace, s.merge, step, names)
                                   : detail_merge(trace, s.merge, names));
        case TraceStep::Kind::artifact:
            return prefix +
                   (plain ? plain_artifact(s.artifact, names) : detail_artifact(s.artifact, names));
        case TraceStep::Kind::classifier:
            return prefix + (plain ? plain_classifier(s.classifier, names)
                                   : detail_classifier(s.classifier, names));
    }
    return prefix;
}

std::string_view step_event(const Trace& trace, std::size_t step) {
    if (step == 0 || trace.steps.empty()) return "start";
    const TraceStep& s = trace.steps[std::min(step, trace.steps.size()) - 1];
    switch (s.kind) {
        case TraceStep::Kind::merge:
            return s.merge.accepted ? "merged" : "refused";
        case TraceStep::Kind::artifact:
            return s.artifact.dissolved ? "dissolved" : "kept";
        case TraceStep::Kind::classifier:
            return "classified";
    }
    return "start";
}

void draw_explanation(ImDrawList* draw, const Frame& frame, const ViewSettings& settings,
                      Rect rect) {
    if (frame.timeline == nullptr) return;
    const Theme& t = theme();
    draw->AddRectFilled(rect.min, rect.max, t.panel, 4.0f);
    draw->AddRect(rect.min, rect.max, t.panel_border, 4.0f);
    const std::size_t step = frame.timeline->state().step;
    const std::string head =
        "Step " + std::to_string(step) + " of " + std::to_string(frame.timeline->steps());
    const float scale = t.caption_scale;
    const float y = (rect.min.y + rect.max.y - detail::font_size(scale)) * 0.5f;
    const float x = rect.min.x + t.padding * 1.5f;
    const float text_x = x + detail::text_size("Step 00000 of 00000", scale).x + t.padding * 2;
    detail::draw_fitted_text(draw, frame, ImVec2(x, y), t.text_dim, scale, head,
                             text_x - x - t.padding, "explanation.step", "explanation");
    const std::string words =
        explain_step(frame.timeline->trace(), step, settings.explanation, frame.skill_names);
    detail::draw_fitted_text(draw, frame, ImVec2(text_x, y), t.text, scale, words,
                             rect.max.x - text_x - t.padding, "explanation.words", "explanation");
}

}  // namespace cocotte::views
