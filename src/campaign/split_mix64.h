// The random numbers of a campaign's plan (src/campaign/run_plan.h): SplitMix64 streams and the
// formulas that turn them into numbers, written here rather than taken from std:: distributions,
// whose output differs between standard libraries. Every call is part of every campaign's plan:
// changing one changes which scenario each run of an existing campaign is.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace cartpole {

// SplitMix64 (Steele, Lea and Flood 2014): a counter-based stream, cheap to key by index.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in (0, 1): 53 random bits, never 0 (so log() below is finite).
  double unit() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

// Box–Muller: one standard normal from two uniforms.
inline double standard_normal(SplitMix64& rng) {
  const double u1 = rng.unit(), u2 = rng.unit();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// |z| of standard_normal() from two 53-bit uniforms never exceeds sqrt(-2 ln 2^-54) = 8.65: the
// bound that keeps a distribution's draws finite when its settings are checked against it.
inline constexpr double kMaxStandardNormal = 8.7;

}  // namespace cartpole
