// Frame times of the studio, split by whether a learning job was running (the benchmark),
// with each frame's time divided into waiting (the 60 fps cap), building the UI, rendering
// it and swapping.
#pragma once

#include <chrono>
#include <iosfwd>
#include <vector>

namespace cocotte::studio {

class FrameStats {
  public:
    void started();               // after waiting for the frame's turn and polling events
    void built();                 // after the views and panels are built (ImGui draw lists)
    void rendered(int vertices);  // after the GL calls, with the frame's vertex count
    // Call once per frame, after swapping; `learning` tells which series the frame joins.
    void frame_done(bool learning);
    void print(std::ostream& out) const;

    struct Sample {
        double total_ms;
        double wait_ms;
        double build_ms;
        double render_ms;
        double swap_ms;
        int vertices;
    };

  private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point last_ = Clock::now();
    Clock::time_point started_ = last_;
    Clock::time_point built_ = last_;
    Clock::time_point rendered_ = last_;
    int vertices_ = 0;
    bool first_ = true;
    std::vector<Sample> learning_;
    std::vector<Sample> idle_;
};

}  // namespace cocotte::studio
