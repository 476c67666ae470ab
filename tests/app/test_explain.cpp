// explain_step: a merge, a refusal, an artifact (dissolved and kept) and the classifier in words.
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
    EXPECT_EQ(explain_step(trace, 0),
              "the start: each of the 20 points is a set of its own, with a constant model");
}

TEST(ExplainStep, AcceptedMergeNamesFamilyAndRule) {
    Trace trace = one_output_trace();
    trace.steps = {merge_step(true)};
    EXPECT_EQ(explain_step(trace, 1),
              "sets 12 and 15 (distance 0.031): y needs degree 2 in q1_0, complexity 3 <= 2 + 2 "
              "\u2014 merged into set 21");
}

TEST(ExplainStep, RefusedMergeSaysNoPolynomialFits) {
    Trace trace = one_output_trace();
    trace.steps = {merge_step(true), merge_step(false)};
    EXPECT_EQ(explain_step(trace, 2),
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
    const std::string text = explain_step(trace, 1);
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
    EXPECT_EQ(explain_step(trace, 1),
              "set 30 (2 points) is an artifact: its points join sets 25 and 27 without raising "
              "their complexity \u2014 dissolved");
    EXPECT_EQ(explain_step(trace, 2),
              "set 31 (1 point) stays: no other set explains point 7 \u2014 kept");
}

TEST(ExplainStep, ClassifierTrained) {
    Trace trace = one_output_trace();
    TraceStep step;
    step.kind = TraceStep::Kind::classifier;
    step.classifier.sets = {25, 27, 31};
    step.classifier.trees = 100;
    trace.steps = {step};
    EXPECT_EQ(explain_step(trace, 1),
              "classifier trained: 100 trees tell the domains of sets 25, 27 and 31 apart");
    trace.steps[0].classifier.sets = {25};
    EXPECT_EQ(explain_step(trace, 1),
              "classifier trained: one set covers every input, no forest needed");
}

TEST(ExplainStep, SeveralGroupsNameTheGroup) {
    Trace trace = one_output_trace();
    trace.output_names = {"y", "z"};
    trace.groups = {OutputGroup{{0}}, OutputGroup{{1}}};
    TraceStep step = merge_step(true);
    step.merge.candidate.group = 1;
    trace.steps = {step};
    EXPECT_EQ(explain_step(trace, 1).rfind("group z: sets 12 and 15", 0), 0u);
}

}  // namespace
}  // namespace cocotte::views
