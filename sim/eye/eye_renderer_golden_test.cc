// Golden hashes of spherical-cornea (Q = 0) renders and their truth: the conic cornea
// (cornea_surface.h) must leave the sphere's images and truth bit for bit as they were before
// it. The hashes were printed by this test on the tree just before the conic cornea was added
// (commit 1247f0a, the same compiler and flags; set PURKINJE_PRINT_GOLDEN=1 to print them).
// A deliberate change of the renderer's output must re-record them, saying so in the commit.
// Re-recorded (image hashes only; truth unchanged) when glints became the images of the LED
// discs (glint_footprint.h) instead of round paraxial discs, and the plain image's hash again
// when camera rays moved to the single-precision packet tracer (packet_tracer.h; the
// spectacle scene still takes the double-precision TraceRay, and its hash did not change),
// and the plain image's hash once more when the packet tracer's skin textures were folded into
// one padded lookup (procedural_texture.h CombineTiles), its lash coverage went to float and
// the face-skin pass took the ring between the lash shell and the lid sphere (truth and the
// glasses scene unchanged; the ground-truth solvers' speed-up left every bit of the truth).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/eye/eye_renderer.h"
#include "sim/eye/eye_test_fixtures.h"

namespace purkinje::sim {
namespace {

uint64_t Fnv1a(const void* data, size_t n, uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

struct Hashes {
  uint64_t image, truth;
};

Hashes HashOf(const EyeRender& r) {
  nlohmann::json j = ToJson(r.truth);
  j.erase("cornea_asphericity_q");  // a key added with the conic cornea (0 here)
  const std::string t = j.dump();
  return {Fnv1a(r.irradiance.data, r.irradiance.total() * r.irradiance.elemSize()),
          Fnv1a(t.data(), t.size())};
}

void Check(const char* name, const EyeRender& r, uint64_t image, uint64_t truth) {
  const Hashes h = HashOf(r);
  if (std::getenv("PURKINJE_PRINT_GOLDEN"))
    std::printf("%s: image 0x%016llxull truth 0x%016llxull\n", name,
                static_cast<unsigned long long>(h.image), static_cast<unsigned long long>(h.truth));
  EXPECT_EQ(h.image, image) << name;
  EXPECT_EQ(h.truth, truth) << name;
}

TEST(EyeRendererGolden, SphericalCorneaImageAndTruthUnchanged) {
  const EyeRig rig = testing::V3Rig();
  EyeState st;
  st.gaze_yaw_deg = 6;
  st.gaze_pitch_deg = 3;
  const EyeRender plain =
      RenderEye(rig, testing::TypicalAnatomy(), EyeSide::kRight, st, RenderOptions{}, 5);
  Check("plain", plain, 0x39b9c4a127ca21eaull, 0x7f1b2b6c256151e8ull);

  // Spectacles and the fourth Purkinje image: the Newton paths through the lens and the eye.
  EyeAnatomy a = testing::TypicalAnatomy();
  SpectacleLens lens;
  lens.back_radius_mm = 120;
  lens.front_radius_mm = 160;
  lens.vertex_distance_mm = 9;
  a.spectacles = lens;
  RenderOptions opt;
  opt.fourth_purkinje = true;
  st.gaze_yaw_deg = -4;
  const EyeRender glasses = RenderEye(rig, a, EyeSide::kLeft, st, opt, 6);
  Check("glasses_p4", glasses, 0x4899b777170e3975ull, 0x43e3be3df230e0caull);
}

}  // namespace
}  // namespace purkinje::sim
