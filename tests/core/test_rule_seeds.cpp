// Seeds and the forest's settings (README, "Forest"): another seed gives another forest, the
// same seed the same one, and the forest is built as documented.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include <cocotte/classifier.hpp>
#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>

namespace cocotte {
namespace {

// Points in [0, 1]^inputs labelled 4 where their sum is below inputs / 2, else 8.
struct Labelled {
    Eigen::MatrixXd inputs;
    std::vector<SetId> labels;
};

Labelled halves(int count, int inputs) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Labelled out{Eigen::MatrixXd(count, inputs), {}};
    for (int i = 0; i < count; ++i) {
        double sum = 0.0;
        for (int c = 0; c < inputs; ++c) sum += out.inputs(i, c) = unit(random);
        out.labels.push_back(sum < inputs / 2.0 ? 4 : 8);
    }
    return out;
}

std::vector<std::string> forest(const Labelled& data, std::uint64_t seed, int trees = 10) {
    ForestOptions options;
    options.trees = trees;
    options.seed = seed;
    return Classifier::train(data.inputs, data.labels, options, 1).serialized_forests();
}

TEST(RuleSeeds, AnotherSeedGivesAnotherForestAndTheSameSeedTheSame) {
    const Labelled data = halves(200, 2);
    const std::vector<std::string> one = forest(data, 1);
    ASSERT_FALSE(one.empty());
    EXPECT_EQ(forest(data, 1), one);
    EXPECT_NE(forest(data, 2), one);
    EXPECT_NE(forest(data, 3), forest(data, 2));
    EXPECT_NE(forest(data, 0), one);
}

TEST(RuleSeeds, LearningWithAnotherSeedGivesAnotherModelFile) {
    const std::string assets = COCOTTE_ASSETS_DIR;
    const Dataset data =
        read_dataset(assets + "/examples/step/data.csv", assets + "/examples/step/structure.txt");
    const auto model_file = [&](std::uint64_t seed) {
        LearnOptions options;
        options.forest_seed = seed;
        options.trees = 10;
        return model_to_json(learn(data, options));
    };
    const std::string one = model_file(1);
    EXPECT_EQ(model_file(1), one);
    const std::string two = model_file(2);
    EXPECT_NE(two, one);
    // Only the forest (and the recorded options) may differ: the skills are the same.
    auto a = nlohmann::json::parse(one), b = nlohmann::json::parse(two);
    EXPECT_NE(a["groups"][0]["forests"], b["groups"][0]["forests"]);
    EXPECT_EQ(a["groups"][0]["skills"], b["groups"][0]["skills"]);
}

TEST(RuleForest, SettingsAreTheDocumentedOnes) {
    // Three inputs, 7 trees: max depth 2 * 3, min sample count 2, every input at each split;
    // two sub-forests, of 4 and 3 trees.
    const Labelled data = halves(150, 3);
    const std::vector<std::string> forests = forest(data, 5, 7);
    ASSERT_EQ(forests.size(), 2u);
    EXPECT_EQ(nlohmann::json::parse(forests[1]).at("ntrees"), 3);
    const auto document = nlohmann::json::parse(forests[0]);
    const auto& parameters = document.at("training_params");
    EXPECT_EQ(parameters.at("max_depth"), 6);
    EXPECT_EQ(parameters.at("min_sample_count"), 2);
    EXPECT_EQ(parameters.at("nactive_vars"), 3);
    EXPECT_EQ(document.at("ntrees"), 4);
    EXPECT_EQ(document.at("trees").size(), 4u);
}

TEST(RuleForest, LearnPassesTheTreeCount) {
    const std::string assets = COCOTTE_ASSETS_DIR;
    const Dataset data =
        read_dataset(assets + "/examples/step/data.csv", assets + "/examples/step/structure.txt");
    LearnOptions options;
    options.trees = 3;
    const Model model = learn(data, options);
    ASSERT_EQ(model.groups.size(), 1u);
    EXPECT_EQ(model.groups[0].classifier.trees(), 3);
    const std::vector<std::string> forests = model.groups[0].classifier.serialized_forests();
    ASSERT_EQ(forests.size(), 2u);
    EXPECT_EQ(nlohmann::json::parse(forests[0]).at("ntrees"), 2);
    EXPECT_EQ(nlohmann::json::parse(forests[1]).at("ntrees"), 1);
}

}  // namespace
}  // namespace cocotte
