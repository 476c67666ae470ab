// The neighbour rule: which skills explain each training point, when it overrides the forest,
// its place in the model file, and what it does on the arm's held-out rows.
#include <cocotte/neighbour_rule.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include <cocotte/errors.hpp>
#include <cocotte/explained.hpp>
#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>

#include "../support/datasets.hpp"

namespace cocotte {
namespace {

using nlohmann::json;

// x = 0..9; y = 0 up to x = 4, 1 from x = 6, at precision 0.1; x = 5 has y = 0.5 at precision
// 0.6, within the precision of both constants.
Dataset two_steps() {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(10, 1);
    data.outputs.resize(10, 1);
    data.precisions = Eigen::MatrixXd::Constant(10, 1, 0.1);
    for (int i = 0; i < 10; ++i) {
        data.inputs(i, 0) = i;
        data.outputs(i, 0) = i < 5 ? 0.0 : 1.0;
    }
    data.outputs(5, 0) = 0.5;
    data.precisions(5, 0) = 0.6;
    return data;
}

// The paper's options: the forest alone, unless a test adds the rule.
LearnOptions few_trees() {
    LearnOptions options = paper_options();
    options.trees = 10;
    return options;
}

const Model& two_steps_model() {
    static const Model model = learn(two_steps(), few_trees());
    return model;
}

// The skills of the two steps: {left, right}, by the points they hold.
std::pair<SetId, SetId> left_and_right(const GroupModel& group) {
    SetId left = 0, right = 0;
    for (const Skill& skill : group.skills) {
        const auto holds = [&](PointIndex p) {
            return std::find(skill.points.begin(), skill.points.end(), p) != skill.points.end();
        };
        if (holds(0)) left = skill.id;
        if (holds(9)) right = skill.id;
    }
    return {left, right};
}

NeighbourRule two_steps_rule(std::size_t neighbours, double margin) {
    return NeighbourRule::build(two_steps(), two_steps().groups[0],
                                two_steps_model().groups[0].skills, neighbours, margin);
}

TEST(NeighbourRule, ListsEverySkillThatExplainsATrainingPoint) {
    const GroupModel& group = two_steps_model().groups.at(0);
    ASSERT_EQ(group.skills.size(), 2u);
    const auto [left, right] = left_and_right(group);
    ASSERT_NE(left, right);
    const NeighbourRule rule = two_steps_rule(3, 0.3);
    ASSERT_EQ(rule.explained_by().size(), 10u);
    for (PointIndex p = 0; p < 10; ++p) {
        std::vector<SetId> expected;
        if (p <= 5) expected.push_back(left);
        if (p >= 5) expected.push_back(right);
        std::sort(expected.begin(), expected.end());
        EXPECT_EQ(rule.explained_by()[p], expected) << "point " << p;
        EXPECT_EQ(rule.inputs()(p, 0), p);
    }
}

TEST(NeighbourRule, OverridesAForestChoiceThatExplainsNoNeighbourHoweverSure) {
    const auto [left, right] = left_and_right(two_steps_model().groups.at(0));
    const NeighbourRule rule = two_steps_rule(3, 0.3);
    const double near_nine = 8.2;  // neighbours 8, 9, 7: the right step's
    EXPECT_EQ(rule.choose(&near_nine, left, 1.0), right);
    EXPECT_EQ(rule.choose(&near_nine, right, 1.0), right);
    const double near_one = 0.8;  // neighbours 1, 0, 2
    EXPECT_EQ(rule.choose(&near_one, right, 0.9), left);
}

TEST(NeighbourRule, ASureForestKeepsAChoiceThatExplainsANeighbour) {
    const auto [left, right] = left_and_right(two_steps_model().groups.at(0));
    const NeighbourRule rule = two_steps_rule(3, 0.3);
    const double query = 5.9;  // neighbours 6, 5, 7: the right explains 3, the left 1 (5)
    EXPECT_EQ(rule.choose(&query, left, 0.31), left);
    // Within the margin the skill explaining the most wins.
    EXPECT_EQ(rule.choose(&query, left, 0.3), right);
    EXPECT_EQ(rule.choose(&query, left, 0.0), right);
}

TEST(NeighbourRule, ATieGoesToTheForest) {
    const auto [left, right] = left_and_right(two_steps_model().groups.at(0));
    // At x = 5, points 4 and 6 are as near: the first in training order (4) is taken, so the
    // neighbours are 5, 4, 6 and each step explains two of them.
    const NeighbourRule three = two_steps_rule(3, 1.0);
    const double query = 5.0;
    EXPECT_EQ(three.choose(&query, left, 0.0), left);
    EXPECT_EQ(three.choose(&query, right, 0.0), right);
    const NeighbourRule two = two_steps_rule(2, 1.0);  // 5 and 4: the left explains both
    EXPECT_EQ(two.choose(&query, right, 0.0), left);
}

TEST(NeighbourRule, ModelPredictUsesTheRule) {
    Model model = two_steps_model();
    const auto [left, right] = left_and_right(model.groups[0]);
    Eigen::MatrixXd inputs(2, 1);
    inputs << 0.0, 9.0;
    ASSERT_EQ(model.predict(inputs).skills[0], (std::vector<SetId>{left, right}));
    // All ten neighbours at any margin: the left step explains six of them (0 to 5), the right
    // five, so the rule sends every query to the left, whose constant predicts 0.
    model.groups[0].neighbour_rule = two_steps_rule(10, 1.0);
    const Prediction prediction = model.predict(inputs);
    EXPECT_EQ(prediction.skills[0], (std::vector<SetId>{left, left}));
    EXPECT_NEAR(prediction.outputs(1, 0), 0.0, 0.1);
}

TEST(NeighbourRule, RestoreRefusesWhatNoLearnerWrites) {
    const std::vector<SetId> skills{3, 7};
    const Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(2, 1);
    const std::vector<std::vector<SetId>> explained{{3}, {3, 7}};
    EXPECT_NO_THROW(NeighbourRule::restore(2, 0.5, inputs, explained, skills, 1));
    const auto refused = [&](std::size_t k, double margin, const Eigen::MatrixXd& rows,
                             const std::vector<std::vector<SetId>>& lists, std::size_t width,
                             const std::string& message) {
        try {
            NeighbourRule::restore(k, margin, rows, lists, skills, width);
            ADD_FAILURE() << "accepted: " << message;
        } catch (const std::invalid_argument& error) {
            EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
        }
    };
    refused(0, 0.5, inputs, explained, 1, "neighbour count must be from 1 to 2");
    refused(3, 0.5, inputs, explained, 1, "neighbour count must be from 1 to 2");
    refused(1, 1.5, inputs, explained, 1, "margin must be from 0 to 1");
    refused(1, -0.1, inputs, explained, 1, "margin must be from 0 to 1");
    refused(1, 0.5, inputs, explained, 2, "have 1 inputs, the model 2");
    refused(1, 0.5, inputs, {{3}}, 1, "2 points but 1 lists");
    refused(1, 0.5, inputs, {{3}, {5}}, 1, "names skill 5");
    refused(1, 0.5, inputs, {{7, 3}, {3}}, 1, "increasing");
    Eigen::MatrixXd infinite = inputs;
    infinite(1, 0) = std::numeric_limits<double>::infinity();
    refused(1, 0.5, infinite, explained, 1, "finite");
    refused(1, 0.5, Eigen::MatrixXd(0, 1), {}, 1, "needs training points");
}

TEST(NeighbourRule, TheModelFileKeepsTheRuleAndOnlyWhenLearnedWithIt) {
    Model paper = two_steps_model();
    paper.learned_with = LearnRecord{few_trees(), std::nullopt};
    const std::string plain = model_to_json(paper);
    EXPECT_EQ(plain.find("neighbour"), std::string::npos);
    const Model plain_read = model_from_json(plain, "plain.json");
    EXPECT_FALSE(plain_read.groups[0].neighbour_rule);
    // No neighbours in the record is the forest alone, whatever the default has become.
    EXPECT_EQ(plain_read.learned_with->options.neighbours, 0u);
    EXPECT_TRUE(follows_paper(plain_read.learned_with->options));

    LearnOptions options = few_trees();
    options.neighbours = 3;
    options.neighbour_margin = 0.25;
    Model learned = learn(two_steps(), options);
    learned.learned_with = LearnRecord{options, std::nullopt};
    ASSERT_TRUE(learned.groups[0].neighbour_rule);
    EXPECT_NE(learned.options.find(" neighbours=3 neighbour_margin=0.25"), std::string::npos);
    const std::string text = model_to_json(learned);
    const Model read = model_from_json(text, "rule.json");
    EXPECT_EQ(model_to_json(read), text);
    const NeighbourRule& rule = *read.groups[0].neighbour_rule;
    EXPECT_EQ(rule.neighbours(), 3u);
    EXPECT_EQ(rule.margin(), 0.25);
    EXPECT_EQ(rule.explained_by(), learned.groups[0].neighbour_rule->explained_by());
    EXPECT_EQ(read.learned_with->options.neighbours, 3u);
    EXPECT_EQ(read.learned_with->options.neighbour_margin, 0.25);
    Eigen::MatrixXd grid(41, 1);
    for (int i = 0; i <= 40; ++i) grid(i, 0) = -0.5 + 0.25 * i;
    EXPECT_EQ(read.predict(grid).skills, learned.predict(grid).skills);
}

TEST(NeighbourRule, ADamagedRuleInTheModelFileIsNamed) {
    LearnOptions options = few_trees();
    options.neighbours = 2;
    const json good = json::parse(model_to_json(learn(two_steps(), options)));
    const auto expect_named = [&](const std::function<void(json&)>& damage,
                                  const std::string& field) {
        json document = good;
        damage(document["groups"][0]["neighbour_rule"]);
        try {
            model_from_json(document.dump(), "damaged.json");
            ADD_FAILURE() << "accepted a damaged " << field;
        } catch (const InputError& error) {
            EXPECT_EQ(error.file(), "damaged.json");
            EXPECT_NE(error.field().find(field), std::string::npos) << error.what();
        }
    };
    expect_named([](json& rule) { rule.erase("neighbours"); }, "neighbour_rule.neighbours");
    expect_named([](json& rule) { rule["neighbours"] = 0; }, "neighbour_rule.neighbours");
    expect_named([](json& rule) { rule["margin"] = "high"; }, "neighbour_rule.margin");
    expect_named([](json& rule) { rule["margin"] = 2.0; }, "groups[0].neighbour_rule");
    expect_named(
        [](json& rule) {
            rule["inputs"][3] = json::array({1.0, 2.0});
        },
        "neighbour_rule.inputs[3]");
    expect_named([](json& rule) { rule["inputs"][3][0] = "x"; }, "neighbour_rule.inputs[3][0]");
    expect_named([](json& rule) { rule["explained_by"].erase(0); }, "neighbour_rule.explained_by");
    expect_named([](json& rule) { rule["explained_by"][2] = json::array({-1}); },
                 "neighbour_rule.explained_by[2][0]");
    expect_named([](json& rule) { rule["explained_by"][2] = json::array({123456}); },
                 "groups[0].neighbour_rule");
}

// Values of `data` that `prediction` misses, per output.
std::vector<int> misses(const Prediction& prediction, const Dataset& data) {
    std::vector<int> count(data.output_names.size(), 0);
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
        for (Eigen::Index t = 0; t < data.outputs.cols(); ++t) {
            if (!explains(normalised_error(prediction.outputs(i, t), data.outputs(i, t),
                                           data.precisions(i, t)))) {
                ++count[static_cast<std::size_t>(t)];
            }
        }
    }
    return count;
}

// QUALITY.md, "The neighbour rule": on the arm's 5 000 held-out rows the rule at k = 3 and
// margin 0.3 sends to another skill the points whose forest choice explains none of their
// nearest training points; z is the output it helps most (the fallen regime's frontier).
TEST(NeighbourRule, OnTheArmItMissesFewerHeldOutValuesThanTheForestAlone) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset training = test_support::arm_dataset();
    const Dataset dev = read_dataset(test_support::arm_file("dev.csv"),
                                     test_support::arm_file("dev-structure.txt"));
    LearnOptions options;
    options.neighbours = 3;
    options.neighbour_margin = 0.3;
    const Model model = learn(training, options);
    const std::vector<int> with_rule = misses(model.predict(dev.inputs), dev);
    Model forest_alone = model;
    forest_alone.groups[0].neighbour_rule.reset();
    const std::vector<int> without = misses(forest_alone.predict(dev.inputs), dev);
    ASSERT_EQ(with_rule.size(), 3u);
    EXPECT_LT(with_rule[0] + with_rule[1] + with_rule[2], without[0] + without[1] + without[2]);
    EXPECT_LT(with_rule[1], without[1]);  // y
    EXPECT_LT(with_rule[2], without[2]);  // z
}

TEST(NeighbourRule, TheDefaultPredictsWithTheRuleAndIsOtherwiseThePapers) {
    const LearnOptions defaults;
    EXPECT_EQ(defaults.neighbours, 5u);
    EXPECT_EQ(defaults.neighbour_margin, 0.5);
    EXPECT_FALSE(follows_paper(defaults));
    // --paper takes the rule away and nothing else: every other default is the paper's.
    LearnOptions paper = paper_options(defaults);
    EXPECT_TRUE(follows_paper(paper));
    EXPECT_EQ(paper.neighbours, 0u);
    LearnOptions without_rule = defaults;
    without_rule.neighbours = 0;
    EXPECT_TRUE(follows_paper(without_rule));
    const Model model = learn(two_steps(), LearnOptions{});
    ASSERT_TRUE(model.groups[0].neighbour_rule);
    // Ten points: the rule asks for five of them.
    EXPECT_EQ(model.groups[0].neighbour_rule->neighbours(), 5u);
    EXPECT_EQ(model.groups[0].neighbour_rule->margin(), 0.5);
}

TEST(NeighbourRule, PaperOptionsPutBackEverySettingThatChangesTheResult) {
    LearnOptions changed;
    changed.mode = LearnMode::cocotte_plus;
    changed.plus_passes = PlusPasses::until_stable;
    changed.distance = DistanceOptions{Metric::euclidean, false};
    changed.forest_depth = 4;
    changed.artifact_filter = false;
    changed.precision_scale = 0.97;
    changed.neighbours = 7;
    changed.batches.every = 30;
    changed.drop_outliers = true;
    changed.find_outliers = true;
    changed.trees = 12;
    changed.forest_seed = 9;
    changed.threads = 1;
    changed.reference_fit = true;
    const LearnOptions paper = paper_options(changed);
    EXPECT_TRUE(follows_paper(paper));
    EXPECT_EQ(paper.mode, LearnMode::cocotte);
    EXPECT_EQ(paper.plus_passes, PlusPasses::once);
    EXPECT_EQ(paper.distance.metric, Metric::manhattan);  // the authors': ALGORITHM.md 5
    EXPECT_TRUE(paper.distance.use_outputs);
    EXPECT_EQ(paper.forest_depth, 0);
    EXPECT_TRUE(paper.artifact_filter);
    EXPECT_EQ(paper.precision_scale, 1.0);
    EXPECT_EQ(paper.neighbours, 0u);
    EXPECT_TRUE(paper.batches.one_go());
    EXPECT_FALSE(paper.drop_outliers);
    // What the paper leaves free, or what changes no result, stays.
    EXPECT_TRUE(paper.find_outliers);
    EXPECT_EQ(paper.trees, 12);
    EXPECT_EQ(paper.forest_seed, 9u);
    EXPECT_EQ(paper.threads, 1u);
    EXPECT_TRUE(paper.reference_fit);
    // Each setting alone takes a run off the paper.
    const auto off = [&](const std::function<void(LearnOptions&)>& change) {
        LearnOptions options = paper;
        change(options);
        return !follows_paper(options);
    };
    EXPECT_TRUE(off([](LearnOptions& o) { o.mode = LearnMode::cocotte_plus; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.plus_passes = PlusPasses::until_stable; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.distance.metric = Metric::euclidean; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.distance.use_outputs = false; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.forest_depth = 3; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.artifact_filter = false; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.precision_scale = 0.5; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.neighbours = 1; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.batches.count = 2; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.batches.every = 5; }));
    EXPECT_TRUE(off([](LearnOptions& o) { o.drop_outliers = true; }));
    EXPECT_FALSE(off([](LearnOptions& o) { o.neighbour_margin = 0.1; }));  // no rule to use it
}

// On arm-2016 the rule only predicts: the default and --paper learn the very same skills and
// forest, and differ only in which skill some held-out rows are given; the default's tree
// finds the same neighbours as a scan of every training point.
TEST(NeighbourRule, OnTheArmTheDefaultLearnsThePapersSkillsAndOnlyPredictsOtherwise) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset training = test_support::arm_dataset();
    const Dataset dev = read_dataset(test_support::arm_file("dev.csv"),
                                     test_support::arm_file("dev-structure.txt"));
    const Model by_default = learn(training, LearnOptions{});
    const Model paper = learn(training, paper_options());
    ASSERT_EQ(by_default.groups.size(), 1u);
    const GroupModel& rule_group = by_default.groups[0];
    const GroupModel& paper_group = paper.groups[0];
    EXPECT_FALSE(paper_group.neighbour_rule);
    ASSERT_TRUE(rule_group.neighbour_rule);
    ASSERT_EQ(rule_group.skills.size(), paper_group.skills.size());
    for (std::size_t s = 0; s < paper_group.skills.size(); ++s) {
        const Skill& a = rule_group.skills[s];
        const Skill& b = paper_group.skills[s];
        EXPECT_EQ(a.id, b.id);
        EXPECT_EQ(a.points, b.points);
        ASSERT_EQ(a.models.size(), b.models.size());
        for (std::size_t t = 0; t < a.models.size(); ++t) {
            EXPECT_EQ(a.models[t].complexity, b.models[t].complexity);
            EXPECT_EQ(a.models[t].form.family, b.models[t].form.family);
            EXPECT_EQ(a.models[t].form.exponents, b.models[t].form.exponents);
            EXPECT_EQ(a.models[t].form.coefficients, b.models[t].form.coefficients);
        }
    }
    const std::vector<SetId> forest = rule_group.classifier.predict(dev.inputs);
    EXPECT_EQ(paper_group.classifier.predict(dev.inputs), forest);
    const Prediction with_rule = by_default.predict(dev.inputs);
    const Prediction without = paper.predict(dev.inputs);
    EXPECT_EQ(without.skills[0], forest);
    std::size_t moved = 0;
    const std::vector<double> margins = rule_group.classifier.vote_margins(dev.inputs);
    std::vector<double> row;
    for (Eigen::Index i = 0; i < dev.inputs.rows(); ++i) {
        const auto r = static_cast<std::size_t>(i);
        copy_row(dev.inputs, i, row);
        ASSERT_EQ(with_rule.skills[0][r],
                  rule_group.neighbour_rule->choose_by_scan(row.data(), forest[r], margins[r]))
            << "dev row " << i;
        if (with_rule.skills[0][r] == forest[r]) {
            EXPECT_EQ(with_rule.outputs.row(i), without.outputs.row(i)) << "dev row " << i;
        } else {
            ++moved;
        }
    }
    // QUALITY.md: the rule gives 90 of 5000 dev rows another skill (z misses 114 -> 88).
    EXPECT_GT(moved, 0u);
    EXPECT_LT(moved, 500u);
    const std::vector<int> rule_misses = misses(with_rule, dev);
    const std::vector<int> paper_misses = misses(without, dev);
    EXPECT_LT(rule_misses[2], paper_misses[2]);  // z, the fallen regime's frontier
}

}  // namespace
}  // namespace cocotte
