// The step trace: every step the learner took, recorded from its observer events, and its file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <cocotte/dataset.hpp>
#include <cocotte/learn_options.hpp>
#include <cocotte/observer.hpp>

namespace cocotte {

inline constexpr const char* kTraceFormat = "cocotte-trace";
inline constexpr int kTraceVersion = 1;

struct TraceStep {
    enum class Kind { merge, artifact, classifier };
    Kind kind = Kind::merge;
    MergeAttempt merge;            // kind == merge
    ArtifactAttempt artifact;      // kind == artifact
    ClassifierTrained classifier;  // kind == classifier

    std::size_t group() const;
};

struct Trace {
    std::size_t points = 0;
    std::vector<std::string> input_names;
    std::vector<std::string> output_names;
    std::vector<OutputGroup> groups;
    std::vector<TraceStep> steps;
    std::optional<LearnRecord> learned_with;  // the options and source, when they were recorded
};

// Records a learning run; pass it as the learner's observer (it forwards nothing).
class TraceRecorder final : public LearnObserver {
  public:
    explicit TraceRecorder(const Dataset& data);
    void merge_accepted(const MergeAttempt& attempt) override;
    void merge_refused(const MergeAttempt& attempt) override;
    void artifact_dissolved(const ArtifactAttempt& attempt) override;
    void artifact_kept(const ArtifactAttempt& attempt) override;
    void classifier_trained(const ClassifierTrained& trained) override;
    const Trace& trace() const { return trace_; }
    Trace take() { return std::move(trace_); }

  private:
    Trace trace_;
};

std::string trace_to_json(const Trace& trace);
// Throws InputError naming `file_name` and the field for anything malformed.
Trace trace_from_json(const std::string& text, const std::string& file_name);
void save_trace(const Trace& trace, const std::filesystem::path& path);
Trace load_trace(const std::filesystem::path& path);

}  // namespace cocotte
