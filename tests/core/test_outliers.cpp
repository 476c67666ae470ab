// Outliers (README, "Outliers"): on two planes with four gross outliers injected, exactly those
// are found, every larger set refuses them, and dropping them gives the skills of the clean data.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>

#include "../support/datasets.hpp"

namespace cocotte {
namespace {

using test_support::piecewise_with_outliers;

class OutlierReports final : public LearnObserver {
  public:
    void outliers_found(const OutlierReport& report) override { reports.push_back(report); }
    std::vector<OutlierReport> reports;
};

LearnOptions options_for(LearnMode mode) {
    LearnOptions options;
    options.mode = mode;
    options.trees = 10;
    return options;
}

std::vector<PointIndex> reported_points(const OutlierReport& report) {
    std::vector<PointIndex> points;
    for (const Outlier& outlier : report.outliers) points.push_back(outlier.point);
    return points;
}

// The dataset without the injected points: what dropping them should learn.
Dataset without_outliers(const test_support::PiecewiseWithOutliers& dirty) {
    std::vector<PointIndex> kept;
    for (PointIndex p = 0; p < dirty.data.size(); ++p) {
        if (!std::binary_search(dirty.outliers.begin(), dirty.outliers.end(), p)) kept.push_back(p);
    }
    return dirty.data.subset(kept);
}

class OutliersInBothModes : public ::testing::TestWithParam<LearnMode> {};

TEST_P(OutliersInBothModes, AreExactlyTheInjectedPointsAndEveryLargerSetRefusesThem) {
    const auto dirty = piecewise_with_outliers();
    LearnOptions options = options_for(GetParam());
    options.find_outliers = true;
    OutlierReports observer;
    const Model model = learn(dirty.data, options, &observer);
    ASSERT_EQ(observer.reports.size(), 1u);
    const OutlierReport& report = observer.reports.front();
    EXPECT_EQ(report.max_points, LearnOptions{}.outlier_max_points);
    EXPECT_FALSE(report.dropped);
    EXPECT_EQ(reported_points(report), dirty.outliers);
    // Kept: the sets that hold them are still skills of the model.
    std::size_t larger_skills = 0;
    for (const Skill& skill : model.groups[0].skills) {
        if (skill.points.size() > report.max_points) ++larger_skills;
    }
    ASSERT_GT(larger_skills, 0u);
    for (const Outlier& outlier : report.outliers) {
        EXPECT_TRUE(std::find(report.sets.begin(), report.sets.end(), outlier.set) !=
                    report.sets.end());
        ASSERT_EQ(outlier.refusals.size(), larger_skills) << "point " << outlier.point;
        for (std::size_t r = 0; r < outlier.refusals.size(); ++r) {
            const OutlierRefusal& refusal = outlier.refusals[r];
            if (r > 0) {
                EXPECT_LE(outlier.refusals[r - 1].distance, refusal.distance);
            }
            ASSERT_EQ(refusal.complexities.size(), 1u);
            EXPECT_EQ(refusal.complexities[0].outcome,
                      UnionComplexity::Outcome::unexplained_within_budget);
            // 6 off a plane whose points sit within a quarter of the precision.
            EXPECT_GT(refusal.errors[0], 100.0);
        }
    }
}

TEST_P(OutliersInBothModes, DroppedTheyLeaveTheSkillsOfTheCleanData) {
    const auto dirty = piecewise_with_outliers();
    const Model clean = learn(without_outliers(dirty), options_for(GetParam()));
    LearnOptions options = options_for(GetParam());
    options.drop_outliers = true;
    OutlierReports observer;
    const Model dropped = learn(dirty.data, options, &observer);
    ASSERT_EQ(observer.reports.size(), 1u);
    EXPECT_TRUE(observer.reports[0].dropped);
    EXPECT_EQ(reported_points(observer.reports[0]), dirty.outliers);
    EXPECT_EQ(dropped.groups[0].skills.size(), clean.groups[0].skills.size());
    std::size_t points = 0;
    for (const Skill& skill : dropped.groups[0].skills) {
        points += skill.points.size();
        for (PointIndex p : dirty.outliers) {
            EXPECT_FALSE(std::binary_search(skill.points.begin(), skill.points.end(), p));
        }
    }
    EXPECT_EQ(points, dirty.data.size() - dirty.outliers.size());
    // The classifier knows only the skills left.
    EXPECT_EQ(dropped.groups[0].classifier.classes().size(), dropped.groups[0].skills.size());
    EXPECT_NE(dropped.options.find("drop_outliers=yes"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Modes, OutliersInBothModes,
                         ::testing::Values(LearnMode::cocotte, LearnMode::cocotte_plus),
                         [](const auto& info) {
                             return info.param == LearnMode::cocotte ? "Cocotte" : "CocottePlus";
                         });

TEST(Outliers, FindingThemLeavesTheModelAsItWas) {
    const auto dirty = piecewise_with_outliers();
    const LearnOptions plain = options_for(LearnMode::cocotte);
    LearnOptions finding = plain;
    finding.find_outliers = true;
    EXPECT_EQ(model_to_json(learn(dirty.data, plain)), model_to_json(learn(dirty.data, finding)));
}

TEST(Outliers, TwoPointsAreTooFewHereForTheOutliersVouchForEachOther) {
    // Far from every inlier, the four merge among themselves: 4 points of one output always fit
    // a cubic in one input (complexity 4 <= the parts' sum). That set of 4 is not "a few" when
    // a few is 2, so nothing is found: why the default is 5.
    const auto dirty = piecewise_with_outliers();
    LearnOptions options = options_for(LearnMode::cocotte);
    options.find_outliers = true;
    options.outlier_max_points = 2;
    OutlierReports observer;
    const Model model = learn(dirty.data, options, &observer);
    ASSERT_EQ(observer.reports.size(), 1u);
    EXPECT_TRUE(observer.reports[0].outliers.empty());
    bool outliers_together = false;
    for (const Skill& skill : model.groups[0].skills) {
        outliers_together |= skill.points == dirty.outliers;
    }
    EXPECT_TRUE(outliers_together);
}

TEST(Outliers, ASetOfNoPointsIsRefused) {
    LearnOptions options = options_for(LearnMode::cocotte);
    options.find_outliers = true;
    options.outlier_max_points = 0;
    EXPECT_THROW(learn(piecewise_with_outliers().data, options), std::invalid_argument);
}

}  // namespace
}  // namespace cocotte
