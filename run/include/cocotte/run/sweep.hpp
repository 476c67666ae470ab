// Learning curves (`cocotte sweep`): which training rows one run learns from, the baselines
// measured beside COCOTTE, and the runs file a sweep folder keeps (read back on resume).
// A run is one (variant, n, repeat): reproducible alone from its subset seed.
#pragma once

#include <Eigen/Core>
#include <cocotte/dataset.hpp>
#include <cocotte/ids.hpp>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cocotte::run {

// The subset seed of run (n, repeat) of a sweep seeded `seed`: SplitMix64's finaliser over the
// three values in turn, so two runs differing in any of them draw unrelated rows.
std::uint64_t subset_seed(std::uint64_t seed, std::size_t n, std::size_t repeat);

// `n` distinct rows of `total` (n <= total), drawn by a partial Fisher-Yates shuffle of
// 0..total-1 driven by std::mt19937_64 seeded with `subset_seed`, then sorted: the subset keeps
// the file's row order. Throws std::invalid_argument when n > total.
std::vector<PointIndex> subset_rows(std::uint64_t subset_seed, std::size_t n, std::size_t total);

// The baselines a sweep measures beside COCOTTE, in the order they are listed.
enum class Baseline { nearest_neighbour, global_polynomial, forest_regression };

// "nearest-neighbour", "global-polynomial", "forest-regression".
std::vector<std::string> baseline_names();
std::string to_string(Baseline baseline);
std::optional<Baseline> parse_baseline(const std::string& name);

// The global polynomial: the least degree, up to this cap, whose polynomials in every input that
// varies on the training points explain them all (complexity N * d + 1), and with fewer
// coefficients than points; when none does, the best L-infinity fit of the last degree tried.
inline constexpr int kGlobalPolynomialDegreeCap = 2;

// A baseline learned on `training` and its predictions of `test_inputs` (rows x the training's
// inputs, in its order).
struct BaselineFit {
    // The pieces the predictor chooses between: the stored points for nearest neighbour, 1 for
    // the polynomial and the forest.
    std::size_t models = 0;
    // Per output of the training data, in its order: stored points (nearest neighbour), the
    // polynomial's complexity N * d + 1, the forest's leaves summed over its trees.
    std::vector<std::int64_t> complexity;
    Eigen::MatrixXd predictions;  // test points x outputs
    std::uint64_t lp_solves = 0;
};

BaselineFit fit_baseline(Baseline baseline, const Dataset& training,
                         const Eigen::MatrixXd& test_inputs);

// One row of a sweep's runs file.
struct RunRow {
    std::string variant;
    std::size_t n = 0;
    std::size_t repeat = 0;  // 1-based
    std::uint64_t seed = 0;  // the subset seed
    std::size_t models = 0;
    std::vector<std::int64_t> complexity;  // per output
    std::vector<double> error_rate;        // per output, in [0, 1]
    std::uint64_t lp_solves = 0;
    double wall_seconds = 0.0;
};

struct RunsTable {
    std::vector<std::string> outputs;
    std::vector<RunRow> rows;
};

// `variant,n,repeat,seed,models,` then `<output>_complexity,<output>_error_rate` per output,
// then `lp_solves,wall_seconds`, and a line end.
std::string runs_header(const std::vector<std::string>& outputs);
// One line, ended; numbers as format_double writes them.
std::string format_run_row(const RunRow& row);

// A runs file as format_run_row writes it (LF or CRLF). A last line without a line end is an
// append cut short by a kill and is left out. Throws InputError naming `file_name`, the line and
// the field for anything else: a wrong header, a missing or extra field, a bad number, a run
// listed twice.
RunsTable parse_runs_file(const std::string& text, const std::string& file_name);

// Per variant and n, in the order they first appear in `rows`: the count of runs, then the
// mean and the sample standard deviation (0 for one run) of models, each output's complexity
// and error rate, LP solves and wall seconds.
std::string format_summary(const RunsTable& runs);
// The sample mean and standard deviation (n - 1 in the denominator; 0 for one value), as
// summary.csv and the learning curves give them.
std::pair<double, double> mean_and_sd(const std::vector<double>& values);

}  // namespace cocotte::run

namespace cocotte::run {

// A sweep folder's sweep.txt: the options that decide every run's row, as `cocotte sweep`
// wrote them. `sweep-run DIR K` and `sweep --collect DIR` read the sweep from it alone, so a
// job needs nothing but the folder. Values are kept as text; the sweep command checks them.
struct SweepManifest {
    std::string data;  // absolute paths
    std::string structure;
    std::string test;
    std::string test_structure;
    std::string points;
    std::string repeats;
    std::string seed;
    std::vector<std::string> variants;   // NAME=LEARN OPTIONS, in the sweep's order
    std::vector<std::string> baselines;  // names, in the sweep's order
};

// `cocotte-sweep 1`, then one `--NAME VALUE` line per option: the seven single ones in the
// order above, then the variants, then the baselines.
std::string format_sweep_manifest(const SweepManifest& manifest);

// A manifest as format_sweep_manifest writes it (LF or CRLF). Throws InputError naming
// `file_name`, the line and the option for a wrong first line, an unknown or repeated option, an
// empty value, or a single option missing (line 0).
SweepManifest parse_sweep_manifest(const std::string& text, const std::string& file_name);

}  // namespace cocotte::run
