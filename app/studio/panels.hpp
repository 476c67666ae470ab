// The studio's widgets: messages, scene picker, parameters, import, learning, playback, view.
#pragma once

#include "analysis.hpp"
#include "explore.hpp"
#include "session.hpp"
#include "settings.hpp"

namespace cocotte::studio {

// The side panel at the left edge, `height` tall; returns its width in pixels (0 when the
// panels are hidden, where a small progress overlay shows a running job instead).
// `analysis` and `explore` have their sections among them.
float draw_panels(Session& session, StudioSettings& settings, float height, Analysis& analysis,
                  ExploreMode& explore);

// The options schema's learner options (cocotte/run/options.hpp) as widgets: the next Learn's,
// or compare mode's second option set. Each is clamped to its command-line range; `points`, the
// rows the learning takes (0: not known), bounds the batches. A control that does not apply to
// the chosen mode is greyed out, its tooltip saying why.
void learner_options(LearnOptions& options, std::size_t points);

}  // namespace cocotte::studio
