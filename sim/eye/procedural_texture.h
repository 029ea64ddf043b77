// Seeded procedural textures for the eye renderer: a tileable value-noise image for skin and
// sclera, and an iris albedo map in polar coordinates (radial fibres, collarette, crypts,
// limbal ring). Same seed, same texture; cached per thread by seed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace purkinje::sim {

/// floor(x) as an int for |x| < 2^31, without a libm call (the renderer samples textures for
/// every pixel; the result equals static_cast<int>(std::floor(x)) exactly).
inline int FloorToInt(double x) {
  const int i = static_cast<int>(x);
  return i - (x < i ? 1 : 0);
}

/// Tileable scalar texture with values around 0 (roughly in [-1, 1]), sampled bilinearly with
/// wrap-around. Coordinates are in texels.
struct TileTexture {
  int size = 0;  // power of two
  std::vector<float> v;
  float Sample(double x, double y) const {
    const int fx = FloorToInt(x), fy = FloorToInt(y);
    const int mask = size - 1;
    const int ix = fx & mask, iy = fy & mask;
    const int jx = (ix + 1) & mask, jy = (iy + 1) & mask;
    const float tx = static_cast<float>(x - fx), ty = static_cast<float>(y - fy);
    const float* r0 = &v[iy * size];
    const float* r1 = &v[jy * size];
    const float a = r0[ix], b = r0[jx], c = r1[ix], d = r1[jx];
    return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
  }
};

/// Iris albedo multiplier (mean about 1) over rho in [0, 1] (pupil margin to iris root) and
/// angle in [0, 2 pi).
struct IrisTexture {
  int n_rho = 0, n_theta = 0;
  std::vector<float> v;  // n_rho * n_theta, rho-major
  float Sample(double rho, double theta_rad) const {
    double r = rho * n_rho - 0.5;
    if (r < 0) r = 0;
    if (r > n_rho - 1) r = n_rho - 1;
    double a = theta_rad / (2 * M_PI) * n_theta;
    a -= FloorToInt(a / n_theta) * static_cast<double>(n_theta);
    const int r0 = static_cast<int>(r), r1 = std::min(r0 + 1, n_rho - 1);
    const int fa = FloorToInt(a);
    const int a0 = static_cast<int>(a) % n_theta, a1 = (a0 + 1) % n_theta;
    const float tr = static_cast<float>(r - r0), ta = static_cast<float>(a - fa);
    const float* row0 = &v[r0 * n_theta];
    const float* row1 = &v[r1 * n_theta];
    return (1 - tr) * ((1 - ta) * row0[a0] + ta * row0[a1]) +
           tr * ((1 - ta) * row1[a0] + ta * row1[a1]);
  }
};

/// A TileTexture laid out for SIMD bilinear lookups (packet_tracer.h): size x size texels
/// stored with stride size + 1, the first column repeated after the last and the first row
/// after the last. A lookup at wrapped texel (ix, iy) reads v[iy * stride + ix] and its right
/// neighbour, and the same pair one row down: two adjacent floats each, never wrapping.
struct PaddedTile {
  int size = 0;          // power of two
  std::vector<float> v;  // (size + 1) * (size + 1)
  int stride() const { return size + 1; }
  /// Same value as TileTexture::Sample of the texture it was made from.
  float Sample(double x, double y) const {
    const int fx = FloorToInt(x), fy = FloorToInt(y);
    const int mask = size - 1;
    const float tx = static_cast<float>(x - fx), ty = static_cast<float>(y - fy);
    const float* r0 = &v[static_cast<size_t>(fy & mask) * stride() + (fx & mask)];
    const float* r1 = r0 + stride();
    return (1 - ty) * ((1 - tx) * r0[0] + tx * r0[1]) + ty * ((1 - tx) * r1[0] + tx * r1[1]);
  }
};

/// `t` padded (same texels).
PaddedTile PadTile(const TileTexture& t);

/// One texture of 2 * coarse.size texels whose bilinear sample at (x, y) is
/// w_coarse * coarse.Sample(x / 2, y / 2) + w_fine * fine.Sample(x, y), exactly up to float
/// rounding: each texel cell of the result lies inside one cell of `coarse`, where coarse's
/// bilinear interpolant is itself bilinear in (x, y), so interpolating its values at the
/// result's texels reproduces it. (Why: the skin shading sums two textures at scales 1 : 2;
/// one lookup instead of two.) Throws std::invalid_argument unless fine.size divides
/// 2 * coarse.size.
PaddedTile CombineTiles(const TileTexture& coarse, float w_coarse, const TileTexture& fine,
                        float w_fine);

// How the renderer applies the skin textures (eye_scene.cc, packet_tracer_lanes.inc): texture
// coordinates are head-frame x, y in mm times these scales, and the albedo is modulated by
// 1 + contrast * (weight * skin + kSkinDetailWeight * detail).
constexpr double kSkinTexelsPerMm = 6.4, kDetailTexelsPerMm = 12.8;
constexpr double kFaceSkinWeight = 0.15, kLidSkinWeight = 0.12, kSkinDetailWeight = 0.04;

struct EyeTextures {
  TileTexture skin;    // multi-octave noise, 256 texels
  TileTexture detail;  // fine noise (pores, sclera vessels), 256 texels
  IrisTexture iris;
  // The packet tracer's copies: padded, and for the skin with the shading weights folded in
  // (CombineTiles, sampled at kDetailTexelsPerMm).
  PaddedTile face_skin;  // kFaceSkinWeight skin + kSkinDetailWeight detail
  PaddedTile lid_skin;   // kLidSkinWeight skin + kSkinDetailWeight detail
  PaddedTile detail_padded;
  std::vector<float> iris_padded;  // n_rho x (n_theta + 1), column 0 repeated at the end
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
