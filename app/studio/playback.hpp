// Where the studio is in a timeline and how it moves: play, pause, step, seek, at a speed.
#pragma once

#include <cstddef>

namespace cocotte::studio {

// Pure state, no clock of its own: the main loop feeds it the frame's duration, so tests and
// scripted screenshots drive it with a fixed step and get the same frames every run.
class Playback {
  public:
    static constexpr double kMinSpeed = 0.25;   // steps per second
    static constexpr double kMaxSpeed = 500.0;  // steps per second
    static constexpr double kDefaultSpeed = 8.0;

    // A new timeline: back to step 0, paused unless asked to play.
    void reset(std::size_t steps, bool play = false);

    std::size_t step() const { return step_; }
    std::size_t steps() const { return steps_; }
    bool playing() const { return playing_; }
    bool at_end() const { return step_ == steps_; }
    double speed() const { return speed_; }
    void set_speed(double steps_per_second);

    // Advances by `seconds` of play; stops at the last step.
    void update(double seconds);

    // Play from the start when at the end, so Space after a finished run replays it.
    void toggle();
    void pause() { playing_ = false; }
    void step_forward();
    void step_back();
    void first();
    void last();
    void restart();  // first() and play
    void seek(std::size_t step);

  private:
    std::size_t step_ = 0;
    std::size_t steps_ = 0;
    bool playing_ = false;
    double speed_ = kDefaultSpeed;
    double pending_ = 0.0;  // fraction of a step accumulated between frames
};

// The scene view's replay clock: seconds into the replayed experiment, on its own clock. It
// advances by the frame's duration times the replay speed, so a change of speed takes effect
// from the next frame on without a jump in the replay.
class ReplayClock {
  public:
    // A newly selected experiment starts from its first frame.
    void restart() { seconds_ = 0.0; }
    void update(double frame_seconds, double speed) { seconds_ += frame_seconds * speed; }
    double seconds() const { return seconds_; }

  private:
    double seconds_ = 0.0;
};

}  // namespace cocotte::studio
