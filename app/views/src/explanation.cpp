// The explanation line: the current step in words (plain for a class, or in detail), and the
// strip that shows it.
#include <algorithm>
#include <array>
#include <cmath>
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
    // Merges as made, for the batches' replays: children and size.
    std::map<SetId, std::pair<std::array<SetId, 2>, std::size_t>> made;
    const auto made_size = [&](SetId id) {
        const auto it = made.find(id);
        return it == made.end() ? std::size_t{1} : it->second.second;
    };
    for (std::size_t i = 0; i + 1 < steps && i < trace.steps.size(); ++i) {
        const TraceStep& step = trace.steps[i];
        if (step.group() != group) continue;
        if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            const std::size_t size = sizes[step.merge.candidate.a] + sizes[step.merge.candidate.b];
            made[step.merge.merged] = {{step.merge.candidate.a, step.merge.candidate.b}, size};
            sizes.erase(step.merge.candidate.a);
            sizes.erase(step.merge.candidate.b);
            sizes[step.merge.merged] = size;
        } else if (step.kind == TraceStep::Kind::artifact && step.artifact.dissolved) {
            for (const auto& [point, target] : step.artifact.moves) {
                (void)point;
                ++sizes[target];
            }
            sizes.erase(step.artifact.set);
        } else if (step.kind == TraceStep::Kind::pair &&
                   step.pair.outcome != PlusPairStep::Outcome::refused &&
                   step.pair.removed.size() == 2) {
            const PlusPairStep& pair = step.pair;
            const std::size_t a = sizes[pair.removed[0]];
            const std::size_t b = sizes[pair.removed[1]];
            sizes.erase(pair.removed[0]);
            sizes.erase(pair.removed[1]);
            if (pair.outcome == PlusPairStep::Outcome::merge && pair.added.size() == 1) {
                sizes[pair.added[0]] = a + b;
            } else if (pair.added.size() == 2) {
                const std::size_t stolen = pair.stolen_points.size();
                const std::size_t victim = pair.victim == pair.removed[0] ? a : b;
                sizes[pair.added[0]] = a + b - victim + stolen;
                sizes[pair.added[1]] = victim > stolen ? victim - stolen : 0;
            }
        } else if (step.kind == TraceStep::Kind::rollback) {
            const RollbackStep& r = step.rollback;
            const auto node = made.find(r.node);
            if (node == made.end()) continue;
            if (r.kind == RollbackStep::Kind::opened) {
                sizes.erase(r.node);
                for (SetId child : node->second.first) sizes[child] = made_size(child);
            } else if (r.kind == RollbackStep::Kind::validated) {
                for (SetId child : node->second.first) sizes.erase(child);
                sizes[r.node] = node->second.second;
            }
        } else if (step.kind == TraceStep::Kind::outliers && step.outliers.dropped) {
            for (SetId id : step.outliers.sets) sizes.erase(id);
            for (const auto& [point, target] : step.outliers.moves) {
                if (target == point) {
                    sizes[target] = 1;
                } else {
                    ++sizes[target];
                }
            }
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

// ---- COCOTTE+, batches, outliers ------------------------------------------------------------

std::string points_word(std::size_t n) {
    return std::to_string(n) + (n == 1 ? " point" : " points");
}

// "x: constant, y: line in q1" -- the family of every output of a submodel, for the detail line.
std::string families(const Trace& trace, std::size_t group,
                     const std::vector<DimensionModel>& models) {
    std::string text;
    for (std::size_t j = 0; j < models.size(); ++j) {
        if (!text.empty()) text += ", ";
        text += output_name(trace, group, j) + " " +
                run::family_in_words(models[j].form.family, trace.input_names);
    }
    return text;
}

const char* remainder_words(PlusChange::Remainder remainder) {
    switch (remainder) {
        case PlusChange::Remainder::orphan:
            return "what is left is one submodel, kept as it was";
        case PlusChange::Remainder::refit:
            return "what is left is refit as one node";
        case PlusChange::Remainder::fallback:
            return "what is left could not be refit within the victim's budget and keeps the "
                   "victim's functions (fallback)";
        case PlusChange::Remainder::none:
            break;
    }
    return "";
}

std::string detail_pair(const Trace& trace, const PlusPairStep& pair,
                        const run::SkillNames* names) {
    std::ostringstream text;
    text << "pair " << pair.p << "-" << pair.q << " (distance "
         << detail::format_3_digits(pair.distance) << "), models "
         << (pair.removed.size() == 2 ? join_ids(pair.removed, names) : std::string("?")) << ": ";
    switch (pair.outcome) {
        case PlusPairStep::Outcome::refused:
            text << "no merge fits and no steal is cheaper (" << pair.steals_tried
                 << " submodels tried) \u2014 refused";
            break;
        case PlusPairStep::Outcome::merge:
            text << "merged into "
                 << (pair.added.empty() ? std::string("?") : set_label(pair.added[0], names))
                 << ", cost " << pair.cost_before << " -> " << pair.cost_after << ", models "
                 << pair.roots_before << " -> " << pair.roots_after << " (" << pair.steals_tried
                 << " steals tried, none cheaper) \u2014 merged";
            break;
        case PlusPairStep::Outcome::steal:
            text << "model " << set_label(pair.thief, names) << " steals submodel " << pair.stolen
                 << " (" << points_word(pair.stolen_points.size()) << "; "
                 << families(trace, pair.group, pair.stolen_models) << ") from model "
                 << set_label(pair.victim, names) << " into "
                 << (pair.added.empty() ? std::string("?") : set_label(pair.added[0], names))
                 << ", remainder " << remainder_name(pair.remainder)
                 << (pair.added.size() == 2 ? " " + set_label(pair.added[1], names) : "")
                 << ", cost " << pair.cost_before << " -> " << pair.cost_after << " ("
                 << pair.steals_tried << " steals tried) \u2014 stolen";
            break;
    }
    return text.str();
}

std::string plain_pair(const Trace& trace, const PlusPairStep& pair, std::size_t step,
                       const run::SkillNames* names) {
    const std::map<SetId, std::size_t> sizes = set_sizes_before(trace, pair.group, step);
    const auto size_of = [&](SetId id) {
        const auto it = sizes.find(id);
        return it == sizes.end() ? std::size_t{0} : it->second;
    };
    const std::size_t a = pair.removed.empty() ? 0 : size_of(pair.removed.front());
    const std::size_t b = pair.removed.size() < 2 ? 0 : size_of(pair.removed[1]);
    const std::string both = pair_in_words(a, b);
    switch (pair.outcome) {
        case PlusPairStep::Outcome::refused:
            return both +
                   " neither fit one model together nor get cheaper by moving a "
                   "submodel, so they stay apart";
        case PlusPairStep::Outcome::merge:
            return both +
                   " fit one model together, no simpler than their two, so they merge "
                   "(total cost " +
                   std::to_string(pair.cost_before) + " -> " + std::to_string(pair.cost_after) +
                   ")";
        case PlusPairStep::Outcome::steal: {
            const std::string thief = run::skill_name(names, pair.thief);
            return "Set " + (thief.empty() ? std::to_string(pair.thief) : thief) + " takes " +
                   points_word(pair.stolen_points.size()) + " from set " +
                   std::to_string(pair.victim) + ": together they cost less (total " +
                   std::to_string(pair.cost_before) + " -> " + std::to_string(pair.cost_after) +
                   "), and " + remainder_words(pair.remainder);
        }
    }
    return both;
}

std::string explain_steal_try(const StealTry& s, bool plain, const run::SkillNames* names) {
    const std::string thief = set_label(s.thief, names);
    const std::string victim = set_label(s.victim, names);
    const std::string best = std::to_string(s.best);
    const std::string rest =
        s.remainder_cost < 0 ? std::string()
                             : "the rest " + std::to_string(s.remainder_cost) +
                                   (s.remainder == PlusChange::Remainder::none
                                        ? std::string()
                                        : std::string(" (") + remainder_name(s.remainder) + ")");
    if (plain) {
        const std::string head = "Set " + thief + " tries taking submodel " +
                                 std::to_string(s.stolen) + " from set " + victim + ": ";
        switch (s.verdict) {
            case StealTry::Verdict::bound:
                return head + "even at the least each could cost, it would not be cheaper than " +
                       best + ", so nothing is fitted";
            case StealTry::Verdict::thief_refused:
                return head + "no model simple enough explains them together";
            case StealTry::Verdict::not_cheaper:
                return head + "together they cost " + std::to_string(s.thief_cost) +
                       (rest.empty() ? "" : ", " + rest) + ", not less than " + best;
            case StealTry::Verdict::cheaper:
                return head + "together they cost " + std::to_string(s.thief_cost) + ", " + rest +
                       ": less than " + best + ", the best so far";
        }
        return head;
    }
    // Short enough for one line of the views beside the studio's panel at 1280 px, with
    // three-digit ids: the verdict at its end is the point of the step.
    std::string text = "steal tried: submodel " + std::to_string(s.stolen) + " of " + victim +
                       " by " + thief + ", thief ";
    text +=
        s.thief_cost < 0
            ? std::string(s.verdict == StealTry::Verdict::thief_refused ? "refused" : "not fitted")
            : std::to_string(s.thief_cost);
    if (s.remainder_cost >= 0) {
        text += " + rest " + std::to_string(s.remainder_cost);
        if (s.remainder != PlusChange::Remainder::none)
            text += std::string(" (") + remainder_name(s.remainder) + ")";
    }
    text += " vs best " + best + " \u2014 " + verdict_name(s.verdict);
    return text;
}

std::string explain_batch(const BatchAdded& batch, bool plain) {
    const std::string rows =
        std::to_string(batch.first_row + 1) + " to " + std::to_string(batch.end_row);
    if (plain) {
        return "Batch " + std::to_string(batch.batch) + " of " + std::to_string(batch.batches) +
               ": rows " + rows + " join what was learned so far";
    }
    return "batch " + std::to_string(batch.batch) + "/" + std::to_string(batch.batches) +
           ": rows [" + std::to_string(batch.first_row) + ", " + std::to_string(batch.end_row) +
           ") added";
}

// "3 merges and 1 steal": what a COCOTTE+ pass changed.
std::string changes_words(std::size_t merges, std::size_t steals) {
    return std::to_string(merges) + (merges == 1 ? " merge and " : " merges and ") +
           std::to_string(steals) + (steals == 1 ? " steal" : " steals");
}

// Short enough for one line beside the studio's panel at 1280 px with two-digit counts: the
// reason a pass runs (what the previous one changed) or why none follows is the point.
std::string explain_pass(const PlusPass& pass, bool plain) {
    const std::string number = std::to_string(pass.pass);
    const std::string changes = changes_words(pass.merges, pass.steals);
    if (pass.kind == PlusPass::Kind::started) {
        if (pass.pass == 1) {
            return plain ? "Pass 1 begins: every pair of points is tried once, the closest first"
                         : "pass 1 started: every pair of points, closest first \u2014 pass 1";
        }
        const std::string previous = std::to_string(pass.pass - 1);
        return plain ? "Pass " + number + " tries every pair again: pass " + previous +
                           " changed the sets (" + changes + ")"
                     : "pass " + number + " started after pass " + previous + "'s " + changes +
                           " (until-stable) \u2014 pass " + number;
    }
    if (pass.end == PlusPass::End::stable) {
        return plain ? "Pass " + number + " changed nothing, so no pass follows: the sets are " +
                           "stable after " + number + (pass.pass == 1 ? " pass" : " passes")
                     : "passes ended: pass " + number +
                           " made no merge and no steal (until-stable) \u2014 stable after " +
                           number + (pass.pass == 1 ? " pass" : " passes");
    }
    return plain ? "One pass over the pairs, as the authors: it made " + changes
                 : "passes ended: pass 1 made " + changes + " (--plus-passes once) \u2014 one pass";
}

std::string distance_text(double value) {
    return std::isfinite(value) ? detail::format_3_digits(value) : std::string("none");
}

std::string explain_rollback(const RollbackStep& r, bool plain) {
    const std::string node = std::to_string(r.node);
    switch (r.kind) {
        case RollbackStep::Kind::opened:
            return plain
                       ? "A new point comes within " + distance_text(r.distance) + " of set " +
                             node + ", closer than its merges were made (" +
                             distance_text(r.bound) +
                             "): it is opened, its old merges to be replayed or undone"
                       : "set " + node + " opened: closest new point " + distance_text(r.distance) +
                             " < B(m) " + distance_text(r.bound) + " \u2014 opened";
        case RollbackStep::Kind::kept:
            return plain ? "Set " + node + " stays closed: no new point comes closer than " +
                               distance_text(r.bound)
                         : "set " + node + " kept: closest new point " + distance_text(r.distance) +
                               " >= B(m) " + distance_text(r.bound) + " \u2014 kept";
        case RollbackStep::Kind::validated:
            return plain ? "The old merge that made set " + node +
                               " is replayed as it was: no new point took one of its sides "
                               "first"
                         : "merge " + node + " replayed at delta " + distance_text(r.distance) +
                               ", old functions, no refit \u2014 replayed";
        case RollbackStep::Kind::rolled_back:
            return plain ? "The old merge that made set " + node + " is rolled back: set " +
                               std::to_string(r.consumer) + " took its side " +
                               std::to_string(r.child) + " first"
                         : "merge " + node + " rolled back: its child " + std::to_string(r.child) +
                               " was consumed by " + std::to_string(r.consumer) +
                               " \u2014 rolled back";
    }
    return {};
}

std::string explain_outliers(const OutlierReport& report, bool plain) {
    std::vector<std::string> points;
    for (const Outlier& outlier : report.outliers) points.push_back(std::to_string(outlier.point));
    const std::size_t n = report.outliers.size();
    if (n == 0) {
        return plain ? "No outliers: every point is in a set larger than " +
                           std::to_string(report.max_points) + " or taken in by one"
                     : "outliers: none (sets of at most " + std::to_string(report.max_points) +
                           " points)";
    }
    const std::string list = run::join_in_words(points);
    if (plain) {
        return std::to_string(n) + (n == 1 ? " point is an outlier" : " points are outliers") +
               " (" + list + "): every larger set nearby refuses " + (n == 1 ? "it" : "them") +
               (report.dropped
                    ? std::string(n == 1 ? ", so it is" : ", so they are") +
                          " left out of the skills and the classifier"
                    : std::string(n == 1 ? "; it stays in its" : "; they stay in their") +
                          " small set" + (n == 1 ? "" : "s"));
    }
    return "outliers: point" + std::string(n == 1 ? " " : "s ") + list + " in sets of at most " +
           std::to_string(report.max_points) + " points, refused by every larger set" +
           (report.dropped ? " \u2014 dropped" : " \u2014 reported");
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
        // Learning in batches, no row is in before the first batch step (Timeline's rule).
        const auto first_batch =
            std::find_if(trace.steps.begin(), trace.steps.end(),
                         [](const TraceStep& s) { return s.kind == TraceStep::Kind::batch; });
        if (first_batch != trace.steps.end()) {
            const std::string batches = std::to_string(first_batch->batch.batches);
            return plain ? "At the start no experiment is in yet: the " + points + " come in " +
                               batches + " batches of the next rows in file order"
                         : "the start: no row yet; " + points + " rows in " + batches +
                               " batches, in file order";
        }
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
        case TraceStep::Kind::pair:
            return prefix + (plain ? plain_pair(trace, s.pair, step, names)
                                   : detail_pair(trace, s.pair, names));
        case TraceStep::Kind::batch:
            return prefix + explain_batch(s.batch, plain);
        case TraceStep::Kind::rollback:
            return prefix + explain_rollback(s.rollback, plain);
        case TraceStep::Kind::outliers:
            return prefix + explain_outliers(s.outliers, plain);
        case TraceStep::Kind::steal:
            return prefix + explain_steal_try(s.steal, plain, names);
        case TraceStep::Kind::pass:
            return prefix + explain_pass(s.pass, plain);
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
        case TraceStep::Kind::pair:
            switch (s.pair.outcome) {
                case PlusPairStep::Outcome::refused:
                    return "refused";
                case PlusPairStep::Outcome::merge:
                    return "merged";
                case PlusPairStep::Outcome::steal:
                    return "stolen";
            }
            return "refused";
        case TraceStep::Kind::batch:
            return "batch added";
        case TraceStep::Kind::rollback:
            switch (s.rollback.kind) {
                case RollbackStep::Kind::opened:
                    return "opened";
                case RollbackStep::Kind::kept:
                    return "kept";
                case RollbackStep::Kind::validated:
                    return "replayed";
                case RollbackStep::Kind::rolled_back:
                    return "rolled back";
            }
            return "kept";
        case TraceStep::Kind::outliers:
            return s.outliers.dropped ? "dropped" : "reported";
        case TraceStep::Kind::steal:
            return "steal tried";
        case TraceStep::Kind::pass:
            return s.pass.kind == PlusPass::Kind::started ? "pass started" : "passes ended";
    }
    return "start";
}

std::string fit_explanation(const std::string& words, float scale, float width) {
    const std::size_t verdict_at = words.rfind(" \u2014 ");
    if (verdict_at == std::string::npos || detail::text_size(words, scale).x <= width)
        return detail::fit_text(words, scale, width);
    const std::string verdict = words.substr(verdict_at);
    const float verdict_width = detail::text_size(verdict, scale).x;
    // A line too narrow for half a sentence besides its verdict is shortened as any other.
    if (verdict_width > width * 0.5f) return detail::fit_text(words, scale, width);
    return detail::fit_text(std::string_view(words).substr(0, verdict_at), scale,
                            width - verdict_width) +
           verdict;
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
    const std::string fitted = fit_explanation(words, scale, rect.max.x - text_x - t.padding);
    detail::draw_text(draw, ImVec2(text_x, y), t.text, scale, fitted);
    const ImVec2 size = detail::text_size(fitted, scale);
    const Rect box{ImVec2(text_x, y), ImVec2(text_x + size.x, y + size.y)};
    detail::record_box(frame, "explanation.words", "explanation", box);
    if (frame.record != nullptr && fitted != words)
        frame.record->shortened.push_back(ShortenedText{box, words});
}

}  // namespace cocotte::views
