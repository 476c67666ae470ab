// Tests of the domain classifier: training, determinism, serialisation and restore.
#include <cocotte/classifier.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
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
    EXPECT_TRUE(classifier.serialized_forests().empty());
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
    EXPECT_FALSE(classifier.serialized_forests().empty());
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
    ASSERT_FALSE(first.serialized_forests().empty());
    EXPECT_EQ(first.serialized_forests(), second.serialized_forests());
    // Training with another seed in between must not disturb the next run with seed 42.
    Classifier::train(problem.inputs, problem.labels, options(20, 7), 1);
    const Classifier third = Classifier::train(problem.inputs, problem.labels, options(20, 42), 1);
    EXPECT_EQ(first.serialized_forests(), third.serialized_forests());
}

TEST(ClassifierTest, RestoredForestPredictsTheSame) {
    const Problem problem = diagonal_problem(300, true);
    const Classifier original = Classifier::train(problem.inputs, problem.labels, options(30), 1);
    const std::vector<std::string> text = original.serialized_forests();
    ASSERT_EQ(text.size(), 2u);
    const Classifier restored = Classifier::restore(original.classes(), text, 2);
    EXPECT_EQ(restored.classes(), original.classes());
    EXPECT_EQ(restored.trees(), original.trees());
    const Eigen::MatrixXd points = grid(41);
    EXPECT_EQ(restored.predict(points), original.predict(points));
    EXPECT_EQ(restored.predict(problem.inputs), original.predict(problem.inputs));
    // Serialising the restored forest gives the same text again.
    EXPECT_EQ(restored.serialized_forests(), text);
}

TEST(ClassifierTest, RestoreSingleClass) {
    const Classifier restored = Classifier::restore({11}, "", 2);
    EXPECT_EQ(restored.classes(), (std::vector<SetId>{11}));
    const double x[] = {1.0, 2.0};
    EXPECT_EQ(restored.predict(x, 2), 11u);
}

TEST(ClassifierTest, RestoreRejectsGarbage) {
    const Problem problem = diagonal_problem(100, false);
    const Classifier original = Classifier::train(problem.inputs, problem.labels, options(5), 1);
    const std::string text = original.serialized_forests().at(0);
    EXPECT_THROW(Classifier::restore({3, 9}, "this is not a forest", 2), std::invalid_argument);
    EXPECT_THROW(Classifier::restore({3, 9}, "{}", 2), std::invalid_argument);
    EXPECT_THROW(Classifier::restore({3, 9}, "", 2), std::invalid_argument);
    EXPECT_THROW(Classifier::restore({3, 9}, text.substr(0, text.size() / 2), 2),
                 std::invalid_argument);
    // The classes must be sorted, non-empty, and one class has no forest.
    EXPECT_THROW(Classifier::restore({9, 3}, text, 2), std::invalid_argument);
    EXPECT_THROW(Classifier::restore({}, text, 2), std::invalid_argument);
    EXPECT_THROW(Classifier::restore({3}, text, 2), std::invalid_argument);
}

TEST(ClassifierTest, RestoreRejectsAForestForOtherClasses) {
    // A forest trained on three classes cannot answer for two.
    const Problem problem = diagonal_problem(300, true);
    const Classifier original = Classifier::train(problem.inputs, problem.labels, options(10), 1);
    bool threw = false;
    try {
        const Classifier restored = Classifier::restore({3, 9}, original.serialized_forests(), 2);
        // If accepted, every prediction must at least be one of the given classes.
        for (SetId id : restored.predict(grid(11))) EXPECT_TRUE(id == 3 || id == 9) << id;
    } catch (const std::invalid_argument&) {
        threw = true;
    }
    EXPECT_TRUE(threw) << "a forest for 3 classes must not restore with 2";
}

TEST(ClassifierTest, TrainingOnAnotherThreadGivesTheSameForest) {
    const Problem problem = diagonal_problem(200, true);
    const Classifier here = Classifier::train(problem.inputs, problem.labels, options(20, 5), 1);
    std::vector<std::string> there;
    std::thread worker([&] {
        there = Classifier::train(problem.inputs, problem.labels, options(20, 5), 1)
                    .serialized_forests();
    });
    worker.join();
    ASSERT_FALSE(there.empty());
    EXPECT_EQ(there, here.serialized_forests());
    // And two threads at once agree too.
    std::vector<std::string> left, right;
    std::thread a([&] {
        left = Classifier::train(problem.inputs, problem.labels, options(20, 5), 1)
                   .serialized_forests();
    });
    std::thread b([&] {
        right = Classifier::train(problem.inputs, problem.labels, options(20, 5), 1)
                    .serialized_forests();
    });
    a.join();
    b.join();
    EXPECT_EQ(left, here.serialized_forests());
    EXPECT_EQ(right, here.serialized_forests());
}

// The number of trees OpenCV's serialisation of one sub-forest holds.
int trees_in(const std::string& forest) {
    return nlohmann::json::parse(forest).at("ntrees");
}

TEST(ClassifierTest, SubForestsAreTheSameOnAnyThreadCount) {
    const Problem problem = diagonal_problem(300, true);
    ForestOptions forest = options(21, 9);
    forest.sub_forests = 3;
    const Classifier alone = Classifier::train(problem.inputs, problem.labels, forest, 1);
    const std::vector<std::string> texts = alone.serialized_forests();
    ASSERT_EQ(texts.size(), 3u);
    EXPECT_EQ(alone.trees(), 21);
    for (const std::string& text : texts) EXPECT_EQ(trees_in(text), 7);
    // Each sub-forest has its own seed.
    EXPECT_NE(texts[0], texts[1]);
    EXPECT_NE(texts[1], texts[2]);
    for (unsigned threads : {2u, 3u, 4u, 0u}) {
        const Classifier parallel =
            Classifier::train(problem.inputs, problem.labels, forest, threads);
        EXPECT_EQ(parallel.serialized_forests(), texts) << threads << " threads";
        EXPECT_EQ(parallel.predict(grid(21)), alone.predict(grid(21))) << threads << " threads";
    }
}

TEST(ClassifierTest, TreesAreSharedOutAmongTheSubForests) {
    const Problem problem = diagonal_problem(100, false);
    ForestOptions forest = options(5);
    const Classifier five = Classifier::train(problem.inputs, problem.labels, forest, 2);
    ASSERT_EQ(five.serialized_forests().size(), 2u);
    EXPECT_EQ(trees_in(five.serialized_forests()[0]), 3);
    EXPECT_EQ(trees_in(five.serialized_forests()[1]), 2);
    // Fewer trees than sub-forests: one sub-forest per tree.
    const Classifier one = Classifier::train(problem.inputs, problem.labels, options(1), 2);
    EXPECT_EQ(one.serialized_forests().size(), 1u);
    EXPECT_EQ(one.trees(), 1);
    forest.sub_forests = 0;
    EXPECT_THROW(Classifier::train(problem.inputs, problem.labels, forest, 1),
                 std::invalid_argument);
}

TEST(ClassifierTest, TheFirstSubForestIsTheForestOfTheSeed) {
    // So a classifier of one sub-forest is the single forest a seed always gave.
    const Problem problem = diagonal_problem(200, true);
    ForestOptions whole = options(10, 42);
    whole.sub_forests = 1;
    ForestOptions halves = options(20, 42);
    const std::vector<std::string> one =
        Classifier::train(problem.inputs, problem.labels, whole, 1).serialized_forests();
    const std::vector<std::string> two =
        Classifier::train(problem.inputs, problem.labels, halves, 2).serialized_forests();
    ASSERT_EQ(one.size(), 1u);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0], one[0]);
}

TEST(ClassifierTest, VotesAreSummedOverSubForests) {
    // Two forests that disagree everywhere: `low` says 3 below x = 0.5 and 9 above, `high` the
    // reverse. Every tree of either is sure far from the boundary.
    Eigen::MatrixXd inputs(40, 1);
    std::vector<SetId> low_labels, high_labels;
    for (int i = 0; i < 40; ++i) {
        inputs(i, 0) = i / 39.0;
        low_labels.push_back(i < 20 ? 3 : 9);
        high_labels.push_back(i < 20 ? 9 : 3);
    }
    const auto forest_of = [&](const std::vector<SetId>& labels, int trees) {
        ForestOptions forest = options(trees, 11);
        forest.sub_forests = 1;
        const std::vector<std::string> texts =
            Classifier::train(inputs, labels, forest, 1).serialized_forests();
        EXPECT_EQ(texts.size(), 1u);
        return texts.at(0);
    };
    const std::string low3 = forest_of(low_labels, 3), low2 = forest_of(low_labels, 2);
    const std::string high3 = forest_of(high_labels, 3), high2 = forest_of(high_labels, 2);
    const double left = 0.1, right = 0.9;
    const auto predicted = [&](const std::vector<std::string>& forests, double x) {
        return Classifier::restore({3, 9}, forests, 1).predict(&x, 1);
    };
    ASSERT_EQ(predicted({low2}, left), 3u);
    ASSERT_EQ(predicted({high2}, left), 9u);
    // Three votes beat two, in either order of the sub-forests.
    EXPECT_EQ(predicted({low3, high2}, left), 3u);
    EXPECT_EQ(predicted({high2, low3}, left), 3u);
    EXPECT_EQ(predicted({low3, high2}, right), 9u);
    EXPECT_EQ(predicted({low2, high3}, left), 9u);
    EXPECT_EQ(predicted({high3, low2}, right), 3u);
    // Two against two: the smaller set id.
    EXPECT_EQ(predicted({low2, high2}, left), 3u);
    EXPECT_EQ(predicted({high2, low2}, right), 3u);
    // One sub-forest of a damaged pair is named.
    try {
        Classifier::restore({3, 9}, std::vector<std::string>{low2, "{}"}, 1);
        ADD_FAILURE() << "a damaged sub-forest was accepted";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("sub-forest 1"), std::string::npos)
            << error.what();
    }
    EXPECT_THROW(Classifier::restore({3, 9}, std::vector<std::string>{}, 1), std::invalid_argument);
}

// Damaged forests that OpenCV's reader accepts and then reads outside its arrays with: each
// must be refused on restore, before predict() or write() can see it.
TEST(ClassifierTest, RestoreRejectsForestsOpenCvWouldMisread) {
    const Problem problem = diagonal_problem(200, false);
    const Classifier original = Classifier::train(problem.inputs, problem.labels, options(3), 1);
    const std::string text = original.serialized_forests().at(0);
    ASSERT_NO_THROW(Classifier::restore({3, 9}, text, 2));
    const auto replaced = [&](const std::string& from, const std::string& to) {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        std::string damaged = text;
        if (at != std::string::npos) damaged.replace(at, from.size(), to);
        return damaged;
    };
    // A tree whose nodes are renamed away: OpenCV makes a root of index -1.
    EXPECT_THROW(Classifier::restore({3, 9}, replaced("\"nodes\"", "\"nod1es\""), 2),
                 std::invalid_argument);
    // A split on an input that does not exist.
    EXPECT_THROW(Classifier::restore({3, 9}, replaced("\"var\": 0", "\"var\": 7"), 2),
                 std::invalid_argument);
    // A forest over two inputs read for a model of three.
    EXPECT_THROW(Classifier::restore({3, 9}, text, 3), std::invalid_argument);
    // A tree cut after a split: the split's second child is missing.
    {
        nlohmann::json document = nlohmann::json::parse(text);
        auto& nodes = document["trees"][0]["nodes"];
        ASSERT_GE(nodes.size(), 3u);
        nodes.erase(nodes.size() - 1);
        EXPECT_THROW(Classifier::restore({3, 9}, document.dump(), 2), std::invalid_argument);
    }
    // No training parameters: OpenCV would write back a file it cannot read.
    EXPECT_THROW(
        Classifier::restore({3, 9}, replaced("\"training_params\"", "\"traileng_params\""), 2),
        std::invalid_argument);
    // A threshold beyond a float: OpenCV would keep infinity and write ".Inf", not JSON.
    {
        nlohmann::json document = nlohmann::json::parse(text);
        document["trees"][0]["nodes"][0]["splits"][0]["le"] = 5e101;
        EXPECT_THROW(Classifier::restore({3, 9}, document.dump(), 2), std::invalid_argument);
    }
    // A key twice in one node: OpenCV would read the first, a JSON library the last.
    EXPECT_THROW(
        Classifier::restore(
            {3, 9},
            replaced("\"norm_class_idx\": 0", "\"norm_class_idx\": 5, \"norm_class_idx\": 0"), 2),
        std::invalid_argument);
    // More trees announced than given.
    {
        nlohmann::json document = nlohmann::json::parse(text);
        document["ntrees"] = 4;
        EXPECT_THROW(Classifier::restore({3, 9}, document.dump(), 2), std::invalid_argument);
    }
    // The same document re-encoded by another writer is still accepted.
    EXPECT_NO_THROW(Classifier::restore({3, 9}, nlohmann::json::parse(text).dump(), 2));
}

}  // namespace
}  // namespace cocotte
