// The Analysis panel's sweep: the request from the panel's settings, the worker that loads the
// training and test points and runs the sweep, and the run of a clicked curve point.
#include "analysis.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cocotte/run/usage.hpp>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "session.hpp"

namespace cocotte::studio {
namespace {

constexpr int kMaxRepeats = 1000;

// The lines of the variants field, blank ones skipped.
std::vector<std::string> variant_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (!run::split_words(line).empty()) lines.push_back(line);
    }
    return lines;
}

// The words of `text` as a shell splits them: blanks part words, and single or double quotes,
// anywhere in a word, keep blanks in it (`euclidean="--metric euclidean"` is one word).
std::vector<std::string> shell_words(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    bool in_word = false;
    char quote = 0;
    for (const char c : text) {
        if (quote != 0) {
            if (c == quote) {
                quote = 0;
            } else {
                word += c;
            }
        } else if (c == '"' || c == '\'') {
            quote = c;
            in_word = true;
        } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            if (in_word) words.push_back(word);
            word.clear();
            in_word = false;
        } else {
            word += c;
            in_word = true;
        }
    }
    if (quote != 0) throw std::invalid_argument("--analysis: a quote is not closed");
    if (in_word) words.push_back(word);
    return words;
}

double parameter(const std::map<std::string, double>& parameters, const std::string& name,
                 double otherwise) {
    const auto found = parameters.find(name);
    return found == parameters.end() ? otherwise : found->second;
}

}  // namespace

std::vector<std::size_t> default_sizes(std::size_t rows) {
    std::vector<std::size_t> sizes;
    for (std::size_t quarter = 1; quarter <= 3; ++quarter) {
        const std::size_t n = std::max<std::size_t>(2, rows * quarter / 4);
        if (n <= rows && std::find(sizes.begin(), sizes.end(), n) == sizes.end())
            sizes.push_back(n);
    }
    return sizes;
}

void apply_analysis_spec(const std::string& spec, AnalysisSettings& settings) {
    CLI::App parser{"the Analysis panel's sweep", "--analysis"};
    AnalysisSettings given = settings;
    std::vector<std::string> variants;
    std::vector<std::string> baselines;
    std::optional<std::uint64_t> test_seed;
    std::optional<int> test_points;
    parser.add_option("--points", given.points, "subset sizes, comma separated");
    parser.add_option("--repeats", given.repeats)->check(CLI::Range(1, kMaxRepeats));
    parser.add_option("--seed", given.seed, "the subsets' seed");
    parser.add_option("--test-seed", test_seed, "a scene's test data: its scene seed");
    parser.add_option("--test-points", test_points)->check(CLI::Range(1, 100'000'000));
    parser.add_option("--test", given.test_csv, "an import's held-out CSV");
    parser.add_option("--test-structure", given.test_structure, "its structure file");
    parser.add_option("--variant", variants, "NAME=LEARN OPTIONS")->allow_extra_args(false);
    parser.add_option("--baseline", baselines)->allow_extra_args(false);
    parser.add_option("--jobs", given.jobs)->check(CLI::Range(1, 1024));
    const std::vector<std::string> words = shell_words(spec);
    std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11's order
    try {
        parser.parse(reversed);
    } catch (const CLI::ParseError& error) {
        throw std::invalid_argument("--analysis: " + run::usage_message(parser, error));
    }
    given.test_scene_seed = test_seed;
    given.test_points = test_points;
    given.variants.clear();
    for (const std::string& variant : variants) given.variants += variant + "\n";
    given.baselines = baselines;
    try {  // the same checks as Run, now
        (void)run::parse_variants(variant_lines(given.variants), baselines);
        if (!given.points.empty()) (void)run::parse_points(given.points);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(std::string("--analysis: ") + error.what());
    }
    settings = std::move(given);
}

AnalysisRequest make_analysis_request(const AnalysisSettings& settings, const LearnRequest& base) {
    AnalysisRequest request;
    request.title = base.title;
    request.source = base.source;
    if (!settings.points.empty()) (void)run::parse_points(settings.points);  // checked now
    request.points = settings.points;
    if (settings.repeats < 1 || settings.repeats > kMaxRepeats) {
        throw std::invalid_argument("repeats must be from 1 to " + std::to_string(kMaxRepeats));
    }
    request.repeats = static_cast<std::size_t>(settings.repeats);
    request.seed = settings.seed;
    request.variants = run::parse_variants(variant_lines(settings.variants), settings.baselines);
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    request.jobs = settings.jobs > 0 ? static_cast<std::size_t>(settings.jobs) : hardware;

    if (const auto* scene = std::get_if<run::SceneSource>(&base.source)) {
        run::SceneSource test = *scene;
        const double seed = parameter(scene->parameters, "seed", 0.0);
        const std::uint64_t test_seed =
            settings.test_scene_seed.value_or(static_cast<std::uint64_t>(seed) + 1);
        test.parameters["seed"] = static_cast<double>(test_seed);
        if (settings.test_points) test.parameters["points"] = *settings.test_points;
        request.test = test;
        request.test_name = scene->name + " with scene seed " + std::to_string(test_seed);
    } else {
        if (settings.test_csv.empty() || settings.test_structure.empty()) {
            throw std::invalid_argument(
                "test data: an imported dataset is tested on a held-out file: choose its CSV "
                "and structure file");
        }
        request.test = run::FileSource{settings.test_csv, settings.test_structure, {}, {}};
        request.test_name = std::filesystem::path(settings.test_csv).filename().string();
    }
    return request;
}

AnalysisJob::AnalysisJob(AnalysisRequest request)
    : request_(std::move(request)), thread_([this] { run(); }) {}

AnalysisJob::~AnalysisJob() {
    cancel();
}  // thread_ joins here, before the members it uses are destroyed

std::string AnalysisJob::phase() const {
    const std::lock_guard lock(mutex_);
    return phase_;
}

double AnalysisJob::seconds() const {
    const std::lock_guard lock(mutex_);
    const auto end = end_.value_or(std::chrono::steady_clock::now());
    return std::chrono::duration<double>(end - start_).count();
}

std::optional<double> AnalysisJob::seconds_left() const {
    const std::size_t finished_runs = done();
    if (finished_runs == 0 || finished()) return std::nullopt;
    return seconds() / static_cast<double>(finished_runs) *
           static_cast<double>(total() - finished_runs);
}

run::RunsTable AnalysisJob::runs() const {
    const std::lock_guard lock(mutex_);
    run::RunsTable table{outputs_, {}};
    for (const auto& row : rows_) {
        if (row) table.rows.push_back(*row);
    }
    return table;
}

std::vector<run::SweepTask> AnalysisJob::tasks() const {
    const std::lock_guard lock(mutex_);
    return tasks_;
}

std::size_t AnalysisJob::training_rows() const {
    const std::lock_guard lock(mutex_);
    return training_rows_;
}

void AnalysisJob::run() {
    try {
        const Dataset training = run::load_source(request_.source).data;
        if (cancel_.load()) throw LearnCancelled();
        run::SweepTest test;
        if (const auto* file = std::get_if<run::FileSource>(&request_.test)) {
            test = run::read_sweep_test(training, file->csv, file->structure, request_.title);
        } else {
            test = run::make_sweep_test(training, run::load_source(request_.test).data,
                                        request_.test_name);
        }
        const std::vector<std::size_t> sizes = request_.points.empty()
                                                   ? default_sizes(training.size())
                                                   : run::parse_points(request_.points);
        for (std::size_t n : sizes) {
            if (n > training.size()) {
                throw std::invalid_argument("points: " + std::to_string(n) + " is more than the " +
                                            std::to_string(training.size()) + " points of " +
                                            request_.title);
            }
        }
        const std::vector<run::SweepTask> tasks =
            run::plan_tasks(request_.variants.size(), sizes, request_.repeats);
        {
            const std::lock_guard lock(mutex_);
            tasks_ = tasks;
            rows_.assign(tasks.size(), std::nullopt);
            outputs_ = training.output_names;
            training_rows_ = training.size();
            phase_ = "learning";
        }
        total_.store(tasks.size());
        (void)run::run_sweep_tasks(
            tasks, request_.variants, request_.seed, training, test, request_.jobs, cancel_,
            [this](std::size_t index, const run::RunRow& row, std::size_t finished_runs) {
                const std::lock_guard lock(mutex_);
                rows_[index] = row;
                done_.store(finished_runs);
            });
        const std::lock_guard lock(mutex_);
        phase_ = cancel_.load() && done_.load() < total_.load() ? "cancelled" : "done";
    } catch (const LearnCancelled&) {
        const std::lock_guard lock(mutex_);
        phase_ = "cancelled";
    } catch (const std::exception& failure) {
        const std::lock_guard lock(mutex_);
        phase_ = "failed";
        error_ = failure.what();
        if (error_.empty()) error_ = "the sweep failed";
    }
    {
        const std::lock_guard lock(mutex_);
        end_ = std::chrono::steady_clock::now();
    }
    finished_.store(true, std::memory_order_release);
}

std::optional<std::size_t> repeat_nearest_mean(const run::RunsTable& runs,
                                               const std::string& variant, std::size_t n,
                                               std::size_t output, views::CurveMetric metric) {
    std::vector<const run::RunRow*> members;
    for (const run::RunRow& row : runs.rows) {
        if (row.variant == variant && row.n == n) members.push_back(&row);
    }
    if (members.empty()) return std::nullopt;
    const auto value = [&](const run::RunRow& row) {
        return metric == views::CurveMetric::complexity
                   ? static_cast<double>(row.complexity.at(output))
                   : row.error_rate.at(output);
    };
    std::vector<double> values;
    for (const run::RunRow* row : members) values.push_back(value(*row));
    const double mean = run::mean_and_sd(values).first;  // the mean the curve draws
    const run::RunRow* best = nullptr;
    double best_distance = std::numeric_limits<double>::infinity();
    for (const run::RunRow* row : members) {
        const double distance = std::abs(value(*row) - mean);
        if (distance < best_distance ||
            (distance == best_distance && best != nullptr && row->repeat < best->repeat)) {
            best = row;
            best_distance = distance;
        }
    }
    return best->repeat;
}

void Analysis::start(const Session& session) {
    error.clear();
    if (job_) {
        job_->cancel();
        retiring_.push_back(std::move(job_));
    }
    try {
        job_ = std::make_unique<AnalysisJob>(make_analysis_request(settings, session.request()));
    } catch (const std::exception& failure) {
        error = failure.what();
        return;
    }
    ++generation_;
    curves_visible = true;
}

void Analysis::cancel() {
    if (job_) job_->cancel();
}

void Analysis::poll() {
    std::erase_if(retiring_, [](const auto& job) { return job->finished(); });
}

const views::CurvesData& Analysis::curves() {
    if (!job_) {
        curves_ = {};
        return curves_;
    }
    if (curves_generation_ != generation_ || curves_version_ != job_->version() + 1) {
        curves_ = views::make_curves_data(job_->runs());
        curves_generation_ = generation_;
        curves_version_ = job_->version() + 1;  // 0 stands for "never built"
    }
    return curves_;
}

void Analysis::open(const views::CurvePointHit& hit, Session& session) {
    if (!job_) return;
    const views::CurvesData& data = curves();
    if (hit.series >= data.series.size()) return;
    const std::string& variant_name = data.series[hit.series].name;
    const AnalysisRequest& request = job_->request();
    const auto variant =
        std::find_if(request.variants.begin(), request.variants.end(),
                     [&](const run::Variant& v) { return v.name == variant_name; });
    if (variant == request.variants.end()) return;
    if (variant->baseline) {
        error = variant_name +
                " is a baseline: it has no timeline to open (only COCOTTE's "
                "variants learn step by step)";
        return;
    }
    const run::RunsTable runs = job_->runs();
    const std::optional<std::size_t> repeat =
        repeat_nearest_mean(runs, variant_name, hit.n, hit.output, hit.metric);
    if (!repeat) return;
    const auto row = std::find_if(runs.rows.begin(), runs.rows.end(), [&](const run::RunRow& r) {
        return r.variant == variant_name && r.n == hit.n && r.repeat == *repeat;
    });
    const run::SweepTask task{static_cast<std::size_t>(variant - request.variants.begin()), hit.n,
                              *repeat};
    LearnRequest learn = session.request();
    learn.source = request.source;  // the points the sweep drew from, not the ones edited since
    learn.options = variant->options;
    learn.subset = run::task_rows(task, request.seed, job_->training_rows());
    learn.title = request.title + " \xC2\xB7 " + variant_name + ", n " + std::to_string(hit.n) +
                  ", repeat " + std::to_string(*repeat);
    session.learn(std::move(learn));
    opened_ = OpenedRun{variant_name, hit.n, *repeat, row->models, row->complexity};
    error.clear();
    curves_visible = false;  // the timeline shows the run
}

}  // namespace cocotte::studio
