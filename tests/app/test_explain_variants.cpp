// explain_step and step_event for trace version 2's steps: COCOTTE+ pairs (a steal with its
// stolen submodel), batches, rollback steps and outliers, learned on small data.
#include <gtest/gtest.h>

#include <cocotte/learner.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "../core/rule_helpers.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

Trace record(const Dataset& data, const LearnOptions& options) {
    TraceRecorder recorder(data);
    learn(data, options, &recorder);
    return recorder.take();
}

// The first step (counted from 1) matching `pick`, or 0.
template <typename Pick>
std::size_t first_step(const Trace& trace, Pick pick) {
    for (std::size_t k = 0; k < trace.steps.size(); ++k) {
        if (pick(trace.steps[k])) return k + 1;
    }
    return 0;
}

TEST(ExplainVariants, AStealNamesThiefVictimStolenPointsAndCosts) {
    // VARIANTS.md A.8: p2 (point 1) takes p3 (point 2) from {p3, p4} (set 6).
    const Dataset data =
        rules::columns({{1.0, 2.0, 2.9, 3.0, 4.1, 5.3}}, {{0.0, 0.0, 0.0, 0.5, 0.5, 0.5}}, 0.1);
    LearnOptions options;
    options.mode = LearnMode::cocotte_plus;
    options.trees = 5;
    const Trace trace = record(data, options);
    const std::size_t steal = first_step(trace, [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::pair && s.pair.outcome == PlusPairStep::Outcome::steal;
    });
    ASSERT_EQ(steal, 3u);  // after the pass's start and the merge of p3 and p4
    EXPECT_EQ(step_event(trace, steal), "stolen");
    EXPECT_EQ(step_event(trace, 1), "pass started");
    EXPECT_EQ(step_event(trace, 2), "merged");
    EXPECT_EQ(explain_step(trace, steal, Explanation::plain, nullptr),
              "Set 1 takes 1 point from set 6: together they cost less (total 6 -> 5), and what "
              "is left is one submodel, kept as it was");
    const std::string detail = explain_step(trace, steal, Explanation::detail, nullptr);
    EXPECT_NE(detail.find("pair 1-2 (distance 0.9"), std::string::npos) << detail;
    EXPECT_NE(detail.find("model 1 steals submodel 2 (1 point; y0 constant) from model 6"),
              std::string::npos)
        << detail;
    EXPECT_NE(detail.find("remainder orphan 3, cost 6 -> 5"), std::string::npos) << detail;
    const std::size_t refused = first_step(trace, [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::pair && s.pair.outcome == PlusPairStep::Outcome::refused;
    });
    ASSERT_GT(refused, 0u);
    EXPECT_EQ(step_event(trace, refused), "refused");
    EXPECT_NE(explain_step(trace, refused, Explanation::plain, nullptr).find("stay apart"),
              std::string::npos);
}

TEST(ExplainVariants, AStealTriedSaysWhatWasTriedAndWhy) {
    const Dataset data =
        rules::columns({{1.0, 2.0, 2.9, 3.0, 4.1, 5.3}}, {{0.0, 0.0, 0.0, 0.5, 0.5, 0.5}}, 0.1);
    LearnOptions options;
    options.mode = LearnMode::cocotte_plus;
    options.trees = 5;
    TraceRecorder recorder(data, StealDetail::recorded);
    learn(data, options, &recorder);
    const Trace trace = recorder.take();
    // A.8's winning try: leaf p3 (2) of A (6) into p2 (1), cost 1 + 1 against the quadratic's 3.
    const std::size_t cheaper = first_step(trace, [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::steal && s.steal.verdict == StealTry::Verdict::cheaper;
    });
    ASSERT_GT(cheaper, 0u);
    EXPECT_EQ(step_event(trace, cheaper), "steal tried");
    EXPECT_EQ(explain_step(trace, cheaper, Explanation::detail, nullptr),
              "steal tried: submodel 2 of 6 by 1, thief 1 + rest 1 (orphan) vs best 3 \u2014 "
              "cheaper");
    EXPECT_EQ(explain_step(trace, cheaper, Explanation::plain, nullptr),
              "Set 1 tries taking submodel 2 from set 6: together they cost 1, the rest 1 "
              "(orphan): less than 3, the best so far");
    // The steal it led to is the next step.
    EXPECT_EQ(step_event(trace, cheaper + 1), "stolen");
    // A thief fit that failed says so, with no cost.
    Trace refused = trace;
    StealTry& tried = refused.steps[cheaper - 1].steal;
    tried.verdict = StealTry::Verdict::thief_refused;
    tried.thief_cost = -1;
    tried.remainder_cost = -1;
    tried.remainder = PlusChange::Remainder::none;
    EXPECT_EQ(explain_step(refused, cheaper, Explanation::detail, nullptr),
              "steal tried: submodel 2 of 6 by 1, thief refused vs best 3 \u2014 thief-refused");
    EXPECT_EQ(explain_step(refused, cheaper, Explanation::plain, nullptr),
              "Set 1 tries taking submodel 2 from set 6: no model simple enough explains them "
              "together");
}

using ExplanationLine = test_support::ImGuiFixture;

// Issue 15: a detail caption too long for its line (a COCOTTE+ steal's, beside the studio's panel
// at 1280 px) loses words before its verdict, not the verdict; one that fits is drawn whole, and
// a sentence without a verdict is shortened at its end.
TEST_F(ExplanationLine, ATooLongDetailCaptionKeepsItsVerdict) {
    const Dataset data =
        rules::columns({{1.0, 2.0, 2.9, 3.0, 4.1, 5.3}}, {{0.0, 0.0, 0.0, 0.5, 0.5, 0.5}}, 0.1);
    LearnOptions options;
    options.mode = LearnMode::cocotte_plus;
    options.trees = 5;
    const Trace trace = record(data, options);
    const std::size_t steal = first_step(trace, [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::pair && s.pair.outcome == PlusPairStep::Outcome::steal;
    });
    ASSERT_GT(steal, 0u);
    const std::string words = explain_step(trace, steal, Explanation::detail, nullptr);
    const float scale = theme().caption_scale;
    EXPECT_EQ(fit_explanation(words, scale, 10000.0f), words);
    const std::string fitted = fit_explanation(words, scale, 500.0f);
    EXPECT_LT(fitted.size(), words.size());
    const std::string verdict = " \u2014 stolen";
    ASSERT_GE(fitted.size(), verdict.size());
    EXPECT_EQ(fitted.substr(fitted.size() - verdict.size()), verdict) << fitted;
    EXPECT_NE(fitted.find("... \u2014 stolen"), std::string::npos) << fitted;
    EXPECT_EQ(fitted.substr(0, 20), words.substr(0, 20));
    const std::string plain = explain_step(trace, steal, Explanation::plain, nullptr);
    const std::string shortened = fit_explanation(plain, scale, 300.0f);
    EXPECT_EQ(shortened.substr(shortened.size() - 3), "...") << shortened;
}

TEST(ExplainVariants, BatchesSayTheRowsAndWhatTheRollbackDid) {
    std::vector<double> x;
    std::vector<double> y;
    for (int i = 0; i <= 10; ++i) {
        x.push_back(0.1 * i);
        y.push_back(0.0);
    }
    x.push_back(0.55);
    y.push_back(0.0);
    for (int i = 0; i < 10; ++i) {
        x.push_back(10.0 + 0.1 * i);
        y.push_back(5.0);
    }
    LearnOptions options;
    options.trees = 5;
    options.batches.every = 11;
    const Trace trace = record(rules::columns({x}, {y}, 0.1), options);
    const std::size_t second = first_step(trace, [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::batch && s.batch.batch == 2;
    });
    ASSERT_GT(second, 0u);
    // Before the first batch step no row is in (the timeline draws none): the start says so.
    EXPECT_EQ(explain_step(trace, 0, Explanation::plain, nullptr),
              "At the start no experiment is in yet: the 22 come in 2 batches of the next rows "
              "in file order");
    EXPECT_EQ(explain_step(trace, 0, Explanation::detail, nullptr),
              "the start: no row yet; 22 rows in 2 batches, in file order");
    EXPECT_EQ(step_event(trace, second), "batch added");
    EXPECT_EQ(explain_step(trace, second, Explanation::plain, nullptr),
              "Batch 2 of 2: rows 12 to 22 join what was learned so far");
    const std::size_t rolled = first_step(trace, [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::rollback &&
               s.rollback.kind == RollbackStep::Kind::rolled_back;
    });
    ASSERT_GT(rolled, 0u);
    EXPECT_EQ(step_event(trace, rolled), "rolled back");
    const RollbackStep& r = trace.steps[rolled - 1].rollback;
    EXPECT_EQ(explain_step(trace, rolled, Explanation::plain, nullptr),
              "The old merge that made set " + std::to_string(r.node) + " is rolled back: set " +
                  std::to_string(r.consumer) + " took its side " + std::to_string(r.child) +
                  " first");
    const std::size_t opened = first_step(trace, [](const TraceStep& s) {
        return s.kind == TraceStep::Kind::rollback && s.rollback.kind == RollbackStep::Kind::opened;
    });
    ASSERT_GT(opened, 0u);
    EXPECT_NE(explain_step(trace, opened, Explanation::detail, nullptr).find("< B(m)"),
              std::string::npos);
}

TEST(ExplainVariants, OutliersNameTheirPoints) {
    std::vector<double> x;
    std::vector<double> y;
    for (int i = 0; i <= 10; ++i) {
        x.push_back(0.1 * i);
        y.push_back(0.0);
    }
    x.push_back(0.5);
    y.push_back(3.0);  // far off the constant
    LearnOptions options;
    options.trees = 5;
    options.drop_outliers = true;
    const Trace trace = record(rules::columns({x}, {y}, 0.1), options);
    const std::size_t found =
        first_step(trace, [](const TraceStep& s) { return s.kind == TraceStep::Kind::outliers; });
    ASSERT_GT(found, 0u);
    EXPECT_EQ(step_event(trace, found), "dropped");
    EXPECT_EQ(explain_step(trace, found, Explanation::plain, nullptr),
              "1 point is an outlier (11): every larger set nearby refuses it, so it is left "
              "out of the skills and the classifier");
}

}  // namespace
}  // namespace cocotte::views
