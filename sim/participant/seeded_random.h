// Deterministic random numbers for the participant simulator: the same seed gives the same
// bytes on every platform (std::normal_distribution is implementation-defined, so normals
// are generated here from the standard-specified std::mt19937_64 bit stream).
#pragma once

#include <cstdint>
#include <random>

namespace purkinje::sim {

/// SplitMix64 mixing step: derives well-separated child seeds, e.g. one per participant
/// (MixSeed(population_seed, index)) so participant i does not depend on how many are drawn.
uint64_t MixSeed(uint64_t seed, uint64_t stream);

class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform();
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal (Box-Muller, no cached second value so the stream is easy to reason about).
  double Normal();
  double Normal(double mean, double sd) { return mean + sd * Normal(); }
  /// Normal truncated to [lo, hi] by rejection (at most 64 draws, then clamped).
  double TruncatedNormal(double mean, double sd, double lo, double hi);
  /// Exponential waiting time with the given rate (1/s); rate <= 0 returns +infinity.
  double Exponential(double rate);
  bool Bernoulli(double p) { return Uniform() < p; }
  uint64_t NextU64() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace purkinje::sim
