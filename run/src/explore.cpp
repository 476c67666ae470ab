// Active exploration: the rounds, the two ways of choosing a round's experiments, and the curve
// and data files an exploration writes.
#include <cocotte/run/explore.hpp>

#include <cocotte/cancelled.hpp>
#include <cocotte/io.hpp>
#include <cocotte/run/evaluation.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/sweep.hpp>
#include <cocotte/scenes/uniform_source.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace cocotte::run {
namespace {

// What each seed of a round is for: the round's draws come from unrelated streams.
enum class Draw : std::size_t { candidates = 1, noise = 2 };

std::uint64_t round_seed(std::uint64_t seed, std::size_t round, Draw draw) {
    return subset_seed(seed, round, static_cast<std::size_t>(draw));
}

Eigen::MatrixXd draw_inputs(const std::vector<scenes::InputRange>& ranges, std::size_t count,
                            std::uint64_t seed) {
    scenes::UniformSource source(seed);
    Eigen::MatrixXd inputs(static_cast<Eigen::Index>(count),
                           static_cast<Eigen::Index>(ranges.size()));
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        for (std::size_t j = 0; j < ranges.size(); ++j) {
            inputs(i, static_cast<Eigen::Index>(j)) = source.between(ranges[j].min, ranges[j].max);
        }
    }
    return inputs;
}

Eigen::RowVectorXd scaled(const Eigen::RowVectorXd& row,
                          const std::vector<scenes::InputRange>& ranges) {
    Eigen::RowVectorXd out(row.size());
    for (Eigen::Index j = 0; j < row.size(); ++j) {
        const scenes::InputRange& range = ranges[static_cast<std::size_t>(j)];
        out[j] = (row[j] - range.min) / (range.max - range.min);
    }
    return out;
}

// The least vote margin over the output groups, per candidate.
std::vector<double> least_margins(const Model& model, const Eigen::MatrixXd& candidates) {
    std::vector<double> least(static_cast<std::size_t>(candidates.rows()), 1.0);
    for (const GroupModel& group : model.groups) {
        const std::vector<double> margins = group.classifier.vote_margins(candidates);
        for (std::size_t i = 0; i < least.size(); ++i) least[i] = std::min(least[i], margins[i]);
    }
    return least;
}

// The rows of `candidates` the frontier strategy takes, in the order taken (see explore.hpp).
std::vector<Eigen::Index> frontier_choice(const Model& model, const Eigen::MatrixXd& known,
                                          const Eigen::MatrixXd& candidates, std::size_t count,
                                          const std::vector<scenes::InputRange>& ranges) {
    const std::vector<double> margins = least_margins(model, candidates);
    std::vector<double> nearest = nearest_scaled_distances(candidates, known, ranges);
    std::vector<bool> taken(margins.size(), false);
    std::vector<Eigen::Index> chosen;
    const double dimensions = static_cast<double>(ranges.size());
    for (std::size_t k = 0; k < count; ++k) {
        const double known_points = static_cast<double>(known.rows()) + static_cast<double>(k);
        const double spacing = std::pow(1.0 / known_points, 1.0 / dimensions);
        double best_score = -1.0;
        std::size_t best = 0;
        for (std::size_t i = 0; i < margins.size(); ++i) {
            if (taken[i]) continue;
            const double score =
                (1.0 - margins[i] + kFrontierFloor) * std::min(1.0, nearest[i] / spacing);
            if (score > best_score) {  // strict: ties go to the earlier candidate
                best_score = score;
                best = i;
            }
        }
        taken[best] = true;
        chosen.push_back(static_cast<Eigen::Index>(best));
        const Eigen::RowVectorXd picked = scaled(candidates.row(chosen.back()), ranges);
        for (std::size_t i = 0; i < margins.size(); ++i) {
            const double distance =
                (scaled(candidates.row(static_cast<Eigen::Index>(i)), ranges) - picked).norm();
            nearest[i] = std::min(nearest[i], distance);
        }
    }
    return chosen;
}

void append(Dataset& data, const Dataset& more) {
    if (data.size() == 0) {
        data = more;
        return;
    }
    const Eigen::Index rows = data.inputs.rows();
    const Eigen::Index added = more.inputs.rows();
    data.inputs.conservativeResize(rows + added, Eigen::NoChange);
    data.outputs.conservativeResize(rows + added, Eigen::NoChange);
    data.precisions.conservativeResize(rows + added, Eigen::NoChange);
    data.inputs.bottomRows(added) = more.inputs;
    data.outputs.bottomRows(added) = more.outputs;
    data.precisions.bottomRows(added) = more.precisions;
}

class StopWhen final : public LearnObserver {
  public:
    explicit StopWhen(const std::atomic<bool>& cancel) : cancel_(cancel) {}
    bool records_merge_models() override { return false; }
    bool cancel_requested() override { return cancel_.load(); }

  private:
    const std::atomic<bool>& cancel_;
};

// Learns everything run so far from scratch and scores it; false when cancelled.
bool learn_round(ExploreProgress& progress, ExploreRound round, const Dataset& test,
                 const LearnOptions& options, const std::atomic<bool>& cancel) {
    StopWhen stop(cancel);
    try {
        LearnedRun learned = learn_run(SourceData{progress.data, nullptr, std::nullopt}, options,
                                       &stop, TraceRecording::skip);
        progress.model = std::move(learned.model);
    } catch (const LearnCancelled&) {
        return false;
    }
    const Model& model = *progress.model;
    round.experiments = progress.data.size();
    round.complexity.assign(model.output_names.size(), 0);
    round.error_rate.assign(model.output_names.size(), 0.0);
    for (const GroupScore& group : score_model(model, test, test.inputs, "the test set")) {
        round.models += group.models;
        for (const DimensionScore& dimension : group.dimensions) {
            const auto at =
                std::find(model.output_names.begin(), model.output_names.end(), dimension.name) -
                model.output_names.begin();
            round.complexity[static_cast<std::size_t>(at)] = dimension.total_complexity;
            round.error_rate[static_cast<std::size_t>(at)] = dimension.error_rate();
        }
    }
    progress.rounds.push_back(std::move(round));
    return true;
}

}  // namespace

std::vector<std::string> explore_strategy_names() {
    return {"frontier", "random"};
}

std::string to_string(ExploreStrategy strategy) {
    return strategy == ExploreStrategy::frontier ? "frontier" : "random";
}

std::optional<ExploreStrategy> parse_explore_strategy(const std::string& name) {
    if (name == "frontier") return ExploreStrategy::frontier;
    if (name == "random") return ExploreStrategy::random;
    return std::nullopt;
}

void check_explore_settings(const ExploreSettings& settings) {
    if (settings.start < 1 || settings.start > settings.budget) {
        throw std::invalid_argument("--start must be from 1 to the budget (" +
                                    std::to_string(settings.budget) + "), got " +
                                    std::to_string(settings.start));
    }
    if (settings.batch < 1) throw std::invalid_argument("--batch must be at least 1");
    if (settings.candidates_per_choice < 1) {
        throw std::invalid_argument("the candidates per choice must be at least 1");
    }
}

ExploreProgress explore(const scenes::Scene& scene, const Dataset& test, ExploreStrategy strategy,
                        const ExploreSettings& settings, const LearnOptions& options,
                        const std::atomic<bool>& cancel, const RoundFinished& on_round) {
    check_explore_settings(settings);
    const std::vector<scenes::InputRange> ranges = scene.input_ranges();
    if (ranges.empty()) {
        throw std::invalid_argument("this scene cannot run experiments at chosen inputs");
    }
    ExploreProgress progress;
    progress.strategy = strategy;
    for (std::size_t round = 0; progress.data.size() < settings.budget; ++round) {
        if (cancel.load()) break;
        ExploreRound record;
        record.round = round;
        Eigen::MatrixXd chosen;
        if (round == 0) {
            chosen = draw_inputs(ranges, settings.start,
                                 round_seed(settings.seed, round, Draw::candidates));
        } else {
            const std::size_t count =
                std::min(settings.batch, settings.budget - progress.data.size());
            record.candidates = draw_inputs(ranges, count * settings.candidates_per_choice,
                                            round_seed(settings.seed, round, Draw::candidates));
            chosen.resize(static_cast<Eigen::Index>(count), record.candidates.cols());
            if (strategy == ExploreStrategy::random) {
                chosen = record.candidates.topRows(static_cast<Eigen::Index>(count));
            } else {
                const std::vector<Eigen::Index> rows = frontier_choice(
                    *progress.model, progress.data.inputs, record.candidates, count, ranges);
                for (std::size_t k = 0; k < rows.size(); ++k) {
                    chosen.row(static_cast<Eigen::Index>(k)) = record.candidates.row(rows[k]);
                }
            }
        }
        const Dataset ran =
            scene.run_experiments(chosen, round_seed(settings.seed, round, Draw::noise));
        ExploreProgress next = progress;
        append(next.data, ran);
        next.round_of.insert(next.round_of.end(), static_cast<std::size_t>(ran.size()), round);
        if (!learn_round(next, std::move(record), test, options, cancel)) break;
        progress = std::move(next);
        if (on_round) on_round(progress);
    }
    return progress;
}

std::string explore_curve_header(const std::vector<std::string>& outputs) {
    std::string header = "strategy,round,experiments,models";
    for (const std::string& output : outputs) {
        header += "," + output + "_complexity," + output + "_error_rate";
    }
    return header + "\n";
}

std::string format_explore_curve(const ExploreProgress& progress) {
    std::string text;
    for (const ExploreRound& round : progress.rounds) {
        // Appended piece by piece: GCC 12 warns (-Wrestrict) on `"," + std::to_string(...)`.
        const auto field = [&text](const std::string& value) {
            text += ',';
            text += value;
        };
        text += to_string(progress.strategy);
        field(std::to_string(round.round));
        field(std::to_string(round.experiments));
        field(std::to_string(round.models));
        for (std::size_t j = 0; j < round.complexity.size(); ++j) {
            field(std::to_string(round.complexity[j]));
            field(format_double(round.error_rate[j]));
        }
        text += '\n';
    }
    return text;
}

std::string format_explore_data(const ExploreProgress& progress) {
    const std::string csv = format_csv(progress.data);
    std::string text;
    std::size_t line = 0;
    std::size_t begin = 0;
    while (begin < csv.size()) {
        const std::size_t end = csv.find('\n', begin);
        text += csv.substr(begin, end - begin);
        text += ", ";
        text += line == 0 ? std::string("round") : std::to_string(progress.round_of.at(line - 1));
        text += '\n';
        begin = end + 1;
        ++line;
    }
    return text;
}

std::vector<double> nearest_scaled_distances(const Eigen::MatrixXd& points,
                                             const Eigen::MatrixXd& known,
                                             const std::vector<scenes::InputRange>& ranges) {
    std::vector<Eigen::RowVectorXd> known_scaled;
    for (Eigen::Index k = 0; k < known.rows(); ++k)
        known_scaled.push_back(scaled(known.row(k), ranges));
    std::vector<double> nearest(static_cast<std::size_t>(points.rows()),
                                std::numeric_limits<double>::infinity());
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
        const Eigen::RowVectorXd point = scaled(points.row(i), ranges);
        for (const Eigen::RowVectorXd& other : known_scaled) {
            nearest[static_cast<std::size_t>(i)] =
                std::min(nearest[static_cast<std::size_t>(i)], (point - other).norm());
        }
    }
    return nearest;
}

}  // namespace cocotte::run

namespace cocotte::run {

std::size_t explore_round_count(const ExploreSettings& settings) {
    if (settings.batch == 0 || settings.start >= settings.budget) return 1;
    return 1 + (settings.budget - settings.start + settings.batch - 1) / settings.batch;
}

Dataset generate_explore_test_set(const scenes::SceneEntry& entry, const scenes::Scene& scene,
                                  std::size_t points, std::uint64_t seed) {
    const std::unique_ptr<scenes::Scene> test_scene = entry.create();
    for (const scenes::Parameter& parameter : scene.parameters())
        test_scene->set_parameter(parameter.name, parameter.value);
    test_scene->set_parameter("points", static_cast<double>(points));
    test_scene->set_parameter("seed", static_cast<double>(seed));
    return test_scene->generate();
}

void write_explore_files(const std::filesystem::path& folder,
                         const std::vector<ExploreProgress>& done, bool per_strategy_folders) {
    std::string curve;
    for (const ExploreProgress& progress : done) {
        if (progress.rounds.empty()) continue;
        if (curve.empty()) curve = explore_curve_header(progress.data.output_names);
        curve += format_explore_curve(progress);
        const std::filesystem::path data_folder =
            per_strategy_folders ? folder / to_string(progress.strategy) : folder;
        std::filesystem::create_directories(data_folder);
        write_file_atomically(data_folder / "data.csv", format_explore_data(progress));
        write_file_atomically(data_folder / "structure.txt", format_structure(progress.data));
    }
    if (!curve.empty()) write_file_atomically(folder / "curve.csv", curve);
}

RunsTable explore_runs_table(const std::vector<ExploreProgress>& done, std::uint64_t seed) {
    RunsTable table;
    for (const ExploreProgress& progress : done) {
        if (progress.rounds.empty()) continue;
        table.outputs = progress.data.output_names;
        for (const ExploreRound& round : progress.rounds) {
            RunRow row;
            row.variant = to_string(progress.strategy);
            row.n = round.experiments;
            row.repeat = 1;
            row.seed = seed;
            row.models = round.models;
            row.complexity.assign(round.complexity.begin(), round.complexity.end());
            row.error_rate = round.error_rate;
            table.rows.push_back(row);
        }
    }
    return table;
}

}  // namespace cocotte::run
