// The worker: generate, publish a preview, learn with a trace, build the timeline and views.
#include "learning_job.hpp"

#include <cocotte/trace.hpp>
#include <exception>

namespace cocotte::studio {

// Forwards the learner's progress into the job's atomics and its cancel flag back.
class LearningJob::Observer final : public LearnObserver {
  public:
    explicit Observer(LearningJob& job) : job_(job) {}
    void progress(std::string_view phase, double fraction) override {
        job_.set_phase(phase, fraction);
    }
    bool cancel_requested() override { return job_.cancel_.load(std::memory_order_relaxed); }

  private:
    LearningJob& job_;
};

void prepare_views(LearnedSession& session, std::size_t group,
                   const views::DataViewSettings& settings) {
    session.group = group;
    const Trace& trace = session.timeline->trace();
    session.colours = views::compute_set_colours(trace, group);
    session.complexity = views::compute_complexity_history(*session.timeline, group);
    session.domains.reset();
    if (session.model) {
        session.domains = views::compute_domain_map(session.data, *session.model, group, settings);
    }
}

LearningJob::LearningJob(LearnRequest request)
    : thread_([this, request = std::move(request)] { run(request); }) {}

LearningJob::~LearningJob() {
    cancel();
}  // thread_ joins here, before the members it uses are destroyed

std::string LearningJob::phase() const {
    std::lock_guard lock(mutex_);
    return phase_;
}

double LearningJob::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void LearningJob::set_phase(std::string_view phase, double fraction) {
    fraction_.store(fraction, std::memory_order_relaxed);
    std::lock_guard lock(mutex_);
    if (phase_ != phase) phase_ = std::string(phase);
}

std::unique_ptr<LearnedSession> LearningJob::take_preview() {
    std::lock_guard lock(mutex_);
    return std::move(preview_);
}

std::unique_ptr<LearnedSession> LearningJob::take_result() {
    if (!finished()) return nullptr;
    return std::move(result_);
}

void LearningJob::run(const LearnRequest& request) {
    try {
        set_phase("generating", 0.0);
        std::shared_ptr<scenes::Scene> scene = request.make_scene();
        for (const auto& [name, value] : request.parameters) scene->set_parameter(name, value);
        Dataset data = scene->generate();
        data.validate();
        if (cancel_.load(std::memory_order_relaxed)) throw LearnCancelled();

        auto preview = std::make_unique<LearnedSession>();
        preview->title = request.title;
        preview->scene = scene;
        preview->data = data;
        Trace empty{data.size(), data.input_names, data.output_names, data.groups, {}};
        preview->timeline = std::make_unique<Timeline>(preview->data, std::move(empty));
        prepare_views(*preview, 0, request.view_settings);
        {
            std::lock_guard lock(mutex_);
            preview_ = std::move(preview);
        }

        auto session = std::make_unique<LearnedSession>();
        session->title = request.title;
        session->scene = scene;
        session->data = std::move(data);
        Observer progress(*this);
        TraceRecorder recorder(session->data);
        ObserverFanout observers({&progress, &recorder});
        session->model = learn(session->data, request.options, &observers, &session->stats);
        set_phase("preparing the views", 1.0);
        session->timeline = std::make_unique<Timeline>(session->data, recorder.take());
        prepare_views(*session, 0, request.view_settings);
        result_ = std::move(session);
    } catch (const LearnCancelled&) {
        was_cancelled_ = true;
    } catch (const std::exception& failure) {
        error_ = failure.what();
        if (error_.empty()) error_ = "learning failed";
    }
    finished_.store(true, std::memory_order_release);
}

}  // namespace cocotte::studio
