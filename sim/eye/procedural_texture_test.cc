#include "sim/eye/procedural_texture.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace purkinje::sim
