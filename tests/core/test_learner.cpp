// The whole pipeline: the paper's step function and arm data, the observer, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/linkage.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/trace.hpp>

#include "../support/datasets.hpp"

namespace cocotte {
namespace {

using test_support::arm_data_present;
using test_support::arm_dataset;
using test_support::step_dataset;

TEST(Learner, StepFunctionEndsInTwoConstantSets) {
    const Dataset data = step_dataset();
    const Model model = learn(data, LearnOptions{});
    ASSERT_EQ(model.groups.size(), 1u);
    const GroupModel& group = model.groups[0];
    ASSERT_EQ(group.skills.size(), 2u);
    std::vector<double> constants;
    for (const Skill& skill : group.skills) {
        const DimensionModel& y = skill.models.at(0);
        EXPECT_EQ(y.complexity, 1);
        EXPECT_TRUE(y.form.family.is_constant());
        constants.push_back(y.form.coefficients.at(0));
        // Each set lies on one side of the step at x = 0.5.
        const bool left = data.inputs(skill.points.front(), 0) < 0.5;
        for (PointIndex p : skill.points) EXPECT_EQ(data.inputs(p, 0) < 0.5, left) << p;
    }
    std::sort(constants.begin(), constants.end());
    EXPECT_NEAR(constants[0], 0.2, 0.05);
    EXPECT_NEAR(constants[1], 1.0, 0.05);
}

TEST(Learner, ArmDataGivesThePapersModelsOnY) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = arm_dataset();
    const Model model = learn(data, LearnOptions{});
    const GroupModel& group = model.groups.at(0);
    ASSERT_EQ(group.outputs.size(), 3u);  // x y z
    EXPECT_EQ(group.skills.size(), 4u);
    std::vector<int> y_degrees;
    for (const Skill& skill : group.skills) {
        const Family& y = skill.models.at(1).form.family;
        if (y.is_constant()) {
            y_degrees.push_back(0);
            continue;
        }
        y_degrees.push_back(y.degree);
        ASSERT_EQ(y.inputs.size(), 1u);
        // The action's joints (q1_*), never the start configuration.
        EXPECT_EQ(data.input_names.at(y.inputs[0]).rfind("q1_", 0), 0u)
            << data.input_names[y.inputs[0]];
    }
    std::sort(y_degrees.begin(), y_degrees.end());
    EXPECT_EQ(y_degrees, (std::vector<int>{0, 0, 2, 3}));
    EXPECT_EQ(group.total_complexity(0), 4);
    EXPECT_EQ(group.total_complexity(1), 9);
    EXPECT_EQ(group.total_complexity(2), 4);
}

TEST(Learner, ArmDataHeldOutErrorRate) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset all = arm_dataset();
    std::vector<PointIndex> train, test;
    for (PointIndex p = 0; p < all.size(); ++p) (p % 3 == 2 ? test : train).push_back(p);
    const Model model = learn(all.subset(train), LearnOptions{});
    const Dataset held_out = all.subset(test);
    const Prediction prediction = model.predict(held_out.inputs);
    std::size_t errors = 0;
    for (Eigen::Index i = 0; i < held_out.inputs.rows(); ++i) {
        if (std::abs(prediction.outputs(i, 1) - held_out.outputs(i, 1)) >
            held_out.precisions(i, 1)) {
            ++errors;
        }
    }
    const double rate = static_cast<double>(errors) / static_cast<double>(test.size());
    EXPECT_LT(rate, 0.15) << errors << " of " << test.size();
}

// Records every event as a line, so order and content can be checked together.
class Recorder final : public LearnObserver {
  public:
    std::vector<std::string> events;
    std::vector<MergeAttempt> merges;
    void merge_tried(const MergeCandidate& c) override {
        events.push_back("tried " + std::to_string(c.a) + " " + std::to_string(c.b));
    }
    void merge_accepted(const MergeAttempt& a) override {
        events.push_back("accepted " + std::to_string(a.candidate.a) + " " +
                         std::to_string(a.candidate.b));
        merges.push_back(a);
    }
    void merge_refused(const MergeAttempt& a) override {
        events.push_back("refused " + std::to_string(a.candidate.a) + " " +
                         std::to_string(a.candidate.b));
    }
    void artifact_tried(std::size_t, SetId set) override {
        events.push_back("artifact " + std::to_string(set));
    }
    void artifact_dissolved(const ArtifactAttempt& a) override {
        events.push_back("dissolved " + std::to_string(a.set));
    }
    void artifact_kept(const ArtifactAttempt& a) override {
        events.push_back("kept " + std::to_string(a.set));
    }
    void classifier_trained(const ClassifierTrained& c) override {
        events.push_back("classifier " + std::to_string(c.sets.size()));
    }
};

TEST(Learner, ObserverSeesEveryStepInOrder) {
    const Dataset data = step_dataset();
    Recorder recorder;
    LearnStats stats;
    const Model model = learn(data, LearnOptions{}, &recorder, &stats);
    const auto& events = recorder.events;
    ASSERT_FALSE(events.empty());
    enum class Phase { merging, artifacts, classifier } phase = Phase::merging;
    std::size_t tried = 0, decided = 0, artifacts = 0;
    for (std::size_t i = 0; i < events.size(); ++i) {
        const std::string& e = events[i];
        if (e.rfind("tried ", 0) == 0) {
            ASSERT_EQ(phase, Phase::merging) << i;
            ASSERT_LT(i + 1, events.size());
            // The decision follows its attempt at once and names the same pair.
            const std::string pair = e.substr(6);
            EXPECT_TRUE(events[i + 1] == "accepted " + pair || events[i + 1] == "refused " + pair)
                << events[i + 1];
            ++tried;
        } else if (e.rfind("accepted ", 0) == 0 || e.rfind("refused ", 0) == 0) {
            ++decided;
        } else if (e.rfind("artifact ", 0) == 0) {
            phase = Phase::artifacts;
            ASSERT_LT(i + 1, events.size());
            const std::string set = e.substr(9);
            EXPECT_TRUE(events[i + 1] == "dissolved " + set || events[i + 1] == "kept " + set);
            ++artifacts;
        } else if (e.rfind("classifier ", 0) == 0) {
            phase = Phase::classifier;
            EXPECT_EQ(i + 1, events.size()) << "the classifier is the last step";
            EXPECT_EQ(e, "classifier 2");
        }
    }
    EXPECT_EQ(phase, Phase::classifier);
    EXPECT_EQ(tried, decided);
    EXPECT_EQ(tried, stats.merges_tried);
    EXPECT_EQ(artifacts, stats.artifacts_tried);
    // Unions get fresh ids in creation order, after the point ids.
    SetId expected = static_cast<SetId>(data.size());
    for (const auto& merge : recorder.merges) EXPECT_EQ(merge.merged, expected++);
    EXPECT_EQ(recorder.merges.size(), stats.merges_accepted);
    EXPECT_EQ(data.size() - stats.merges_accepted,
              model.groups[0].skills.size() + stats.artifacts_dissolved);
}

TEST(Learner, SameInputsGiveTheSameModelOnAnyThread) {
    const Dataset data = arm_data_present() ? arm_dataset(120) : step_dataset();
    const std::string first = model_to_json(learn(data, LearnOptions{}));
    const std::string second = model_to_json(learn(data, LearnOptions{}));
    EXPECT_EQ(first, second);
    std::string on_thread;
    std::thread worker([&] { on_thread = model_to_json(learn(data, LearnOptions{})); });
    worker.join();
    EXPECT_EQ(first, on_thread);
}

// Byte-identical model and trace files however many learners run at once: nothing a run
// computes may depend on another thread (GLPK's and OpenCV's per-thread state, the order
// threads happen to run in).
TEST(Learner, ModelAndTraceBytesAreTheSameWithOneTwoOrFourThreadsLearning) {
    const Dataset data = arm_data_present() ? arm_dataset(120) : step_dataset();
    const auto run = [&data] {
        TraceRecorder recorder(data);
        const Model model = learn(data, LearnOptions{}, &recorder);
        return std::pair{model_to_json(model), trace_to_json(recorder.trace())};
    };
    const auto reference = run();
    ASSERT_FALSE(reference.second.empty());
    for (std::size_t threads : {1u, 2u, 4u}) {
        std::vector<std::pair<std::string, std::string>> results(threads);
        {
            std::vector<std::jthread> workers;
            for (std::size_t i = 0; i < threads; ++i) {
                workers.emplace_back([&results, &run, i] { results[i] = run(); });
            }
        }
        for (std::size_t i = 0; i < threads; ++i) {
            EXPECT_EQ(results[i].first, reference.first) << threads << " threads, learner " << i;
            EXPECT_EQ(results[i].second, reference.second) << threads << " threads, learner " << i;
        }
    }
}

// Three regions over two inputs: a constant, a quadratic and a plane, with bounded noise.
Dataset piecewise_surface(std::size_t points, std::uint64_t seed) {
    Dataset data;
    data.input_names = {"u", "v"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(static_cast<Eigen::Index>(points), 2);
    data.outputs.resize(static_cast<Eigen::Index>(points), 1);
    data.precisions = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(points), 1, 0.01);
    std::mt19937_64 random(seed);
    const auto uniform = [&] { return static_cast<double>(random() >> 11) * 0x1.0p-53; };
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
        const double u = uniform(), v = uniform();
        const double y = u < 0.3 ? 0.2 : (v > 0.5 ? u * u + v : 1.0 - u);
        data.inputs(i, 0) = u;
        data.inputs(i, 1) = v;
        data.outputs(i, 0) = y + (uniform() - 0.5) * 0.01;
    }
    return data;
}

void expect_same_partition(const Dataset& data, const std::string& name) {
    LearnOptions reference;
    reference.reference_fit = true;
    const Model fast = learn(data, LearnOptions{});
    const Model slow = learn(data, reference);
    ASSERT_EQ(fast.groups.size(), slow.groups.size()) << name;
    for (std::size_t g = 0; g < fast.groups.size(); ++g) {
        const auto& a = fast.groups[g].skills;
        const auto& b = slow.groups[g].skills;
        ASSERT_EQ(a.size(), b.size()) << name;
        for (std::size_t s = 0; s < a.size(); ++s) {
            EXPECT_EQ(a[s].id, b[s].id) << name;
            EXPECT_EQ(a[s].points, b[s].points) << name;
            for (std::size_t t = 0; t < a[s].models.size(); ++t) {
                EXPECT_EQ(a[s].models[t].complexity, b[s].models[t].complexity) << name;
                EXPECT_EQ(a[s].models[t].form.family, b[s].models[t].form.family) << name;
            }
        }
    }
}

TEST(Learner, ReferenceFitGivesTheSamePartition) {
    expect_same_partition(step_dataset(), "step");
    expect_same_partition(piecewise_surface(250, 3), "piecewise surface, seed 3");
    expect_same_partition(piecewise_surface(250, 4), "piecewise surface, seed 4");
}

TEST(Learner, ReferenceFitGivesTheSamePartitionOnTheArm) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    expect_same_partition(arm_dataset(), "arm-2016");
}

TEST(Learner, PredictionsMatchAfterSavingAndLoading) {
    const Dataset data = step_dataset();
    const Model model = learn(data, LearnOptions{});
    const Model loaded = model_from_json(model_to_json(model), "memory");
    const Prediction a = model.predict(data.inputs);
    const Prediction b = loaded.predict(data.inputs);
    EXPECT_EQ(a.skills, b.skills);
    EXPECT_TRUE(a.outputs == b.outputs);
}

TEST(Learner, RejectsInvalidOptionsAndData) {
    Dataset data = step_dataset();
    LearnOptions options;
    options.trees = 0;
    EXPECT_THROW(learn(data, options), std::invalid_argument);
    data.precisions(3, 0) = 0.0;
    EXPECT_THROW(learn(data, LearnOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace cocotte

namespace cocotte {
namespace {

TEST(Learner, TooManyPointsAreRefusedBeforeTheDistanceMatrixIsAllocated) {
    const Dataset data = piecewise_surface(kMaxLinkagePoints + 1, 1);
    try {
        learn(data, LearnOptions{});
        FAIL() << "learning " << data.size() << " points was accepted";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("--points"), std::string::npos) << error.what();
    }
}

}  // namespace
}  // namespace cocotte
