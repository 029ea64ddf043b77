// The eye ray tracer's camera rays in single precision, eight at a time (SIMD lanes): the
// renderer's primary pass and its edge supersamples.
//
// Same scene model and shading as TraceRay (eye_scene.h) — face bowl, lid sphere with the
// palpebral fissure, lashes on their shell, sclera, corneal cap (sphere or conicoid) with
// Snell refraction onto the iris plane and pupil — for rays from the camera centre in scenes
// without a spectacle lens (Supports()); the renderer falls back to TraceRay otherwise. Float
// arithmetic moves surfaces by ~1e-5 mm (~1e-4 px), so materials agree with TraceRay except at
// that distance from a boundary, and radiance agrees to ~1e-5 relative (packet_tracer_test.cc);
// the ground truth is still computed in double precision by eye_ground_truth.
//
// Why: TraceRay in double costs about 1000 instructions a ray; at 640x480 the ~150k rays inside
// the lash shell made a frame take ~25 ms. The lanes share every scene constant and usually the
// same surfaces, so one packet costs little more than one scalar ray.
#pragma once

#include <cstdint>
#include <memory>

#include "sim/eye/eye_scene.h"

namespace purkinje::sim {

class PacketTracer {
 public:
  static constexpr int kLanes = 8;

  /// True when the packet tracer covers the scene (no spectacle lens).
  static bool Supports(const EyeScene& scene) { return !scene.lens.has_value(); }

  /// Which kernels run: 4 SSE lanes (baseline x86-64), 8 AVX2 lanes, 16 AVX-512 lanes. All
  /// give the same bits (element-wise IEEE single precision, no FMA).
  enum class Simd { kSse, kAvx2, kAvx512 };

  /// Prepares the frame's constants in float. `scene` must outlive the tracer (its textures and
  /// lashes are used in place). Uses the widest kernels the CPU runs, up to `widest`. Throws
  /// std::invalid_argument if !Supports(scene).
  explicit PacketTracer(const EyeScene& scene, Simd widest = Simd::kAvx512);
  /// The kernels in use.
  Simd simd() const { return simd_; }
  ~PacketTracer();
  PacketTracer(const PacketTracer&) = delete;
  PacketTracer& operator=(const PacketTracer&) = delete;

  /// Traces kLanes camera rays from the camera centre with directions (dx[i], dy[i], 1) in the
  /// camera frame (x/z, y/z of undistorted normalised coordinates). Writes each ray's radiance
  /// (as TraceRay(...).radiance) and its Material as uint8_t.
  void Trace(const float* dx, const float* dy, float* radiance, uint8_t* material) const;
  /// The same for n >= 0 rays, in packets of the kernels' width (16 with AVX-512).
  void TraceMany(const float* dx, const float* dy, int n, float* radiance, uint8_t* material) const;

  /// Bit i set where camera ray (dx[i], dy[i], 1) can see only the face skin, i.e. where Trace
  /// would shade it as bare face: rays that cannot reach the lash shell (RayMissesEyeRegion in
  /// eye_scene.h), and rays between the shell's and the lid sphere's silhouettes whose shell
  /// point lies in a lash-grid cell without lashes. Cone tests in float with a 1e-5 relative
  /// margin towards "may reach": a borderline ray takes Trace. 0 in spectacle scenes.
  unsigned MissesEyeRegion(const float* dx, const float* dy) const;

  /// Face skin lighting and head-frame texture coordinates (FaceSample) at the two ends of a
  /// span of a pixel row; the renderer interpolates FaceShading samples this way.
  struct FaceSpan {
    float light0 = 0, light1 = 0, x0_mm = 0, x1_mm = 0, y0_mm = 0, y1_mm = 0;
  };
  /// Face skin radiance (FaceRadiance in eye_scene.h) of kLanes samples at fractions
  /// fraction[i] in [0, 1] along `span`, the lighting and coordinates interpolated linearly.
  void FaceRadiance(const float* fraction, const FaceSpan& span, float* radiance) const;

  struct Constants;

 private:
  const EyeScene& scene_;
  std::unique_ptr<const Constants> k_;
  Simd simd_ = Simd::kSse;
};

}  // namespace purkinje::sim
