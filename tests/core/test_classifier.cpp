// Tests of the domain classifier: training, determinism, restore, and reading OpenCV's forests.
#include <cocotte/classifier.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace cocotte {
namespace {

// Points in [0, 1]^2 labelled 3 below the diagonal x + y < 1, 9 above, and 5 in a corner
// (x > 0.8, y > 0.8) when `three_classes`.
struct Problem {
    Eigen::MatrixXd inputs;
    std::vector<SetId> labels;
};

SetId label_of(double x, double y, bool three_classes) {
    if (three_classes && x > 0.8 && y > 0.8) return 5;
    return x + y < 1.0 ? 3 : 9;
}

Problem diagonal_problem(int count, bool three_classes, unsigned seed = 4) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Problem problem;
    problem.inputs.resize(count, 2);
    for (int i = 0; i < count; ++i) {
        const double x = unit(random), y = unit(random);
        problem.inputs(i, 0) = x;
        problem.inputs(i, 1) = y;
        problem.labels.push_back(label_of(x, y, three_classes));
    }
    return problem;
}

Eigen::MatrixXd grid(int steps) {
    Eigen::MatrixXd points(steps * steps, 2);
    for (int i = 0; i < steps; ++i) {
        for (int j = 0; j < steps; ++j) {
            points(i * steps + j, 0) = -0.1 + 1.2 * i / (steps - 1);
            points(i * steps + j, 1) = -0.1 + 1.2 * j / (steps - 1);
        }
    }
    return points;
}

ForestOptions options(int trees, std::uint64_t seed = 1) {
    ForestOptions forest;
    forest.trees = trees;
    forest.seed = seed;
    return forest;
}

TEST(ClassifierTest, SingleClassNeedsNoForest) {
    Eigen::MatrixXd inputs(5, 2);
    inputs << 0, 0, 1, 1, 2, 2, 3, 3, 4, 4;
    const Classifier classifier = Classifier::train(inputs, {7, 7, 7, 7, 7}, options(10), 1);
    EXPECT_EQ(classifier.classes(), (std::vector<SetId>{7}));
    EXPECT_EQ(classifier.trees(), 0);
    EXPECT_EQ(classifier.forest().tree_count(), 0u);
    const double far[] = {-100.0, 100.0};
    EXPECT_EQ(classifier.predict(far, 2), 7u);
    EXPECT_EQ(classifier.predict(grid(3)), std::vector<SetId>(9, 7));
}

TEST(ClassifierTest, UntrainedClassifierRefusesToPredict) {
    const Classifier classifier;
    EXPECT_TRUE(classifier.classes().empty());
    EXPECT_EQ(classifier.trees(), 0);
    const double x[] = {0.0, 0.0};
    EXPECT_THROW(classifier.predict(x, 2), std::logic_error);
}

TEST(ClassifierTest, RejectsBadTrainingInput) {
    Eigen::MatrixXd inputs(3, 1);
    inputs << 0, 1, 2;
    EXPECT_THROW(Classifier::train(inputs, {1, 2}, options(5), 1), std::invalid_argument);
    EXPECT_THROW(Classifier::train(Eigen::MatrixXd(0, 1), {}, options(5), 1),
                 std::invalid_argument);
    EXPECT_THROW(Classifier::train(inputs, {1, 2, 1}, options(0), 1), std::invalid_argument);
}

TEST(ClassifierTest, SeparableOneDimensionalProblem) {
    Eigen::MatrixXd inputs(40, 1);
    std::vector<SetId> labels;
    for (int i = 0; i < 40; ++i) {
        inputs(i, 0) = i / 39.0;
        labels.push_back(i < 20 ? 12 : 4);
    }
    const Classifier classifier = Classifier::train(inputs, labels, options(25), 1);
    EXPECT_EQ(classifier.classes(), (std::vector<SetId>{4, 12}));
    EXPECT_EQ(classifier.trees(), 25);
    EXPECT_GT(classifier.forest().tree_count(), 0u);
    EXPECT_EQ(classifier.predict(inputs), labels);
    for (double x : {-5.0, 0.0, 0.1, 0.3}) {
        EXPECT_EQ(classifier.predict(&x, 1), 12u) << x;
    }
    for (double x : {0.7, 0.9, 1.0, 5.0}) {
        EXPECT_EQ(classifier.predict(&x, 1), 4u) << x;
    }
}

// The forest is sure far from the diagonal and unsure near it: the margins active exploration
// reads are smallest at the frontier, on average (a single point on it can still be unanimous).
TEST(ClassifierTest, VoteMarginsAreSmallestOnTheFrontier) {
    const Problem problem = diagonal_problem(400, false);
    const Classifier classifier = Classifier::train(problem.inputs, problem.labels, options(50), 1);
    const Eigen::MatrixXd points = grid(41);
    const std::vector<double> margins = classifier.vote_margins(points);
    ASSERT_EQ(margins.size(), static_cast<std::size_t>(points.rows()));
    double near_sum = 0.0, far_sum = 0.0;
    int near_count = 0, far_count = 0;
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
        const double margin = margins[static_cast<std::size_t>(i)];
        EXPECT_GE(margin, 0.0);
        EXPECT_LE(margin, 1.0);
        const double off = std::abs(points(i, 0) + points(i, 1) - 1.0);
        if (off < 0.05) {
            near_sum += margin;
            ++near_count;
        } else if (off > 0.4) {
            far_sum += margin;
            ++far_count;
        }
    }
    const double near_mean = near_sum / near_count;
    const double far_mean = far_sum / far_count;
    EXPECT_GT(far_mean, 0.9);
    EXPECT_LT(near_mean, far_mean - 0.3) << "near " << near_mean << ", far " << far_mean;
    Eigen::MatrixXd two(2, 2);
    two << 0.1, 0.1, 0.9, 0.9;
    const Classifier single = Classifier::train(two, {7, 7}, options(10), 1);
    EXPECT_EQ(single.vote_margins(two), (std::vector<double>{1.0, 1.0}));
    EXPECT_THROW((void)Classifier().vote_margins(two), std::logic_error);
}

TEST(ClassifierTest, DiagonalProblemIsMostlyRight) {
    const Problem problem = diagonal_problem(400, false);
    const Classifier classifier = Classifier::train(problem.inputs, problem.labels, options(50), 1);
    EXPECT_EQ(classifier.classes(), (std::vector<SetId>{3, 9}));
    // Far from the boundary, every answer must be right.
    const Eigen::MatrixXd points = grid(21);
    const auto predicted = classifier.predict(points);
    int checked = 0;
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
        const double x = points(i, 0), y = points(i, 1);
        if (std::abs(x + y - 1.0) < 0.25 || x < 0 || y < 0 || x > 1 || y > 1) continue;
        EXPECT_EQ(predicted[i], label_of(x, y, false)) << x << ", " << y;
        ++checked;
    }
    EXPECT_GT(checked, 150);
    // On the training points, a deep forest is almost always right.
    const auto training = classifier.predict(problem.inputs);
    int wrong = 0;
    for (std::size_t i = 0; i < training.size(); ++i) wrong += training[i] != problem.labels[i];
    EXPECT_LT(wrong, 20);
}

TEST(ClassifierTest, ThreeClassesAreAllPredicted) {
    const Problem problem = diagonal_problem(600, true);
    const Classifier classifier = Classifier::train(problem.inputs, problem.labels, options(40), 1);
    EXPECT_EQ(classifier.classes(), (std::vector<SetId>{3, 5, 9}));
    const double low[] = {0.1, 0.1}, middle[] = {0.7, 0.6}, corner[] = {0.95, 0.95};
    EXPECT_EQ(classifier.predict(low, 2), 3u);
    EXPECT_EQ(classifier.predict(middle, 2), 9u);
    EXPECT_EQ(classifier.predict(corner, 2), 5u);
}

TEST(ClassifierTest, SameSeedGivesTheSameForest) {
    const Problem problem = diagonal_problem(200, true);
    const Classifier first = Classifier::train(problem.inputs, problem.labels, options(20, 42), 1);
    const Classifier second = Classifier::train(problem.inputs, problem.labels, options(20, 42), 1);
    ASSERT_EQ(first.forest().tree_count(), 20u);
    EXPECT_EQ(first.forest(), second.forest());
    // Training with another seed in between must not disturb the next run with seed 42.
    const Classifier other = Classifier::train(problem.inputs, problem.labels, options(20, 7), 1);
    EXPECT_NE(other.forest(), first.forest());
    const Classifier third = Classifier::train(problem.inputs, problem.labels, options(20, 42), 1);
    EXPECT_EQ(first.forest(), third.forest());
}

TEST(ClassifierTest, RestoredForestPredictsTheSame) {
    const Problem problem = diagonal_problem(300, true);
    const Classifier original = Classifier::train(problem.inputs, problem.labels, options(30), 1);
    const Classifier restored = Classifier::restore(original.classes(), original.forest(), 2);
    EXPECT_EQ(restored.classes(), original.classes());
    EXPECT_EQ(restored.trees(), 30);
    const Eigen::MatrixXd points = grid(41);
    EXPECT_EQ(restored.predict(points), original.predict(points));
    EXPECT_EQ(restored.predict(problem.inputs), original.predict(problem.inputs));
    EXPECT_EQ(restored.forest(), original.forest());
}

TEST(ClassifierTest, RestoreSingleClass) {
    const Classifier restored = Classifier::restore({11}, DecisionForest{}, 2);
    EXPECT_EQ(restored.classes(), (std::vector<SetId>{11}));
    const double x[] = {1.0, 2.0};
    EXPECT_EQ(restored.predict(x, 2), 11u);
    EXPECT_EQ(Classifier::restore_opencv({11}, {}, 2).predict(x, 2), 11u);
}

// One tree over one input: x <= `threshold` votes for `below`, above for `above` (positions).
DecisionForest stumps(int count, double threshold, int below, int above) {
    DecisionForest forest;
    for (int t = 0; t < count; ++t)
        forest.add_tree({0, -1, -1}, {threshold, below * 1.0, above * 1.0}, 1, 2);
    return forest;
}

TEST(ClassifierTest, RestoreRejectsDamagedForests) {
    const DecisionForest good = stumps(2, 0.5, 0, 1);
    ASSERT_NO_THROW(Classifier::restore({3, 9}, good, 1));
    const auto rejected = [](std::vector<SetId> classes, const DecisionForest& forest,
                             std::size_t inputs) {
        EXPECT_THROW(Classifier::restore(std::move(classes), forest, inputs),
                     std::invalid_argument);
    };
    // The classes must be sorted, non-empty, one class has no forest, several need one.
    rejected({9, 3}, good, 1);
    rejected({}, good, 1);
    rejected({3}, good, 1);
    rejected({3, 9}, DecisionForest{}, 1);
    rejected({3, 9}, good, 0);
    // A leaf for a third class of two.
    DecisionForest damaged = good;
    damaged.nodes[2].value = 2;
    rejected({3, 9}, damaged, 1);
    // Nodes outside their tree, a split on a missing input, a threshold that is not a number.
    damaged = good;
    damaged.nodes[0].second = 7;
    rejected({3, 9}, damaged, 1);
    damaged = good;
    damaged.nodes[3].second = 1;
    damaged.nodes[3].input = 0;
    rejected({3, 9}, damaged, 1);
    damaged = good;
    damaged.nodes[0].input = 1;
    rejected({3, 9}, damaged, 1);
    damaged = good;
    damaged.nodes[0].value = std::nan("");
    rejected({3, 9}, damaged, 1);
    damaged = good;
    damaged.roots[1] = 2;  // the first tree cut short, the second one node too long
    rejected({3, 9}, damaged, 1);
    // add_tree refuses what is not a whole tree.
    DecisionForest forest;
    EXPECT_THROW(forest.add_tree({0, -1}, {0.5, 0}, 1, 2), std::invalid_argument);
    EXPECT_THROW(forest.add_tree({-1, -1}, {0, 0}, 1, 2), std::invalid_argument);
    EXPECT_THROW(forest.add_tree({0, -1, -1}, {0.5, 0}, 1, 2), std::invalid_argument);
    EXPECT_THROW(forest.add_tree({-2}, {0}, 1, 2), std::invalid_argument);
    EXPECT_THROW(forest.add_tree({-1}, {0.5}, 1, 2), std::invalid_argument);
    EXPECT_EQ(forest.tree_count(), 0u);
}

TEST(ClassifierTest, RestoreRejectsAForestForOtherClasses) {
    // A forest trained on three classes cannot answer for two.
    const Problem problem = diagonal_problem(300, true);
    const Classifier original = Classifier::train(problem.inputs, problem.labels, options(10), 1);
    EXPECT_THROW(Classifier::restore({3, 9}, original.forest(), 2), std::invalid_argument);
}

TEST(ClassifierTest, TrainingOnAnotherThreadGivesTheSameForest) {
    const Problem problem = diagonal_problem(200, true);
    const Classifier here = Classifier::train(problem.inputs, problem.labels, options(20, 5), 1);
    DecisionForest there, left, right;
    std::thread worker([&] {
        there = Classifier::train(problem.inputs, problem.labels, options(20, 5), 1).forest();
    });
    worker.join();
    ASSERT_EQ(there.tree_count(), 20u);
    EXPECT_EQ(there, here.forest());
    // And two threads at once agree too.
    std::thread a([&] {
        left = Classifier::train(problem.inputs, problem.labels, options(20, 5), 1).forest();
    });
    std::thread b([&] {
        right = Classifier::train(problem.inputs, problem.labels, options(20, 5), 1).forest();
    });
    a.join();
    b.join();
    EXPECT_EQ(left, here.forest());
    EXPECT_EQ(right, here.forest());
}

TEST(ClassifierTest, TheForestIsTheSameOnAnyThreadAndPartCount) {
    const Problem problem = diagonal_problem(300, true);
    ForestOptions forest = options(21, 9);
    forest.sub_forests = 1;
    const Classifier alone = Classifier::train(problem.inputs, problem.labels, forest, 1);
    EXPECT_EQ(alone.trees(), 21);
    for (int parts : {2, 3, 21, 40}) {
        for (unsigned threads : {1u, 2u, 3u, 0u}) {
            forest.sub_forests = parts;
            const Classifier parallel =
                Classifier::train(problem.inputs, problem.labels, forest, threads);
            EXPECT_EQ(parallel.forest(), alone.forest()) << parts << " parts, " << threads;
        }
    }
    forest.sub_forests = 0;
    EXPECT_THROW(Classifier::train(problem.inputs, problem.labels, forest, 1),
                 std::invalid_argument);
}

TEST(ClassifierTest, EachTreeHasItsOwnSeed) {
    // The first ten trees of a forest of twenty are the forest of ten of the same seed, and no
    // two trees are the same.
    const Problem problem = diagonal_problem(200, true);
    const DecisionForest ten =
        Classifier::train(problem.inputs, problem.labels, options(10, 42), 2).forest();
    const DecisionForest twenty =
        Classifier::train(problem.inputs, problem.labels, options(20, 42), 2).forest();
    ASSERT_EQ(twenty.tree_count(), 20u);
    EXPECT_TRUE(std::equal(ten.nodes.begin(), ten.nodes.end(), twenty.nodes.begin()));
    const auto tree = [&](std::size_t t) {
        return std::vector<DecisionForest::Node>(
            twenty.nodes.begin() + twenty.roots[t],
            twenty.nodes.begin() + static_cast<std::ptrdiff_t>(twenty.tree_end(t)));
    };
    for (std::size_t t = 1; t < 20; ++t) EXPECT_NE(tree(t), tree(t - 1)) << t;
}

TEST(ClassifierTest, VotesAreCountedOverTheTrees) {
    // Stumps at x = 0.5: `low` trees say 3 below and 9 above, `high` trees the reverse.
    const auto predicted = [](int low, int high, double x) {
        DecisionForest forest = stumps(low, 0.5, 0, 1);
        for (int t = 0; t < high; ++t) forest.add_tree({0, -1, -1}, {0.5, 1, 0}, 1, 2);
        return Classifier::restore({3, 9}, std::move(forest), 1).predict(&x, 1);
    };
    EXPECT_EQ(predicted(2, 0, 0.1), 3u);
    EXPECT_EQ(predicted(0, 2, 0.1), 9u);
    // Three votes beat two.
    EXPECT_EQ(predicted(3, 2, 0.1), 3u);
    EXPECT_EQ(predicted(3, 2, 0.9), 9u);
    EXPECT_EQ(predicted(2, 3, 0.1), 9u);
    // Two against two: the smaller set id. A value on the threshold goes below.
    EXPECT_EQ(predicted(2, 2, 0.1), 3u);
    EXPECT_EQ(predicted(2, 2, 0.9), 3u);
    EXPECT_EQ(predicted(3, 0, 0.5), 3u);
    EXPECT_EQ(predicted(3, 0, std::nextafter(0.5, 1.0)), 9u);
}

// OpenCV's text of a forest, from a version 2 model file of the step example (one input, two
// skills, three trees in two sub-forests).
std::string opencv_text() {
    const std::filesystem::path file = std::filesystem::path(COCOTTE_CORE_TEST_DATA_DIR) / ".." /
                                       ".." / "fuzz" / "corpus" / "model" / "v2-step-3-trees.json";
    std::ifstream in(file);
    const nlohmann::json document = nlohmann::json::parse(in);
    return document.at("groups").at(0).at("forests").at(0).get<std::string>();
}

// Damaged forests that OpenCV's reader accepted and then read outside its arrays with: each
// must be refused on restore.
TEST(ClassifierTest, RestoreRejectsOpenCvForestsItWouldHaveMisread) {
    const std::string text = opencv_text();
    ASSERT_NO_THROW(Classifier::restore_opencv({3, 9}, {text}, 1));
    const auto rejected = [](const std::string& forest, std::size_t inputs = 1) {
        EXPECT_THROW(Classifier::restore_opencv({3, 9}, {forest}, inputs), std::invalid_argument);
    };
    const auto replaced = [&](const std::string& from, const std::string& to) {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        std::string damaged = text;
        if (at != std::string::npos) damaged.replace(at, from.size(), to);
        return damaged;
    };
    rejected("this is not a forest");
    rejected("{}");
    rejected("");
    rejected(text.substr(0, text.size() / 2));
    EXPECT_THROW(Classifier::restore_opencv({9, 3}, {text}, 1), std::invalid_argument);
    EXPECT_THROW(Classifier::restore_opencv({3}, {text}, 1), std::invalid_argument);
    EXPECT_THROW(Classifier::restore_opencv({3, 9}, {}, 1), std::invalid_argument);
    // A tree whose nodes are renamed away.
    rejected(replaced("\"nodes\"", "\"nod1es\""));
    // A split on an input that does not exist.
    rejected(replaced("\"var\": 0", "\"var\": 7"));
    // A forest over one input read for a model of three.
    rejected(text, 3);
    // A tree cut after a split: the split's second child is missing.
    {
        nlohmann::json document = nlohmann::json::parse(text);
        auto& nodes = document["trees"][0]["nodes"];
        ASSERT_GE(nodes.size(), 3u);
        nodes.erase(nodes.size() - 1);
        rejected(document.dump());
    }
    // No training parameters: OpenCV would have written back a file it cannot read.
    rejected(replaced("\"training_params\"", "\"traileng_params\""));
    // A threshold beyond a float.
    {
        nlohmann::json document = nlohmann::json::parse(text);
        document["trees"][0]["nodes"][0]["splits"][0]["le"] = 5e101;
        rejected(document.dump());
    }
    // A key twice in one node: OpenCV read the first, a JSON library the last.
    rejected(replaced("\"norm_class_idx\": 0", "\"norm_class_idx\": 5, \"norm_class_idx\": 0"));
    // A class label beyond the classes.
    rejected(replaced("\"value\": 0", "\"value\": 2"));
    // More trees announced than given.
    {
        nlohmann::json document = nlohmann::json::parse(text);
        document["ntrees"] = 4;
        rejected(document.dump());
    }
    // The same document re-encoded by another writer is still accepted.
    EXPECT_NO_THROW(Classifier::restore_opencv({3, 9}, {nlohmann::json::parse(text).dump()}, 1));
    // Of two sub-forests, the damaged one is named.
    try {
        Classifier::restore_opencv({3, 9}, {text, "{}"}, 1);
        ADD_FAILURE() << "a damaged sub-forest was accepted";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("sub-forest 1"), std::string::npos)
            << error.what();
    }
}

// OpenCV compared float(x) with a float threshold: for every double x, x <= t says the same.
TEST(ClassifierTest, AFloatThresholdBecomesTheDoubleThatComparesAlike) {
    std::mt19937_64 random(3);
    std::vector<float> thresholds = {0.0f,
                                     -0.0f,
                                     1.0f,
                                     -1.0f,
                                     0.1f,
                                     std::numeric_limits<float>::max(),
                                     -std::numeric_limits<float>::max(),
                                     std::numeric_limits<float>::denorm_min(),
                                     std::numeric_limits<float>::min()};
    std::uniform_real_distribution<float> any(-10.0f, 10.0f);
    for (int i = 0; i < 2000; ++i) thresholds.push_back(any(random));
    for (float c : thresholds) {
        const double t = float_threshold_as_double(c);
        ASSERT_LE(static_cast<float>(t), c) << c;
        ASSERT_GT(static_cast<float>(std::nextafter(t, HUGE_VAL)), c) << c;
        // Doubles around c and around the next float up.
        const double next = std::nextafter(c, std::numeric_limits<float>::infinity());
        for (double base : {static_cast<double>(c), next, t}) {
            double x = base;
            for (int step = 0; step < 3; ++step) x = std::nextafter(x, -HUGE_VAL);
            for (int step = 0; step < 7; ++step, x = std::nextafter(x, HUGE_VAL)) {
                EXPECT_EQ(static_cast<float>(x) <= c, x <= t) << c << " at " << x;
            }
        }
    }
}

// A split OpenCV wrote as "gt" (inverted) sent a value <= its threshold to the second child.
TEST(ClassifierTest, AnInvertedOpenCvSplitSendsValuesAtOrBelowToTheSecondChild) {
    const std::string text = opencv_text();
    nlohmann::json document = nlohmann::json::parse(text);
    for (auto& tree : document["trees"]) {
        for (auto& node : tree["nodes"]) {
            if (!node.contains("splits")) continue;
            auto& split = node["splits"][0];
            split["gt"] = split["le"];
            split.erase("le");
        }
    }
    const Classifier plain = Classifier::restore_opencv({3, 9}, {text}, 1);
    const Classifier inverted = Classifier::restore_opencv({3, 9}, {document.dump()}, 1);
    // Every split turned round: the stumps' votes swap sides wherever a tree has one split.
    const DecisionForest& a = plain.forest();
    const DecisionForest& b = inverted.forest();
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    int checked = 0;
    for (double x = 0.0; x < 40.0; x += 0.25) {
        for (std::size_t t = 0; t < a.tree_count(); ++t) {
            if (a.tree_end(t) - a.tree_begin(t) != 3) continue;  // only the one-split trees
            const DecisionForest::Node& split = a.nodes[a.tree_begin(t)];
            const double mirror =
                x <= split.value ? std::nextafter(split.value, HUGE_VAL) : split.value;
            EXPECT_EQ(a.leaf(t, &x).value, b.leaf(t, &mirror).value) << x;
            ++checked;
        }
    }
    EXPECT_GT(checked, 0);
}

TEST(RegressionForestTest, FitsAStepAndIsSeeded) {
    // y = 1 below x = 0.5, 3 above, with a second input that carries nothing.
    std::mt19937 random(8);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::MatrixXd inputs(200, 2);
    Eigen::VectorXd values(200);
    for (int i = 0; i < 200; ++i) {
        inputs(i, 0) = unit(random);
        inputs(i, 1) = unit(random);
        values[i] = inputs(i, 0) < 0.5 ? 1.0 : 3.0;
    }
    const RegressionForest forest = RegressionForest::train(inputs, values, options(20, 3));
    EXPECT_EQ(forest.trees(), 20);
    EXPECT_GE(forest.leaves(), 40u);  // at least the two sides in every tree
    Eigen::MatrixXd points(2, 2);
    points << 0.2, 0.7, 0.8, 0.1;
    const Eigen::VectorXd predicted = forest.predict(points);
    EXPECT_NEAR(predicted[0], 1.0, 1e-12);
    EXPECT_NEAR(predicted[1], 3.0, 1e-12);
    EXPECT_EQ(RegressionForest::train(inputs, values, options(20, 3)).predict(inputs),
              forest.predict(inputs));
    values[7] = std::nan("");
    EXPECT_THROW(RegressionForest::train(inputs, values, options(20, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace cocotte
