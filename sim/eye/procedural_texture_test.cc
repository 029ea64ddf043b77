#include "sim/eye/procedural_texture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace purkinje::sim {
namespace {

// The inlined floor used by the texture lookups must equal std::floor exactly, including
// negative coordinates, integers and values just below an integer.
TEST(ProceduralTexture, FloorToIntEqualsStdFloor) {
  const double values[] = {0.0,           -0.0,   0.5,     -0.5,  1.0,    -1.0,      2.9999999999,
                           -2.9999999999, 1e-300, -1e-300, 255.5, -255.5, 123456.75, -123456.75};
  for (double x : values) EXPECT_EQ(FloorToInt(x), static_cast<int>(std::floor(x))) << x;
  for (int i = -2000; i <= 2000; ++i) {
    const double x = i * 0.37;
    EXPECT_EQ(FloorToInt(x), static_cast<int>(std::floor(x))) << x;
    EXPECT_EQ(FloorToInt(std::nextafter(double(i), -1e9)), i - 1) << i;
  }
}

// Sampling wraps around the tile and interpolates bilinearly between texels.
TEST(ProceduralTexture, TileSampleWrapsAndInterpolates) {
  const auto tex = GetEyeTextures(3);
  const TileTexture& t = tex->skin;
  ASSERT_EQ(t.size, 256);
  EXPECT_EQ(t.Sample(3, 5), t.v[5 * 256 + 3]);
  EXPECT_EQ(t.Sample(3 - 256, 5 + 512), t.v[5 * 256 + 3]);
  EXPECT_FLOAT_EQ(t.Sample(-0.5, 0), 0.5f * (t.v[255] + t.v[0]));
  EXPECT_FLOAT_EQ(t.Sample(10, 7.25), 0.75f * t.v[7 * 256 + 10] + 0.25f * t.v[8 * 256 + 10]);
}

// The padded copy samples exactly as the original, including across the wrap-around seams
// (where the padding column and row stand in for column and row 0).
TEST(ProceduralTexture, PaddedTileSamplesAsTheOriginal) {
  const auto tex = GetEyeTextures(3);
  const PaddedTile p = PadTile(tex->detail);
  ASSERT_EQ(p.size, 256);
  ASSERT_EQ(p.v.size(), 257u * 257u);
  uint64_t h = 11;
  int differing = 0;
  for (int i = 0; i < 20000; ++i) {
    h = SplitMix64(h);
    const double x = -600 + 1200 * HashToUnit(h);
    h = SplitMix64(h);
    const double y = i % 10 == 0 ? 255.0 + HashToUnit(h) : -600 + 1200 * HashToUnit(h);
    differing += p.Sample(x, y) != tex->detail.Sample(x, y);
  }
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(tex->detail_padded.v, p.v);
}

// CombineTiles: one bilinear lookup of the combined texture at (x, y) equals
// w_c coarse(x / 2, y / 2) + w_f fine(x, y) of the two textures' own bilinear lookups, up to
// float rounding (the texels are rounded once more, and the bilinear weights of the two
// lookups differ in their last bit). Both skin textures of EyeTextures are checked.
TEST(ProceduralTexture, CombinedSkinTexturesEqualTheWeightedSumOfBoth) {
  const auto tex = GetEyeTextures(9);
  ASSERT_EQ(tex->face_skin.size, 2 * tex->skin.size);
  struct Case {
    const PaddedTile* combined;
    double w_skin;
  };
  for (const Case& c :
       {Case{&tex->face_skin, kFaceSkinWeight}, Case{&tex->lid_skin, kLidSkinWeight}}) {
    uint64_t h = 5;
    double max_err = 0;
    for (int i = 0; i < 20000; ++i) {
      h = SplitMix64(h);
      const double x = -700 + 1400 * HashToUnit(h);
      h = SplitMix64(h);
      const double y = -700 + 1400 * HashToUnit(h);
      const double sum =
          c.w_skin * tex->skin.Sample(x / 2, y / 2) + kSkinDetailWeight * tex->detail.Sample(x, y);
      max_err = std::max(max_err, std::abs(c.combined->Sample(x, y) - sum));
    }
    // Texel values are O(1) and the weights 0.04-0.15: float rounding is ~1e-8.
    EXPECT_LT(max_err, 1e-6) << c.w_skin;
    std::printf("combined skin texture (skin weight %.2f) vs the sum of both: max error %.2e\n",
                c.w_skin, max_err);
  }
  TileTexture odd;
  odd.size = 3;
  odd.v.assign(9, 0.f);
  EXPECT_THROW(CombineTiles(tex->skin, 1, odd, 1), std::invalid_argument);
}

}  // namespace
}  // namespace purkinje::sim
