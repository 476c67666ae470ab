// One learned run, the one place every entry point learns through: a data source (a registered
// scene or a CSV + structure pair) and the learner's options in; the dataset, the scene for
// replays, the model, the trace's timeline and the statistics out.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include <cocotte/dataset.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model.hpp>
#include <cocotte/observer.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/trace.hpp>

namespace cocotte::run {

// A registered scene, its parameters set over the scene's own defaults.
struct SceneSource {
    std::string name;
    std::map<std::string, double> parameters;
};

// A CSV and its structure file (the authors' format). Without parameters the first `rows` rows
// are read; with them the files are imported as a scene (`open_dataset_scene`: points, seed,
// noise), as the studio does.
struct FileSource {
    std::filesystem::path csv;
    std::filesystem::path structure;
    std::optional<std::size_t> rows;  // all rows when empty
    std::map<std::string, double> parameters;
};

using DataSource = std::variant<SceneSource, FileSource>;

// The points of a source, and the scene that made them (for replays; null when read from a
// file without parameters).
struct SourceData {
    Dataset data;
    std::shared_ptr<const scenes::Scene> scene;
    std::optional<SceneRecord> record;  // a registered scene's name and final parameters
};

// The registered scene `name`; throws UsageError (cocotte/run/usage.hpp) naming the known
// scenes and the closest one.
const scenes::SceneEntry& scene_entry(const std::string& name);

// Generates or reads the points. Throws std::invalid_argument for an unknown scene or a
// parameter out of range, InputError for a bad file.
SourceData load_source(const DataSource& source);

// Whether the run records the learner's steps: the timeline needs them, `cocotte learn` only
// when --trace asks. `record_steals` also records every steal COCOTTE+ tries as a step of its
// own (the studio; `learn --trace-steals`), `record` counts them per pair.
enum class TraceRecording { record, record_steals, skip };

struct LearnedRun {
    Dataset data;
    std::shared_ptr<const scenes::Scene> scene;  // for replays; may be null
    // Empty only in a preview (the points before learning).
    std::optional<Model> model;
    // Every step, seekable; empty when the trace was not recorded.
    std::optional<Timeline> timeline;
    LearnStats stats;

    const Trace* trace() const { return timeline ? &timeline->trace() : nullptr; }
};

// Learns `source.data` with `options`. Progress and cancellation go through `observer` (may be
// null); the model and trace carry the options and the scene in `learned_with`. Throws as
// learn() does (LearnCancelled when the observer asks to stop). Every mode is traced: COCOTTE+,
// batches and outliers have trace steps of their own (trace version 2; 3 for the steals tried).
LearnedRun learn_run(SourceData source, const LearnOptions& options, LearnObserver* observer,
                     TraceRecording recording = TraceRecording::record);
LearnedRun learn_run(const DataSource& source, const LearnOptions& options, LearnObserver* observer,
                     TraceRecording recording = TraceRecording::record);

// The points alone, with an empty timeline and no model: what the studio shows while learning.
LearnedRun preview_run(SourceData source);

}  // namespace cocotte::run
