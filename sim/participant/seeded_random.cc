#include "sim/participant/seeded_random.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace purkinje::sim {

uint64_t MixSeed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double SeededRandom::Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double SeededRandom::Normal() {
  // Box-Muller; u1 in (0, 1] so the log is finite.
  const double u1 = 1.0 - Uniform();
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double SeededRandom::TruncatedNormal(double mean, double sd, double lo, double hi) {
  if (sd <= 0) return std::clamp(mean, lo, hi);
  for (int i = 0; i < 64; ++i) {
    const double v = Normal(mean, sd);
    if (v >= lo && v <= hi) return v;
  }
  return std::clamp(mean, lo, hi);
}

double SeededRandom::Exponential(double rate) {
  if (rate <= 0) return std::numeric_limits<double>::infinity();
  return -std::log(1.0 - Uniform()) / rate;
}

}  // namespace purkinje::sim
