#include "sim/eye/packet_tracer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "sim/eye/packet_tracer_constants.h"

#if defined(__SSE__)
#include <immintrin.h>
#endif

#define PURKINJE_PACKET_NS packet_sse
#define PURKINJE_PACKET_LANES 4
#define PURKINJE_PACKET_AVX2 0
#define PURKINJE_PACKET_AVX512 0
#include "sim/eye/packet_tracer_lanes.inc"

namespace purkinje::sim {

namespace {
packet_internal::C3 ToC3(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
}  // namespace

struct PacketTracer::Constants : packet_internal::PacketConstants {
  std::vector<packet_internal::PacketLash> lash_storage;
};

PacketTracer::PacketTracer(const EyeScene& s, Simd widest) : scene_(s) {
  if (widest >= Simd::kAvx512 && packet_avx512::Available())
    simd_ = Simd::kAvx512;
  else if (widest >= Simd::kAvx2 && packet_avx2::Available())
    simd_ = Simd::kAvx2;
  if (!Supports(s))
    throw std::invalid_argument("PacketTracer: scenes with a spectacle lens are not covered");
  auto k = std::make_unique<Constants>();
  if (s.leds.size() > static_cast<size_t>(Constants::kMaxLeds))
    throw std::invalid_argument("PacketTracer: more than 16 LEDs");
  k->face_skin = s.tex->face_skin.v.data();
  k->lid_skin = s.tex->lid_skin.v.data();
  k->skin_size = s.tex->face_skin.size;
  if (s.tex->lid_skin.size != k->skin_size)
    throw std::invalid_argument("PacketTracer: face and lid skin textures differ in size");
  k->detail = s.tex->detail_padded.v.data();
  k->detail_size = s.tex->detail_padded.size;
  k->lash_cell_start = s.lash_cell_start.data();
  k->lash_cell_items = s.lash_cell_items.data();
  k->lash_storage.reserve(s.lashes.size());
  for (const Lash& l : s.lashes) {
    auto f = [](double x) { return static_cast<float>(x); };
    auto inv_len2 = [](double vx, double vy) {
      const double l2 = vx * vx + vy * vy;
      return static_cast<float>(l2 > 0 ? 1 / l2 : 0);
    };
    const double v1x = l.x1 - l.x0, v1y = l.y1 - l.y0, v2x = l.x2 - l.x1, v2y = l.y2 - l.y1;
    k->lash_storage.push_back({f(l.x0), f(l.y0), f(v1x), f(v1y), inv_len2(v1x, v1y), f(l.x1),
                               f(l.y1), f(v2x), f(v2y), inv_len2(v2x, v2y), f(l.width), f(l.min_x),
                               f(l.max_x), f(l.min_y), f(l.max_y)});
  }
  k->lash = k->lash_storage.data();
  k->lash_footprint = static_cast<float>(s.lash_footprint);
  k->inv_lash_footprint = static_cast<float>(1 / s.lash_footprint);
  k->iris = s.tex->iris_padded.data();
  k->iris_n_rho = s.tex->iris.n_rho;
  k->iris_n_theta = s.tex->iris.n_theta;
  for (const SceneLight& l : s.leds) {
    packet_internal::PacketLed p;
    p.position = ToC3(l.position_mm);
    p.direction = ToC3(l.direction);
    p.intensity = static_cast<float>(l.intensity);
    p.cone_lut = l.cone_lut.data();
    k->leds[k->n_leds++] = p;
  }
  k->diffuse_scale = static_cast<float>(s.light_scale / M_PI);
  k->ambient = static_cast<float>(s.ambient);
  const EyePose& e = s.pose;
  k->c = ToC3(e.rotation_center_mm);
  k->c2 = static_cast<float>(e.rotation_center_mm.squaredNorm());
  k->hx = ToC3(s.hx);
  k->hy = ToC3(s.hy);
  k->hz = ToC3(s.hz);
  k->shell_cos2 = static_cast<float>(s.shell_cos2);
  {
    const double dist = e.rotation_center_mm.norm(), r = s.lid_radius_mm;
    k->lid_cos2 = dist > r ? static_cast<float>(1 - (r / dist) * (r / dist)) : -1.f;
  }
  k->face_k = static_cast<float>(s.face_curvature);
  k->face_ox = static_cast<float>(s.face_cam_x);
  k->face_oy = static_cast<float>(s.face_cam_y);
  k->face_c = static_cast<float>(s.face_cam_c);
  k->face_depth = static_cast<float>(s.face_depth_mm);
  k->lid_r = static_cast<float>(s.lid_radius_mm);
  k->lash_r = static_cast<float>(s.lash_radius_mm);
  k->lashes = !s.lashes.empty();
  k->canthus_x = static_cast<float>(s.canthus_x);
  k->temporal_sign = static_cast<float>(s.temporal_sign);
  k->canthal_tilt = static_cast<float>(s.canthal_tilt);
  k->lid_skew = static_cast<float>(s.lid_skew);
  k->lid_top = static_cast<float>(s.lid_top);
  k->lid_bottom = static_cast<float>(s.lid_bottom);
  k->skin_albedo = static_cast<float>(s.skin_albedo);
  k->skin_contrast = static_cast<float>(s.skin_contrast);
  k->lash_albedo = static_cast<float>(s.lash_albedo);
  k->mascara = s.mascara;
  k->eyeball_r = static_cast<float>(e.eyeball_radius_mm);
  k->cornea_sphere = e.cornea.IsSphere();
  k->cornea_center = ToC3(e.cornea.center_mm());
  k->cornea_apex = ToC3(e.cornea.apex_mm());
  k->cornea_axis_out = ToC3(e.cornea.optical_axis());
  k->cornea_r = static_cast<float>(e.cornea.radius_mm());
  k->cornea_q = static_cast<float>(e.cornea.q());
  k->limbus_depth = static_cast<float>(e.cornea.limbus_depth_mm());
  {
    const CorneaSurface& cs = e.cornea;
    k->cornea_cc =
        static_cast<float>(cs.center_mm().squaredNorm() - cs.radius_mm() * cs.radius_mm());
    const double wz = cs.apex_mm().dot(cs.optical_axis());
    k->cornea_wz = static_cast<float>(wz);
    k->cornea_conic_c =
        static_cast<float>(cs.apex_mm().squaredNorm() + cs.q() * wz * wz - 2 * cs.radius_mm() * wz);
    k->iris_plane = static_cast<float>(e.iris_center_mm.dot(e.optical_axis));
  }
  k->n_cornea = static_cast<float>(s.n_cornea);
  k->iris_center = ToC3(e.iris_center_mm);
  k->optical_axis = ToC3(e.optical_axis);
  k->pupil_center = ToC3(e.pupil_center_mm);
  k->eye_x = ToC3(e.R_cam_from_eye.col(0));
  k->eye_y = ToC3(e.R_cam_from_eye.col(1));
  k->eye_z = ToC3(e.R_cam_from_eye.col(2));
  k->iris_r = static_cast<float>(s.iris_radius_mm);
  k->visible_iris_r = static_cast<float>(std::min(s.iris_radius_mm, e.limbus_radius_mm));
  k->pupil_r = static_cast<float>(e.pupil_radius_mm);
  k->limbus_axial = static_cast<float>(e.limbus_axial_mm);
  k->limbus_r = static_cast<float>(e.limbus_radius_mm);
  k->iris_albedo = static_cast<float>(s.iris_albedo);
  k->iris_contrast = static_cast<float>(s.iris_contrast);
  k->sclera_albedo = static_cast<float>(s.sclera_albedo);
  k->pupil_albedo = static_cast<float>(s.pupil_albedo);
  k_ = std::move(k);
}

PacketTracer::~PacketTracer() = default;

// kLanes rays: one AVX2 kernel call or two SSE ones (identical bits either way; the AVX-512
// kernel is only used for TraceMany's full packets of 16).
void PacketTracer::Trace(const float* dx, const float* dy, float* radiance,
                         uint8_t* material) const {
  static_assert(kLanes == packet_avx2::kLanes && kLanes == 2 * packet_sse::kLanes);
  if (simd_ != Simd::kSse) return packet_avx2::Trace(*k_, dx, dy, radiance, material);
  packet_sse::Trace(*k_, dx, dy, radiance, material);
  packet_sse::Trace(*k_, dx + 4, dy + 4, radiance + 4, material + 4);
}

void PacketTracer::TraceMany(const float* dx, const float* dy, int n, float* radiance,
                             uint8_t* material) const {
  int i = 0;
  if (simd_ == Simd::kAvx512) {
    constexpr int kWide = packet_avx512::kLanes;
    for (; i + kWide <= n; i += kWide)
      packet_avx512::Trace(*k_, dx + i, dy + i, radiance + i, material + i);
  }
  for (; i + kLanes <= n; i += kLanes) Trace(dx + i, dy + i, radiance + i, material + i);
  if (i < n) {
    // The tail: padded with copies of the last ray.
    float px[kLanes], py[kLanes], rad[kLanes];
    uint8_t mat[kLanes];
    for (int l = 0; l < kLanes; ++l) {
      px[l] = dx[std::min(i + l, n - 1)];
      py[l] = dy[std::min(i + l, n - 1)];
    }
    Trace(px, py, rad, mat);
    for (int l = 0; i + l < n; ++l) {
      radiance[i + l] = rad[l];
      material[i + l] = mat[l];
    }
  }
}

unsigned PacketTracer::MissesEyeRegion(const float* dx, const float* dy) const {
  if (simd_ != Simd::kSse) return packet_avx2::MissesEyeRegion(*k_, dx, dy);
  const unsigned low = packet_sse::MissesEyeRegion(*k_, dx, dy);
  const unsigned high = packet_sse::MissesEyeRegion(*k_, dx + 4, dy + 4);
  return low | high << 4;
}

void PacketTracer::FaceRadiance(const float* fraction, const FaceSpan& span,
                                float* radiance) const {
  const float s[6] = {span.light0, span.light1, span.x0_mm, span.x1_mm, span.y0_mm, span.y1_mm};
  if (simd_ != Simd::kSse) return packet_avx2::FaceRadiance(*k_, fraction, s, radiance);
  packet_sse::FaceRadiance(*k_, fraction, s, radiance);
  packet_sse::FaceRadiance(*k_, fraction + 4, s, radiance + 4);
}

}  // namespace purkinje::sim
