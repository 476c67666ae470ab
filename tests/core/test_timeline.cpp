// The trace and the timeline: replay equals a stopped learner, seeking is consistent, files
// round-trip.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <set>

#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/trace.hpp>

#include "../support/datasets.hpp"

namespace cocotte {
namespace {

Dataset small_data() {
    if (test_support::arm_data_present()) return test_support::arm_dataset(50);
    return test_support::step_dataset();
}

Trace record(const Dataset& data) {
    TraceRecorder recorder(data);
    learn(data, LearnOptions{}, &recorder);
    return recorder.take();
}

void expect_same_models(const std::vector<DimensionModel>& a, const std::vector<DimensionModel>& b,
                        const std::string& where) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (std::size_t t = 0; t < a.size(); ++t) {
        EXPECT_EQ(a[t].complexity, b[t].complexity) << where;
        EXPECT_EQ(a[t].form.family, b[t].form.family) << where;
        EXPECT_EQ(a[t].form.coefficients, b[t].form.coefficients) << where;
    }
}

void expect_state_matches(const TimelineState& state, const std::vector<Partition>& partitions) {
    ASSERT_EQ(state.groups.size(), partitions.size());
    for (std::size_t g = 0; g < partitions.size(); ++g) {
        const auto& sets = state.groups[g].sets;
        ASSERT_EQ(sets.size(), partitions[g].size()) << "step " << state.step;
        std::vector<int> totals(state.groups[g].total_complexity.size(), 0);
        for (const auto& [id, set] : partitions[g]) {
            const auto it = sets.find(id);
            ASSERT_NE(it, sets.end()) << "step " << state.step << " set " << id;
            EXPECT_EQ(it->second.points, set.points) << "step " << state.step << " set " << id;
            expect_same_models(*it->second.models, set.models,
                               "step " + std::to_string(state.step) + " set " + std::to_string(id));
            for (std::size_t t = 0; t < totals.size(); ++t) totals[t] += set.models[t].complexity;
        }
        EXPECT_EQ(state.groups[g].total_complexity, totals) << "step " << state.step;
        std::set<SetId> grouped;
        for (const auto& [id, set] : partitions[g])
            if (set.points.size() > 1) grouped.insert(id);
        EXPECT_EQ(state.groups[g].grouped, grouped) << "step " << state.step;
    }
}

TEST(Timeline, EveryStepEqualsALearnerStoppedThere) {
    const Dataset data = small_data();
    Timeline timeline(data, record(data), 7);
    ASSERT_GT(timeline.steps(), 10u);
    for (std::size_t k = 0; k <= timeline.steps(); ++k) {
        const TimelineState& state = timeline.seek(k);
        ASSERT_EQ(state.step, k);
        expect_state_matches(state, partitions_after(data, LearnOptions{}, k));
    }
    EXPECT_TRUE(timeline.state().groups[0].classified);
    EXPECT_EQ(timeline.last_step()->kind, TraceStep::Kind::classifier);
}

TEST(Timeline, SeekingBackAndForthGivesIdenticalStates) {
    const Dataset data = small_data();
    const Trace trace = record(data);
    Timeline scrubbed(data, trace, 5);
    std::mt19937 random(7);
    for (int i = 0; i < 200; ++i) {
        const std::size_t k = random() % (scrubbed.steps() + 1);
        const TimelineState& state = scrubbed.seek(k);
        Timeline fresh(data, trace, 1000000);  // a single keyframe: replay from step 0
        const TimelineState& expected = fresh.seek(k);
        ASSERT_EQ(state.step, expected.step);
        for (std::size_t g = 0; g < state.groups.size(); ++g) {
            ASSERT_EQ(state.groups[g].sets.size(), expected.groups[g].sets.size()) << k;
            for (const auto& [id, set] : expected.groups[g].sets) {
                const auto& other = state.groups[g].sets.at(id);
                EXPECT_EQ(other.points, set.points) << k;
                expect_same_models(*other.models, *set.models, "k=" + std::to_string(k));
            }
            EXPECT_EQ(state.groups[g].total_complexity, expected.groups[g].total_complexity);
        }
    }
    EXPECT_EQ(scrubbed.seek(scrubbed.steps() + 50).step, scrubbed.steps());
    EXPECT_EQ(scrubbed.seek(0).step, 0u);
    EXPECT_EQ(scrubbed.last_step(), nullptr);
}

TEST(Timeline, TraceFileRoundTrips) {
    const Dataset data = small_data();
    const Trace trace = record(data);
    const std::string text = trace_to_json(trace);
    const Trace loaded = trace_from_json(text, "memory.json");
    EXPECT_EQ(trace_to_json(loaded), text);
    Timeline original(data, trace);
    Timeline reloaded(data, loaded);
    ASSERT_EQ(original.steps(), reloaded.steps());
    for (std::size_t k = 0; k <= original.steps(); k += 3) {
        const auto& a = original.seek(k);
        const auto& b = reloaded.seek(k);
        for (std::size_t g = 0; g < a.groups.size(); ++g) {
            ASSERT_EQ(a.groups[g].sets.size(), b.groups[g].sets.size());
            for (const auto& [id, set] : a.groups[g].sets) {
                EXPECT_EQ(b.groups[g].sets.at(id).points, set.points);
                expect_same_models(*b.groups[g].sets.at(id).models, *set.models,
                                   "k=" + std::to_string(k));
            }
        }
    }
}

TEST(Timeline, ATraceOfAnotherDatasetOrAnInconsistentOneIsRefused) {
    const Dataset data = small_data();
    Trace trace = record(data);
    EXPECT_THROW(Timeline(data.head(data.size() - 1), trace), std::invalid_argument);
    for (auto& step : trace.steps) {
        if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            step.merge.candidate.a = 999999;  // a set that never existed
            break;
        }
    }
    EXPECT_THROW(Timeline(data, trace), std::invalid_argument);
}

TEST(Timeline, MalformedTraceFilesNameTheFileAndField) {
    const Dataset data = small_data();
    const std::string text = trace_to_json(record(data));
    try {
        trace_from_json(text.substr(0, text.size() / 2), "half.json");
        FAIL() << "a truncated trace was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("half.json"), std::string::npos);
    }
    std::string wrong_kind = text;
    const auto at = wrong_kind.find("\"kind\": \"merge\"");
    ASSERT_NE(at, std::string::npos);
    wrong_kind.replace(at, 15, "\"kind\": \"magic\"");
    try {
        trace_from_json(wrong_kind, "kind.json");
        FAIL() << "an unknown step kind was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("steps["), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("kind"), std::string::npos);
    }
    EXPECT_THROW(trace_from_json("{\"format\": \"cocotte-model\", \"version\": 1}", "m.json"),
                 InputError);
    EXPECT_THROW(load_trace("/nonexistent/trace.json"), InputError);
}

TEST(Learner, CancelStopsLearning) {
    class CancelAfter final : public LearnObserver {
      public:
        int steps = 0;
        void merge_tried(const MergeCandidate&) override { ++steps; }
        bool cancel_requested() override { return steps >= 5; }
    } observer;
    const Dataset data = small_data();
    EXPECT_THROW(learn(data, LearnOptions{}, &observer), LearnCancelled);
    EXPECT_EQ(observer.steps, 5);
}

}  // namespace
}  // namespace cocotte
