// The Analysis panel's widgets: its section of the side panel (what to sweep, Run and Cancel,
// the progress) and the window of learning curves over the views, where a click on a curve
// point opens that run in the timeline.
#pragma once

#include <cocotte/views/views.hpp>

#include "analysis.hpp"
#include "session.hpp"

namespace cocotte::studio {

// The side panel's "Analysis" section.
void analysis_section(Analysis& analysis, Session& session);

// The curves window filling `area` (the views' part of the window) while it is visible.
void draw_analysis_curves(Analysis& analysis, Session& session, views::Rect area);

}  // namespace cocotte::studio
