// The views area of the window: the shared layout drawn behind the panels, plus the mouse:
// hover a point to read it, click it to replay it, click or drag the timeline to seek.
#pragma once

#include <string>

#include <cocotte/views/views.hpp>

#include "session.hpp"

namespace cocotte::studio {

struct CanvasInput {
    std::string layout;
    views::Rect area;
    double replay_time = 0.0;
    double phase = 0.0;
    bool mouse = true;  // false in scripted runs: the pointer's place must not change frames
};

// Remembers a drag that started on the timeline, across frames.
class Canvas {
  public:
    void draw(Session& session, const CanvasInput& input);

  private:
    void handle_mouse(Session& session, const views::Frame& frame, const views::Layout& layout,
                      const views::DataViewSettings& data_settings);
    bool scrubbing_ = false;
};

}  // namespace cocotte::studio
