// ImGui widgets of Explore mode: the side panel's section (the command's options, start,
// pause, cancel) and the window over the views (the inputs each round chose from and chose, on
// the last model's domains, and the learning curves growing).
#pragma once

#include <cocotte/views/views.hpp>

#include "explore.hpp"
#include "session.hpp"

namespace cocotte::studio {

void explore_section(ExploreMode& explore, Session& session);
// Fills `area` (the views' room) with the Explore window while it is visible.
void draw_explore_window(ExploreMode& explore, views::Rect area);

// "frontier round 3 / 10 · 130 of 400 experiments · learning round 4 · 12.3 s", or how it ended.
std::string explore_progress_text(const ExploreJob& job, const ExploreSnapshot* snapshot);

// Draws the inputs plot of `snapshot` in `rect`: the last model's domains over the two plotted
// inputs, every experiment run so far, the last round's candidates faint and its chosen
// experiments marked, axes and a legend. Only adds to `draw`.
// `strategy` indexes the snapshot's strategies.
void draw_explore_inputs(ImDrawList* draw, const ExploreSnapshot& snapshot, std::size_t strategy,
                         views::Rect rect);

}  // namespace cocotte::studio
