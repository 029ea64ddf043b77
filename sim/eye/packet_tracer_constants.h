// Per-frame constants of the packet tracer (packet_tracer.h) in single precision, and the
// lane kernels that read them. Internal to sim/eye: the kernels are compiled once per SIMD
// width (packet_tracer_lanes.inc) and chosen at run time; this header keeps them free of
// library types (plain floats and pointers) so that no inline library code is compiled for a
// wider instruction set than the machine may have.
#pragma once

#include <array>
#include <cstdint>

#include "sim/eye/eye_scene.h"

namespace purkinje::sim::packet_internal {

// A scene vector (camera frame).
struct C3 {
  float x = 0, y = 0, z = 0;
};

struct PacketLed {
  C3 position, direction;
  float intensity = 0;
  const float* cone_lut = nullptr;  // SceneLight::cone_lut, 257 entries
};

// A lash (EyeScene::Lash) for LashCoverage in float: its two segments as origin, direction
// and inverse squared length (0 for a degenerate segment), root width, and bounding box.
struct PacketLash {
  float x0, y0, v1x, v1y, inv1, x1, y1, v2x, v2y, inv2, width;
  float min_x, max_x, min_y, max_y;
};

struct PacketConstants {
  static constexpr int kMaxLeds = 16;
  PacketLed leds[kMaxLeds];
  int n_leds = 0;
  // Padded textures (PaddedTile, procedural_texture.h): texels, size (a power of two), stride
  // size + 1. The skin ones have the shading weights folded in (EyeTextures::face_skin ...).
  const float* face_skin = nullptr;
  const float* lid_skin = nullptr;
  const float* detail = nullptr;
  int skin_size = 0, detail_size = 0;
  const float* iris = nullptr;  // EyeTextures::iris_padded, n_rho x (n_theta + 1), rho-major
  int iris_n_rho = 0, iris_n_theta = 0;
  const int* lash_cell_start = nullptr;  // EyeScene::lash_cell_start
  const int* lash_cell_items = nullptr;  // EyeScene::lash_cell_items
  const PacketLash* lash = nullptr;      // EyeScene::lashes in float
  float lash_footprint = 0, inv_lash_footprint = 0;
  float diffuse_scale = 0;  // light_scale / pi
  float ambient = 0;
  C3 c;  // rotation centre
  float c2 = 0;
  C3 hx, hy, hz;
  float shell_cos2 = -1;  // EyeScene::shell_cos2
  float lid_cos2 = -1;    // the same for the lid sphere (-1: camera inside it)
  float face_k = 0, face_ox = 0, face_oy = 0, face_c = 0, face_depth = 0;
  float lid_r = 0, lash_r = 0;
  bool lashes = false;
  float canthus_x = 0, temporal_sign = 1, canthal_tilt = 0, lid_skew = 1, lid_top = 0,
        lid_bottom = 0;
  float skin_albedo = 0, skin_contrast = 0, lash_albedo = 0;
  bool mascara = false;
  // Globe.
  float eyeball_r = 0;
  bool cornea_sphere = true;
  C3 cornea_center, cornea_apex, cornea_axis_out;
  float cornea_r = 0, cornea_q = 0, limbus_depth = 0;
  // Per-frame terms of the rays from the camera centre (computed in double): sphere |c|^2 - R^2;
  // conicoid wz = apex.out and C = |apex|^2 + Q wz^2 - 2 R wz; iris plane offset iris.axis.
  float cornea_cc = 0, cornea_wz = 0, cornea_conic_c = 0, iris_plane = 0;
  float n_cornea = 1.3375;
  C3 iris_center, optical_axis, pupil_center, eye_x, eye_y, eye_z;
  float iris_r = 0, visible_iris_r = 0, pupil_r = 0, limbus_axial = 0, limbus_r = 0;
  float iris_albedo = 0, iris_contrast = 0, sclera_albedo = 0, pupil_albedo = 0;
};

}  // namespace purkinje::sim::packet_internal

namespace purkinje::sim::packet_sse {
constexpr int kLanes = 4;
/// The kernels on kLanes rays: as PacketTracer::Trace, MissesEyeRegion and FaceRadiance.
void Trace(const packet_internal::PacketConstants& k, const float* dx, const float* dy,
           float* radiance, uint8_t* material);
unsigned MissesEyeRegion(const packet_internal::PacketConstants& k, const float* dx,
                         const float* dy);
void FaceRadiance(const packet_internal::PacketConstants& k, const float* fraction,
                  const float* span, float* radiance);
}  // namespace purkinje::sim::packet_sse

namespace purkinje::sim::packet_avx2 {
constexpr int kLanes = 8;
/// True when this build has the AVX2 kernels and the CPU runs them.
bool Available();
void Trace(const packet_internal::PacketConstants& k, const float* dx, const float* dy,
           float* radiance, uint8_t* material);
unsigned MissesEyeRegion(const packet_internal::PacketConstants& k, const float* dx,
                         const float* dy);
void FaceRadiance(const packet_internal::PacketConstants& k, const float* fraction,
                  const float* span, float* radiance);
}  // namespace purkinje::sim::packet_avx2

namespace purkinje::sim::packet_avx512 {
constexpr int kLanes = 16;
/// True when this build has the AVX-512 kernels and the CPU runs them (F and DQ).
bool Available();
void Trace(const packet_internal::PacketConstants& k, const float* dx, const float* dy,
           float* radiance, uint8_t* material);
unsigned MissesEyeRegion(const packet_internal::PacketConstants& k, const float* dx,
                         const float* dy);
void FaceRadiance(const packet_internal::PacketConstants& k, const float* fraction,
                  const float* span, float* radiance);
}  // namespace purkinje::sim::packet_avx512
