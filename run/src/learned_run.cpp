// The learned run: load the source, learn with a trace recorder beside the caller's observer,
// build the timeline.
#include <cocotte/run/learned_run.hpp>

#include <stdexcept>
#include <vector>

#include <cocotte/io.hpp>
#include <cocotte/run/usage.hpp>

namespace cocotte::run {
namespace {

void set_parameters(scenes::Scene& scene, const std::map<std::string, double>& parameters) {
    for (const auto& [name, value] : parameters) scene.set_parameter(name, value);
}

SourceData load(const SceneSource& source) {
    std::shared_ptr<scenes::Scene> scene = scene_entry(source.name).create();
    set_parameters(*scene, source.parameters);
    SourceData loaded{scene->generate(), scene, SceneRecord{source.name, {}}};
    for (const scenes::Parameter& parameter : scene->parameters()) {
        loaded.record->parameters[parameter.name] = parameter.value;
    }
    return loaded;
}

SourceData load(const FileSource& source) {
    if (source.parameters.empty()) {
        return {read_dataset(source.csv, source.structure, source.rows), nullptr, std::nullopt};
    }
    std::shared_ptr<scenes::Scene> scene =
        scenes::open_dataset_scene(source.csv.string(), source.structure.string());
    if (source.rows) scene->set_parameter("points", static_cast<double>(*source.rows));
    set_parameters(*scene, source.parameters);
    return {scene->generate(), scene, std::nullopt};
}

}  // namespace

const scenes::SceneEntry& scene_entry(const std::string& name) {
    const scenes::SceneEntry* entry = scenes::find_scene(name);
    if (entry == nullptr) {
        throw UsageError("--scene: " + unknown_name_message("scene", name, scene_names()));
    }
    return *entry;
}

SourceData load_source(const DataSource& source) {
    SourceData loaded = std::visit([](const auto& s) { return load(s); }, source);
    loaded.data.validate();
    return loaded;
}

LearnedRun learn_run(SourceData source, const LearnOptions& options, LearnObserver* observer,
                     TraceRecording recording) {
    LearnedRun run;
    run.data = std::move(source.data);
    run.scene = std::move(source.scene);
    const LearnRecord record{options, std::move(source.record)};
    const bool recorded = recording != TraceRecording::skip;
    TraceRecorder recorder(run.data, recording == TraceRecording::record_steals
                                         ? StealDetail::recorded
                                         : StealDetail::counted);
    std::vector<LearnObserver*> observers;
    if (observer != nullptr) observers.push_back(observer);
    if (recorded) observers.push_back(&recorder);
    ObserverFanout fanout(observers);
    run.model = learn(run.data, options, &fanout, &run.stats);
    run.model->learned_with = record;
    if (recorded) {
        Trace trace = recorder.take();
        trace.learned_with = record;
        run.timeline.emplace(run.data, std::move(trace));
    }
    return run;
}

LearnedRun learn_run(const DataSource& source, const LearnOptions& options, LearnObserver* observer,
                     TraceRecording recording) {
    return learn_run(load_source(source), options, observer, recording);
}

LearnedRun preview_run(SourceData source) {
    LearnedRun run;
    run.data = std::move(source.data);
    run.scene = std::move(source.scene);
    run.timeline.emplace(
        run.data,
        Trace{
            run.data.size(), run.data.input_names, run.data.output_names, run.data.groups, {}, {}});
    return run;
}

}  // namespace cocotte::run
