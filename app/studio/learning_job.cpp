// The worker: load the source, publish a preview, learn the run, prepare the views.
#include "learning_job.hpp"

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
        run::SourceData source = run::load_source(request.source);
        if (request.subset) source.data = source.data.subset(*request.subset);
        if (cancel_.load(std::memory_order_relaxed)) throw LearnCancelled();

        auto preview = std::make_unique<LearnedSession>();
        preview->title = request.title;
        preview->run = run::preview_run(source);
        preview->views = views::compute_view_caches(preview->run, 0, request.view_settings);
        {
            std::lock_guard lock(mutex_);
            preview_ = std::move(preview);
        }

        auto session = std::make_unique<LearnedSession>();
        session->title = request.title;
        Observer progress(*this);
        // The studio shows every steal COCOTTE+ tries as a step of its own.
        session->run = run::learn_run(std::move(source), request.options, &progress,
                                      run::TraceRecording::record_steals);
        set_phase("preparing the views", 1.0);
        session->views = views::compute_view_caches(session->run, 0, request.view_settings);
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
