// explain_step: the start, a merge, a refusal, an artifact (dissolved and kept) and the
// classifier, in detail and in plain words for a class, with the names the user gave.
#include <gtest/gtest.h>

#include <cocotte/views/views.hpp>

namespace cocotte::views {
namespace {

Trace one_output_trace() {
    Trace trace;
    trace.points = 20;
    trace.input_names = {"q1_0", "q2_0"};
    trace.output_names = {"y"};
    trace.groups = {OutputGroup{{0}}};
    return trace;
}

TraceStep merge_step(bool accepted) {
    TraceStep step;
    step.kind = TraceStep::Kind::merge;
    step.merge.candidate = MergeCandidate{0, 12, 15, 0.031};
    step.merge.accepted = accepted;
    step.merge.complexity_a = {2};
    step.merge.complexity_b = {2};
    step.merge.budgets = {4};
    if (accepted) {
        step.merge.merged = 21;
        step.merge.complexity_union = {UnionComplexity::explained_at(3)};
        DimensionModel model;
        model.form.family = Family{2, {0}};
        model.complexity = 3;
        step.merge.models = {model};
    } else {
        step.merge.complexity_union = {UnionComplexity::unexplained()};
    }
    return step;
}

TEST(ExplainStep, StartSaysEveryPointIsAlone) {
    Trace trace = one_output_trace();
    EXPECT_EQ(explain_step(trace, 0, Explanation::detail),
              "the start: each of the 20 points is a set of its own, with a constant model");
}

TEST(ExplainStep, AcceptedMergeNamesFamilyAndRule) {
    Trace trace = one_output_trace();
    trace.steps = {merge_step(true)};
    EXPECT_EQ(explain_step(trace, 1, Explanation::detail),
              "sets 12 and 15 (distance 0.031): y needs degree 2 in q1_0, complexity 3 <= 2 + 2 "
              "\u2014 merged into set 21");
}

TEST(ExplainStep, RefusedMergeSaysNoPolynomialFits) {
    Trace trace = one_output_trace();
    trace.steps = {merge_step(true), merge_step(false)};
    EXPECT_EQ(explain_step(trace, 2, Explanation::detail),
              "sets 12 and 15 (distance 0.031): y fits no polynomial of complexity <= 2 + 2 "
              "\u2014 refused");
}

TEST(ExplainStep, RefusalSkipsDimensionsNeverSearched) {
    Trace trace = one_output_trace();
    trace.output_names = {"y", "z"};
    trace.groups = {OutputGroup{{0, 1}}};
    TraceStep step = merge_step(false);
    step.merge.complexity_a = {1, 1};
    step.merge.complexity_b = {1, 1};
    step.merge.complexity_union = {UnionComplexity::unexplained(), UnionComplexity{}};
    step.merge.budgets = {2, 2};
    trace.steps = {step};
    const std::string text = explain_step(trace, 1, Explanation::detail);
    EXPECT_NE(text.find("y fits no polynomial of complexity <= 1 + 1"), std::string::npos) << text;
    EXPECT_EQ(text.find("z "), std::string::npos) << text;
}

TEST(ExplainStep, ArtifactDissolvedAndKept) {
    Trace trace = one_output_trace();
    TraceStep dissolved;
    dissolved.kind = TraceStep::Kind::artifact;
    dissolved.artifact.set = 30;
    dissolved.artifact.points = 2;
    dissolved.artifact.dissolved = true;
    dissolved.artifact.moves = {{3, 25}, {4, 27}};
    dissolved.artifact.updated = {{25, {}}, {27, {}}};
    TraceStep kept;
    kept.kind = TraceStep::Kind::artifact;
    kept.artifact.set = 31;
    kept.artifact.points = 1;
    kept.artifact.reason = "no other set explains point 7";
    trace.steps = {dissolved, kept};
    EXPECT_EQ(explain_step(trace, 1, Explanation::detail),
              "set 30 (2 points) is an artifact: its points join sets 25 and 27 without raising "
              "their complexity \u2014 dissolved");
    EXPECT_EQ(explain_step(trace, 2, Explanation::detail),
              "set 31 (1 point) stays: no other set explains point 7 \u2014 kept");
}

TEST(ExplainStep, ClassifierTrained) {
    Trace trace = one_output_trace();
    TraceStep step;
    step.kind = TraceStep::Kind::classifier;
    step.classifier.sets = {25, 27, 31};
    step.classifier.trees = 100;
    trace.steps = {step};
    EXPECT_EQ(explain_step(trace, 1, Explanation::detail),
              "classifier trained: 100 trees tell the domains of sets 25, 27 and 31 apart");
    trace.steps[0].classifier.sets = {25};
    EXPECT_EQ(explain_step(trace, 1, Explanation::detail),
              "classifier trained: one set covers every input, no forest needed");
}

TEST(ExplainStep, SeveralGroupsNameTheGroup) {
    Trace trace = one_output_trace();
    trace.output_names = {"y", "z"};
    trace.groups = {OutputGroup{{0}}, OutputGroup{{1}}};
    TraceStep step = merge_step(true);
    step.merge.candidate.group = 1;
    trace.steps = {step};
    EXPECT_EQ(explain_step(trace, 1, Explanation::detail).rfind("group z: sets 12 and 15", 0), 0u);
}

// ---- plain words for a class ---------------------------------------------------------------

TraceStep accepted_merge(SetId a, SetId b, SetId merged, std::vector<Family> families) {
    TraceStep step;
    step.kind = TraceStep::Kind::merge;
    step.merge.candidate = MergeCandidate{0, a, b, 0.5};
    step.merge.accepted = true;
    step.merge.merged = merged;
    for (const Family& family : families) {
        DimensionModel model;
        model.form.family = family;
        model.complexity = family.complexity();
        step.merge.models.push_back(model);
        step.merge.complexity_a.push_back(1);
        step.merge.complexity_b.push_back(1);
        step.merge.budgets.push_back(2);
        step.merge.complexity_union.push_back(UnionComplexity::explained_at(family.complexity()));
    }
    return step;
}

// Twenty points; steps 1-2 grow set 21 to 3 points, steps 3-6 set 25 to 5 points, and step 7
// merges them on a straight line in x_actuator into set 26 (8 points).
Trace growing_trace() {
    Trace trace;
    trace.points = 20;
    trace.input_names = {"x_actuator", "q1_4"};
    trace.output_names = {"x_object"};
    trace.groups = {OutputGroup{{0}}};
    const Family constant{0, {}};
    trace.steps = {
        accepted_merge(0, 1, 20, {constant}),        accepted_merge(20, 2, 21, {constant}),
        accepted_merge(3, 4, 22, {constant}),        accepted_merge(22, 5, 23, {constant}),
        accepted_merge(23, 6, 24, {constant}),       accepted_merge(24, 7, 25, {constant}),
        accepted_merge(25, 21, 26, {Family{1, {0}}})};
    return trace;
}

TEST(ExplainPlain, StartSaysEveryPointIsAloneAndWhy) {
    EXPECT_EQ(explain_step(one_output_trace(), 0, Explanation::plain),
              "At the start each of the 20 points is a set of its own: one point is always "
              "explained by a constant");
}

TEST(ExplainPlain, MergesSayTheSizesAndTheSharedFunction) {
    const Trace trace = growing_trace();
    EXPECT_EQ(explain_step(trace, 1, Explanation::plain),
              "Two single points still fit one constant together, so they merge");
    EXPECT_EQ(explain_step(trace, 2, Explanation::plain),
              "A set of 2 points and a single point still fit one constant together, so they "
              "merge");
    EXPECT_EQ(explain_step(trace, 7, Explanation::plain),
              "Sets of 5 and 3 points still fit one straight line in x_actuator together, so "
              "they merge");
    // The detail line of the same step is the numbers, as before.
    EXPECT_EQ(explain_step(trace, 7, Explanation::detail),
              "sets 25 and 21 (distance 0.5): x_object needs degree 1 in x_actuator, complexity 2 "
              "<= 1 + 1 \u2014 merged into set 26");
}

TEST(ExplainPlain, NamedSetsAreCalledByTheirNames) {
    const Trace trace = growing_trace();
    const run::SkillNames names = {{26, "pushed"}};
    EXPECT_EQ(explain_step(trace, 7, Explanation::plain, &names),
              "Sets of 5 and 3 points still fit one straight line in x_actuator together, so "
              "they merge into \"pushed\"");
    EXPECT_NE(
        explain_step(trace, 7, Explanation::detail, &names).find("merged into set 26 (pushed)"),
        std::string::npos);
}

TEST(ExplainPlain, RefusalSaysTheyStayApart) {
    Trace trace = growing_trace();
    TraceStep refused = merge_step(false);
    refused.merge.candidate = MergeCandidate{0, 26, 9, 0.8};
    trace.steps.push_back(refused);
    EXPECT_EQ(explain_step(trace, 8, Explanation::plain),
              "A set of 8 points and a single point cannot share a polynomial as simple as their "
              "two together, so they stay apart");
}

TEST(ExplainPlain, SeveralOutputsSayEachAndNameTheOneThatRefused) {
    Trace trace = one_output_trace();
    trace.input_names = {"q1_0", "q1_4"};
    trace.output_names = {"y", "z", "x"};
    trace.groups = {OutputGroup{{0, 1, 2}}};
    TraceStep refused = merge_step(false);
    refused.merge.complexity_a = {1, 1, 1};
    refused.merge.complexity_b = {1, 1, 1};
    refused.merge.budgets = {2, 2, 2};
    refused.merge.complexity_union = {UnionComplexity::explained_at(2),
                                      UnionComplexity::unexplained(), UnionComplexity{}};
    trace.steps = {accepted_merge(3, 4, 20, {Family{2, {1}}, Family{0, {}}, Family{0, {}}}),
                   refused};
    EXPECT_EQ(explain_step(trace, 1, Explanation::plain),
              "Two single points still fit together (y: one curve of degree 2 in q1_4; z and x: "
              "one constant), so they merge");
    EXPECT_EQ(explain_step(trace, 2, Explanation::plain),
              "Two single points cannot share a polynomial for z as simple as their two "
              "together, so they stay apart");
}

TEST(ExplainPlain, ArtifactsDissolvedAndKept) {
    Trace trace = one_output_trace();
    TraceStep dissolved;
    dissolved.kind = TraceStep::Kind::artifact;
    dissolved.artifact.set = 30;
    dissolved.artifact.points = 2;
    dissolved.artifact.dissolved = true;
    dissolved.artifact.moves = {{3, 25}, {4, 27}};
    dissolved.artifact.updated = {{25, {}}, {27, {}}};
    TraceStep alone = dissolved;
    alone.artifact.points = 1;
    alone.artifact.moves = {{3, 25}};
    alone.artifact.updated = {{25, {}}};
    TraceStep kept;
    kept.kind = TraceStep::Kind::artifact;
    kept.artifact.set = 31;
    kept.artifact.points = 1;
    kept.artifact.reason = "no other set explains point 7";
    trace.steps = {dissolved, alone, kept};
    const run::SkillNames names = {{27, "fallen"}};
    EXPECT_EQ(explain_step(trace, 1, Explanation::plain, &names),
              "A set of 2 points was an artifact: its points join sets 25 and 27 (fallen) without "
              "making them more complex, so it dissolves");
    EXPECT_EQ(explain_step(trace, 2, Explanation::plain),
              "A single point was an artifact: it joins set 25 without making it more complex, "
              "so it dissolves");
    EXPECT_EQ(explain_step(trace, 3, Explanation::plain),
              "A single point stays on its own: no other set explains point 7");
}

TEST(ExplainPlain, ClassifierLearnsWhereEachSkillApplies) {
    Trace trace = one_output_trace();
    TraceStep step;
    step.kind = TraceStep::Kind::classifier;
    step.classifier.sets = {25, 27, 31};
    step.classifier.trees = 100;
    trace.steps = {step};
    EXPECT_EQ(explain_step(trace, 1, Explanation::plain),
              "A random forest of 100 trees learns where each of the 3 skills applies, from their "
              "points");
    const run::SkillNames names = {{25, "pushed"}, {31, "fallen"}};
    EXPECT_EQ(explain_step(trace, 1, Explanation::plain, &names),
              "A random forest of 100 trees learns where each of the 3 skills (pushed, set 27 and "
              "fallen) applies, from their points");
    EXPECT_EQ(explain_step(trace, 1, Explanation::detail, &names),
              "classifier trained: 100 trees tell the domains of sets 25 (pushed), 27 and 31 "
              "(fallen) apart");
    trace.steps[0].classifier.sets = {25};
    EXPECT_EQ(explain_step(trace, 1, Explanation::plain),
              "One skill explains every point, so nothing is left to choose: no forest is needed");
}

TEST(ExplainPlain, ModeNamesParseAndClassIsTheDefault) {
    EXPECT_EQ(explanation_names(), (std::vector<std::string>{"class", "detail"}));
    EXPECT_EQ(parse_explanation("class"), Explanation::plain);
    EXPECT_EQ(parse_explanation("detail"), Explanation::detail);
    EXPECT_FALSE(parse_explanation("Class").has_value());
    EXPECT_FALSE(parse_explanation("").has_value());
    EXPECT_EQ(explanation_name(Explanation::plain), "class");
    EXPECT_EQ(explanation_name(Explanation::detail), "detail");
    EXPECT_EQ(ViewSettings{}.explanation, Explanation::plain);
}

}  // namespace
}  // namespace cocotte::views
