// The learner's options, and the record of how a model or trace was learned that both files keep.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <cocotte/distance_options.hpp>
#include <cocotte/fit.hpp>

namespace cocotte {

// Which learner runs: the paper's COCOTTE (closest-first merging, then artifact elimination) or
// the authors' later COCOTTE+ (point stealing over trees of submodels, no artifact elimination;
// ../shared/docs/VARIANTS.md, section A). Both end with the same classifier.
enum class LearnMode { cocotte, cocotte_plus };

// "cocotte" and "cocotte-plus", as the command line and the files spell them.
std::string to_string(LearnMode mode);
std::optional<LearnMode> parse_learn_mode(const std::string& text);

// How many times COCOTTE+ goes over its pairs. The authors' loop makes one pass (VARIANTS.md
// A.3.5), whose result need not be a fixed point: a pair refused early can fit once the trees
// have changed. `until_stable` repeats whole passes until one changes nothing -- a deviation
// from the authors (D.5). It ends: a merge lowers |L| and never raises the total cost, a steal
// lowers the total cost.
enum class PlusPasses { once, until_stable };

// "once" and "until-stable", as the command line and the files spell them.
std::string to_string(PlusPasses passes);
std::optional<PlusPasses> parse_plus_passes(const std::string& text);

// The deepest forest `--forest-depth` accepts: far beyond any tree a few thousand points grow.
inline constexpr int kMaxForestDepth = 64;

// The range `--precision-scale` accepts: a tighter band than a thousandth of the precision, or
// a looser one than ten times it, says more about the data's precision than about the learner.
inline constexpr double kMinPrecisionScale = 0.001;
inline constexpr double kMaxPrecisionScale = 10.0;

// Learning in batches (../shared/docs/VARIANTS.md, section B): the rows in file order, batch k
// taking the next ones (the authors' executable takes them from the end of the file). COCOTTE
// rolls old merges back where new points come close (B.2), COCOTTE+ adds the points and reruns
// stealing over all pairs (B.1). One batch is learning in one go.
struct BatchOptions {
    std::size_t count = 1;  // --batches K: K batches of floor(n / K) rows, the rest in the last
    std::size_t every = 0;  // --batches-every N: N rows a batch, the rest in the last; 0: `count`

    bool one_go() const { return every == 0 && count == 1; }
};

// The end (one past the last row) of every batch over `points` rows, in order. Throws
// std::invalid_argument when a batch would be empty (more batches than points).
std::vector<std::size_t> batch_ends(std::size_t points, const BatchOptions& batches);

// Every default of the learner lives here: the command line, the studio and the files take them
// from this struct.
struct LearnOptions {
    LearnMode mode = LearnMode::cocotte;
    PlusPasses plus_passes = PlusPasses::once;  // COCOTTE+ only
    DistanceOptions distance;
    std::uint64_t forest_seed = 1;  // the classifier's random forest
    int trees = 100;
    // How many threads may train the classifier's sub-forests at once; 0: as many as the
    // hardware has. How the work runs, not what it gives: the model is the same on any count,
    // so it is not recorded in the files.
    unsigned threads = 0;
    // The largest depth of the forest's trees; 0 is the authors' setting, twice the number of
    // inputs.
    int forest_depth = 0;
    bool reference_fit = false;   // every LP on all points, from scratch (the baseline)
    bool artifact_filter = true;  // the authors' cheap pre-check before trying to dissolve
    // The learner explains a point when its error is within this many times its precision
    // (README, "Precision scale"); 1 is the paper's rule. Below 1, the stored models keep a
    // margin inside the band that the held-out points, which the training points do not
    // cover, need. Evaluating a model always uses the data's own precision.
    double precision_scale = 1.0;
    // The neighbour rule (README, "Neighbour rule"): k >= 1 lets the skill explaining most of a
    // query's k nearest training points override the forest where its vote margin is at most
    // `neighbour_margin`, or where the forest's skill explains none of them; 0 predicts with the
    // forest alone (the paper). The default, 5 at 0.5, missed fewer held-out arm-2016 values
    // and pusher-table ones than the forest alone in every measurement (QUALITY.md).
    std::size_t neighbours = 5;
    double neighbour_margin = 0.5;
    BatchOptions batches;
    // Outliers (README, "Outliers"): found after merging when asked (the observer gets them), and
    // left out of the classifier and the skills when dropped (dropping implies finding).
    bool find_outliers = false;
    bool drop_outliers = false;
    std::size_t outlier_max_points = 5;  // "a few": the largest set whose points can be outliers
    std::shared_ptr<LpBackend> backend;  // GLPK when empty
};

// The paper's COCOTTE (`--paper`): `options` with every setting that changes what is learned
// or predicted put back to the paper's (where the paper leaves a choice open, the authors'
// code's: ALGORITHM.md, README "The algorithm's open choices"): COCOTTE's merging and artifact
// elimination in one go, L1 over inputs and outputs, the authors' forest depth and artifact
// filter, the data's own precision, no outliers dropped, the forest alone to predict. The
// seeds, the trees, the threads, the fit's path (reference or active set: the same answer) and
// outlier reporting are kept.
LearnOptions paper_options(LearnOptions options = {});
// True when `options` are the paper's on every setting paper_options() puts back.
bool follows_paper(const LearnOptions& options);

// A registered scene and the parameter values it generated the points with.
struct SceneRecord {
    std::string name;
    std::map<std::string, double> parameters;
};

// How a run was learned, for the record in its model and trace files (the LP backend is not
// recorded: files are only written by runs on GLPK).
struct LearnRecord {
    LearnOptions options;
    std::optional<SceneRecord> scene;  // empty when the points came from a file
};

}  // namespace cocotte
