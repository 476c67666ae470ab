// `cocotte sweep` (learning curves) and `cocotte evaluate --list-errors`: the subset rule, the
// baselines on data with known answers, runs.csv the same on any number of jobs, the summary's
// arithmetic, resuming, bad usage, and the classifier / model misses.
#include <gtest/gtest.h>

#include <cmath>
#include <cocotte/fit.hpp>
#include <cocotte/io.hpp>
#include <cocotte/run/sweep.hpp>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

const std::string kStepData = test_support::step_data_file();
const std::string kStepStructure = test_support::step_structure_file();

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> fields;
        std::istringstream row(line);
        for (std::string field; std::getline(row, field, ',');) {
            const auto begin = field.find_first_not_of(' ');
            fields.push_back(begin == std::string::npos ? "" : field.substr(begin));
        }
        if (!line.empty() && line.back() == ',') fields.push_back("");
        rows.push_back(fields);
    }
    return rows;
}

// The runs file without its last column (wall seconds).
std::string without_wall_time(const std::string& text) {
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
}

std::string small_sweep(const std::string& folder, const std::string& extra = "") {
    return "sweep --data " + quote(kStepData) + " --structure " + quote(kStepStructure) +
           " --test " + quote(kStepData) + " --test-structure " + quote(kStepStructure) +
           " --points 10,20 --repeats 2 --seed 7 --variant 'euclidean=--metric euclidean'"
           " --baseline nearest-neighbour --baseline global-polynomial"
           " --baseline forest-regression -o " +
           quote(folder) + (extra.empty() ? "" : " " + extra);
}

// A dataset of one input x and one output y (precision 0.01) from the given rows.
Dataset one_output(const std::vector<std::pair<double, double>>& rows) {
    std::string text = "x, y\n";
    for (const auto& [x, y] : rows) text += format_double(x) + ", " + format_double(y) + "\n";
    return make_dataset(parse_structure("x\ny 0.01\n\ny\n", "s.txt"), parse_csv(text, "d.csv"));
}

// ---- the subset rule ----

TEST(SweepSubset, SameSeedSizeAndRepeatGiveTheSameRows) {
    const std::uint64_t seed = run::subset_seed(1, 50, 3);
    EXPECT_EQ(seed, run::subset_seed(1, 50, 3));
    EXPECT_EQ(run::subset_rows(seed, 50, 300), run::subset_rows(seed, 50, 300));
}

TEST(SweepSubset, AnotherRepeatOrSeedGivesOtherRows) {
    const auto rows = run::subset_rows(run::subset_seed(1, 50, 3), 50, 300);
    EXPECT_NE(rows, run::subset_rows(run::subset_seed(1, 50, 4), 50, 300));
    EXPECT_NE(rows, run::subset_rows(run::subset_seed(2, 50, 3), 50, 300));
    EXPECT_NE(run::subset_seed(1, 50, 3), run::subset_seed(1, 51, 3));
}

TEST(SweepSubset, RowsAreDistinctSortedAndWithinRange) {
    for (std::size_t repeat = 1; repeat <= 20; ++repeat) {
        const auto rows = run::subset_rows(run::subset_seed(5, 37, repeat), 37, 40);
        ASSERT_EQ(rows.size(), 37u);
        EXPECT_EQ(std::set<PointIndex>(rows.begin(), rows.end()).size(), 37u);
        EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
        EXPECT_LT(rows.back(), 40u);
    }
    const auto all = run::subset_rows(9, 40, 40);
    EXPECT_EQ(all.front(), 0u);
    EXPECT_EQ(all.back(), 39u);
    EXPECT_THROW(run::subset_rows(9, 41, 40), std::invalid_argument);
}

// ---- the baselines ----

TEST(SweepBaseline, NearestNeighbourPredictsTheNearestTrainingRowOnScaledInputs) {
    const Dataset training = one_output({{0.0, 1.0}, {1.0, 2.0}, {3.0, 5.0}});
    Eigen::MatrixXd test(3, 1);
    test << 0.4, 0.6, 2.9;
    const run::BaselineFit fit =
        run::fit_baseline(run::Baseline::nearest_neighbour, training, test);
    EXPECT_EQ(fit.models, 3u);
    EXPECT_EQ(fit.complexity, std::vector<std::int64_t>{3});
    EXPECT_EQ(fit.predictions(0, 0), 1.0);
    EXPECT_EQ(fit.predictions(1, 0), 2.0);
    EXPECT_EQ(fit.predictions(2, 0), 5.0);
}

TEST(SweepBaseline, NearestNeighbourScalesEachInputByItsRange) {
    // a spans 1000, b spans 1.
    const Dataset training = make_dataset(parse_structure("a\nb\ny 0.01\n\ny\n", "s.txt"),
                                          parse_csv("a, b, y\n0, 0, 1\n1000, 1, 2\n", "d.csv"));
    Eigen::MatrixXd test(1, 2);
    // Scaled (0.4, 0.9): nearer the second row; unscaled, a alone would pick the first.
    test << 400.0, 0.9;
    const auto fit = run::fit_baseline(run::Baseline::nearest_neighbour, training, test);
    EXPECT_EQ(fit.predictions(0, 0), 2.0);
}

TEST(SweepBaseline, GlobalPolynomialOnExactQuadraticDataHasItsComplexityAndNoError) {
    std::vector<std::pair<double, double>> rows;
    for (int i = 0; i < 20; ++i) {
        const double x = -1.0 + 0.1 * i;
        rows.emplace_back(x, 0.5 - 2.0 * x + 3.0 * x * x);
    }
    const Dataset training = one_output(rows);
    const run::BaselineFit fit =
        run::fit_baseline(run::Baseline::global_polynomial, training, training.inputs);
    EXPECT_EQ(fit.models, 1u);
    EXPECT_EQ(fit.complexity, std::vector<std::int64_t>{3});  // degree 2 in one input: 2 * 1 + 1
    EXPECT_GT(fit.lp_solves, 0u);
    for (Eigen::Index i = 0; i < training.inputs.rows(); ++i) {
        EXPECT_NEAR(fit.predictions(i, 0), training.outputs(i, 0), 0.01) << "row " << i;
    }
}

// No polynomial of degree 2 or less follows a sine within 0.01: the fallback is the best
// L-infinity fit of degree 2, found by one fit of that degree (its LPs counted once), after the
// optimum fits of degrees 0 and 1 that refused.
TEST(SweepBaseline, GlobalPolynomialFitsItsLastDegreeOnceWhenNoDegreeExplains) {
    std::vector<std::pair<double, double>> rows;
    for (int i = 0; i < 40; ++i) {
        const double x = -1.0 + 0.05 * i;
        rows.emplace_back(x, std::sin(6.0 * x));
    }
    const Dataset training = one_output(rows);
    std::vector<PointIndex> points(training.size());
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = static_cast<PointIndex>(i);
    FitCounters counters;
    const FitContext context{make_glpk_backend(), false, &counters};
    for (int degree = 0; degree < 2; ++degree) {
        const Family family{degree, degree == 0 ? std::vector<int>{} : std::vector<int>{0}};
        const FitResult refused =
            fit_family(training, 0, points, family, {}, FitGoal::optimum, context);
        ASSERT_EQ(refused.status, FitResult::Status::cannot_explain) << "degree " << degree;
    }
    const FitResult best =
        fit_family(training, 0, points, Family{2, {0}}, {}, FitGoal::best, context);
    ASSERT_EQ(best.status, FitResult::Status::cannot_explain);

    const run::BaselineFit fit =
        run::fit_baseline(run::Baseline::global_polynomial, training, training.inputs);
    EXPECT_EQ(fit.complexity, std::vector<std::int64_t>{3});  // degree 2 in one input
    EXPECT_EQ(fit.lp_solves, counters.lp_solves.load());
    const Eigen::VectorXd expected = best.form.evaluate(training.inputs);
    for (Eigen::Index i = 0; i < training.inputs.rows(); ++i) {
        EXPECT_EQ(fit.predictions(i, 0), expected[i]) << "row " << i;
    }
}

// On arm-2016's subset n = 200, repeat 4 (seed 1), the first LP of z's degree-2 fit (the 26
// spread points of the active set on 25 nearly dependent columns) stalls GLPK's dual simplex;
// the primal simplex from a fresh basis solves it. Before the simplex's iterations were bounded
// by the LP's size, the two dual attempts ran 200 000 iterations each, seconds of CPU time.
TEST(SweepBaseline, GlobalPolynomialOnANearlySingularFirstLpTakesUnderACpuSecond) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset all = test_support::arm_dataset();
    const Dataset training =
        all.subset(run::subset_rows(run::subset_seed(1, 200, 4), 200, all.size()));
    std::vector<PointIndex> points(training.size());
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = static_cast<PointIndex>(i);
    std::vector<int> varying;
    for (Eigen::Index j = 0; j < training.inputs.cols(); ++j) {
        if (training.inputs.col(j).maxCoeff() > training.inputs.col(j).minCoeff()) {
            varying.push_back(static_cast<int>(j));
        }
    }
    ASSERT_EQ(varying.size(), 6u);
    const std::size_t z = 2;
    ASSERT_EQ(training.output_names[z], "z");
    FitCounters counters;
    const FitContext context{make_glpk_backend(), false, &counters};
    const std::clock_t start = std::clock();
    const FitResult result =
        fit_family(training, z, points, Family{2, varying}, {}, FitGoal::best, context);
    const double cpu_seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    EXPECT_EQ(result.status, FitResult::Status::cannot_explain);
    EXPECT_NEAR(result.max_error, 2.63027, 1e-5);
    EXPECT_LT(cpu_seconds, 1.0);
}

TEST(SweepBaseline, ForestRegressionOnConstantDataHasNoError) {
    std::vector<std::pair<double, double>> rows;
    for (int i = 0; i < 30; ++i) rows.emplace_back(0.1 * i, 0.75);
    const Dataset training = one_output(rows);
    Eigen::MatrixXd test(3, 1);
    test << -1.0, 1.55, 10.0;
    const run::BaselineFit fit =
        run::fit_baseline(run::Baseline::forest_regression, training, test);
    EXPECT_EQ(fit.models, 1u);
    ASSERT_EQ(fit.complexity.size(), 1u);
    EXPECT_GE(fit.complexity[0], 100);  // at least a leaf per tree
    for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(fit.predictions(i, 0), 0.75, 1e-6);
}

// ---- the runs file ----

TEST(SweepRunsFile, RoundTripsAndNamesTheLineAndFieldOfABadValue) {
    run::RunRow row{"default", 10, 2, 123, 3, {4}, {0.25}, 17, 0.5};
    const std::string text = run::runs_header({"y"}) + run::format_run_row(row);
    const run::RunsTable table = run::parse_runs_file(text, "runs.csv");
    ASSERT_EQ(table.rows.size(), 1u);
    EXPECT_EQ(run::format_run_row(table.rows[0]), run::format_run_row(row));
    // An append cut short by a kill is left out.
    EXPECT_EQ(run::parse_runs_file(text + "default,10,3", "runs.csv").rows.size(), 1u);
    try {
        run::parse_runs_file(text + "default,10,3,1,1,4,1.5,0,0\n", "runs.csv");
        FAIL() << "an error rate of 1.5 was read";
    } catch (const InputError& error) {
        EXPECT_EQ(error.file(), "runs.csv");
        EXPECT_EQ(error.line(), 3u);
        EXPECT_EQ(error.field(), "y_error_rate");
    }
    EXPECT_THROW(run::parse_runs_file(text + run::format_run_row(row), "runs.csv"), InputError);
    EXPECT_THROW(run::parse_runs_file("variant,n\n", "runs.csv"), InputError);
}

// ---- the command ----

TEST(SweepCli, RunsFileIsTheSameOnOneAndTwoJobsAndTheSummaryAgrees) {
    ScratchDir scratch;
    const CliResult one = run_cli(small_sweep(scratch / "one", "--jobs 1"), scratch);
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const CliResult two = run_cli(small_sweep(scratch / "two", "--jobs 2"), scratch);
    ASSERT_EQ(two.exit_code, 0) << two.err;
    const std::string runs = read_text(scratch / "one/runs.csv");
    EXPECT_EQ(without_wall_time(runs), without_wall_time(read_text(scratch / "two/runs.csv")));

    const auto rows = csv_rows(runs);
    ASSERT_EQ(rows.size(), 1u + 5 * 2 * 2);  // 5 variants x 2 sizes x 2 repeats
    EXPECT_EQ(rows[0][0], "variant");
    EXPECT_EQ(rows[1][0], "default");
    EXPECT_EQ(rows[5][0], "euclidean");
    EXPECT_EQ(rows[9][0], "nearest-neighbour");
    EXPECT_EQ(rows[17][0], "forest-regression");
    EXPECT_EQ(rows[1][1] + "/" + rows[1][2], "10/1");
    EXPECT_EQ(rows[2][1] + "/" + rows[2][2], "10/2");
    EXPECT_EQ(rows[3][1] + "/" + rows[3][2], "20/1");
    EXPECT_EQ(rows[9][4], "10");  // nearest neighbour: one model per stored point
    EXPECT_EQ(rows[1][3], std::to_string(run::subset_seed(7, 10, 1)));

    // summary.csv: per variant and n the mean and sample standard deviation of each column.
    const auto summary = csv_rows(read_text(scratch / "one/summary.csv"));
    ASSERT_EQ(summary.size(), 1u + 5 * 2);
    const std::vector<std::string> header = summary[0];
    for (std::size_t s = 1; s < summary.size(); ++s) {
        std::vector<const std::vector<std::string>*> members;
        for (std::size_t r = 1; r < rows.size(); ++r) {
            if (rows[r][0] == summary[s][0] && rows[r][1] == summary[s][1])
                members.push_back(&rows[r]);
        }
        ASSERT_EQ(members.size(), 2u);
        EXPECT_EQ(summary[s][2], "2");
        // runs.csv columns 4.. (models, y_complexity, y_error_rate, lp_solves, wall_seconds)
        for (std::size_t c = 4; c < rows[0].size(); ++c) {
            const double a = std::stod((*members[0])[c]);
            const double b = std::stod((*members[1])[c]);
            const double mean = (a + b) / 2.0;
            const double sd = std::sqrt(((a - mean) * (a - mean) + (b - mean) * (b - mean)) / 1.0);
            const std::size_t at = 3 + 2 * (c - 4);
            EXPECT_EQ(header[at], rows[0][c] + "_mean");
            EXPECT_NEAR(std::stod(summary[s][at]), mean, 1e-12 * (1 + std::abs(mean)));
            EXPECT_NEAR(std::stod(summary[s][at + 1]), sd, 1e-9 * (1 + sd));
        }
    }
}

TEST(SweepCli, RerunSkipsFinishedRunsAndRefusesOtherOptions) {
    ScratchDir scratch;
    const CliResult first = run_cli(small_sweep(scratch / "dir", "--jobs 2"), scratch);
    ASSERT_EQ(first.exit_code, 0) << first.err;
    EXPECT_NE(first.err.find("20 to do"), std::string::npos) << first.err;
    const std::string runs = read_text(scratch / "dir/runs.csv");
    const CliResult again = run_cli(small_sweep(scratch / "dir", "--jobs 1"), scratch);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_NE(again.err.find("20 already done, 0 to do"), std::string::npos) << again.err;
    EXPECT_EQ(read_text(scratch / "dir/runs.csv"), runs);  // wall times too: nothing recomputed

    // Rows lost (an interrupted sweep): only those are learned again.
    std::string cut = runs.substr(0, runs.find("forest-regression"));
    write_text(scratch / "dir/runs.csv", cut);
    const CliResult rest = run_cli(small_sweep(scratch / "dir"), scratch);
    ASSERT_EQ(rest.exit_code, 0) << rest.err;
    EXPECT_NE(rest.err.find("16 already done, 4 to do"), std::string::npos) << rest.err;
    EXPECT_EQ(without_wall_time(read_text(scratch / "dir/runs.csv")), without_wall_time(runs));

    const CliResult other =
        run_cli("sweep --data " + quote(kStepData) + " --structure " + quote(kStepStructure) +
                    " --test " + quote(kStepData) + " --test-structure " + quote(kStepStructure) +
                    " --points 10,30 --repeats 2 --seed 7 --variant 'euclidean=--metric euclidean'"
                    " --baseline nearest-neighbour --baseline global-polynomial"
                    " --baseline forest-regression -o " +
                    quote(scratch / "dir"),
                scratch);
    EXPECT_EQ(other.exit_code, 1);
    EXPECT_NE(other.err.find("--points was '10,20' there and is '10,30' now"), std::string::npos)
        << other.err;

    write_text(scratch / "dir/runs.csv", runs + "default,10,9,1,x,1,0,1,0\n");
    const CliResult damaged = run_cli(small_sweep(scratch / "dir"), scratch);
    EXPECT_EQ(damaged.exit_code, 1);
    EXPECT_NE(damaged.err.find("runs.csv"), std::string::npos) << damaged.err;
    EXPECT_NE(damaged.err.find("runs.csv:22: models: "), std::string::npos) << damaged.err;
}

TEST(SweepCli, BadUsageNamesTheOption) {
    ScratchDir scratch;
    const std::string base = "sweep --data " + quote(kStepData) + " --structure " +
                             quote(kStepStructure) + " --test " + quote(kStepData) +
                             " --test-structure " + quote(kStepStructure) + " -o out";
    // A value the command checks itself exits 1, as `learn --points 0` does (README).
    for (const std::string points : {"0", "ten", "10,", "10,10"}) {
        const CliResult bad = run_cli(base + " --points " + quote(points), scratch);
        EXPECT_EQ(bad.exit_code, 1) << points;
        EXPECT_NE(bad.err.find("--points"), std::string::npos) << bad.err;
    }
    const CliResult too_many = run_cli(base + " --points 41", scratch);
    EXPECT_EQ(too_many.exit_code, 1);
    EXPECT_NE(too_many.err.find("more than the 40 rows"), std::string::npos) << too_many.err;

    const CliResult baseline = run_cli(base + " --points 10 --baseline nearest-neighbor", scratch);
    EXPECT_EQ(baseline.exit_code, 2);
    EXPECT_NE(baseline.err.find("did you mean nearest-neighbour?"), std::string::npos)
        << baseline.err;

    const CliResult option = run_cli(base + " --points 10 --variant 'fast=--tress 10'", scratch);
    EXPECT_EQ(option.exit_code, 2);
    EXPECT_NE(option.err.find("--variant fast: unknown option '--tress'"), std::string::npos)
        << option.err;
    EXPECT_NE(option.err.find("did you mean --trees?"), std::string::npos) << option.err;

    const CliResult value = run_cli(base + " --points 10 --variant 'few=--trees 0'", scratch);
    EXPECT_EQ(value.exit_code, 1);
    EXPECT_NE(value.err.find("--variant few: --trees must be"), std::string::npos) << value.err;

    const auto other = scratch.write("other.csv", "x, z, z_prec\n0.1, 0.2, 0.05\n");
    const auto other_structure = scratch.write("other.txt", "x\nz z_prec\n\nz\n");
    const CliResult columns = run_cli(
        "sweep --data " + quote(kStepData) + " --structure " + quote(kStepStructure) + " --test " +
            quote(other) + " --test-structure " + quote(other_structure) + " --points 10 -o out",
        scratch);
    EXPECT_EQ(columns.exit_code, 1);
    EXPECT_NE(columns.err.find(other.string()), std::string::npos) << columns.err;
    EXPECT_NE(columns.err.find("differ"), std::string::npos) << columns.err;
    EXPECT_FALSE(std::filesystem::exists(scratch / "out/runs.csv"));
}

// ---- evaluate --list-errors ----

TEST(EvaluateListErrors, TellsClassifierMissesFromModelMisses) {
    ScratchDir scratch;
    const std::string model = scratch / "step.model.json";
    ASSERT_EQ(run_cli("learn --data " + quote(kStepData) + " --structure " + quote(kStepStructure) +
                          " -o " + quote(model),
                      scratch)
                  .exit_code,
              0);
    // The high skill's value at x = 0.75, from the model itself.
    const auto query = scratch.write("query.csv", "x\n0.75\n0.25\n");
    ASSERT_EQ(run_cli("predict --model " + quote(model) + " --data " + quote(query) + " -o " +
                          quote(scratch / "p.csv"),
                      scratch)
                  .exit_code,
              0);
    const auto predicted = csv_rows(read_text(scratch / "p.csv"));
    ASSERT_EQ(predicted.size(), 3u);
    const std::string high = predicted[1][1];
    const std::string low_skill = predicted[2][2];
    const std::string high_skill = predicted[1][2];
    ASSERT_NE(low_skill, high_skill);
    // Line 2: the high value where the low skill applies (a classifier miss); line 3: a value
    // no skill explains (a model miss); line 4: explained.
    const auto test =
        scratch.write("test.csv", "x, y, y_prec\n0.25, " + high + ", 0.05\n0.25, 5, 0.05\n0.75, " +
                                      high + ", 0.05\n");
    const CliResult result =
        run_cli("evaluate --model " + quote(model) + " --data " + quote(test) + " --structure " +
                    quote(kStepStructure) + " --list-errors " + quote(scratch / "errors.csv"),
                scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.out.find("misses of y: 1 classifier, 1 model"), std::string::npos)
        << result.out;
    const auto errors = csv_rows(read_text(scratch / "errors.csv"));
    ASSERT_EQ(errors.size(), 3u);
    EXPECT_EQ(errors[0][0], "line");
    EXPECT_EQ(errors[1][0], "2");
    EXPECT_EQ(errors[1][2], "y");
    EXPECT_EQ(errors[1][3], low_skill);
    EXPECT_EQ(errors[1][8], high_skill);
    EXPECT_EQ(errors[1][9], "classifier");
    EXPECT_EQ(errors[2][0], "3");
    EXPECT_EQ(errors[2][5], "5");
    EXPECT_EQ(errors[2][8], "");
    EXPECT_EQ(errors[2][9], "model");
}

}  // namespace
}  // namespace cocotte::testing
