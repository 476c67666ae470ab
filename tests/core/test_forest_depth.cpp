// `--forest-depth`: the learner's classifier grows no tree deeper than the option says, and the
// option is recorded in the model's text; without it the trees keep the authors' depth.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include <cocotte/learner.hpp>

namespace cocotte {
namespace {

// Three plateaus, y = 0, 5 and 10 over x = 0..9, 10..19 and 20..29 (precision 0.1): three skills
// along one input, which one split cannot tell apart.
Dataset three_plateaus() {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(30, 1);
    data.outputs.resize(30, 1);
    data.precisions = Eigen::MatrixXd::Constant(30, 1, 0.1);
    for (int i = 0; i < 30; ++i) {
        data.inputs(i, 0) = i;
        data.outputs(i, 0) = 5.0 * (i / 10);
    }
    return data;
}

// The depth of the deepest node of any tree in the group's forest.
int deepest_node(const Model& model) {
    const DecisionForest& forest = model.groups.at(0).classifier.forest();
    int deepest = 0;
    for (std::size_t t = 0; t < forest.tree_count(); ++t) {
        std::vector<int> waiting{0};  // depths of the subtrees still to read, in preorder
        for (std::size_t at = forest.tree_begin(t); at < forest.tree_end(t); ++at) {
            const int depth = waiting.back();
            waiting.pop_back();
            deepest = std::max(deepest, depth);
            if (forest.nodes[at].input >= 0) waiting.insert(waiting.end(), {depth + 1, depth + 1});
        }
    }
    return deepest;
}

TEST(ForestDepth, TheDefaultGrowsTreesDeepEnoughForThreeSkills) {
    LearnOptions options;
    options.trees = 5;
    const Model model = learn(three_plateaus(), options);
    ASSERT_EQ(model.groups.at(0).skills.size(), 3u);
    EXPECT_GE(deepest_node(model), 2);
    EXPECT_EQ(model.options.find("forest_depth"), std::string::npos) << model.options;
}

TEST(ForestDepth, ADepthOfOneStopsEveryTreeAtOneSplit) {
    // The forest alone predicts: the neighbour rule would put the misplaced points right.
    LearnOptions options = paper_options();
    options.trees = 5;
    options.forest_depth = 1;
    const Model model = learn(three_plateaus(), options);
    ASSERT_EQ(model.groups.at(0).skills.size(), 3u);
    EXPECT_EQ(deepest_node(model), 1);
    EXPECT_NE(model.options.find(" forest_depth=1"), std::string::npos) << model.options;
    // One split per tree cannot send both ends of x to three classes: some point is misplaced.
    const Prediction predicted = model.predict(three_plateaus().inputs);
    std::size_t wrong = 0;
    for (Eigen::Index i = 0; i < 30; ++i) {
        if (std::abs(predicted.outputs(i, 0) - 5.0 * static_cast<double>(i / 10)) > 0.1) ++wrong;
    }
    EXPECT_GT(wrong, 0u);
}

}  // namespace
}  // namespace cocotte
