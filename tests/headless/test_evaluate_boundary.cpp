// `cocotte evaluate` and `cocotte learn` agree on points that lie exactly on, or within an ulp
// of, the edge of their precision, as the worst points of every Chebyshev fit do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

// One CSV row of a dataset with input x, output y and y's precision, as text (the doubles
// the CLI reads back exactly).
struct Row {
    std::string x;
    std::string y;
    std::string precision;
};

double number(const std::string& text) {
    return std::strtod(text.c_str(), nullptr);
}

struct Learned {
    nlohmann::json model;
    std::size_t errors = 0;
};

// Learns `rows` and evaluates the model on the same rows; expects one skill over every point
// (so learn called every point explained by it, whatever the classifier does).
Learned learn_and_evaluate(const std::string& name, const std::vector<Row>& rows) {
    const ScratchDir scratch("evaluate-boundary-" + name);
    std::string csv = "x, y, y_prec\n";
    for (const Row& row : rows) csv += row.x + ", " + row.y + ", " + row.precision + "\n";
    write_text(scratch / "data.csv", csv);
    write_text(scratch / "structure.txt", "x\ny y_prec\n\ny\n");
    const std::string data = "--data " + quote(scratch / "data.csv") + " --structure " +
                             quote(scratch / "structure.txt");
    const CliResult learned =
        run_cli("learn " + data + " -o " + quote(scratch / "model.json"), scratch);
    EXPECT_EQ(learned.exit_code, 0) << learned.err;
    Learned result;
    result.model = nlohmann::json::parse(read_text(scratch / "model.json"));
    const auto& skills = result.model.at("groups").at(0).at("skills");
    EXPECT_EQ(skills.size(), 1u) << result.model.dump();
    EXPECT_EQ(skills.at(0).at("points").size(), rows.size());
    const CliResult evaluated = run_cli(
        "evaluate --model " + quote(scratch / "model.json") + " " + data + " --json", scratch);
    EXPECT_EQ(evaluated.exit_code, 0) << evaluated.err;
    const auto scores = nlohmann::json::parse(evaluated.out);
    const auto& dimension = scores.at("groups").at(0).at("dimensions").at(0);
    EXPECT_EQ(dimension.at("points").get<std::size_t>(), rows.size());
    result.errors = dimension.at("errors").get<std::size_t>();
    return result;
}

// Whether some point lies beyond the bare precision of the learned constant c,
// |c - y| > precision: the comparison evaluate made before it used the learner's rule.
bool some_point_beyond_bare_precision(const nlohmann::json& model, const std::vector<Row>& rows) {
    const auto& form = model.at("groups").at(0).at("skills").at(0).at("models").at(0);
    EXPECT_EQ(form.at("degree").get<int>(), 0);
    const double constant = form.at("coefficients").at(0).get<double>();
    for (const Row& row : rows) {
        if (std::abs(constant - number(row.y)) > number(row.precision)) return true;
    }
    return false;
}

// The minimax constant of {0, 2} with precision 1 is 1: both points exactly on the edge.
TEST(EvaluateBoundary, PointsExactlyOnAConstantFitsEdgeAreNoErrors) {
    const std::vector<Row> rows = {{"0", "0", "1"}, {"1", "2", "1"}};
    const Learned learned = learn_and_evaluate("exact", rows);
    EXPECT_EQ(learned.model["groups"][0]["skills"][0]["models"][0]["coefficients"][0], 1.0);
    EXPECT_EQ(learned.errors, 0u);
}

// Precisions of half the spread: the constant's rounding puts one point an ulp beyond it.
TEST(EvaluateBoundary, PointsAnUlpBeyondAConstantFitsEdgeAreNoErrors) {
    const std::vector<std::vector<Row>> cases = {
        {{"0", "1.2572030410805404", "0.10296564456352064"},
         {"1", "1.4631343302075817", "0.10296564456352064"}},
        {{"0", "-0.8953817265409114", "0.23039423480695034"},
         {"1", "-0.43459325692701073", "0.23039423480695034"}},
    };
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const Learned learned = learn_and_evaluate("ulp-" + std::to_string(k), cases[k]);
        EXPECT_TRUE(some_point_beyond_bare_precision(learned.model, cases[k]))
            << "case " << k << " no longer tests the edge: " << learned.model.dump();
        EXPECT_EQ(learned.errors, 0u) << "case " << k;
    }
}

// Residuals alternating +p, -p about a line: the minimax line has every point on its edge
// (evaluate counted 1 and 2 of these points as errors before it used the learner's rule).
TEST(EvaluateBoundary, PointsOnALinearFitsEdgeAreNoErrors) {
    const std::vector<Row> four = {
        {"0", "0.25", "0.25"}, {"1", "0.75", "0.25"}, {"2", "2.25", "0.25"}, {"3", "2.75", "0.25"}};
    EXPECT_EQ(learn_and_evaluate("line-4", four).errors, 0u);
    std::vector<Row> six;
    for (int x = 0; x < 6; ++x) {
        const double y = 0.7 * x + (x % 2 ? 0.05 : -0.05);
        char text[32];
        std::snprintf(text, sizeof text, "%.17g", y);
        six.push_back({std::to_string(x), text, "0.05"});
    }
    EXPECT_EQ(learn_and_evaluate("line-6", six).errors, 0u);
}

}  // namespace
}  // namespace cocotte::testing
