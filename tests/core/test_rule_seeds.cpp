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

DecisionForest forest(const Labelled& data, std::uint64_t seed, int trees = 10) {
    ForestOptions options;
    options.trees = trees;
    options.seed = seed;
    return Classifier::train(data.inputs, data.labels, options, 1).forest();
}

TEST(RuleSeeds, AnotherSeedGivesAnotherForestAndTheSameSeedTheSame) {
    const Labelled data = halves(200, 2);
    const DecisionForest one = forest(data, 1);
    ASSERT_EQ(one.tree_count(), 10u);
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
    EXPECT_NE(a["groups"][0]["trees"], b["groups"][0]["trees"]);
    EXPECT_EQ(a["groups"][0]["skills"], b["groups"][0]["skills"]);
}

// The depth of every node of tree `tree`, in preorder.
std::vector<int> depths(const DecisionForest& forest, std::size_t tree) {
    std::vector<int> out;
    std::vector<int> waiting;  // depths of the subtrees still to read
    waiting.push_back(0);
    for (std::size_t at = forest.tree_begin(tree); at < forest.tree_end(tree); ++at) {
        const int depth = waiting.back();
        waiting.pop_back();
        out.push_back(depth);
        if (forest.nodes[at].input >= 0) {
            waiting.push_back(depth + 1);
            waiting.push_back(depth + 1);
        }
    }
    return out;
}

TEST(RuleForest, SettingsAreTheDocumentedOnes) {
    // Three inputs, 7 trees: max depth 2 * 3, min sample count 2, every input a candidate at
    // each split. Points in [0, 1]^3 are all distinct, so only the depth and the sample count
    // stop a tree before its leaves are pure.
    const Labelled data = halves(150, 3);
    const DecisionForest trees = forest(data, 5, 7);
    ASSERT_EQ(trees.tree_count(), 7u);
    int deepest = 0;
    std::vector<int> inputs_used(3, 0);
    for (std::size_t t = 0; t < trees.tree_count(); ++t) {
        const std::vector<int> depth = depths(trees, t);
        for (std::size_t k = 0; k < depth.size(); ++k) {
            deepest = std::max(deepest, depth[k]);
            const auto& node = trees.nodes[trees.tree_begin(t) + k];
            if (node.input >= 0) ++inputs_used[static_cast<std::size_t>(node.input)];
        }
    }
    EXPECT_LE(deepest, 6);
    EXPECT_GE(deepest, 4);
    for (int uses : inputs_used) EXPECT_GT(uses, 0);
    // A tree on 1 allowed level has at most one split.
    Classifier shallow;
    {
        ForestOptions options;
        options.trees = 4;
        options.max_depth = 1;
        shallow = Classifier::train(data.inputs, data.labels, options, 1);
    }
    for (std::size_t t = 0; t < shallow.forest().tree_count(); ++t) {
        EXPECT_EQ(shallow.forest().tree_end(t) - shallow.forest().tree_begin(t), 3u);
    }
    // More samples needed to split than there are: every tree is one leaf.
    ForestOptions options;
    options.trees = 3;
    options.min_sample_count = 150;
    const DecisionForest stumps = Classifier::train(data.inputs, data.labels, options, 1).forest();
    EXPECT_EQ(stumps.nodes.size(), 3u);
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
    EXPECT_EQ(model.groups[0].classifier.forest().tree_count(), 3u);
}

}  // namespace
}  // namespace cocotte
