// A learned run as frames: the per-group caches and the one place a Frame is filled.
#include <stdexcept>

#include <cocotte/views/views.hpp>

namespace cocotte::views {
namespace {

Timeline& timeline_of(run::LearnedRun& run) {
    if (!run.timeline) throw std::logic_error("views: a run without a trace has no frames");
    return *run.timeline;
}

}  // namespace

ViewCaches compute_view_caches(run::LearnedRun& run, std::size_t group,
                               const DataViewSettings& settings) {
    if (group >= run.data.groups.size()) {
        throw std::invalid_argument("views: output group " + std::to_string(group) +
                                    " does not exist");
    }
    Timeline& timeline = timeline_of(run);
    ViewCaches caches;
    caches.group = group;
    caches.colours = compute_set_colours(timeline.trace(), group);
    caches.complexity = compute_complexity_history(timeline, group);
    if (run.model) caches.domains = compute_domain_map(run.data, *run.model, group, settings);
    return caches;
}

Frame make_frame(run::LearnedRun& run, const ViewCaches& caches, const std::string& title,
                 const FrameMoment& moment) {
    Timeline& timeline = timeline_of(run);
    timeline.seek(moment.step);
    Frame frame;
    frame.data = &run.data;
    frame.timeline = &timeline;
    frame.group = caches.group;
    frame.model = run.model ? &*run.model : nullptr;
    frame.domains = caches.domains ? &*caches.domains : nullptr;
    frame.complexity = &caches.complexity;
    frame.colours = &caches.colours;
    frame.hovered = moment.hovered;
    frame.selected = moment.selected;
    frame.replay = moment.replay;
    // A formula or a file has no physics to replay: the scene view says so.
    frame.can_replay = run.scene && run.scene->can_replay();
    frame.replay_time = moment.replay_time;
    frame.replay_speed = moment.replay_speed;
    frame.phase = moment.phase;
    frame.title = title;
    return frame;
}

}  // namespace cocotte::views
