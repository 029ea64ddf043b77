#include "sim/eye/eye_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sim/eye/eye_ground_truth.h"
#include "sim/eye/eye_scene.h"
#include "sim/eye/glint_footprint.h"
#include "sim/eye/packet_tracer.h"
#include "sim/eye/procedural_texture.h"
#include "sim/eye/ray_table.h"

namespace purkinje::sim {

EyeRender RenderEye(const EyeRig& rig, const EyeAnatomy& anatomy, EyeSide side,
                    const EyeState& state, const RenderOptions& options, uint64_t seed) {
  const CameraIntrinsics& cam = rig.camera;
  if (options.samples_per_pixel < 1)
    throw std::invalid_argument("RenderOptions.samples_per_pixel must be >= 1");
  if (options.max_simd_lanes != 4 && options.max_simd_lanes != 8 && options.max_simd_lanes != 16)
    throw std::invalid_argument("RenderOptions.max_simd_lanes must be 4, 8 or 16");
  const auto table = GetRayTable(cam);  // validates the image size and focal lengths
  const EyeScene scene = PrepareEyeScene(rig, anatomy, side, state, options);
  const int W = cam.width_px, H = cam.height_px;

  EyeRender out;
  out.irradiance.create(H, W, CV_32FC1);
  thread_local std::vector<uint8_t> material;
  material.resize(static_cast<size_t>(W) * H);

  // Cheap skin shading: away from the eye region, the skin's lighting and texture coordinates
  // are sampled every kStep pixels and interpolated bilinearly; only the texture is looked up
  // per pixel. (Relative error of the interpolated lighting: below 1e-3 on the fixtures.)
  constexpr int kStep = 8;
  const int gw = (W + kStep - 1) / kStep + 1, gh = (H + kStep - 1) / kStep + 1;
  thread_local std::vector<FaceSample> grid_storage;
  grid_storage.assign(static_cast<size_t>(gw) * gh, FaceSample{});
  thread_local std::vector<uint8_t> grid_done_storage;
  grid_done_storage.assign(static_cast<size_t>(gw) * gh, 0);
  FaceSample* const grid = grid_storage.data();
  uint8_t* const grid_done = grid_done_storage.data();
  auto node = [&](int gi, int gj) -> const FaceSample& {
    const size_t k = static_cast<size_t>(gj) * gw + gi;
    if (!grid_done[k]) {
      const int u = std::min(gi * kStep, W - 1), v = std::min(gj * kStep, H - 1);
      double dx, dy;
      table->Direction(u, v, 0.5, 0.5, &dx, &dy);
      grid[k] = FaceShading(scene, Eigen::Vector3d(dx, dy, 1.0));
      grid_done[k] = 1;
    }
    return grid[k];
  };

  // Camera rays go through the single-precision packet tracer where it covers the scene (no
  // spectacle lens), else through TraceRay one at a time.
  std::optional<PacketTracer> packets;
  if (PacketTracer::Supports(scene)) {
    using Simd = PacketTracer::Simd;
    packets.emplace(scene, options.max_simd_lanes >= 16  ? Simd::kAvx512
                           : options.max_simd_lanes >= 8 ? Simd::kAvx2
                                                         : Simd::kSse);
  }
  constexpr int kLanes = PacketTracer::kLanes;

  // Pass 1: one ray through each pixel centre.
  if (packets) {
    // Per row, kLanes pixels at a time (inside one grid cell, as kStep is a multiple of
    // kLanes): lanes whose ray misses the lash shell take the face skin interpolated from the
    // cell's grid nodes (texture per pixel); the rest are collected and traced kLanes at a time.
    static_assert(kStep % kLanes == 0);
    // Fractions along a whole cell (u1 - u0 = kStep); the last cell of a row may be shorter.
    float cell_frac[kStep];
    for (int l = 0; l < kStep; ++l) cell_frac[l] = static_cast<float>(l) / kStep;
    // Per-row scratch (thread_local storage reused across frames, used through plain pointers
    // so that the loops do not look up the thread's storage at each access).
    thread_local std::vector<int> pending_storage;
    thread_local std::vector<float> pending_xyr;
    thread_local std::vector<uint8_t> pending_mat_storage;
    pending_storage.resize(W);
    pending_xyr.resize(3 * static_cast<size_t>(W));
    pending_mat_storage.resize(W);
    int* const pending = pending_storage.data();
    float* const pending_x = pending_xyr.data();
    float* const pending_y = pending_x + W;
    float* const pending_rad = pending_y + W;
    uint8_t* const pending_mat = pending_mat_storage.data();
    for (int v = 0; v < H; ++v) {
      float* row = out.irradiance.ptr<float>(v);
      uint8_t* mrow = &material[static_cast<size_t>(v) * W];
      const int gj = v / kStep;
      const int v0 = gj * kStep, v1 = std::min((gj + 1) * kStep, H - 1);
      const double fv = v1 > v0 ? double(v - v0) / (v1 - v0) : 0;
      const float* row_x = &table->center_xf[static_cast<size_t>(v) * W];
      const float* row_y = &table->center_yf[static_cast<size_t>(v) * W];
      int n_pending = 0;
      for (int gi = 0, u0 = 0; u0 < W; ++gi, u0 += kStep) {
        const int u1 = std::min(u0 + kStep, W - 1);
        bool nodes_known = false, nodes_hit = false;
        PacketTracer::FaceSpan span;
        for (int c0 = u0; c0 < std::min(u0 + kStep, W); c0 += kLanes) {
          const int n_lanes = std::min(kLanes, W - c0);
          float px[kLanes], py[kLanes], short_frac[kLanes], rad[kLanes];
          const float *lx = row_x + c0, *ly = row_y + c0, *frac = cell_frac + (c0 - u0);
          if (n_lanes < kLanes || u1 - u0 != kStep) {
            for (int l = 0; l < kLanes; ++l) {
              const int u = c0 + std::min(l, n_lanes - 1);
              px[l] = row_x[u];
              py[l] = row_y[u];
              short_frac[l] =
                  u1 > u0 ? static_cast<float>(u - u0) / static_cast<float>(u1 - u0) : 0.f;
            }
            lx = px;
            ly = py;
            frac = short_frac;
          }
          unsigned face = packets->MissesEyeRegion(lx, ly);
          if (face && !nodes_known) {
            nodes_known = true;
            const FaceSample& a = node(gi, gj);
            const FaceSample& b = node(gi + 1, gj);
            const FaceSample& c = node(gi, gj + 1);
            const FaceSample& e = node(gi + 1, gj + 1);
            nodes_hit = a.hit && b.hit && c.hit && e.hit;
            span.light0 = static_cast<float>((1 - fv) * a.light + fv * c.light);
            span.light1 = static_cast<float>((1 - fv) * b.light + fv * e.light);
            span.x0_mm = static_cast<float>((1 - fv) * a.x_mm + fv * c.x_mm);
            span.x1_mm = static_cast<float>((1 - fv) * b.x_mm + fv * e.x_mm);
            span.y0_mm = static_cast<float>((1 - fv) * a.y_mm + fv * c.y_mm);
            span.y1_mm = static_cast<float>((1 - fv) * b.y_mm + fv * e.y_mm);
          }
          if (!nodes_hit) face = 0;
          if (face) packets->FaceRadiance(frac, span, rad);
          if (face == (1u << kLanes) - 1 && n_lanes == kLanes) {  // the common case
            std::memcpy(row + c0, rad, sizeof rad);
            std::memset(mrow + c0, static_cast<int>(Material::kFace), kLanes);
            continue;
          }
          for (int l = 0; l < n_lanes; ++l) {
            if (face >> l & 1) {
              row[c0 + l] = rad[l];
              mrow[c0 + l] = static_cast<uint8_t>(Material::kFace);
            } else {
              pending[n_pending++] = c0 + l;
            }
          }
        }
      }
      for (int i = 0; i < n_pending; ++i) {
        pending_x[i] = row_x[pending[i]];
        pending_y[i] = row_y[pending[i]];
      }
      packets->TraceMany(pending_x, pending_y, n_pending, pending_rad, pending_mat);
      for (int i = 0; i < n_pending; ++i) {
        row[pending[i]] = pending_rad[i];
        mrow[pending[i]] = pending_mat[i];
      }
    }
  } else {
    for (int v = 0; v < H; ++v) {
      float* row = out.irradiance.ptr<float>(v);
      uint8_t* mrow = &material[static_cast<size_t>(v) * W];
      const int gj = v / kStep;
      const int v0 = gj * kStep, v1 = std::min((gj + 1) * kStep, H - 1);
      const double fv = v1 > v0 ? double(v - v0) / (v1 - v0) : 0;
      const double* row_x = &table->center_x[static_cast<size_t>(v) * W];
      const double* row_y = &table->center_y[static_cast<size_t>(v) * W];
      // The four grid nodes of the current cell, looked up once per cell (lazily).
      int cell_gi = -1;
      const FaceSample *na = nullptr, *nb = nullptr, *nc = nullptr, *ne = nullptr;
      for (int u = 0; u < W; ++u) {
        const Eigen::Vector3d d(row_x[u], row_y[u], 1.0);  // = Direction(u, v, 0.5, 0.5)
        if (RayMissesEyeRegion(scene, d)) {
          const int gi = u / kStep;
          const int u0 = gi * kStep, u1 = std::min((gi + 1) * kStep, W - 1);
          if (gi != cell_gi) {
            na = &node(gi, gj);
            nb = &node(gi + 1, gj);
            nc = &node(gi, gj + 1);
            ne = &node(gi + 1, gj + 1);
            cell_gi = gi;
          }
          const FaceSample& a = *na;
          const FaceSample& b = *nb;
          const FaceSample& c = *nc;
          const FaceSample& e = *ne;
          if (a.hit && b.hit && c.hit && e.hit) {
            const double fu = u1 > u0 ? double(u - u0) / (u1 - u0) : 0;
            FaceSample f;
            f.hit = true;
            auto lerp = [&](double qa, double qb, double qc, double qe) {
              return (1 - fv) * ((1 - fu) * qa + fu * qb) + fv * ((1 - fu) * qc + fu * qe);
            };
            f.light = lerp(a.light, b.light, c.light, e.light);
            f.x_mm = lerp(a.x_mm, b.x_mm, c.x_mm, e.x_mm);
            f.y_mm = lerp(a.y_mm, b.y_mm, c.y_mm, e.y_mm);
            row[u] = static_cast<float>(FaceRadiance(scene, f));
            mrow[u] = static_cast<uint8_t>(Material::kFace);
            continue;
          }
        }
        const RayHit h = TraceRay(scene, d, options);
        row[u] = static_cast<float>(h.radiance);
        mrow[u] = static_cast<uint8_t>(h.material);
      }
    }
  }

  // Pass 2: adaptive supersampling of pixels on a material edge (pupil boundary, limbus, lid
  // margins, frame): n x n stratified samples, jittered within their strata by a hash of the
  // seed and the pixel, replacing the centre sample.
  const int n = static_cast<int>(
      std::floor(std::sqrt(static_cast<double>(options.samples_per_pixel)) + 1e-9));
  if (n > 1) {
    // Sample directions of every edge pixel first, then trace them (kLanes at a time).
    thread_local std::vector<int> edge_pixels;
    thread_local std::vector<double> sx, sy;
    thread_local std::vector<double> srad;
    edge_pixels.clear();
    sx.clear();
    sy.clear();
    // Edge flags a row at a time: nonzero where a 4-neighbour has another material (byte xor /
    // or, which the compiler vectorises), then the sparse edges found 8 bytes at a time.
    thread_local std::vector<uint8_t> edge_row;
    edge_row.assign(W + 8, 0);
    for (int v = 0; v < H; ++v) {
      // (__restrict: the rows do not overlap the flags, so the loop vectorises.)
      const uint8_t* __restrict m = &material[static_cast<size_t>(v) * W];
      const uint8_t* __restrict up = v > 0 ? m - W : m;
      const uint8_t* __restrict down = v + 1 < H ? m + W : m;
      uint8_t* __restrict e = edge_row.data();
      const int last = W - 1;
      for (int u = 1; u < last; ++u)
        e[u] = (m[u] ^ up[u]) | (m[u] ^ down[u]) | (m[u] ^ m[u - 1]) | (m[u] ^ m[u + 1]);
      e[0] = (m[0] ^ up[0]) | (m[0] ^ down[0]) | (W > 1 ? m[0] ^ m[1] : 0);
      if (W > 1)
        e[W - 1] = (m[W - 1] ^ up[W - 1]) | (m[W - 1] ^ down[W - 1]) | (m[W - 1] ^ m[W - 2]);
      for (int u = 0; u < W; ++u) {
        if ((u & 7) == 0) {
          uint64_t word;
          std::memcpy(&word, e + u, sizeof word);  // edge_row has 8 bytes of zero padding
          if (word == 0) {
            u += 7;
            continue;
          }
        }
        if (!e[u]) continue;
        edge_pixels.push_back(v * W + u);
        const RayTable::PixelCorners corners = table->Corners(u, v);
        uint64_t h = SplitMix64(seed ^ (static_cast<uint64_t>(v) * W + u) * 0x9E3779B97F4A7C15ull);
        const size_t first = sx.size();
        sx.resize(first + n * n);
        sy.resize(first + n * n);
        for (int j = 0, k = 0; j < n; ++j) {
          for (int i = 0; i < n; ++i, ++k) {
            h = SplitMix64(h);
            const double ju = HashToUnit(h);
            h = SplitMix64(h);
            const double jv = HashToUnit(h);
            corners.Direction((i + ju) / n, (j + jv) / n, &sx[first + k], &sy[first + k]);
          }
        }
      }
    }
    const size_t n_samples = sx.size();
    srad.resize(n_samples);
    if (packets) {
      thread_local std::vector<float> fx, fy, frad;
      thread_local std::vector<uint8_t> fmat;
      fx.resize(n_samples);
      fy.resize(n_samples);
      frad.resize(n_samples);
      fmat.resize(n_samples);
      for (size_t i = 0; i < n_samples; ++i) {
        fx[i] = static_cast<float>(sx[i]);
        fy[i] = static_cast<float>(sy[i]);
      }
      packets->TraceMany(fx.data(), fy.data(), static_cast<int>(n_samples), frad.data(),
                         fmat.data());
      for (size_t i = 0; i < n_samples; ++i) srad[i] = frad[i];
    } else {
      for (size_t i = 0; i < n_samples; ++i)
        srad[i] = TraceRay(scene, Eigen::Vector3d(sx[i], sy[i], 1.0), options).radiance;
    }
    const int nn = n * n;
    for (size_t e = 0; e < edge_pixels.size(); ++e) {
      double sum = 0;
      for (int k = 0; k < nn; ++k) sum += srad[e * nn + k];
      out.irradiance.ptr<float>()[edge_pixels[e]] = static_cast<float>(sum / nn);
    }
  }

  // Ground truth, and the glints drawn as the images of the LED discs (polygons, see
  // glint_footprint.h) integrated exactly over each pixel's square.
  GroundTruth gt = ComputeGroundTruth(scene, cam, state.blink, options);
  for (const GlintSpot& g : gt.spots) {
    if (g.footprint_px.size() < 3) continue;
    double min_u = g.footprint_px[0].x(), max_u = min_u;
    double min_v = g.footprint_px[0].y(), max_v = min_v;
    for (const Eigen::Vector2d& p : g.footprint_px) {
      min_u = std::min(min_u, p.x()), max_u = std::max(max_u, p.x());
      min_v = std::min(min_v, p.y()), max_v = std::max(max_v, p.y());
    }
    if (!(max_u >= -0.5 && min_u <= W - 0.5 && max_v >= -0.5 && min_v <= H - 0.5)) continue;
    const int u0 = std::max(0, static_cast<int>(std::floor(min_u + 0.5)));
    const int u1 = std::min(W - 1, static_cast<int>(std::ceil(max_u - 0.5)));
    const int v0 = std::max(0, static_cast<int>(std::floor(min_v + 0.5)));
    const int v1 = std::min(H - 1, static_cast<int>(std::ceil(max_v - 0.5)));
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const double a =
            PolygonRectangleOverlap(g.footprint_px, u - 0.5, v - 0.5, u + 0.5, v + 0.5);
        if (a > 0) out.irradiance.at<float>(v, u) += static_cast<float>(a * g.radiance);
      }
    }
  }
  out.truth = std::move(gt.truth);
  return out;
}

}  // namespace purkinje::sim
