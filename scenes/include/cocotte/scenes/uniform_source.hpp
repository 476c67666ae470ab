// Seeded uniform numbers with an explicit mapping from std::mt19937_64, so that a seed gives
// the same dataset with any standard library (std::uniform_real_distribution is not portable).
#pragma once

#include <cstdint>
#include <random>

namespace cocotte::scenes {

class UniformSource {
  public:
    explicit UniformSource(std::uint64_t seed) : engine_(seed) {}

    // In [0, 1): the top 53 bits of one draw.
    double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double between(double low, double high) { return low + (high - low) * unit(); }
    // In [-amplitude, amplitude).
    double symmetric(double amplitude) { return amplitude * (2.0 * unit() - 1.0); }

  private:
    std::mt19937_64 engine_;
};

}  // namespace cocotte::scenes
