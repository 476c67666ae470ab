// Trace version 2: COCOTTE+'s pairs, batches with their rollback steps and outliers are recorded,
// written and read back, and replayed so that the state after every learner step is the one a
// learner stopped there holds; version 1 files still read.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>

#include <cocotte/errors.hpp>
#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/trace.hpp>

#include "../support/datasets.hpp"
#include "rule_helpers.hpp"

namespace cocotte {
namespace {

LearnOptions plus_options() {
    LearnOptions options;
    options.mode = LearnMode::cocotte_plus;
    options.trees = 10;
    return options;
}

LearnOptions batch_options(std::size_t every, LearnMode mode = LearnMode::cocotte) {
    LearnOptions options;
    options.mode = mode;
    options.trees = 10;
    options.batches.every = every;
    return options;
}

// VARIANTS.md A.8: COCOTTE+ merges p3 p4, then p2 steals p3, then merges the rest.
Dataset six_points() {
    return rules::columns({{1.0, 2.0, 2.9, 3.0, 4.1, 5.3}}, {{0.0, 0.0, 0.0, 0.5, 0.5, 0.5}}, 0.1);
}

// Old points y = 0 on x in [0, 1] every 0.1, then the points of `extra` (test_batches.cpp's).
Dataset flat_then(const std::vector<std::pair<double, double>>& extra) {
    std::vector<double> x;
    std::vector<double> y;
    for (int i = 0; i <= 10; ++i) {
        x.push_back(0.1 * i);
        y.push_back(0.0);
    }
    for (const auto& [xe, ye] : extra) {
        x.push_back(xe);
        y.push_back(ye);
    }
    return rules::columns({x}, {y}, 0.1);
}

// 11 old rows, then 11 new ones (batch_options(11): two batches): 0.55 takes a child of the old
// set first, so the merges above it roll back; ten far points join none of the old sets.
Dataset rolled_back_data() {
    std::vector<std::pair<double, double>> extra{{0.55, 0.0}};
    for (int i = 0; i < 10; ++i) extra.emplace_back(10.0 + 0.1 * i, 5.0);
    return flat_then(extra);
}

// 6 old rows, two constant sets merged into one by a line; then 6 new ones (batch_options(6)):
// (1.1, 0.5) opens the old root and joins neither side, so the old merge is replayed
// (test_batches.cpp's ValidatedNodesAreTheOldSetsWithTheirFunctions, plus five far points).
Dataset replayed_data() {
    std::vector<double> x{0.0, 0.1, 0.2, 2.0, 2.05, 2.1, 1.1};
    std::vector<double> y{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5};
    for (int i = 0; i < 5; ++i) {
        x.push_back(10.0 + 0.1 * i);
        y.push_back(5.0);
    }
    return rules::columns({x}, {y}, 0.01);
}

// One input on [0, 6]: a level, a step at 3, a slope from 4.5, drawn from raw mt19937 words.
Dataset frontier(std::size_t n) {
    std::mt19937 words(3);
    const auto uniform = [&] { return static_cast<double>(words()) / 4294967296.0; };
    std::vector<double> x(n);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = 6.0 * uniform();
        y[i] = (x[i] < 3.0 ? 0.0 : 1.0) + (x[i] > 4.5 ? 0.4 * (x[i] - 4.5) : 0.0) +
               0.08 * (uniform() - 0.5);
    }
    return rules::columns({x}, {y}, 0.1);
}

Trace record(const Dataset& data, const LearnOptions& options,
             StealDetail steals = StealDetail::counted) {
    TraceRecorder recorder(data, steals);
    learn(data, options, &recorder);
    return recorder.take();
}

// The trace as a writer before version 4 recorded it: without COCOTTE+'s pass steps.
Trace without_passes(Trace trace) {
    std::erase_if(trace.steps,
                  [](const TraceStep& step) { return step.kind == TraceStep::Kind::pass; });
    return trace;
}

std::size_t count_steps(const Trace& trace, TraceStep::Kind kind) {
    return static_cast<std::size_t>(
        std::count_if(trace.steps.begin(), trace.steps.end(),
                      [kind](const TraceStep& step) { return step.kind == kind; }));
}

bool has_pair(const Trace& trace, PlusPairStep::Outcome outcome) {
    return std::any_of(trace.steps.begin(), trace.steps.end(), [outcome](const TraceStep& step) {
        return step.kind == TraceStep::Kind::pair && step.pair.outcome == outcome;
    });
}

bool has_rollback(const Trace& trace, RollbackStep::Kind kind) {
    return std::any_of(trace.steps.begin(), trace.steps.end(), [kind](const TraceStep& step) {
        return step.kind == TraceStep::Kind::rollback && step.rollback.kind == kind;
    });
}

void expect_state_matches(const TimelineState& state, const std::vector<Partition>& partitions,
                          const std::string& where) {
    ASSERT_EQ(state.groups.size(), partitions.size()) << where;
    for (std::size_t g = 0; g < partitions.size(); ++g) {
        const auto& sets = state.groups[g].sets;
        ASSERT_EQ(sets.size(), partitions[g].size()) << where;
        std::vector<int> totals(state.groups[g].total_complexity.size(), 0);
        std::set<SetId> grouped;
        for (const auto& [id, set] : partitions[g]) {
            const auto it = sets.find(id);
            ASSERT_NE(it, sets.end()) << where << " set " << id;
            EXPECT_EQ(it->second.points, set.points) << where << " set " << id;
            ASSERT_EQ(it->second.models->size(), set.models.size()) << where;
            for (std::size_t t = 0; t < totals.size(); ++t) {
                const DimensionModel& replayed = (*it->second.models)[t];
                EXPECT_EQ(replayed.complexity, set.models[t].complexity) << where << " set " << id;
                EXPECT_EQ(replayed.form.family, set.models[t].form.family) << where;
                EXPECT_EQ(replayed.form.coefficients, set.models[t].form.coefficients) << where;
                totals[t] += set.models[t].complexity;
            }
            if (set.points.size() > 1) grouped.insert(id);
        }
        EXPECT_EQ(state.groups[g].total_complexity, totals) << where;
        EXPECT_EQ(state.groups[g].grouped, grouped) << where;
    }
}

// For each learner step count k of `ks` (all of them when empty), the timeline right after its
// k-th learner step equals a learner stopped after k steps.
void expect_replay_equals_stopped_learner(const Dataset& data, const LearnOptions& options,
                                          std::vector<std::size_t> ks = {}) {
    Timeline timeline(data, record(data, options), 5);
    const std::size_t learner_steps = timeline.learner_steps(timeline.steps());
    ASSERT_GT(learner_steps, 0u);
    if (ks.empty()) {
        for (std::size_t k = 0; k <= learner_steps; ++k) ks.push_back(k);
    }
    for (std::size_t k : ks) {
        k = std::min(k, learner_steps);
        // The position just after the k-th learner step (0: before any step).
        std::size_t position = 0;
        while (timeline.learner_steps(position) < k) ++position;
        const TimelineState& state = timeline.seek(position);
        ASSERT_EQ(state.step, position);
        expect_state_matches(
            state, partitions_after(data, options, k),
            "learner step " + std::to_string(k) + " (trace step " + std::to_string(position) + ")");
    }
}

TEST(TraceV2, PlusEveryStepEqualsALearnerStoppedThere) {
    const Dataset data = six_points();
    const Trace trace = record(data, plus_options());
    ASSERT_TRUE(has_pair(trace, PlusPairStep::Outcome::steal));
    ASSERT_TRUE(has_pair(trace, PlusPairStep::Outcome::refused));
    expect_replay_equals_stopped_learner(data, plus_options());
    expect_replay_equals_stopped_learner(frontier(40), plus_options());
}

TEST(TraceV2, PlusStealRecordsTheStolenSubmodelAndTheTrees) {
    const Dataset data = six_points();
    Timeline timeline(data, record(data, plus_options()));
    std::size_t steal_at = 0;
    for (std::size_t k = 0; k < timeline.steps(); ++k) {
        if (timeline.trace().steps[k].kind == TraceStep::Kind::pair &&
            timeline.trace().steps[k].pair.outcome == PlusPairStep::Outcome::steal) {
            steal_at = k;
            break;
        }
    }
    const PlusPairStep& steal = timeline.trace().steps[steal_at].pair;
    // A.8: p2 (point 1) takes p3 (point 2) from A = {p3, p4}; {p4} is left, one orphan.
    EXPECT_EQ(steal.stolen, 2u);
    EXPECT_EQ(steal.stolen_points, std::vector<PointIndex>{2});
    EXPECT_EQ(steal.thief, 1u);
    EXPECT_EQ(steal.remainder, PlusChange::Remainder::orphan);
    EXPECT_EQ(steal.cost_before, 6);  // {p1} 1 + {p2} 1 + A 2 + {p5} 1 + {p6} 1
    EXPECT_EQ(steal.cost_after, 5);
    ASSERT_EQ(steal.nodes.size(), 1u);
    EXPECT_EQ(steal.nodes[0].children, (std::vector<SetId>{1, 2}));
    const TimelineState& after = timeline.seek(steal_at + 1);
    const TimelineSet& thief = after.groups[0].sets.at(steal.added[0]);
    EXPECT_EQ(thief.points, (std::vector<PointIndex>{1, 2}));
    EXPECT_EQ(thief.children, (std::vector<SetId>{1, 2}));
    EXPECT_EQ(after.groups[0].sets.at(3).points, std::vector<PointIndex>{3});
    // The victim, a node of the registry, still shows what it was made of.
    const TimelineSet* victim = timeline.node(0, steal.victim);
    ASSERT_NE(victim, nullptr);
    EXPECT_EQ(victim->children, (std::vector<SetId>{2, 3}));
    // The end: C = {p1, p2, p3} and E = {p4, p5, p6}, constants.
    const TimelineState& end = timeline.seek(timeline.steps());
    std::vector<std::vector<PointIndex>> sets;
    for (const auto& [id, set] : end.groups[0].sets) sets.push_back(set.points);
    EXPECT_EQ(sets, (std::vector<std::vector<PointIndex>>{{0, 1, 2}, {3, 4, 5}}));
    EXPECT_EQ(end.groups[0].total_complexity, std::vector<int>{2});
}

TEST(TraceV2, BatchesEveryStepEqualsALearnerStoppedThere) {
    // A new point at 0.55 takes a child of the old set first: the nodes above roll back.
    const Dataset rolled = rolled_back_data();
    const Trace trace = record(rolled, batch_options(11));
    EXPECT_EQ(count_steps(trace, TraceStep::Kind::batch), 2u);
    EXPECT_TRUE(has_rollback(trace, RollbackStep::Kind::opened));
    EXPECT_TRUE(has_rollback(trace, RollbackStep::Kind::rolled_back));
    expect_replay_equals_stopped_learner(rolled, batch_options(11));
    const Dataset replayed = replayed_data();
    EXPECT_TRUE(has_rollback(record(replayed, batch_options(6)), RollbackStep::Kind::validated));
    expect_replay_equals_stopped_learner(replayed, batch_options(6));
    expect_replay_equals_stopped_learner(frontier(45), batch_options(15));
    expect_replay_equals_stopped_learner(frontier(30), batch_options(10, LearnMode::cocotte_plus));
}

TEST(TraceV2, DroppedOutliersAreReplayed) {
    const test_support::PiecewiseWithOutliers piecewise = test_support::piecewise_with_outliers();
    LearnOptions options;
    options.trees = 10;
    options.drop_outliers = true;
    const Trace trace = record(piecewise.data, options);
    ASSERT_EQ(count_steps(trace, TraceStep::Kind::outliers), 1u);
    Timeline timeline(piecewise.data, trace);
    const TimelineState& end = timeline.seek(timeline.steps());
    EXPECT_EQ(end.groups[0].outliers, piecewise.outliers);
    EXPECT_TRUE(end.groups[0].outliers_dropped);
    for (PointIndex p : piecewise.outliers) EXPECT_EQ(set_holding(end.groups[0], p), nullptr);
    const std::size_t all = timeline.learner_steps(timeline.steps());
    // Before the classifier (the outliers are found just before it), and at the end.
    expect_replay_equals_stopped_learner(piecewise.data, options, {all - 1, all});
}

TEST(TraceV2, FilesRoundTripAndAreTheSameRunToRun) {
    struct Case {
        std::string name;
        Dataset data;
        LearnOptions options;
    };
    LearnOptions outliers;
    outliers.trees = 10;
    outliers.find_outliers = true;
    const std::vector<Case> cases{
        {"plus", frontier(40), plus_options()},
        {"batches", rolled_back_data(), batch_options(11)},
        {"plus batches", frontier(30), batch_options(10, LearnMode::cocotte_plus)},
        {"outliers", flat_then({{0.5, 3.0}}), outliers}};
    for (const Case& c : cases) {
        const std::string text = trace_to_json(record(c.data, c.options));
        EXPECT_EQ(trace_to_json(record(c.data, c.options)), text) << c.name;
        // COCOTTE+'s passes are version 4's; a trace without them is written as version 3.
        const bool plus = c.options.mode == LearnMode::cocotte_plus;
        EXPECT_NE(text.find(plus ? "\"version\": 4" : "\"version\": 3"), std::string::npos)
            << c.name;
        const Trace loaded = trace_from_json(text, c.name + ".json");
        EXPECT_EQ(trace_to_json(loaded), text) << c.name;
        Timeline replayed(c.data, loaded);
        EXPECT_TRUE(replayed.seek(replayed.steps()).groups[0].classified) << c.name;
    }
}

// Every mode on the arm data: the trace file twice, byte for byte (Release only: a relearn).
TEST(TraceV2, ArmTraceBytesAreTheSameRunToRunInEveryMode) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = test_support::arm_dataset(100);
    LearnOptions dropping;
    dropping.trees = 10;
    dropping.drop_outliers = true;
    LearnOptions batches;
    batches.trees = 10;
    batches.batches.count = 3;
    LearnOptions plus_batches = plus_options();
    plus_batches.batches.count = 2;
    for (const LearnOptions& options : {plus_options(), batches, plus_batches, dropping}) {
        const std::string first = trace_to_json(record(data, options));
        EXPECT_EQ(trace_to_json(record(data, options)), first);
        Timeline timeline(data, trace_from_json(first, "arm.json"));
        EXPECT_TRUE(timeline.seek(timeline.steps()).groups[0].classified);
    }
}

// A file the version 1 writer wrote (tests/core/data/trace-v1/README.md): it reads, replays to
// the model COCOTTE learns today, and its steps are written the same way in version 2.
TEST(TraceV2, VersionOneFilesStillRead) {
    const std::filesystem::path folder =
        std::filesystem::path(COCOTTE_CORE_TEST_DATA_DIR) / "trace-v1";
    const Trace old = load_trace(folder / "step.trace.json");
    const Dataset data = test_support::step_dataset();
    Timeline timeline(data, old);
    ASSERT_GT(timeline.steps(), 10u);
    LearnOptions options;
    options.trees = 10;
    expect_state_matches(timeline.seek(timeline.steps()),
                         partitions_after(data, options, timeline.steps()), "end");
    Trace today = record(data, options);
    today.learned_with = old.learned_with;
    std::string text = trace_to_json(today);
    const auto version = text.find("\"version\": 3");
    ASSERT_NE(version, std::string::npos);
    text.replace(version, 12, "\"version\": 1");
    std::ifstream file(folder / "step.trace.json");
    std::stringstream saved;
    saved << file.rdbuf();
    EXPECT_EQ(text, saved.str());
}

std::string error_of(const std::string& text) {
    try {
        trace_from_json(text, "bad.json");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(TraceV2, MalformedVersionTwoStepsNameTheFileAndField) {
    const std::string text = trace_to_json(record(six_points(), plus_options()));
    const auto edit = [&](const std::string& from, const std::string& to) {
        std::string changed = text;
        const auto at = changed.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) changed.replace(at, from.size(), to);
        return error_of(changed);
    };
    std::string error = edit("\"outcome\": \"steal\"", "\"outcome\": \"swap\"");
    EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
    EXPECT_NE(error.find(".outcome"), std::string::npos) << error;
    EXPECT_NE(error.find("swap"), std::string::npos) << error;
    error = edit("\"remainder\": \"orphan\"", "\"remainder\": 3");
    EXPECT_NE(error.find(".remainder"), std::string::npos) << error;
    error = edit("\"stolen_points\": [", "\"stolen_points\": [99, ");
    EXPECT_NE(error.find("stolen_points"), std::string::npos) << error;
    // A version 1 file has no COCOTTE+ steps.
    const std::string pairs_only =
        trace_to_json(without_passes(record(six_points(), plus_options())));
    std::string old = pairs_only;
    old.replace(old.find("\"version\": 3"), 12, "\"version\": 1");
    error = error_of(old);
    EXPECT_NE(error.find("need trace version 2"), std::string::npos) << error;
    error = edit("\"version\": 4", "\"version\": 5");
    EXPECT_NE(error.find("version"), std::string::npos) << error;

    const std::string batches = trace_to_json(record(rolled_back_data(), batch_options(11)));
    std::string changed = batches;
    const auto at = changed.find("\"step\": \"opened\"");
    ASSERT_NE(at, std::string::npos);
    changed.replace(at, 16, "\"step\": \"closed\"");
    error = error_of(changed);
    EXPECT_NE(error.find(".step"), std::string::npos) << error;
    EXPECT_NE(error.find("rolled-back"), std::string::npos) << error;
}

TEST(TraceV2, AnInconsistentStealIsRefusedByTheTimeline) {
    const Dataset data = six_points();
    Trace trace = record(data, plus_options());
    for (TraceStep& step : trace.steps) {
        if (step.kind == TraceStep::Kind::pair &&
            step.pair.outcome == PlusPairStep::Outcome::steal) {
            step.pair.added[1] = step.pair.added[0];  // the remainder lost
            break;
        }
    }
    EXPECT_THROW(Timeline(data, trace), std::invalid_argument);
}

// Version 3: every steal tried is a step of its own when asked, and refused pairs and steals
// tried are written as compact rows.

std::size_t count_rows(const std::string& text, const std::string& kind) {
    std::size_t count = 0;
    const std::string key = "[\"" + kind + "\",";
    for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) ++count;
    return count;
}

TEST(TraceV3, EveryStealTriedIsAStepBeforeItsPair) {
    const Dataset data = six_points();
    const Trace counted = record(data, plus_options());
    const Trace trace = record(data, plus_options(), StealDetail::recorded);
    EXPECT_EQ(count_steps(counted, TraceStep::Kind::steal), 0u);
    // The same learner steps, with the tries between them.
    std::vector<std::string> pairs;
    std::size_t tries = 0;
    std::size_t tries_counted = 0;
    bool cheaper_seen = false;
    for (const TraceStep& step : trace.steps) {
        if (step.kind == TraceStep::Kind::steal) {
            ++tries;
            const StealTry& s = step.steal;
            // A.8: p2 (point 1) tries p3 (leaf 2) of A = {p3, p4} (node 6) for pair p2 p3: a
            // constant, the rest {p4} a constant, 2 < the merge's quadratic 3.
            if (s.verdict == StealTry::Verdict::cheaper) {
                EXPECT_FALSE(cheaper_seen);
                cheaper_seen = true;
                EXPECT_EQ(s.victim, 6u);
                EXPECT_EQ(s.stolen, 2u);
                EXPECT_EQ(s.thief, 1u);
                EXPECT_EQ(s.best, 3);
                EXPECT_EQ(s.thief_cost, 1);
                EXPECT_EQ(s.remainder_cost, 1);
                EXPECT_EQ(s.remainder, PlusChange::Remainder::orphan);
            }
            continue;
        }
        if (step.kind != TraceStep::Kind::pair) continue;
        EXPECT_EQ(tries, step.pair.steals_tried) << "pair " << step.pair.p << "-" << step.pair.q;
        tries_counted += step.pair.steals_tried;
        tries = 0;
        pairs.push_back(std::to_string(step.pair.p) + "-" + std::to_string(step.pair.q));
    }
    EXPECT_TRUE(cheaper_seen);
    EXPECT_GT(tries_counted, 0u);
    EXPECT_EQ(count_steps(trace, TraceStep::Kind::steal), tries_counted);
    std::vector<std::string> counted_pairs;
    for (const TraceStep& step : counted.steps) {
        if (step.kind == TraceStep::Kind::pair) {
            counted_pairs.push_back(std::to_string(step.pair.p) + "-" +
                                    std::to_string(step.pair.q));
        }
    }
    EXPECT_EQ(pairs, counted_pairs);
}

// Every position of the timeline, the steals tried included, equals a learner stopped after the
// learner steps before it; with repeated passes too.
TEST(TraceV3, EveryPositionWithStealsTriedEqualsALearnerStoppedThere) {
    LearnOptions until_stable = plus_options();
    until_stable.plus_passes = PlusPasses::until_stable;
    // Seven points a second pass changes (test_plus.cpp's second_pass_merges).
    const Dataset second_pass = rules::columns({{3.0, 4.2, 0.1, 1.8, 1.9, 0.2, 2.0}},
                                               {{0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0}}, 0.1);
    struct Case {
        Dataset data;
        LearnOptions options;
    };
    for (const Case& c : {Case{six_points(), plus_options()}, Case{second_pass, until_stable}}) {
        const Trace trace = record(c.data, c.options, StealDetail::recorded);
        ASSERT_GT(count_steps(trace, TraceStep::Kind::steal), 0u);
        Timeline timeline(c.data, trace_from_json(trace_to_json(trace), "steals.json"), 4);
        for (std::size_t position = 0; position <= timeline.steps(); ++position) {
            const std::size_t k = timeline.learner_steps(position);
            expect_state_matches(timeline.seek(position), partitions_after(c.data, c.options, k),
                                 "position " + std::to_string(position));
        }
        // Backwards too: a keyframe then forward.
        for (std::size_t position = timeline.steps() + 1; position-- > 0;) {
            EXPECT_EQ(timeline.seek(position).step, position);
        }
    }
}

TEST(TraceV3, RefusedPairsAndStealsTriedAreWrittenAsRows) {
    const Dataset data = frontier(40);
    const Trace trace = record(data, plus_options(), StealDetail::recorded);
    std::size_t refused = 0;
    for (const TraceStep& step : trace.steps) {
        refused += step.kind == TraceStep::Kind::pair &&
                   step.pair.outcome == PlusPairStep::Outcome::refused;
    }
    const std::string text = trace_to_json(trace);
    EXPECT_EQ(text, trace_to_json(record(data, plus_options(), StealDetail::recorded)));
    EXPECT_EQ(count_rows(text, "refused"), refused);
    EXPECT_EQ(count_rows(text, "steal"), count_steps(trace, TraceStep::Kind::steal));
    EXPECT_EQ(text.find("\"outcome\": \"refused\""), std::string::npos);
    const Trace loaded = trace_from_json(text, "rows.json");
    ASSERT_EQ(loaded.steps.size(), trace.steps.size());
    EXPECT_EQ(trace_to_json(loaded), text);
    // Counted only, the file is smaller still and has no steal row.
    const std::string counted = trace_to_json(record(data, plus_options()));
    EXPECT_EQ(count_rows(counted, "steal"), 0u);
    EXPECT_LT(counted.size(), text.size());
}

// Files the version 2 writer wrote (tests/core/data/trace-v2/README.md) read, replay to what
// COCOTTE+ learns today, and hold the steps today's learner records.
TEST(TraceV3, VersionTwoFilesStillRead) {
    const std::filesystem::path folder =
        std::filesystem::path(COCOTTE_CORE_TEST_DATA_DIR) / "trace-v2";
    struct Case {
        const char* file;
        LearnOptions options;
    };
    LearnOptions batches = plus_options();
    batches.batches.count = 2;
    for (const Case& c :
         {Case{"six.trace.json", plus_options()}, Case{"six-batches.trace.json", batches}}) {
        const Trace old = load_trace(folder / c.file);
        const Dataset data = read_dataset(folder / "six.csv", folder / "six.structure.txt");
        Timeline timeline(data, old);
        expect_state_matches(timeline.seek(timeline.steps()),
                             partitions_after(data, c.options, timeline.steps()), c.file);
        // Today's trace is version 2's steps and the passes' (version 4).
        Trace today = without_passes(record(data, c.options));
        today.learned_with = old.learned_with;
        EXPECT_EQ(trace_to_json(old), trace_to_json(today)) << c.file;
    }
}

TEST(TraceV3, MalformedRowsNameTheFileAndField) {
    const std::string text =
        trace_to_json(without_passes(record(six_points(), plus_options(), StealDetail::recorded)));
    const auto edit = [&](const std::string& from, const std::string& to) {
        std::string changed = text;
        const auto at = changed.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) changed.replace(at, from.size(), to);
        return error_of(changed);
    };
    std::string error = edit("\"cheaper\"", "\"cheapest\"");
    EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
    EXPECT_NE(error.find(".rows["), std::string::npos) << error;
    EXPECT_NE(error.find("cheapest"), std::string::npos) << error;
    error = edit("[\"steal\",", "[\"swap\",");
    EXPECT_NE(error.find("expected refused or steal"), std::string::npos) << error;
    error = edit("[\"refused\",", "[\"refused\",1,");
    EXPECT_NE(error.find("rows["), std::string::npos) << error;
    EXPECT_NE(error.find("steals_tried"), std::string::npos) << error;
    error = edit("\"version\": 3", "\"version\": 2");
    EXPECT_NE(error.find("'rows' steps need trace version 3"), std::string::npos) << error;
    error = edit("\"rows\": [", "\"rows\": [[], ");
    EXPECT_NE(error.find("expected a row"), std::string::npos) << error;
}

TEST(TraceV3, AStealTriedOfNoSubmodelIsRefusedByTheTimeline) {
    const Dataset data = six_points();
    Trace trace = record(data, plus_options(), StealDetail::recorded);
    for (TraceStep& step : trace.steps) {
        if (step.kind == TraceStep::Kind::steal) {
            step.steal.stolen = step.steal.thief;  // the thief is no part of the victim
            break;
        }
    }
    EXPECT_THROW(Timeline(data, trace), std::invalid_argument);
}

// Version 4: COCOTTE+'s passes over the pairs start and end as steps of their own.

LearnOptions until_stable_options() {
    LearnOptions options = plus_options();
    options.plus_passes = PlusPasses::until_stable;
    return options;
}

// Seven points a second pass changes (test_plus.cpp's second_pass_merges): pass 2 merges
// {3.0; 0.5} and {1.9; 1}, pass 3 changes nothing.
Dataset second_pass() {
    return rules::columns({{3.0, 4.2, 0.1, 1.8, 1.9, 0.2, 2.0}},
                          {{0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0}}, 0.1);
}

std::vector<std::size_t> pass_positions(const Trace& trace) {
    std::vector<std::size_t> positions;
    for (std::size_t k = 0; k < trace.steps.size(); ++k) {
        if (trace.steps[k].kind == TraceStep::Kind::pass) positions.push_back(k);
    }
    return positions;
}

TEST(TraceV4, RepeatedPassesStartAndEndInOrderWithWhatThePreviousPassChanged) {
    const Trace trace = record(second_pass(), until_stable_options());
    const std::vector<std::size_t> at = pass_positions(trace);
    ASSERT_EQ(at.size(), 4u);
    const auto pass = [&](std::size_t i) { return trace.steps[at[i]].pass; };
    EXPECT_EQ(at[0], 0u);  // before the first pair
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(pass(i).kind, PlusPass::Kind::started) << i;
        EXPECT_EQ(pass(i).pass, i + 1) << i;
    }
    EXPECT_EQ(pass(0).merges + pass(0).steals, 0u);
    // Pass 1 made the level's set and the two small ones: merges and, here, no steal.
    std::size_t merges = 0, steals = 0;
    for (std::size_t k = at[0]; k < at[1]; ++k) {
        const TraceStep& step = trace.steps[k];
        merges +=
            step.kind == TraceStep::Kind::pair && step.pair.outcome == PlusPairStep::Outcome::merge;
        steals +=
            step.kind == TraceStep::Kind::pair && step.pair.outcome == PlusPairStep::Outcome::steal;
    }
    EXPECT_GT(merges, 0u);
    EXPECT_EQ(pass(1).merges, merges);
    EXPECT_EQ(pass(1).steals, steals);
    // Pass 2 is the one merge of points 0 and 4; pass 3 changes nothing and ends the passes.
    EXPECT_EQ(pass(2).merges, 1u);
    EXPECT_EQ(pass(2).steals, 0u);
    const auto merge_04 =
        std::find_if(trace.steps.begin(), trace.steps.end(), [](const TraceStep& s) {
            return s.kind == TraceStep::Kind::pair &&
                   s.pair.outcome == PlusPairStep::Outcome::merge && s.pair.p == 0 && s.pair.q == 4;
        });
    ASSERT_NE(merge_04, trace.steps.end());
    const auto merged_at = static_cast<std::size_t>(merge_04 - trace.steps.begin());
    EXPECT_GT(merged_at, at[1]);
    EXPECT_LT(merged_at, at[2]);
    EXPECT_EQ(pass(3).kind, PlusPass::Kind::ended);
    EXPECT_EQ(pass(3).pass, 3u);
    EXPECT_EQ(pass(3).end, PlusPass::End::stable);
    EXPECT_EQ(pass(3).merges + pass(3).steals, 0u);
    // After the passes only the classifier.
    ASSERT_EQ(at[3] + 2, trace.steps.size());
    EXPECT_EQ(trace.steps.back().kind, TraceStep::Kind::classifier);
    // Written as version 4, read back the same, byte for byte run to run.
    const std::string text = trace_to_json(trace);
    EXPECT_NE(text.find("\"version\": 4"), std::string::npos);
    EXPECT_NE(text.find("\"reason\": \"stable\""), std::string::npos);
    EXPECT_EQ(text, trace_to_json(record(second_pass(), until_stable_options())));
    EXPECT_EQ(trace_to_json(trace_from_json(text, "passes.json")), text);
}

TEST(TraceV4, TheTimelineSeeksToEveryPassAndAPassChangesNoSet) {
    const Dataset data = second_pass();
    const Trace trace = record(data, until_stable_options(), StealDetail::recorded);
    const std::vector<std::size_t> at = pass_positions(trace);
    ASSERT_EQ(at.size(), 4u);
    Timeline timeline(data, trace_from_json(trace_to_json(trace), "passes.json"), 3);
    // Backwards first: each seek from a keyframe.
    for (std::size_t i = at.size(); i-- > 0;) {
        const std::size_t position = at[i] + 1;  // just after the pass step
        const TimelineState& state = timeline.seek(position);
        ASSERT_EQ(state.step, position);
        const TimelineGroupState& group = state.groups[0];
        const PlusPass& pass = trace.steps[at[i]].pass;
        EXPECT_EQ(timeline.last_step()->kind, TraceStep::Kind::pass);
        EXPECT_EQ(group.pass, pass.kind == PlusPass::Kind::started ? pass.pass : 3u) << i;
        EXPECT_EQ(group.passes_ended, pass.kind == PlusPass::Kind::ended) << i;
        EXPECT_EQ(group.pass_merges + group.pass_steals, 0u) << i;
        // Not a learner step: the sets are the step before's.
        EXPECT_EQ(timeline.learner_steps(position), timeline.learner_steps(position - 1));
        const auto sets = group.sets;
        const TimelineState& before = timeline.seek(position - 1);
        ASSERT_EQ(before.groups[0].sets.size(), sets.size()) << i;
        for (const auto& [id, set] : sets) {
            ASSERT_TRUE(before.groups[0].sets.count(id)) << i;
            EXPECT_EQ(before.groups[0].sets.at(id).points, set.points);
        }
    }
    // Just before pass 3 starts, pass 2's one merge is counted.
    const TimelineGroupState& end_of_two = timeline.seek(at[2]).groups[0];
    EXPECT_EQ(end_of_two.pass, 2u);
    EXPECT_EQ(end_of_two.pass_merges, 1u);
    // And a learner stopped after any number of steps is the replay there.
    for (std::size_t position = 0; position <= timeline.steps(); ++position) {
        expect_state_matches(
            timeline.seek(position),
            partitions_after(data, until_stable_options(), timeline.learner_steps(position)),
            "position " + std::to_string(position));
    }
}

TEST(TraceV4, OnePassEndsAsAskedAndEachBatchHasItsPasses) {
    const Trace once = record(six_points(), plus_options());
    const std::vector<std::size_t> at = pass_positions(once);
    ASSERT_EQ(at.size(), 2u);
    const PlusPass& end = once.steps[at[1]].pass;
    EXPECT_EQ(end.kind, PlusPass::Kind::ended);
    EXPECT_EQ(end.end, PlusPass::End::once);
    EXPECT_EQ(end.pass, 1u);
    // VARIANTS.md A.8: p3 p4 merged, p2 steals p3, then the rest merge.
    EXPECT_EQ(end.steals, 1u);
    EXPECT_EQ(end.merges, static_cast<std::size_t>(std::count_if(
                              once.steps.begin(), once.steps.end(), [](const TraceStep& s) {
                                  return s.kind == TraceStep::Kind::pair &&
                                         s.pair.outcome == PlusPairStep::Outcome::merge;
                              })));
    // In batches, every batch begins its own passes after its rows join.
    LearnOptions batched = until_stable_options();
    batched.batches.every = 3;  // rows [0, 3), then [3, 7)
    const Trace batches = record(second_pass(), batched);
    std::vector<std::string> events;
    for (const TraceStep& step : batches.steps) {
        if (step.kind == TraceStep::Kind::batch) {
            events.push_back("batch " + std::to_string(step.batch.batch));
        } else if (step.kind == TraceStep::Kind::pass) {
            events.push_back(std::string(pass_step_name(step.pass.kind)) + " " +
                             std::to_string(step.pass.pass));
        }
    }
    ASSERT_GE(events.size(), 6u);
    EXPECT_EQ(events[0], "batch 1");
    EXPECT_EQ(events[1], "started 1");
    const auto second = std::find(events.begin(), events.end(), "batch 2");
    ASSERT_NE(second, events.end());
    EXPECT_EQ(*(second - 1), "ended " + (second - 2)->substr(std::string("started ").size()));
    EXPECT_EQ(*(second + 1), "started 1");
    EXPECT_EQ(events.back().substr(0, 5), "ended");
    Timeline timeline(second_pass(), trace_from_json(trace_to_json(batches), "batches.json"));
    EXPECT_TRUE(timeline.seek(timeline.steps()).groups[0].passes_ended);
    // COCOTTE has no passes: its trace stays version 3, byte for byte.
    LearnOptions cocotte;
    cocotte.trees = 10;
    const Trace plain = record(six_points(), cocotte);
    EXPECT_EQ(count_steps(plain, TraceStep::Kind::pass), 0u);
    EXPECT_NE(trace_to_json(plain).find("\"version\": 3"), std::string::npos);
}

TEST(TraceV4, MalformedPassStepsNameTheFileAndField) {
    const std::string text = trace_to_json(record(second_pass(), until_stable_options()));
    const auto edit = [&](const std::string& from, const std::string& to) {
        std::string changed = text;
        const auto at = changed.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) changed.replace(at, from.size(), to);
        return error_of(changed);
    };
    std::string error = edit("\"step\": \"started\"", "\"step\": \"paused\"");
    EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
    EXPECT_NE(error.find("steps[0].step"), std::string::npos) << error;
    EXPECT_NE(error.find("paused"), std::string::npos) << error;
    error = edit("\"reason\": \"stable\"", "\"reason\": \"tired\"");
    EXPECT_NE(error.find(".reason"), std::string::npos) << error;
    EXPECT_NE(error.find("once, stable"), std::string::npos) << error;
    error = edit("\"pass\": 1,", "\"pass\": 0,");
    EXPECT_NE(error.find("steps[0].pass"), std::string::npos) << error;
    error = edit("\"merges\": 0,\n   \"pass\": 1,", "\"merges\": 2,\n   \"pass\": 1,");
    EXPECT_NE(error.find("the first pass has no previous pass"), std::string::npos) << error;
    error = edit("\"reason\": \"stable\",\n   \"steals\": 0",
                 "\"reason\": \"stable\",\n   \"steals\": 1");
    EXPECT_NE(error.find("'stable' ends with a pass that changed nothing"), std::string::npos)
        << error;
    error = edit("\"reason\": \"stable\"", "\"reason\": \"once\"");
    EXPECT_NE(error.find("'once' ends after pass 1, this is pass 3"), std::string::npos) << error;
    error = edit("\"version\": 4", "\"version\": 3");
    EXPECT_NE(error.find("'steps[0].kind': 'pass' steps need trace version 4, the file says 3"),
              std::string::npos)
        << error;
}

TEST(TraceV4, PassesOutOfOrderOrMiscountedAreRefusedByTheTimeline) {
    const Dataset data = second_pass();
    const Trace trace = record(data, until_stable_options());
    const std::vector<std::size_t> at = pass_positions(trace);
    ASSERT_EQ(at.size(), 4u);
    const auto refused = [&](const std::function<void(Trace&)>& change) {
        Trace changed = trace;
        change(changed);
        try {
            Timeline timeline(data, changed);
        } catch (const std::invalid_argument& error) {
            return std::string(error.what());
        }
        return std::string();
    };
    // Pass 3 announced as pass 4, pass 2's merge not counted, the passes ended twice.
    EXPECT_NE(refused([&](Trace& t) { t.steps[at[2]].pass.pass = 4; }).find("out of order"),
              std::string::npos);
    EXPECT_NE(refused([&](Trace& t) {
                  t.steps[at[2]].pass.merges = 0;
              }).find("counts 0 merges and 0 steals, the pass's pairs 1 and 0"),
              std::string::npos);
    EXPECT_NE(refused([&](Trace& t) {
                  t.steps.insert(t.steps.end() - 1, t.steps[at[3]]);
              }).find("out of order"),
              std::string::npos);
    EXPECT_EQ(refused([](Trace&) {}), "");
}

}  // namespace
}  // namespace cocotte
