// The studio's input as functions over plain state: which keys were pressed and where the mouse
// is, turned into playback, scene, panel and selection changes. keys.cpp and canvas.cpp read
// ImGui's io into these structs; tests and scripted runs build them directly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <cocotte/views/views.hpp>

#include "session.hpp"
#include "settings.hpp"

namespace cocotte::studio {

// The bound keys pressed this frame (auto-repeat already decided by the reader).
struct KeyPresses {
    bool play_pause = false;      // Space
    bool step_forward = false;    // Right
    bool step_back = false;       // Left
    bool first = false;           // Home
    bool last = false;            // End
    bool restart = false;         // R
    bool previous_scene = false;  // [
    bool next_scene = false;      // ]
    bool toggle_panels = false;   // Tab
    bool unpin = false;           // Escape: the inspector follows the step again
};

void apply_keys(const KeyPresses& keys, Session& session, StudioSettings& settings);

// The pointer in window pixels, with the left button's state this frame.
struct MouseState {
    ImVec2 position{-1e30f, -1e30f};  // far away: no pointer
    bool down = false;                // the left button is held
    bool clicked = false;             // it went down this frame
    bool over_panel = false;          // an ImGui window has the mouse (ImGui's WantCaptureMouse)
};

// Hover; click a point to pin it (select it, replay it, inspect its set), click empty space in
// the data view to unpin; click or drag the timeline to seek. Remembers a drag that started on
// the timeline, across frames.
class Pointer {
  public:
    // `frame` and `layout` are this frame's; `radius` is the hit radius in pixels.
    void update(const MouseState& mouse, Session& session, const views::Frame& frame,
                const views::Layout& layout, const views::DataViewSettings& data_settings,
                float radius);
    bool scrubbing() const { return scrubbing_; }

  private:
    bool scrubbing_ = false;
};

// Where a tooltip of `size` goes for the pointer at `pointer`: beside it, below it where the
// window has room, and never over `legend` (to the pointer's left when the right side would
// reach the legend). Returns the tooltip's top-left corner.
ImVec2 tooltip_position(ImVec2 pointer, ImVec2 size, views::Rect legend, views::Rect area);

// What the hover tooltip says about `point` at the current step: a title, its inputs, its
// outputs with their precision, and its set ("in set 12 with 8 points" or "alone in its own
// set").
std::vector<std::string> describe_point(const Session& session, PointIndex point);

}  // namespace cocotte::studio
