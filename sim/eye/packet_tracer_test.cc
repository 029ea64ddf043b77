// The packet tracer against the double-precision scalar tracer (TraceRay) ray by ray, over
// every pixel centre of the v3 fixture image, for scenes that exercise each surface: gaze,
// conic cornea, mascara, half-closed lid, blink, no lashes.
#include "sim/eye/packet_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "sim/eye/eye_test_fixtures.h"
#include "sim/eye/ray_table.h"

namespace purkinje::sim {
namespace {

struct Agreement {
  int rays = 0;
  int material_mismatch = 0;
  int material_mismatch_off_boundary = 0;  // mismatches where TraceRay agrees 0.01 px away
  double max_radiance_error = 0;           // absolute, over rays whose materials agree
  double sum_radiance_error = 0;
  int lanes_per_material[8] = {};
  int face_flagged = 0;     // rays MissesEyeRegion sends to the face-skin pass
  int face_violations = 0;  // ... where TraceRay sees anything but bare face skin
};

Agreement Compare(const EyeAnatomy& anatomy, const EyeState& state) {
  const EyeRig rig = testing::V3Rig();
  const RenderOptions opt;
  const EyeScene scene = PrepareEyeScene(rig, anatomy, EyeSide::kRight, state, opt);
  const PacketTracer tracer(scene);
  const auto table = GetRayTable(rig.camera);
  Agreement a;
  const int W = rig.camera.width_px, H = rig.camera.height_px;
  constexpr int kL = PacketTracer::kLanes;
  std::vector<float> dx(W), dy(W), rad(W);
  std::vector<uint8_t> mat(W);
  for (int v = 0; v < H; ++v) {
    // A whole row through TraceMany (the widest kernels, 16 lanes with AVX-512).
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      dx[u] = static_cast<float>(table->center_x[i]);
      dy[u] = static_cast<float>(table->center_y[i]);
    }
    tracer.TraceMany(dx.data(), dy.data(), W, rad.data(), mat.data());
    static_assert(640 % kL == 0);
    for (int u0 = 0; u0 + kL <= W; u0 += kL) {
      const unsigned face = tracer.MissesEyeRegion(&dx[u0], &dy[u0]);
      for (int l = 0; l < kL; ++l) {
        if (!(face >> l & 1)) continue;
        ++a.face_flagged;
        const RayHit ref = TraceRay(scene, Eigen::Vector3d(dx[u0 + l], dy[u0 + l], 1.0), opt);
        a.face_violations += ref.material != Material::kFace || ref.lash_coverage != 0;
      }
    }
    for (int u = 0; u < W; ++u) {
      // The scalar reference on the same (float) direction.
      const Eigen::Vector3d d(dx[u], dy[u], 1.0);
      const RayHit ref = TraceRay(scene, d, opt);
      ++a.rays;
      ++a.lanes_per_material[mat[u]];
      if (static_cast<uint8_t>(ref.material) != mat[u]) {
        ++a.material_mismatch;
        // A boundary ray: the scalar tracer itself changes material within 0.01 px.
        const double h = 0.01 / rig.camera.fx_px;
        bool boundary = false;
        for (const auto& [ex, ey] : {std::pair{h, 0.0}, {-h, 0.0}, {0.0, h}, {0.0, -h}})
          boundary |=
              TraceRay(scene, Eigen::Vector3d(dx[u] + ex, dy[u] + ey, 1.0), opt, false).material !=
              ref.material;
        if (!boundary) ++a.material_mismatch_off_boundary;
        continue;
      }
      const double err = std::abs(rad[u] - ref.radiance);
      a.max_radiance_error = std::max(a.max_radiance_error, err);
      a.sum_radiance_error += err;
    }
  }
  return a;
}

void Expect(const std::string& name, const Agreement& a) {
  SCOPED_TRACE(name);
  // Float moves a boundary by ~1e-5 mm: only rays within a hair of one may differ.
  EXPECT_EQ(a.material_mismatch_off_boundary, 0);
  EXPECT_LE(a.material_mismatch, 20) << "of " << a.rays;
  // Radiance in EyeRender::irradiance units (white Lambertian at the focus distance = 0.5).
  // Single precision moves lash edges (coverage changes by 1/footprint = ~400 per unit of lid
  // coordinate) and the polynomial exp / atan2 differ from libm by < 3e-8: measured at most
  // 4.2e-5, i.e. 0.01 grey levels if 1.0 were full scale.
  EXPECT_LT(a.max_radiance_error, 1e-4);
  // The face-skin pass takes only rays that TraceRay shades as bare face skin.
  EXPECT_EQ(a.face_violations, 0) << "of " << a.face_flagged;
  EXPECT_GT(a.face_flagged, a.rays / 3);
  std::printf("%s: materials", name.c_str());
  for (int m = 0; m < 8; ++m) std::printf(" %d", a.lanes_per_material[m]);
  std::printf("\n");
  std::printf(
      "%s: %d rays, %d material mismatches (%d off a boundary), radiance error max "
      "%.2e mean %.2e\n",
      name.c_str(), a.rays, a.material_mismatch, a.material_mismatch_off_boundary,
      a.max_radiance_error, a.sum_radiance_error / a.rays);
  std::printf("%s: %d rays to the face-skin pass, %d of them not bare face in TraceRay\n",
              name.c_str(), a.face_flagged, a.face_violations);
}

TEST(PacketTracer, AgreesWithScalarTracerOnEverySurface) {
  EyeState st;
  st.gaze_yaw_deg = 5;
  st.gaze_pitch_deg = 3;
  const Agreement plain = Compare(testing::TypicalAnatomy(), st);
  Expect("plain", plain);
  // The fixture shows every material the packet tracer draws (not the spectacle frame).
  for (Material m : {Material::kFace, Material::kLid, Material::kSclera, Material::kIris,
                     Material::kPupil, Material::kCanthus})
    EXPECT_GT(plain.lanes_per_material[static_cast<int>(m)], 100) << static_cast<int>(m);
}

TEST(PacketTracer, AgreesWithScalarTracerOnHardCases) {
  EyeAnatomy conic = testing::TypicalAnatomy();
  conic.cornea_asphericity_q = -0.26;
  EyeState extreme;
  extreme.gaze_yaw_deg = -22;
  extreme.gaze_pitch_deg = 12;
  const Agreement extreme_gaze = Compare(conic, extreme);
  Expect("conic Q=-0.26, extreme gaze", extreme_gaze);
  // Far off axis the camera sees the limbus through the cornea beyond the iris root.
  EXPECT_GT(extreme_gaze.lanes_per_material[static_cast<int>(Material::kLimbus)], 100);

  EyeAnatomy mascara = testing::TypicalAnatomy();
  mascara.mascara = true;
  EyeState half;
  half.blink = 0.5;
  half.gaze_pitch_deg = -10;
  Expect("mascara, half-closed lid", Compare(mascara, half));

  EyeAnatomy bare = testing::TypicalAnatomy();
  bare.eyelash_density = 0;
  EyeState blink;
  blink.blink = 1;
  Expect("no lashes, blink", Compare(bare, blink));
}

// The 4-lane SSE, 8-lane AVX2 and 16-lane AVX-512 kernels give the same bits (element-wise
// IEEE operations only, no FMA), so images do not depend on the machine's instruction set.
TEST(PacketTracer, SseAvx2AndAvx512KernelsGiveIdenticalBits) {
  const EyeRig rig = testing::V3Rig();
  EyeAnatomy conic = testing::TypicalAnatomy();
  conic.cornea_asphericity_q = -0.26;
  EyeState st;
  st.gaze_yaw_deg = 8;
  st.gaze_pitch_deg = -4;
  const EyeScene scene = PrepareEyeScene(rig, conic, EyeSide::kLeft, st, RenderOptions{});
  using Simd = PacketTracer::Simd;
  const PacketTracer sse(scene, Simd::kSse);
  EXPECT_EQ(sse.simd(), Simd::kSse);
  const PacketTracer avx2(scene, Simd::kAvx2);
  const PacketTracer avx512(scene, Simd::kAvx512);
  if (avx2.simd() != Simd::kAvx2) GTEST_SKIP() << "this CPU has no AVX2";
  const bool has_avx512 = avx512.simd() == Simd::kAvx512;
  if (!has_avx512) std::printf("this CPU has no AVX-512: SSE vs AVX2 only\n");
  const auto table = GetRayTable(rig.camera);
  constexpr int kL = PacketTracer::kLanes;
  const int W = rig.camera.width_px;
  std::vector<float> dx(W), dy(W), r1(W), r2(W), r3(W);
  std::vector<uint8_t> m1(W), m2(W), m3(W);
  int rays = 0, differing = 0;
  for (int v = 0; v < rig.camera.height_px; v += 2) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      dx[u] = static_cast<float>(table->center_x[i]);
      dy[u] = static_cast<float>(table->center_y[i]);
    }
    // W - 3 rays: full packets of every width and a padded tail.
    const int n = W - 3;
    sse.TraceMany(dx.data(), dy.data(), n, r1.data(), m1.data());
    avx2.TraceMany(dx.data(), dy.data(), n, r2.data(), m2.data());
    avx512.TraceMany(dx.data(), dy.data(), n, r3.data(), m3.data());
    for (int u = 0; u < n; ++u) {
      ++rays;
      differing += std::memcmp(&r1[u], &r2[u], sizeof(float)) != 0 || m1[u] != m2[u] ||
                   std::memcmp(&r1[u], &r3[u], sizeof(float)) != 0 || m1[u] != m3[u];
    }
    for (int u0 = 0; u0 + kL <= W; u0 += kL) {
      float f[kL], f1[kL], f2[kL];
      for (int l = 0; l < kL; ++l) f[l] = l / (kL - 1.0f);
      EXPECT_EQ(sse.MissesEyeRegion(&dx[u0], &dy[u0]), avx2.MissesEyeRegion(&dx[u0], &dy[u0]));
      const PacketTracer::FaceSpan span{
          0.2f, 0.3f, dx[u0] * 40, dx[u0 + kL - 1] * 40, dy[u0] * 40, dy[u0 + kL - 1] * 40};
      sse.FaceRadiance(f, span, f1);
      avx2.FaceRadiance(f, span, f2);
      for (int l = 0; l < kL; ++l) differing += std::memcmp(&f1[l], &f2[l], sizeof(float)) != 0;
    }
  }
  EXPECT_EQ(differing, 0) << "of " << rays;
}

TEST(PacketTracer, RefusesSpectacleScenes) {
  EyeAnatomy a = testing::TypicalAnatomy();
  a.spectacles = SpectacleLens{};
  const EyeScene scene =
      PrepareEyeScene(testing::V3Rig(), a, EyeSide::kRight, EyeState{}, RenderOptions{});
  EXPECT_FALSE(PacketTracer::Supports(scene));
  EXPECT_THROW(PacketTracer{scene}, std::invalid_argument);
}

}  // namespace
}  // namespace purkinje::sim
