// Seeded procedural textures for the eye renderer: a tileable value-noise image for skin and
// sclera, and an iris albedo map in polar coordinates (radial fibres, collarette, crypts,
// limbal ring). Same seed, same texture; cached per thread by seed.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace purkinje::sim {

/// Tileable scalar texture with values around 0 (roughly in [-1, 1]), sampled bilinearly with
/// wrap-around. Coordinates are in texels.
struct TileTexture {
  int size = 0;  // power of two
  std::vector<float> v;
  float Sample(double x, double y) const;
};

/// Iris albedo multiplier (mean about 1) over rho in [0, 1] (pupil margin to iris root) and
/// angle in [0, 2 pi).
struct IrisTexture {
  int n_rho = 0, n_theta = 0;
  std::vector<float> v;  // n_rho * n_theta, rho-major
  float Sample(double rho, double theta_rad) const;
};

struct EyeTextures {
  TileTexture skin;    // multi-octave noise, 256 texels
  TileTexture detail;  // fine noise (pores, sclera vessels), 256 texels
  IrisTexture iris;
};

/// Textures for `seed` (cached per thread; cheap to call per frame).
std::shared_ptr<const EyeTextures> GetEyeTextures(uint64_t seed);

/// SplitMix64 step: deterministic 64-bit hash used by the renderer's seeded choices.
inline uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
/// Uniform double in [0, 1) from a hash.
inline double HashToUnit(uint64_t h) { return (h >> 11) * (1.0 / 9007199254740992.0); }

}  // namespace purkinje::sim
