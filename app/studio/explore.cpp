// Explore mode's state: the spec of --explore, the worker that explores and publishes a snapshot
// after every round, and the mode the panel and the window act on.
#include "explore.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cocotte/cancelled.hpp>
#include <cocotte/run/option_set.hpp>
#include <cocotte/run/usage.hpp>
#include <exception>
#include <map>
#include <stdexcept>
#include <utility>

#include "session.hpp"

namespace cocotte::studio {
namespace {

constexpr std::size_t kMaxBudget = 1'000'000;

views::DataViewSettings plane(std::size_t input_x, std::size_t input_y) {
    views::DataViewSettings settings;
    settings.projection = views::Projection::two_inputs;
    settings.input_x = input_x;
    settings.input_y = input_y;
    return settings;
}

// The entropy of the skills' shares of `map`'s cells: highest on a plane where the domains
// part it most evenly, 0 where one skill fills it.
double share_entropy(const views::DomainMap& map) {
    std::map<SetId, std::size_t> counts;
    for (const SetId id : map.cells) ++counts[id];
    double entropy = 0.0;
    for (const auto& [id, count] : counts) {
        const double p = static_cast<double>(count) / static_cast<double>(map.cells.size());
        entropy -= p * std::log(p);
    }
    return entropy;
}

// The plane that shows `progress`'s model best: the pair of inputs whose domains part it most
// evenly (the first such pair on a tie), x the one most models depend on.
std::pair<std::size_t, std::size_t> telling_plane(const run::ExploreProgress& progress) {
    constexpr int kCoarse = 32;  // enough to rank the planes, cheap for many inputs
    const std::size_t inputs = progress.data.input_names.size();
    std::pair<std::size_t, std::size_t> best{0, inputs > 1 ? 1 : 0};
    double best_entropy = -1.0;
    for (std::size_t a = 0; a < inputs; ++a) {
        for (std::size_t b = a + 1; b < inputs; ++b) {
            const double entropy = share_entropy(
                views::compute_domain_map(progress.data, *progress.model, 0, plane(a, b), kCoarse));
            if (entropy > best_entropy + 1e-12) {
                best_entropy = entropy;
                best = {a, b};
            }
        }
    }
    const std::size_t preferred = views::default_input_x(*progress.model, 0, 0);
    if (preferred == best.second) std::swap(best.first, best.second);
    return best;
}

// The plotted inputs of `snapshot`, two different ones within its inputs.
void fit_axes(ExploreSnapshot& snapshot) {
    const std::size_t inputs = snapshot.input_names.size();
    if (inputs < 2) return;
    snapshot.input_x = std::min(snapshot.input_x, inputs - 1);
    snapshot.input_y = std::min(snapshot.input_y, inputs - 1);
    if (snapshot.input_x == snapshot.input_y) snapshot.input_y = snapshot.input_x == 0 ? 1 : 0;
}

// `progress`'s last model's skills, and their domains over the snapshot's inputs.
ExploreSnapshot::Plane plane_of(const ExploreSnapshot& snapshot,
                                const run::ExploreProgress& progress) {
    ExploreSnapshot::Plane out;
    if (!progress.model || progress.data.size() == 0 || progress.model->groups.empty()) return out;
    for (const Skill& skill : progress.model->groups.front().skills) out.skills.push_back(skill.id);
    if (snapshot.input_names.size() < 2) return out;
    out.domains = views::compute_domain_map(progress.data, *progress.model, 0,
                                            plane(snapshot.input_x, snapshot.input_y));
    return out;
}

}  // namespace

const std::vector<std::string>& explore_strategy_choices() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> all = run::explore_strategy_names();
        all.emplace_back("both");
        return all;
    }();
    return names;
}

std::vector<run::ExploreStrategy> explore_strategies(const std::string& choice) {
    if (choice == "both") return {run::ExploreStrategy::frontier, run::ExploreStrategy::random};
    const std::optional<run::ExploreStrategy> one = run::parse_explore_strategy(choice);
    if (!one) {
        throw std::invalid_argument("strategy must be frontier, random or both, got '" + choice +
                                    "'");
    }
    return {*one};
}

void apply_explore_spec(const std::string& spec, ExploreChoices& choices) {
    CLI::App parser{"Explore mode's exploration", "--explore"};
    ExploreChoices given = choices;
    std::optional<std::size_t> start;
    std::optional<std::size_t> pause_after;
    parser.add_option("--budget", given.settings.budget)
        ->check(CLI::Range(std::size_t{1}, kMaxBudget));
    parser.add_option("--start", start)->check(CLI::Range(std::size_t{1}, kMaxBudget));
    parser.add_option("--batch", given.settings.batch)
        ->check(CLI::Range(std::size_t{1}, kMaxBudget));
    parser.add_option("--strategy", given.strategy)
        ->check(CLI::IsMember(explore_strategy_choices()));
    parser.add_option("--seed", given.settings.seed);
    parser.add_option("--test-points", given.test_points)
        ->check(CLI::Range(std::size_t{1}, std::size_t{1'000'000}));
    parser.add_option("--test-seed", given.test_seed);
    parser.add_option("-o,--output", given.output);
    parser.add_option("--pause-after", pause_after, "wait after this round until resumed");
    std::vector<std::string> words = run::split_words(spec);
    std::reverse(words.begin(), words.end());  // CLI11's order
    try {
        parser.parse(words);
    } catch (const CLI::ParseError& error) {
        throw std::invalid_argument("--explore: " + run::usage_message(parser, error));
    }
    // As the command: the start defaults to the settings' own, at most the budget.
    given.settings.start = start.value_or(std::min(given.settings.start, given.settings.budget));
    given.pause_after = pause_after ? pause_after : choices.pause_after;
    try {
        run::check_explore_settings(given.settings);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(std::string("--explore: ") + error.what());
    }
    choices = std::move(given);
}

ExploreJob::ExploreJob(ExploreRequest request) : request_(std::move(request)) {
    strategies_ = explore_strategies(request_.choices.strategy);
    run::check_explore_settings(request_.choices.settings);
    const scenes::SceneEntry* entry = scenes::find_scene(request_.scene);
    if (entry == nullptr) throw std::invalid_argument("unknown scene '" + request_.scene + "'");
    scene_ = entry->create();
    for (const auto& [name, value] : request_.parameters) scene_->set_parameter(name, value);
    if (scene_->input_ranges().empty()) {
        throw std::invalid_argument("scene " + request_.scene +
                                    " cannot run experiments at chosen inputs, so it cannot be "
                                    "explored");
    }
    thread_ = std::jthread([this] { run(); });
}

ExploreJob::~ExploreJob() {
    cancel();
    // std::jthread joins on destruction.
}

void ExploreJob::cancel() {
    {
        const std::lock_guard lock(mutex_);
        cancel_.store(true);
    }
    resume_.notify_all();
}

void ExploreJob::set_paused(bool paused) {
    {
        const std::lock_guard lock(mutex_);
        pause_ = paused;
        // A resume passes the spec's pause round too.
        if (!paused) request_.choices.pause_after.reset();
    }
    resume_.notify_all();
}

bool ExploreJob::pause_requested() const {
    const std::lock_guard lock(mutex_);
    return pause_;
}

std::shared_ptr<const ExploreSnapshot> ExploreJob::snapshot() const {
    const std::lock_guard lock(mutex_);
    return snapshot_;
}

std::string ExploreJob::phase() const {
    const std::lock_guard lock(mutex_);
    return phase_;
}

double ExploreJob::seconds() const {
    const std::lock_guard lock(mutex_);
    const auto end = end_.value_or(std::chrono::steady_clock::now());
    return std::chrono::duration<double>(end - start_).count();
}

std::size_t ExploreJob::rounds_total() const {
    return strategies_.size() * run::explore_round_count(request_.choices.settings);
}

std::size_t ExploreJob::experiments_total() const {
    return strategies_.size() * request_.choices.settings.budget;
}

void ExploreJob::publish(const std::vector<run::ExploreProgress>& done) {
    auto snapshot = std::make_shared<ExploreSnapshot>();
    snapshot->strategies = done;
    const run::ExploreProgress& last = done.back();
    snapshot->input_names = last.data.input_names;
    snapshot->ranges = scene_->input_ranges();
    snapshot->curves =
        views::make_curves_data(run::explore_runs_table(done, request_.choices.settings.seed));
    snapshot->curves.x_label = run::kExploreCurveXLabel;
    if (!input_x_ && last.model && !last.model->groups.empty() &&
        last.data.input_names.size() >= 2) {
        const auto [x, y] = telling_plane(last);
        input_x_ = x;
        input_y_ = y;
    }
    snapshot->input_x = request_.input_x.value_or(input_x_.value_or(0));
    snapshot->input_y = request_.input_y.value_or(input_y_.value_or(1));
    fit_axes(*snapshot);
    // Only the running strategy's model changed: the others keep their planes.
    const std::shared_ptr<const ExploreSnapshot> before = this->snapshot();
    for (std::size_t s = 0; s + 1 < done.size(); ++s) {
        snapshot->planes.push_back(
            before && s < before->planes.size() ? before->planes[s] : plane_of(*snapshot, done[s]));
    }
    snapshot->planes.push_back(plane_of(*snapshot, last));
    if (!request_.choices.output.empty())
        run::write_explore_files(request_.choices.output, done, strategies_.size() > 1);
    std::size_t rounds = 0;
    std::size_t experiments = 0;
    for (const run::ExploreProgress& progress : done) {
        rounds += progress.rounds.size();
        experiments += progress.data.size();
    }
    {
        const std::lock_guard lock(mutex_);
        snapshot_ = std::move(snapshot);
    }
    rounds_done_.store(rounds);
    experiments_done_.store(experiments);
    version_.fetch_add(1);
}

void ExploreJob::wait_if_paused(std::size_t round) {
    std::unique_lock lock(mutex_);
    if (request_.choices.pause_after && *request_.choices.pause_after == round) pause_ = true;
    if (!pause_ || cancel_.load()) return;
    const std::string was = phase_;
    phase_ = "paused";
    waiting_.store(true);
    resume_.wait(lock, [this] { return !pause_ || cancel_.load(); });
    waiting_.store(false);
    phase_ = was;
}

void ExploreJob::run() {
    try {
        const scenes::SceneEntry& entry = *scenes::find_scene(request_.scene);
        const Dataset test = run::generate_explore_test_set(
            entry, *scene_, request_.choices.test_points, request_.choices.test_seed);
        if (!request_.choices.output.empty())
            std::filesystem::create_directories(request_.choices.output);
        {
            const std::lock_guard lock(mutex_);
            phase_ = "learning";
        }
        std::vector<run::ExploreProgress> done;
        for (const run::ExploreStrategy strategy : strategies_) {
            if (cancel_.load()) break;
            done.emplace_back();
            done.back().strategy = strategy;
            const auto on_round = [&](const run::ExploreProgress& progress) {
                done.back() = progress;
                publish(done);
                const bool last = done.size() == strategies_.size() &&
                                  progress.data.size() == request_.choices.settings.budget;
                if (!last) wait_if_paused(progress.rounds.back().round);
            };
            done.back() = run::explore(*scene_, test, strategy, request_.choices.settings,
                                       request_.options, cancel_, on_round);
        }
        const std::lock_guard lock(mutex_);
        const bool complete = done.size() == strategies_.size() && !done.empty() &&
                              done.back().data.size() == request_.choices.settings.budget;
        phase_ = complete ? "done" : "cancelled";
    } catch (const LearnCancelled&) {
        const std::lock_guard lock(mutex_);
        phase_ = "cancelled";
    } catch (const std::exception& failure) {
        const std::lock_guard lock(mutex_);
        phase_ = "failed";
        error_ = failure.what();
        if (error_.empty()) error_ = "the exploration failed";
    }
    {
        const std::lock_guard lock(mutex_);
        end_ = std::chrono::steady_clock::now();
    }
    finished_.store(true, std::memory_order_release);
}

std::shared_ptr<const ExploreSnapshot> ExploreJob::with_axes(const ExploreSnapshot& snapshot,
                                                             std::size_t input_x,
                                                             std::size_t input_y) {
    auto copy = std::make_shared<ExploreSnapshot>(snapshot);
    copy->input_x = input_x;
    copy->input_y = input_y;
    fit_axes(*copy);
    copy->planes.clear();
    for (const run::ExploreProgress& progress : copy->strategies)
        copy->planes.push_back(plane_of(*copy, progress));
    return copy;
}

void ExploreMode::start(const Session& session) {
    error.clear();
    if (job_) {
        job_->cancel();
        retiring_.push_back(std::move(job_));
    }
    shown_.reset();
    if (session.imported()) {
        error =
            "An imported dataset cannot run new experiments: open a scene to explore it (one "
            "that can run experiments at chosen inputs).";
        return;
    }
    const LearnRequest base = session.request();
    const auto* scene = std::get_if<run::SceneSource>(&base.source);
    ExploreRequest request;
    request.scene = scene->name;
    request.parameters = scene->parameters;
    request.options = base.options;
    request.choices = choices;
    request.input_x = input_x;
    request.input_y = input_y;
    try {
        job_ = std::make_unique<ExploreJob>(std::move(request));
    } catch (const std::exception& failure) {
        error = failure.what();
        return;
    }
    ++generation_;
    visible = true;
}

void ExploreMode::cancel() {
    if (job_) job_->cancel();
}

void ExploreMode::poll() {
    std::erase_if(retiring_, [](const auto& job) { return job->finished(); });
}

std::shared_ptr<const ExploreSnapshot> ExploreMode::shown() {
    if (!job_) return nullptr;
    if (shown_generation_ != generation_ || shown_version_ != job_->version()) {
        shown_ = job_->snapshot();
        shown_generation_ = generation_;
        shown_version_ = job_->version();
    }
    if (!shown_) return shown_;
    const std::size_t x = input_x.value_or(shown_->input_x);
    const std::size_t y = input_y.value_or(shown_->input_y);
    if ((shown_->input_x != x || shown_->input_y != y) && x != y &&
        x < shown_->input_names.size() && y < shown_->input_names.size()) {
        shown_ = ExploreJob::with_axes(*shown_, x, y);
    }
    return shown_;
}

std::string ExploreMode::state_words() const {
    if (!job_) return "explore=0";
    std::string strategy = "none";
    if (const auto snapshot = job_->snapshot())
        strategy = run::to_string(snapshot->strategies.back().strategy);
    std::string phase = job_->phase();
    std::replace(phase.begin(), phase.end(), ' ', '_');
    return "explore=1 explore_phase=" + phase +
           " explore_rounds=" + std::to_string(job_->rounds_done()) + "/" +
           std::to_string(job_->rounds_total()) +
           " explore_experiments=" + std::to_string(job_->experiments_done()) + "/" +
           std::to_string(job_->experiments_total()) + " explore_strategy=" + strategy +
           " explore_visible=" + std::to_string(visible ? 1 : 0);
}

}  // namespace cocotte::studio
