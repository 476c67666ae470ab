// The views area of the window: the shared layout drawn behind the panels, plus the mouse:
// hover a point to read it (one tooltip, beside the legend), click it to pin it, click or drag
// the timeline to seek; hover shortened text to read it whole.
#pragma once

#include <string>

#include <cocotte/views/views.hpp>

#include "interaction.hpp"
#include "session.hpp"

namespace cocotte::studio {

struct CanvasInput {
    std::string layout;
    views::Rect area;
    double replay_time = 0.0;                          // on the replay's own clock
    double replay_speed = views::kDefaultReplaySpeed;  // named in the scene's caption
    double phase = 0.0;
    bool mouse = true;  // false in scripted runs without a script: the pointer must not count
    views::Explanation explanation = views::ViewSettings{}.explanation;  // the captions' words
};

// The pointer as ImGui's io has it this frame (real, or injected by a script before NewFrame).
MouseState imgui_mouse();

class Canvas {
  public:
    // Hover, select and scrub from this frame's pointer; call before draw(), so a click's
    // experiment is drawn (from its replay's start) in the same frame.
    void handle_pointer(Session& session, const CanvasInput& input);
    void draw(Session& session, const CanvasInput& input);
    // What the last draw() put where: the views' boxes and the tooltip (parent "overlay").
    const views::DrawRecord& record() const { return record_; }

  private:
    Pointer pointer_;  // remembers a drag on the timeline across frames
    views::DrawRecord record_;
};

}  // namespace cocotte::studio
