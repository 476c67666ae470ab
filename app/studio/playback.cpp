// Playback state: stepping by whole steps, with the fraction of a step carried between frames.
#include "playback.hpp"

#include <algorithm>
#include <cmath>

namespace cocotte::studio {

void Playback::reset(std::size_t steps, bool play) {
    steps_ = steps;
    step_ = 0;
    pending_ = 0.0;
    playing_ = play && steps > 0;
}

void Playback::set_speed(double steps_per_second) {
    if (!std::isfinite(steps_per_second)) return;
    speed_ = std::clamp(steps_per_second, kMinSpeed, kMaxSpeed);
}

void Playback::update(double seconds) {
    if (!playing_ || !(seconds > 0.0)) return;
    pending_ += seconds * speed_;
    // The tolerance keeps 60 frames of 1/60 s at 10 steps/s at 10 steps, not 9.
    const double whole = std::floor(pending_ + 1e-9);
    pending_ = std::max(0.0, pending_ - whole);
    const double room = static_cast<double>(steps_ - step_);
    if (whole >= room) {
        step_ = steps_;
        playing_ = false;
        pending_ = 0.0;
        return;
    }
    step_ += static_cast<std::size_t>(whole);
}

void Playback::toggle() {
    if (playing_) {
        playing_ = false;
        return;
    }
    if (steps_ == 0) return;
    if (at_end()) step_ = 0;
    pending_ = 0.0;
    playing_ = true;
}

void Playback::step_forward() {
    playing_ = false;
    if (step_ < steps_) ++step_;
}

void Playback::step_back() {
    playing_ = false;
    if (step_ > 0) --step_;
}

void Playback::first() {
    playing_ = false;
    step_ = 0;
}

void Playback::last() {
    playing_ = false;
    step_ = steps_;
}

void Playback::restart() {
    step_ = 0;
    pending_ = 0.0;
    playing_ = steps_ > 0;
}

void Playback::seek(std::size_t step) {
    step_ = std::min(step, steps_);
    pending_ = 0.0;
}

}  // namespace cocotte::studio
