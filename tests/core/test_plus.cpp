// COCOTTE+ (../shared/docs/VARIANTS.md, section A): the worked example of A.8 next to COCOTTE,
// the invariants of A.7 checked after every change on several datasets, and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <cocotte/explained.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/plus_remainder.hpp>

#include "../support/datasets.hpp"
#include "rule_helpers.hpp"

namespace cocotte {
namespace {

using test_support::arm_dataset;
using test_support::step_dataset;

LearnOptions plus_options() {
    LearnOptions options;
    options.mode = LearnMode::cocotte_plus;
    options.trees = 10;
    return options;
}

// A.8: p1 (1.0; 0), p2 (2.0; 0), p3 (2.9; 0), p4 (3.0; 0.5), p5 (4.1; 0.5), p6 (5.3; 0.5),
// eps = 0.1 everywhere.
Dataset six_points() {
    return rules::columns({{1.0, 2.0, 2.9, 3.0, 4.1, 5.3}}, {{0.0, 0.0, 0.0, 0.5, 0.5, 0.5}}, 0.1);
}

// Two outputs on two inputs, three pieces along x0 (constant, plane, quadratic), with points
// drawn from a fixed generator (raw mt19937 words: the same numbers on every standard library).
Dataset pieces(std::size_t n) {
    std::mt19937 words(7);
    const auto uniform = [&] { return static_cast<double>(words()) / 4294967296.0; };
    std::vector<std::vector<double>> inputs(2, std::vector<double>(n));
    std::vector<std::vector<double>> outputs(2, std::vector<double>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const double x0 = uniform();
        const double x1 = uniform();
        inputs[0][i] = x0;
        inputs[1][i] = x1;
        if (x0 < 0.3) {
            outputs[0][i] = 0.2;
            outputs[1][i] = -0.5;
        } else if (x0 < 0.7) {
            outputs[0][i] = 0.5 * x0 + 0.3 * x1;
            outputs[1][i] = 1.0 - x1;
        } else {
            outputs[0][i] = 2.0 * x0 * x0 - 1.0;
            outputs[1][i] = x1;
        }
    }
    return rules::columns(inputs, outputs, 0.01);
}

// One input on [0, 6]: a level 0, a step of `jump` at x = 3, a slope from x = 4.5; on a second
// output (when asked) a step at x = 2. Frontier points merge across the step first, as in A.8.
Dataset frontier(std::size_t n, std::uint32_t seed, double jump, bool two_outputs) {
    std::mt19937 words(seed);
    const auto uniform = [&] { return static_cast<double>(words()) / 4294967296.0; };
    std::vector<std::vector<double>> inputs(1, std::vector<double>(n));
    std::vector<std::vector<double>> outputs(two_outputs ? 2 : 1, std::vector<double>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const double x = 6.0 * uniform();
        inputs[0][i] = x;
        outputs[0][i] =
            (x < 3.0 ? 0.0 : jump) + (x > 4.5 ? 0.4 * (x - 4.5) : 0.0) + 0.08 * (uniform() - 0.5);
        if (two_outputs) outputs[1][i] = (x < 2.0 ? 0.0 : jump) + 0.08 * (uniform() - 0.5);
    }
    return rules::columns(inputs, outputs, 0.1);
}

bool explains_all(const Dataset& data, const OutputGroup& group, const PlusNode& node) {
    std::vector<double> row;
    for (PointIndex p : node.points) {
        data.input_row(p, row);
        for (std::size_t t = 0; t < group.outputs.size(); ++t) {
            const std::size_t output = group.outputs[t];
            const double error =
                normalised_error(node.models[t].form.evaluate(row.data()), data.outputs(p, output),
                                 data.precisions(p, output));
            if (!explains(error)) return false;
        }
    }
    return true;
}

// Checks A.7 (1-4) after every change, and keeps the changes.
class InvariantChecker final : public LearnObserver {
  public:
    explicit InvariantChecker(const Dataset& data) : data_(data) {}

    void plus_changed(const PlusChange& change) override {
        changes.push_back(change);
        const PlusForest& forest = *change.forest;
        const OutputGroup& group = data_.groups.at(change.group);
        // 1. L is a partition, and each node's points are the disjoint union of its children's.
        std::vector<int> owner(data_.size(), -1);
        for (SetId root : forest.roots()) {
            EXPECT_EQ(forest.parent(root), PlusForest::kNoParent) << root;
            for (PointIndex p : forest.node(root).points) {
                EXPECT_EQ(owner[p], -1) << "point " << p << " in two top-level models";
                owner[p] = static_cast<int>(root);
                EXPECT_EQ(forest.root_of(p), root);
            }
            check_tree(forest, group, root);
        }
        for (PointIndex p = 0; p < data_.size(); ++p) EXPECT_NE(owner[p], -1) << p;
        // 3. Complexity bounds of the new nodes.
        const PlusNode& first = forest.node(change.added.at(0));
        const std::size_t outputs = group.outputs.size();
        for (std::size_t t = 0; t < outputs; ++t) {
            int sum = 0;
            for (SetId child : first.children) sum += forest.node(child).models[t].complexity;
            EXPECT_LE(first.models[t].complexity, sum) << "node " << first.id << " output " << t;
        }
        int total = 0;
        for (SetId root : forest.roots()) total += forest.node(root).cost();
        EXPECT_EQ(change.cost_after, total);
        EXPECT_EQ(change.roots_after, forest.roots().size());
        // 4. A steal strictly lowers the total cost and keeps |L|; a merge never raises it and
        // lowers |L| by one.
        if (change.kind == PlusChange::Kind::steal) {
            ++steals;
            EXPECT_LT(change.cost_after, change.cost_before);
            EXPECT_EQ(change.roots_after, change.roots_before);
            ASSERT_EQ(change.added.size(), 2u);
            EXPECT_EQ(first.children.size(), 2u);
            const PlusNode& rest = forest.node(change.added[1]);
            const PlusNode& victim = forest.node(change.victim);
            EXPECT_FALSE(forest.alive(change.victim));
            for (std::size_t t = 0; t < outputs; ++t) {
                if (change.remainder != PlusChange::Remainder::orphan) {
                    EXPECT_LE(rest.models[t].complexity, victim.models[t].complexity);
                }
            }
        } else {
            ++merges;
            EXPECT_LE(change.cost_after, change.cost_before);
            EXPECT_EQ(change.roots_after + 1, change.roots_before);
            EXPECT_EQ(change.added.size(), 1u);
        }
    }

    std::vector<PlusChange> changes;
    int steals = 0;
    int merges = 0;

  private:
    void check_tree(const PlusForest& forest, const OutputGroup& group, SetId id) {
        const PlusNode& node = forest.node(id);
        EXPECT_TRUE(forest.alive(id)) << id;
        // 2. Every node explains its points on every output.
        EXPECT_TRUE(explains_all(data_, group, node)) << "node " << id;
        if (node.is_leaf()) {
            EXPECT_EQ(node.points, std::vector<PointIndex>{id});
            EXPECT_EQ(node.cost(), static_cast<int>(group.outputs.size()));  // D.1
            return;
        }
        EXPECT_GE(node.children.size(), 2u);
        EXPECT_TRUE(std::is_sorted(node.children.begin(), node.children.end()));
        std::vector<PointIndex> points;
        for (SetId child : node.children) {
            EXPECT_EQ(forest.parent(child), id);
            EXPECT_LT(child, id);  // children are built first
            points = sorted_union(points, forest.node(child).points);
            check_tree(forest, group, child);
        }
        EXPECT_EQ(points, node.points) << "node " << id;
        EXPECT_TRUE(std::adjacent_find(points.begin(), points.end()) == points.end());
    }

    const Dataset& data_;
};

struct Checked {
    Model model;
    LearnStats stats;
    int steals = 0;
    int merges = 0;
    std::vector<PlusChange> changes;
};

Checked learn_checked(const Dataset& data, const LearnOptions& options = plus_options()) {
    InvariantChecker checker(data);
    Checked result;
    result.model = learn(data, options, &checker, &result.stats);
    result.steals = checker.steals;
    result.merges = checker.merges;
    result.changes = checker.changes;
    // 5. Every pair once a pass.
    const std::uint64_t n = data.size();
    if (options.plus_passes == PlusPasses::once) {
        EXPECT_EQ(result.stats.plus_passes, 1u);
    }
    EXPECT_EQ(result.stats.pairs_popped, result.stats.plus_passes * n * (n - 1) / 2);
    EXPECT_EQ(result.stats.merges_accepted, static_cast<std::uint64_t>(checker.merges));
    EXPECT_EQ(result.stats.steals_accepted, static_cast<std::uint64_t>(checker.steals));
    return result;
}

TEST(CocottePlus, SixPointExampleEndsInTwoConstants) {
    const Checked run = learn_checked(six_points());
    const GroupModel& group = run.model.groups.at(0);
    ASSERT_EQ(group.skills.size(), 2u);
    EXPECT_EQ(group.skills[0].points, (std::vector<PointIndex>{0, 1, 2}));  // C = {p1, p2, p3}
    EXPECT_EQ(group.skills[1].points, (std::vector<PointIndex>{3, 4, 5}));  // E = {p4, p5, p6}
    for (const Skill& skill : group.skills) {
        EXPECT_EQ(skill.models.at(0).complexity, 1);
        EXPECT_TRUE(skill.models[0].form.family.is_constant());
    }
    EXPECT_EQ(group.total_complexity(0), 2);

    // A.8's table: merge {p3, p4}, then the steal of p3 by p2, then merges only.
    EXPECT_EQ(run.steals, 1);
    ASSERT_GE(run.changes.size(), 2u);
    const PlusChange& first = run.changes[0];
    EXPECT_EQ(first.kind, PlusChange::Kind::merge);
    EXPECT_EQ(first.p, 2u);
    EXPECT_EQ(first.q, 3u);
    EXPECT_EQ(first.cost_after, 2 + 4);  // the line {p3, p4} and four leaves
    const PlusChange& steal = run.changes[1];
    EXPECT_EQ(steal.kind, PlusChange::Kind::steal);
    EXPECT_EQ(steal.p, 1u);
    EXPECT_EQ(steal.q, 2u);
    EXPECT_EQ(steal.victim, first.added.at(0));  // A
    EXPECT_EQ(steal.stolen, 2u);                 // leaf p3
    EXPECT_EQ(steal.thief, 1u);                  // leaf p2
    EXPECT_EQ(steal.remainder, PlusChange::Remainder::orphan);
    EXPECT_EQ(steal.added.at(1), 3u);  // {p4} alone
    EXPECT_EQ(steal.cost_before, 6);
    EXPECT_EQ(steal.cost_after, 5);
    EXPECT_EQ(run.changes.back().cost_after, 2);
}

TEST(CocottePlus, CocotteEndsTheSixPointExampleInOneSetOfComplexitySix) {
    LearnOptions options;
    options.trees = 10;
    const Model model = learn(six_points(), options);
    const GroupModel& group = model.groups.at(0);
    ASSERT_EQ(group.skills.size(), 1u);
    EXPECT_EQ(group.skills[0].points.size(), 6u);
    EXPECT_EQ(group.total_complexity(0), 6);
}

TEST(CocottePlus, InvariantsHoldOnTheStepExample) {
    const Checked run = learn_checked(step_dataset());
    EXPECT_GT(run.merges, 0);
    EXPECT_EQ(run.model.groups.at(0).skills.size(), 2u);
}

TEST(CocottePlus, InvariantsHoldOnTwoOutputPieces) {
    const Dataset data = pieces(90);
    const Checked run = learn_checked(data);
    EXPECT_GT(run.merges, 0);
    // Two outputs: every leaf costs 2, and the pieces end in few sets.
    EXPECT_LT(run.model.groups.at(0).skills.size(), 12u);
}

TEST(CocottePlus, InvariantsHoldOnArmData) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Checked run = learn_checked(arm_dataset());
    EXPECT_GT(run.merges, 0);
    EXPECT_EQ(run.stats.artifacts_tried, 0u);  // no artifact elimination in this mode
    // Measured: no steal is ever strictly cheaper here, and the sets are COCOTTE's four.
    const GroupModel& group = run.model.groups.at(0);
    EXPECT_EQ(group.skills.size(), 4u);
    EXPECT_EQ(group.total_complexity(0), 4);
    EXPECT_EQ(group.total_complexity(1), 9);
    EXPECT_EQ(group.total_complexity(2), 4);
}

TEST(CocottePlus, InvariantsHoldAcrossFrontiers) {
    // 24 variants (one output or two, three step heights, four draws): between them they take
    // steals and refit remainders, which the clean datasets above never need.
    int steals = 0;
    std::uint64_t refits = 0;
    for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
        for (double jump : {0.3, 0.5, 0.8}) {
            for (bool two_outputs : {false, true}) {
                SCOPED_TRACE("seed " + std::to_string(seed) + " jump " + std::to_string(jump) +
                             (two_outputs ? " two outputs" : " one output"));
                const Checked run = learn_checked(frontier(60, seed, jump, two_outputs));
                steals += run.steals;
                refits += run.stats.remainder_refits;
            }
        }
    }
    EXPECT_GT(steals, 0);
    EXPECT_GT(refits, 0u);
}

// After every merge, each S on the branches of the popped pair's points in the new tree T: where
// plus_remainder_costs_the_tree proves R = T minus S costs cost(T), the refit it spares does
// cost that (so the steals it refuses are the ones the refit would have refused, and the result
// is the same); and the proofs take fewer LPs than the refits they spare.
class RemainderBoundChecker final : public LearnObserver {
  public:
    explicit RemainderBoundChecker(const Dataset& data) : data_(data) {}

    void plus_changed(const PlusChange& change) override {
        if (change.kind != PlusChange::Kind::merge) return;
        const PlusForest& forest = *change.forest;
        const OutputGroup& group = data_.groups.at(change.group);
        const SetId tree = change.added.at(0);
        for (PointIndex p : {change.p, change.q}) {
            for (SetId stolen = p; forest.parent(stolen) != PlusForest::kNoParent;
                 stolen = forest.parent(stolen)) {
                const std::uint64_t before = proof_counters_.lp_solves;
                const bool proved = plus_remainder_costs_the_tree(data_, group, forest, tree,
                                                                  stolen, proof_fit_, nullptr);
                const std::uint64_t refits_before = refit_counters_.lp_solves;
                const PlusRemainder rest =
                    plus_remainder(data_, group, forest, tree, stolen, refit_fit_, nullptr);
                EXPECT_LE(rest.cost, forest.node(tree).cost());
                if (!proved) {
                    if (rest.cost < forest.node(tree).cost()) ++cheaper;
                    continue;
                }
                ++proofs;
                proof_lps += proof_counters_.lp_solves - before;
                spared_lps += refit_counters_.lp_solves - refits_before;
                EXPECT_NE(rest.kind, PlusChange::Remainder::orphan);
                EXPECT_EQ(rest.cost, forest.node(tree).cost())
                    << "tree " << tree << " minus node " << stolen;
            }
        }
    }

    int proofs = 0;
    int cheaper = 0;  // remainders cheaper than their tree: the bound must leave them open
    std::uint64_t proof_lps = 0;
    std::uint64_t spared_lps = 0;

  private:
    const Dataset& data_;
    FitCounters proof_counters_;
    FitCounters refit_counters_;
    FitContext proof_fit_{make_glpk_backend(), false, &proof_counters_};
    FitContext refit_fit_{make_glpk_backend(), false, &refit_counters_};
};

TEST(CocottePlus, ARemainderProvedToCostItsTreeCostsItWhenRefitted) {
    int proofs = 0;
    int cheaper = 0;
    std::uint64_t proof_lps = 0;
    std::uint64_t spared_lps = 0;
    for (const Dataset& data : {six_points(), frontier(40, 1, 0.5, false),
                                frontier(40, 2, 0.3, true), frontier(40, 3, 0.8, true)}) {
        RemainderBoundChecker checker(data);
        learn(data, plus_options(), &checker);
        proofs += checker.proofs;
        cheaper += checker.cheaper;
        proof_lps += checker.proof_lps;
        spared_lps += checker.spared_lps;
    }
    EXPECT_GT(proofs, 0);
    EXPECT_GT(cheaper, 0);  // the data has remainders the bound must not close
    EXPECT_LT(proof_lps, spared_lps);
    RecordProperty("proofs", proofs);
    RecordProperty("proof_lps", static_cast<int>(proof_lps));
    RecordProperty("spared_lps", static_cast<int>(spared_lps));
}

// The learner asks for the proof before a refit whose steal could only win by a remainder
// cheaper than its tree: on frontier data some are proved and their refits never run.
TEST(CocottePlus, LearningProvesRemaindersInsteadOfRefittingThem) {
    LearnStats stats;
    std::uint64_t bounds = 0;
    for (std::uint32_t seed : {1u, 2u}) {
        for (double jump : {0.3, 0.8}) {
            learn(frontier(40, seed, jump, true), plus_options(), nullptr, &stats);
            bounds += stats.remainder_bounds;
        }
    }
    EXPECT_GT(bounds, 0u);
}

TEST(CocottePlus, ModelBytesAreTheSameRunToRun) {
    const Dataset data = pieces(70);
    const auto bytes = [&] {
        Model model = learn(data, plus_options());
        model.learned_with = LearnRecord{plus_options(), std::nullopt};
        return model_to_json(model);
    };
    const std::string first = bytes();
    EXPECT_EQ(first, bytes());
    EXPECT_NE(first.find("\"mode\": \"cocotte-plus\""), std::string::npos);
    EXPECT_NE(first.find("mode=cocotte-plus"), std::string::npos);
}

TEST(CocottePlus, ArmModelBytesAreTheSameRunToRun) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = arm_dataset();
    const auto bytes = [&] { return model_to_json(learn(data, plus_options())); };
    EXPECT_EQ(bytes(), bytes());
}

// The thief's capped fit: the uncapped answer when it stays within the cap, a refusal past it.
TEST(CocottePlus, ACappedUnionSearchGivesTheUncappedAnswerOrRefuses) {
    const Dataset data = six_points();
    const OutputGroup& group = data.groups[0];
    const FitContext fit = rules::glpk();
    const std::vector<PointIndex> p3{2}, p4{3}, p2{1}, a_points{2, 3};
    const auto m3 = singleton_models(data, group, 2);
    const auto m4 = singleton_models(data, group, 3);
    const auto m2 = singleton_models(data, group, 1);
    const UnionOutcome a = search_union(data, group, {&p3, &m3}, {&p4, &m4}, a_points, fit);
    ASSERT_TRUE(a.mergeable);
    ASSERT_EQ(a.models[0].complexity, 2);  // A = {p3, p4}: a line
    const std::vector<PointIndex> all{1, 2, 3};
    const std::vector<int> budgets{3};
    const SetView leaf{&p2, &m2};
    const SetView line{&a_points, &a.models};
    const UnionOutcome free = search_fit(data, group, {leaf, line}, all, budgets, nullptr, fit);
    ASSERT_TRUE(free.mergeable);
    EXPECT_EQ(free.models[0].complexity, 3);  // the quadratic of A.8
    const UnionOutcome within =
        search_fit(data, group, {leaf, line}, all, budgets, nullptr, fit, 3);
    ASSERT_TRUE(within.mergeable);
    EXPECT_EQ(within.models[0].complexity, 3);
    EXPECT_EQ(within.models[0].form.coefficients, free.models[0].form.coefficients);
    const UnionOutcome past = search_fit(data, group, {leaf, line}, all, budgets, nullptr, fit, 2);
    EXPECT_FALSE(past.mergeable);
}

LearnOptions until_stable() {
    LearnOptions options = plus_options();
    options.plus_passes = PlusPasses::until_stable;
    return options;
}

// Seven points (x; y), eps = 0.1: the first pass leaves {3.0; 0.5} and {1.9; 1} alone, each
// refused by the level's set of five; their own pair was popped before either was alone, so
// only a second pass merges them (a line, cost 2 = 1 + 1).
Dataset second_pass_merges() {
    return rules::columns({{3.0, 4.2, 0.1, 1.8, 1.9, 0.2, 2.0}},
                          {{0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0}}, 0.1);
}

TEST(CocottePlus, ASecondPassMergesWhatTheFirstLeftApart) {
    const Checked once = learn_checked(second_pass_merges());
    ASSERT_EQ(once.model.groups.at(0).skills.size(), 3u);
    const Checked repeated = learn_checked(second_pass_merges(), until_stable());
    // Pass 2 merges the two points, pass 3 changes nothing.
    EXPECT_EQ(repeated.stats.plus_passes, 3u);
    const GroupModel& group = repeated.model.groups.at(0);
    ASSERT_EQ(group.skills.size(), 2u);
    EXPECT_EQ(group.total_complexity(0), 3);
    const PlusChange& last = repeated.changes.back();
    EXPECT_EQ(last.kind, PlusChange::Kind::merge);
    EXPECT_EQ(last.p, 0u);  // {3.0; 0.5}
    EXPECT_EQ(last.q, 4u);  // {1.9; 1}
    // The first pass is the single pass, change for change.
    ASSERT_EQ(repeated.changes.size(), once.changes.size() + 1);
    for (std::size_t i = 0; i < once.changes.size(); ++i) {
        EXPECT_EQ(repeated.changes[i].added, once.changes[i].added) << i;
    }
    const auto bytes = [] {
        Model model = learn(second_pass_merges(), until_stable());
        model.learned_with = LearnRecord{until_stable(), std::nullopt};
        return model_to_json(model);
    };
    const std::string first = bytes();
    EXPECT_EQ(first, bytes());
    EXPECT_NE(first.find("\"plus_passes\": \"until-stable\""), std::string::npos);
    EXPECT_EQ(model_from_json(first, "passes.json").learned_with->options.plus_passes,
              PlusPasses::until_stable);
}

TEST(CocottePlus, ASecondPassThatChangesNothingEndsTheLoop) {
    const Checked once = learn_checked(six_points());
    const Checked repeated = learn_checked(six_points(), until_stable());
    EXPECT_EQ(repeated.stats.plus_passes, 2u);
    EXPECT_EQ(repeated.changes.size(), once.changes.size());
    const auto& a = once.model.groups.at(0).skills;
    const auto& b = repeated.model.groups.at(0).skills;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].points, b[i].points);
}

TEST(CocottePlus, StopsWhereTheStepLimitSays) {
    // Every pair that crosses two models is one step, as a merge attempt is in COCOTTE.
    const Dataset data = six_points();
    const std::vector<Partition> after_one = partitions_after(data, plus_options(), 1);
    ASSERT_EQ(after_one.size(), 1u);
    EXPECT_EQ(after_one[0].size(), 5u);  // {p3, p4} merged
    EXPECT_EQ(after_one[0].rbegin()->second.points, (std::vector<PointIndex>{2, 3}));
}

}  // namespace
}  // namespace cocotte
