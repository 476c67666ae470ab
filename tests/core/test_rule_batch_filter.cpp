// --no-artifact-filter in batches: the model shown after each batch (a finished copy of the
// sets so far) removes artifacts with the run's own filter setting, as the last batch does.
#include <gtest/gtest.h>

#include <cocotte/learner.hpp>

#include "rule_helpers.hpp"

#include <vector>

namespace cocotte {
namespace {

// The first batch is RuleTimeline's step with a pair 0.07 off its side's level (41 points at
// 0, the pair, 41 at 1, precision 0.05): the filter keeps the pair's set, as no other set
// explains its points; without the filter it is dissolved into the two sides. The second batch,
// as many rows, is a level far from both.
constexpr std::size_t kFirstBatchRows = 84;

Dataset step_then_far() {
    std::vector<double> x, y;
    for (int i = 0; i <= 40; ++i) x.push_back(i / 10.0), y.push_back(0.0);
    x.push_back(4.5), y.push_back(0.07);
    x.push_back(4.55), y.push_back(0.93);
    for (int i = 0; i <= 40; ++i) x.push_back(5.05 + i / 10.0), y.push_back(1.0);
    for (std::size_t i = 0; i < kFirstBatchRows; ++i)
        x.push_back(20.0 + i / 10.0), y.push_back(5.0);
    return rules::columns({x}, {y}, 0.05);
}

std::vector<std::vector<PointIndex>> sets_of(const std::vector<Skill>& skills) {
    std::vector<std::vector<PointIndex>> sets;
    for (const Skill& skill : skills) sets.push_back(skill.points);
    return sets;
}

class BatchModels final : public LearnObserver {
  public:
    bool wants_batch_models() override { return true; }
    void batch_model(std::size_t batch, const Model& model) override {
        batches.push_back(batch);
        skills.push_back(model.groups[0].skills);
    }
    std::vector<std::size_t> batches;
    std::vector<std::vector<Skill>> skills;
};

LearnOptions options_with(bool filter) {
    LearnOptions options;
    options.distance = DistanceOptions{Metric::euclidean, false};
    options.artifact_filter = filter;
    options.trees = 5;
    return options;
}

TEST(RuleBatchFilter, TheModelAfterABatchHonoursTheFilterOption) {
    const Dataset data = step_then_far();
    std::vector<std::vector<PointIndex>> one_go[2];
    for (bool filter : {false, true}) {
        // The first batch's rows alone in one go: what the model after that batch must show.
        one_go[filter] =
            sets_of(learn(data.head(kFirstBatchRows), options_with(filter)).groups[0].skills);
        LearnOptions batched = options_with(filter);
        batched.batches.count = 2;
        BatchModels observer;
        learn(data, batched, &observer);
        ASSERT_EQ(observer.batches, std::vector<std::size_t>{1}) << "filter " << filter;
        EXPECT_EQ(sets_of(observer.skills[0]), one_go[filter]) << "filter " << filter;
    }
    // The option decides the step's sets (the pair's kept or dissolved): a copy that ignored it
    // would show the same sets twice.
    EXPECT_EQ(one_go[false].size(), 2u);
    EXPECT_EQ(one_go[true].size(), 3u);
}

}  // namespace
}  // namespace cocotte
