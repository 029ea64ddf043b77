// The packet tracer's lane kernels (packet_tracer.h), written once for any SIMD width and
// included by packet_tracer.cc (4 SSE lanes), packet_tracer_avx2.cc (8 AVX2 lanes) and
// packet_tracer_avx512.cc (16 AVX-512 lanes). Before including, define PURKINJE_PACKET_NS (the
// namespace), PURKINJE_PACKET_LANES, PURKINJE_PACKET_AVX2 and PURKINJE_PACKET_AVX512 (0 or 1).
// Every operation is element-wise IEEE single precision (no fused multiply-add, no approximate
// reciprocals, no libm), so every width gives the same bits. (No include guard: included once per
// width.)

namespace purkinje::sim::PURKINJE_PACKET_NS {
namespace {

using packet_internal::C3;
using packet_internal::PacketLash;
using packet_internal::PacketLed;
using K = packet_internal::PacketConstants;

constexpr int L = PURKINJE_PACKET_LANES;
// GCC/Clang vector extensions: element-wise arithmetic, comparisons giving lane masks (-1 / 0)
// and `mask ? a : b` selects.
typedef float vf __attribute__((vector_size(4 * L)));
typedef int32_t vi __attribute__((vector_size(4 * L)));

inline vf Splat(float x) {
  vf v;
  for (int i = 0; i < L; ++i) v[i] = x;
  return v;
}
inline bool Any(vi m) {
#if PURKINJE_PACKET_AVX512
  static_assert(L == 16);
  __m512i x;
  std::memcpy(&x, &m, sizeof x);
  return _mm512_test_epi32_mask(x, x) != 0;
#elif PURKINJE_PACKET_AVX2
  static_assert(L == 8);
  __m256 x;
  std::memcpy(&x, &m, sizeof x);
  return _mm256_movemask_ps(x) != 0;
#elif defined(__SSE__)
  static_assert(L == 4);
  __m128 x;
  std::memcpy(&x, &m, sizeof x);
  return _mm_movemask_ps(x) != 0;
#else
  for (int i = 0; i < L; ++i)
    if (m[i]) return true;
  return false;
#endif
}
inline vi ToInt(vf x) { return __builtin_convertvector(x, vi); }  // truncates
inline vf ToFloat(vi x) { return __builtin_convertvector(x, vf); }
inline vi FloorInt(vf x) {
  const vi i = ToInt(x);
  return i + (x < ToFloat(i));  // a true comparison is -1
}
// (base[idx[i]], base[idx[i] + 1]) in every lane, for float or int32 tables: the two adjacent
// values as one 64-bit load per lane, assembled into vectors and de-interleaved (moves bits,
// converts nothing). Plain loads rather than the gather instructions: on the AMD cores this was
// measured on, vpgatherdq was the slower of the two (BM_RenderEyeSimdLanes/8, about 4 %).
template <typename V, typename T>
inline void Gather2(const T* base, vi idx, V* first, V* second) {
  static_assert(sizeof(T) == 4 && sizeof(V) == sizeof(vf));
#if PURKINJE_PACKET_AVX512
  static_assert(L == 16);
  // Pairs of lanes 0-7 and 8-15 (a0 b0 a1 b1 ...), then the even and the odd floats of both.
  alignas(64) int32_t ia[16];
  std::memcpy(ia, &idx, sizeof ia);
  auto ld = [&](int k) {
    long long v;
    std::memcpy(&v, base + ia[k], sizeof v);
    return v;
  };
  const __m512 p0 =
      _mm512_castsi512_ps(_mm512_set_epi64(ld(7), ld(6), ld(5), ld(4), ld(3), ld(2), ld(1), ld(0)));
  const __m512 p1 = _mm512_castsi512_ps(
      _mm512_set_epi64(ld(15), ld(14), ld(13), ld(12), ld(11), ld(10), ld(9), ld(8)));
  const __m512i even = _mm512_set_epi32(30, 28, 26, 24, 22, 20, 18, 16, 14, 12, 10, 8, 6, 4, 2, 0);
  const __m512i odd = _mm512_set_epi32(31, 29, 27, 25, 23, 21, 19, 17, 15, 13, 11, 9, 7, 5, 3, 1);
  const __m512 a = _mm512_permutex2var_ps(p0, even, p1);
  const __m512 c = _mm512_permutex2var_ps(p0, odd, p1);
  std::memcpy(first, &a, sizeof a);
  std::memcpy(second, &c, sizeof c);
#elif PURKINJE_PACKET_AVX2
  alignas(32) int32_t ia[8];
  std::memcpy(ia, &idx, sizeof ia);
  auto ld = [&](int k) {
    long long v;
    std::memcpy(&v, base + ia[k], sizeof v);
    return v;
  };
  const __m256 p0 = _mm256_castsi256_ps(_mm256_set_epi64x(ld(3), ld(2), ld(1), ld(0)));
  const __m256 p1 = _mm256_castsi256_ps(_mm256_set_epi64x(ld(7), ld(6), ld(5), ld(4)));
  // p0 = a0 b0 a1 b1 | a2 b2 a3 b3, p1 = a4 b4 a5 b5 | a6 b6 a7 b7.
  const __m256 ev =
      _mm256_shuffle_ps(p0, p1, _MM_SHUFFLE(2, 0, 2, 0));  // a0 a1 a4 a5 | a2 a3 a6 a7
  const __m256 od = _mm256_shuffle_ps(p0, p1, _MM_SHUFFLE(3, 1, 3, 1));
  const __m256 a = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(ev), 0xD8));
  const __m256 c = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(od), 0xD8));
  std::memcpy(first, &a, sizeof a);
  std::memcpy(second, &c, sizeof c);
#else
  alignas(16) int32_t ia[L];
  alignas(16) T oa[L], ob[L];
  std::memcpy(ia, &idx, sizeof ia);
  for (int k = 0; k < L; ++k) {
    oa[k] = base[ia[k]];
    ob[k] = base[ia[k] + 1];
  }
  std::memcpy(first, oa, sizeof oa);
  std::memcpy(second, ob, sizeof ob);
#endif
}
inline vf Min(vf a, vf b) { return a < b ? a : b; }
inline vf Max(vf a, vf b) { return a > b ? a : b; }
inline vf Abs(vf a) { return a < 0 ? -a : a; }
inline vf Clamp01(vf x) { return Min(Max(x, Splat(0)), Splat(1)); }

inline vf Sqrt(vf a) {
#if PURKINJE_PACKET_AVX512
  static_assert(L == 16);
  __m512 x;
  std::memcpy(&x, &a, sizeof x);
  x = _mm512_sqrt_ps(x);
  vf r;
  std::memcpy(&r, &x, sizeof r);
  return r;
#elif PURKINJE_PACKET_AVX2
  static_assert(L % 8 == 0);
  vf r;
  for (int i = 0; i < L; i += 8) {
    __m256 x;
    std::memcpy(&x, reinterpret_cast<const float*>(&a) + i, sizeof x);
    x = _mm256_sqrt_ps(x);
    std::memcpy(reinterpret_cast<float*>(&r) + i, &x, sizeof x);
  }
  return r;
#elif defined(__SSE__)
  static_assert(L % 4 == 0);
  vf r;
  for (int i = 0; i < L; i += 4) {
    __m128 x;
    std::memcpy(&x, reinterpret_cast<const float*>(&a) + i, sizeof x);
    x = _mm_sqrt_ps(x);
    std::memcpy(reinterpret_cast<float*>(&r) + i, &x, sizeof x);
  }
  return r;
#else
  vf r;
  for (int i = 0; i < L; ++i) r[i] = std::sqrt(a[i]);
  return r;
#endif
}

inline vf Smooth01(vf x) {
  x = Clamp01(x);
  return x * x * (3 - 2 * x);
}

// exp(-x) for x >= 0, exactly 0 beyond x = 20 like the scalar tracer's ExpNeg. Range reduction
// x = n ln2 + r (ln2 split in two so n ln2 is exact), |r| <= ln2 / 2, then the degree-7 Taylor
// polynomial (truncation error < 2e-8 relative) and 2^n from the exponent bits. No libm, so the
// bytes do not depend on which libm variant the machine dispatches to.
inline vf ExpNeg(vf x) {
  const vf y = -Min(x, Splat(20));
  const vf t = y * 1.44269504088896341f;
  const vf magic = Splat(12582912.0f);  // 1.5 * 2^23: adding it rounds to an integer
  const vf n = (t + magic) - magic;
  vf r = y - n * 0.693145751953125f;
  r = r - n * 1.428606765330187e-06f;
  vf p = Splat(1.0f / 5040);
  p = p * r + 1.0f / 720;
  p = p * r + 1.0f / 120;
  p = p * r + 1.0f / 24;
  p = p * r + 1.0f / 6;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  const vi e = (__builtin_convertvector(n, vi) + 127) << 23;
  vf scale;
  std::memcpy(&scale, &e, sizeof scale);
  return x > 20 ? Splat(0) : p * scale;
}

// atan2(y, x) in (-pi, pi]: reduction to a = min/max in [0, 1], then to |z| <= tan(pi/8) by
// atan(a) = pi/4 + atan((a - 1) / (a + 1)), then the Taylor series to z^15 (error < 3e-8 rad).
inline vf Atan2(vf y, vf x) {
  const vf ax = Abs(x), ay = Abs(y);
  const vf mx = Max(ax, ay), mn = Min(ax, ay);
  const vf a = mx > 0 ? mn / mx : Splat(0);
  const vi big = a > 0.41421356f;
  const vf z = big ? (a - 1) / (a + 1) : a;
  const vf z2 = z * z;
  vf p = Splat(-1.0f / 15);
  p = p * z2 + 1.0f / 13;
  p = p * z2 - 1.0f / 11;
  p = p * z2 + 1.0f / 9;
  p = p * z2 - 1.0f / 7;
  p = p * z2 + 1.0f / 5;
  p = p * z2 - 1.0f / 3;
  p = p * z2 + 1.0f;
  vf r = z * p + (big ? Splat(0.785398163f) : Splat(0));
  r = ay > ax ? 1.57079633f - r : r;
  r = x < 0 ? 3.14159265f - r : r;
  return y < 0 ? -r : r;
}

struct V3 {
  vf x, y, z;
};
inline V3 Mul(vf t, const V3& d) { return {t * d.x, t * d.y, t * d.z}; }
inline vf Dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

inline vf Dot(const V3& a, const C3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 Sub(const V3& a, const C3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 Normalized(const V3& a) {
  const vf inv = 1 / Sqrt(Dot(a, a));
  return Mul(inv, a);
}

// LED cone emission cos^m from the LUT (as SceneLight::Cone): index and weight in lanes, the
// two table entries loaded lane by lane.
inline vf Cone(const PacketLed& l, vf cos_e) {
  const vf x = Clamp01(cos_e) * 256;
  vi i = ToInt(x);
  i = i > 255 ? vi{} + 255 : i;
  const vf t = x - ToFloat(i);
  vf a, b;
  Gather2(l.cone_lut, i, &a, &b);
  return cos_e > 0 ? (1 - t) * a + t * b : Splat(0);
}

// DiffuseLight (eye_scene.h) for lanes: points p, unit normals n.
inline vf Diffuse(const K& k, const V3& p, const V3& n) {
  vf e = Splat(0);
  for (int j = 0; j < k.n_leds; ++j) {
    const PacketLed& l = k.leds[j];
    const V3 v{l.position.x - p.x, l.position.y - p.y, l.position.z - p.z};
    const vf nv = Dot(n, v);
    if (!Any(nv > 0)) continue;
    const vf inv = 1 / Sqrt(Dot(v, v));
    const vf cos_e = -Dot(v, l.direction) * inv;
    const vf term = l.intensity * Cone(l, cos_e) * nv * (inv * inv * inv);
    e += nv > 0 ? term : Splat(0);
  }
  return e * k.diffuse_scale;
}

inline vf UpperLidY(const K& k, vf X) {
  const vf s = X / k.canthus_x;
  const vf st = s * k.temporal_sign;
  const vf line = k.canthal_tilt * st;
  const vf lid = line + k.lid_top * (1 - s * s) * (1 - 0.15f * k.lid_skew * st);
  return Abs(s) >= 1 ? line : lid;
}
inline vf LowerLidY(const K& k, vf X) {
  const vf s = X / k.canthus_x;
  const vf st = s * k.temporal_sign;
  const vf line = k.canthal_tilt * st;
  const vf lid = line + k.lid_bottom * (1 - s * s) * (1 + 0.2f * k.lid_skew * st);
  return Abs(s) >= 1 ? line : lid;
}

// PaddedTile::Sample for lanes (bilinear, wrap-around; procedural_texture.h); inactive lanes
// read texel 0.
__attribute__((always_inline)) inline vf SampleTile(const float* texels, int size, vi active, vf x,
                                                    vf y) {
  x = active ? x : Splat(0);
  y = active ? y : Splat(0);
  const vi fx = FloorInt(x), fy = FloorInt(y);
  const int mask = size - 1;
  const int shift = __builtin_ctz(static_cast<unsigned>(size));  // size is a power of two
  const vi ix = fx & mask, iy = fy & mask;
  const vf tx = x - ToFloat(fx), ty = y - ToFloat(fy);
  const vi r0 = (iy << shift) + iy + ix;  // stride size + 1
  vf a, b, c, d;
  Gather2(texels, r0, &a, &b);
  Gather2(texels, r0 + (size + 1), &c, &d);
  return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
}

// IrisTexture::Sample for lanes (radial clamp, angular wrap-around); inactive lanes read texel 0.
inline vf SampleIris(const K& k, vi active, vf rho, vf theta) {
  const int nr = k.iris_n_rho, nt = k.iris_n_theta;
  vf r = Min(Max(rho * static_cast<float>(nr) - 0.5f, Splat(0)), Splat(static_cast<float>(nr - 1)));
  vf a = theta * (static_cast<float>(nt) / 6.28318531f);
  a = a - ToFloat(FloorInt(a * (1.0f / nt))) * static_cast<float>(nt);
  r = active ? r : Splat(0);
  a = active ? a : Splat(0);
  const vi r0 = ToInt(r);
  const vi r1 = r0 + 1 > nr - 1 ? vi{} + (nr - 1) : r0 + 1;
  const vi fa = FloorInt(a);
  vi a0 = ToInt(a);
  a0 = a0 >= nt ? a0 - nt : (a0 < 0 ? a0 + nt : a0);
  const vf tr = r - ToFloat(r0), ta = a - ToFloat(fa);
  // Padded rows (stride nt + 1): texel a0 + 1 is column 0 again when a0 = nt - 1.
  const vi row0 = r0 * (nt + 1), row1 = r1 * (nt + 1);
  vf v00, v01, v10, v11;
  Gather2(k.iris, row0 + a0, &v00, &v01);
  Gather2(k.iris, row1 + a0, &v10, &v11);
  return (1 - tr) * ((1 - ta) * v00 + ta * v01) + tr * ((1 - ta) * v10 + ta * v11);
}

// Ray-sphere crossings from the camera centre for a sphere about c of radius r: near and far
// root (the near one may be <= 0), `hit` false where the ray misses. The discriminant is
// written as d2 r^2 - |c x d|^2 (the squared distance of c from the ray, times d2), which in
// float keeps its precision near the silhouette, unlike dc^2 - d2 (|c|^2 - r^2).
struct SphereRoots {
  vi hit;
  vf near, far;
};
inline SphereRoots SphereFromOrigin(const V3& d, vf d2, vf dc, const C3& c, float r) {
  const vf cx = c.y * d.z - c.z * d.y, cy = c.z * d.x - c.x * d.z, cz = c.x * d.y - c.y * d.x;
  const vf disc = d2 * (r * r) - (cx * cx + cy * cy + cz * cz);
  const vf s = Sqrt(Max(disc, Splat(0)));
  return {disc >= 0, (dc - s) / d2, (dc + s) / d2};
}

// Unpolarised Fresnel reflectance from air (index 1) into index n2 (ray_optics.h).
inline vf Fresnel(vf cos_i, float n2) {
  cos_i = Min(Splat(1), Abs(cos_i));
  const vf sin_t = (1 / n2) * Sqrt(Max(Splat(0), 1 - cos_i * cos_i));
  const vf cos_t = Sqrt(Max(Splat(0), 1 - sin_t * sin_t));
  const vf rs = (cos_i - n2 * cos_t) / (cos_i + n2 * cos_t);
  const vf rp = (cos_t - n2 * cos_i) / (cos_t + n2 * cos_i);
  return sin_t >= 1 ? Splat(1) : 0.5f * (rs * rs + rp * rp);
}

// LashCoverage (eye_scene.h) in float for one ray at lid coordinates (X, Y) whose grid cell
// lists lash_cell_items[begin, end): the same lashes, segments, taper and box filter.
inline float LashCoverage(const K& k, float X, float Y, int begin, int end) {
  float transmit = 1;
  const float fp = k.lash_footprint, inv_fp = k.inv_lash_footprint;
  for (int i = begin; i < end; ++i) {
    const PacketLash& l = k.lash[k.lash_cell_items[i]];
    if (X < l.min_x || X > l.max_x || Y < l.min_y || Y > l.max_y) continue;
    const float ax = X - l.x0, ay = Y - l.y0;
    const float t1 = std::min(std::max((ax * l.v1x + ay * l.v1y) * l.inv1, 0.f), 1.f);
    const float e1x = ax - t1 * l.v1x, e1y = ay - t1 * l.v1y;
    const float bx = X - l.x1, by = Y - l.y1;
    const float t2 = std::min(std::max((bx * l.v2x + by * l.v2y) * l.inv2, 0.f), 1.f);
    const float e2x = bx - t2 * l.v2x, e2y = by - t2 * l.v2y;
    const float d1 = e1x * e1x + e1y * e1y, d2 = e2x * e2x + e2y * e2y;
    const float t = d1 < d2 ? 0.5f * t1 : 0.5f + 0.5f * t2;
    const float d = std::sqrt(d1 < d2 ? d1 : d2);
    const float w = l.width * (1 - 0.75f * t);  // tapers to the tip
    // Box-filtered coverage of a line of width w by a pixel of footprint fp.
    const float cov = std::min(std::max((0.5f * w + 0.5f * fp - d) * inv_fp, 0.f), 1.f) *
                      std::min(1.f, w * inv_fp);
    transmit *= 1 - cov;
  }
  return 1 - transmit;
}

// Lanes whose point p_shell on the lash shell (camera frame; lanes in `active`) lies in a
// lash-grid cell that lists lashes (EyeScene::lash_cell_start), the cells' item ranges and
// the lid coordinates (X, Y) of p_shell. One function for Trace and MissesEyeRegion, so that
// both reach the same cells bit for bit.
struct LashCells {
  vi listed, begin, end;
  vf X, Y;
};
inline LashCells FindLashCells(const K& k, const V3& p_shell, vi active) {
  LashCells out;
  const V3 r = Sub(p_shell, k.c);
  const vf inv = 1 / Sqrt(Dot(r, r));
  out.X = Dot(r, k.hx) * inv;
  out.Y = -Dot(r, k.hy) * inv;
  constexpr float scale_x =
      EyeScene::kLashCellsX / (EyeScene::kLashGridMax - EyeScene::kLashGridMin);
  constexpr float scale_y =
      EyeScene::kLashCellsY / (EyeScene::kLashGridMax - EyeScene::kLashGridMin);
  const vi in_grid =
      active & (out.X >= float(EyeScene::kLashGridMin)) & (out.X <= float(EyeScene::kLashGridMax));
  out.listed = in_grid;
  if (!Any(in_grid)) return out;
  // (Max before the conversion also maps NaN to cell 0.)
  vi cx = ToInt(Max((out.X - float(EyeScene::kLashGridMin)) * scale_x, Splat(0)));
  vi cy = ToInt(Min(Max((out.Y - float(EyeScene::kLashGridMin)) * scale_y, Splat(0)),
                    Splat(EyeScene::kLashCellsY - 1)));
  cx = cx > EyeScene::kLashCellsX - 1 ? vi{} + (EyeScene::kLashCellsX - 1) : cx;
  const vi cell = cy * EyeScene::kLashCellsX + cx;
  Gather2(k.lash_cell_start, cell, &out.begin, &out.end);
  out.listed = in_grid & (out.begin != out.end);
  return out;
}

// Face skin radiance at points p (FaceShading + FaceRadiance).
inline vf FaceSkin(const K& k, vi active, const V3& p) {
  const V3 r = Sub(p, k.c);
  const vf rx = Dot(r, k.hx), ry = Dot(r, k.hy);
  const float k2 = 2 * k.face_k;
  const V3 n = Normalized({k.hz.x - k2 * rx * k.hx.x - k2 * ry * k.hy.x,
                           k.hz.y - k2 * rx * k.hx.y - k2 * ry * k.hy.y,
                           k.hz.z - k2 * rx * k.hx.z - k2 * ry * k.hy.z});
  const vf light = Diffuse(k, p, n) + k.ambient;
  constexpr float kScale = kDetailTexelsPerMm;
  const vf tx = SampleTile(k.face_skin, k.skin_size, active, rx * kScale, ry * kScale);
  return k.skin_albedo * (1 + k.skin_contrast * tx) * light;
}

}  // namespace

unsigned MissesEyeRegion(const K& k, const float* dx, const float* dy) {
  if (k.shell_cos2 < 0) return 0;
  vf dxv, dyv;
  std::memcpy(&dxv, dx, sizeof dxv);
  std::memcpy(&dyv, dy, sizeof dyv);
  const V3 d{dxv, dyv, Splat(1)};
  const vf dc = Dot(d, k.c);
  const vf d2 = Dot(d, d);
  const vi reach = (dc > 0) & (dc * dc * (1 + 1e-5f) > k.shell_cos2 * k.c2 * d2);
  vi face = ~reach;
  if (k.lid_cos2 >= 0 && Any(reach)) {
    // The ring between the lash shell's silhouette and the lid sphere's (1.5 mm wide about the
    // lid) shows the face too, unless a lash is in front: Trace finds no lid there (the cone
    // test has the same 1e-5 margin towards "may hit"), and its lash coverage is 0 where the
    // shell point's cell lists no lash (the same FindLashCells as Trace).
    const vi lid_cone = (dc > 0) & (dc * dc * (1 + 1e-5f) > k.lid_cos2 * k.c2 * d2);
    vi ring = reach & ~lid_cone;
    if (k.lashes && Any(ring)) {
      const SphereRoots sh = SphereFromOrigin(d, d2, dc, k.c, k.lash_r);
      ring &= ~FindLashCells(k, Mul(sh.near, d), ring).listed;
    }
    face |= ring;
  }
  unsigned mask = 0;
  for (int i = 0; i < L; ++i)
    if (face[i]) mask |= 1u << i;
  return mask;
}

void FaceRadiance(const K& k, const float* fraction, const float* span, float* radiance) {
  vf f;
  std::memcpy(&f, fraction, sizeof f);
  const vf light = span[0] + f * (span[1] - span[0]);
  const vf x = span[2] + f * (span[3] - span[2]);
  const vf y = span[4] + f * (span[5] - span[4]);
  const vi all = vi{} - 1;
  constexpr float kScale = kDetailTexelsPerMm;
  const vf tx = SampleTile(k.face_skin, k.skin_size, all, x * kScale, y * kScale);
  const vf rad = k.skin_albedo * (1 + k.skin_contrast * tx) * light;
  std::memcpy(radiance, &rad, sizeof rad);
}

void Trace(const K& k, const float* dx_in, const float* dy_in, float* radiance_out,
           uint8_t* material_out) {
  constexpr float kInf = 1e30f;
  vf dxv, dyv;
  std::memcpy(&dxv, dx_in, sizeof dxv);
  std::memcpy(&dyv, dy_in, sizeof dyv);
  const V3 d{dxv, dyv, Splat(1)};
  const vf d2 = Dot(d, d);

  // Face bowl (IntersectFace from the camera centre): A t^2 + B t + C = 0, first root > 0.
  vf t_face;
  vi face_hit;
  {
    const vf dxh = Dot(d, k.hx), dyh = Dot(d, k.hy), dzh = Dot(d, k.hz);
    const vf A = k.face_k * (dxh * dxh + dyh * dyh);
    const vf B = 2 * k.face_k * (k.face_ox * dxh + k.face_oy * dyh) - dzh;
    const float C = k.face_c;
    const vf disc = B * B - 4 * A * C;
    const vf sq = Sqrt(Max(disc, Splat(0)));
    const vf q = -0.5f * (B + (B >= 0 ? sq : -sq));
    vf t0 = q / A, t1 = q != 0 ? C / q : t0;
    const vf lo = Min(t0, t1), hi = Max(t0, t1);
    vf t = lo > 1e-6f ? lo : hi;
    vi hit = (disc >= 0) & (t > 1e-6f);
    // A ray along the bowl's axis (A = 0): the linear root.
    const vi linear = Abs(A) < 1e-15f;
    const vf tl = -C / B;
    t = linear ? tl : t;
    hit = linear ? ((Abs(B) >= 1e-15f) & (tl > 1e-6f)) : hit;
    t_face = hit ? t : Splat(kInf);
    face_hit = hit;
  }

  // Bounding test against the lash shell, then the lid sphere.
  const vf dc = Dot(d, k.c);
  const float R2s = k.lash_r * k.lash_r;
  const vi may_hit_eye = (dc > 0) & (k.c2 - dc * dc / d2 < R2s);
  vf t_surface = t_face;
  vi lid_hit = vi{} != 0;  // all false
  vi in_fissure = lid_hit;
  vf X = Splat(0), Y = Splat(0), Yu = Splat(0), Yl = Splat(0);
  V3 p_lid{Splat(0), Splat(0), Splat(0)};
  V3 r_lid = p_lid;
  if (Any(may_hit_eye)) {
    const SphereRoots lid = SphereFromOrigin(d, d2, dc, k.c, k.lid_r);
    lid_hit = may_hit_eye & lid.hit & (lid.near > 0) & (lid.near < t_surface);
    if (Any(lid_hit)) {
      p_lid = Mul(lid.near, d);
      r_lid = Sub(p_lid, k.c);
      const vf inv = 1 / Sqrt(Dot(r_lid, r_lid));
      X = Dot(r_lid, k.hx) * inv;
      Y = -Dot(r_lid, k.hy) * inv;
      Yu = UpperLidY(k, X);
      Yl = LowerLidY(k, X);
      in_fissure = lid_hit & (Abs(X) < k.canthus_x) & (Y < Yu) & (Y > Yl) & (Dot(r_lid, k.hz) > 0);
      t_surface = lid_hit ? lid.near : t_surface;
    }
  }

  // Eyelashes in front of whatever the ray hits.
  vf lash_cov = Splat(0);
  V3 p_shell{Splat(0), Splat(0), Splat(0)};
  if (k.lashes && Any(may_hit_eye)) {
    const SphereRoots sh = SphereFromOrigin(d, d2, dc, k.c, k.lash_r);
    const vi on_shell = may_hit_eye & sh.hit & (sh.near > 0) & (sh.near < t_surface);
    if (Any(on_shell)) {
      p_shell = Mul(sh.near, d);
      const LashCells cells = FindLashCells(k, p_shell, on_shell);
      if (Any(cells.listed))
        for (int i = 0; i < L; ++i)
          if (cells.listed[i])
            lash_cov[i] = LashCoverage(k, cells.X[i], cells.Y[i], cells.begin[i], cells.end[i]);
    }
  }

  vf radiance = Splat(0);
  vi material = vi{} + static_cast<int>(Material::kFace);
  const float R = k.lid_r;

  // Lids.
  const vi lid_skin = lid_hit & ~in_fissure;
  if (Any(lid_skin)) {
    const V3& r = r_lid;
    const V3 ns = Mul(Splat(1 / R), r);
    const vf rx = Dot(r, k.hx), ry = Dot(r, k.hy);
    const vf above = Dot(r, k.hz) - k.face_depth - k.face_k * (rx * rx + ry * ry);
    const vf w = Smooth01(above * (1.0f / 6));
    const float k2 = 2 * k.face_k;
    const V3 fn = Normalized({k.hz.x - k2 * rx * k.hx.x - k2 * ry * k.hy.x,
                              k.hz.y - k2 * rx * k.hx.y - k2 * ry * k.hy.y,
                              k.hz.z - k2 * rx * k.hx.z - k2 * ry * k.hy.z});
    const V3 n = Normalized(
        {(1 - w) * fn.x + w * ns.x, (1 - w) * fn.y + w * ns.y, (1 - w) * fn.z + w * ns.z});
    vf albedo = Splat(k.skin_albedo);
    const float upper_dark = k.mascara ? 0.85f : 0.55f, lower_dark = k.mascara ? 0.6f : 0.3f;
    albedo *= Y >= Yu ? 1 - upper_dark * ExpNeg((Y - Yu) * (R / 0.6f)) : Splat(1);
    albedo *= Y <= Yl ? 1 - lower_dark * ExpNeg((Yl - Y) * (R / 0.5f)) : Splat(1);
    const vf px = Dot(p_lid, k.hx), py = Dot(p_lid, k.hy);
    constexpr float kScale = kDetailTexelsPerMm;
    albedo *= 1 + k.skin_contrast *
                      SampleTile(k.lid_skin, k.skin_size, lid_skin, px * kScale, py * kScale);
    const vf rad = albedo * (Diffuse(k, p_lid, n) + k.ambient);
    radiance = lid_skin ? rad : radiance;
    material = lid_skin ? static_cast<int>(Material::kLid) : material;
  }

  // Face skin seen directly.
  const vi face_skin = face_hit & ~lid_hit;
  if (Any(face_skin)) {
    const vf rad = FaceSkin(k, face_skin, Mul(t_face, d));
    radiance = face_skin ? rad : radiance;
  }

  // Inside the fissure: the globe.
  if (Any(in_fissure)) {
    const V3 du = Mul(1 / Sqrt(d2), d);
    const vf lid_shadow = (1 - (k.mascara ? 0.6f : 0.45f) * ExpNeg((Yu - Y) * R)) *
                          (1 - 0.2f * ExpNeg((Y - Yl) * (R / 0.6f)));
    // Sclera sphere (IntersectSphere: nearest root > 1e-9) and the corneal cap.
    const SphereRoots ball = SphereFromOrigin(d, d2, dc, k.c, k.eyeball_r);
    const vi te_hit = ball.hit & ((ball.near > 1e-6f) | (ball.far > 1e-6f));
    const vf te = ball.near > 1e-6f ? ball.near : ball.far;
    vi tc_hit;
    vf tc;
    if (k.cornea_sphere) {
      const vf dcc = Dot(d, k.cornea_center);
      const SphereRoots cs = SphereFromOrigin(d, d2, dcc, k.cornea_center, k.cornea_r);
      tc_hit = cs.hit & ((cs.near > 1e-6f) | (cs.far > 1e-6f));
      tc = cs.near > 1e-6f ? cs.near : cs.far;
    } else {
      // Conicoid in the cornea frame (CorneaSurface::Intersect): F(t) = A t^2 + 2 B t + C,
      // inward crossing in the cancellation-free form.
      const float wz = k.cornea_wz;  // w = o - apex = -apex, wz = -w.out
      const vf dz = -Dot(d, k.cornea_axis_out);
      const vf A = d2 + k.cornea_q * dz * dz;
      const vf B = -Dot(d, k.cornea_apex) + k.cornea_q * wz * dz - k.cornea_r * dz;
      const float C = k.cornea_conic_c;
      const vf disc = B * B - A * C;
      const vf sq = Sqrt(Max(disc, Splat(0)));
      const vf enter_pos = -(B + sq) / A;  // B >= 0
      const vf enter_neg = C / (sq - B);   // B < 0
      tc = B >= 0 ? enter_pos : enter_neg;
      tc_hit = (disc >= 0) & ((B < 0) | (A != 0)) & (tc > 1e-6f);
    }
    {
      // Depth behind the apex within the cap (both surfaces).
      const V3 pc = Mul(tc, d);
      const vf z = -Dot(Sub(pc, k.cornea_apex), k.cornea_axis_out);
      tc_hit = tc_hit & (z >= -1e-6f) & (z <= k.limbus_depth);
    }

    const vi canthus = in_fissure & ~te_hit & ~tc_hit;
    const vi cornea = in_fissure & tc_hit & (~te_hit | (tc < te));
    const vi sclera = in_fissure & te_hit & ~cornea;

    if (Any(canthus)) {
      const V3 back{-du.x, -du.y, -du.z};
      const vf rad = 0.35f * k.skin_albedo * (0.3f * Diffuse(k, p_lid, back) + k.ambient);
      radiance = canthus ? rad : radiance;
      material = canthus ? static_cast<int>(Material::kCanthus) : material;
    }
    if (Any(cornea)) {
      const V3 p = Mul(tc, d);
      V3 n;
      if (k.cornea_sphere) {
        n = Mul(Splat(1 / k.cornea_r), Sub(p, k.cornea_center));
      } else {
        // CorneaSurface::Normal: (p - apex) - (Q z - R) axis_out, normalised (outward).
        const V3 w = Sub(p, k.cornea_apex);
        const vf z = -Dot(w, k.cornea_axis_out);
        const vf g = k.cornea_q * z - k.cornea_r;
        n = Normalized({w.x - g * k.cornea_axis_out.x, w.y - g * k.cornea_axis_out.y,
                        w.z - g * k.cornea_axis_out.z});
      }
      const vf cos_i = -Dot(du, n);
      // Snell (Refract, n1 = 1, n2 = n_cornea) with the normal facing the ray.
      const vf sgn = cos_i < 0 ? Splat(-1) : Splat(1);
      const V3 nf = Mul(sgn, n);
      const vf ci = cos_i * sgn;
      const float eta = 1 / k.n_cornea;
      const vf kk = 1 - eta * eta * (1 - ci * ci);
      const vf coef = eta * ci - Sqrt(Max(kk, Splat(0)));
      const V3 dt = Normalized(
          {eta * du.x + coef * nf.x, eta * du.y + coef * nf.y, eta * du.z + coef * nf.z});
      // Iris plane.
      const vf den = Dot(dt, k.optical_axis);
      const vf tplane = (k.iris_plane - Dot(p, k.optical_axis)) / den;
      const vi plane_ok = (kk >= 0) & (Abs(den) >= 1e-15f) & (tplane > 1e-6f);
      const V3 q{p.x + tplane * dt.x, p.y + tplane * dt.y, p.z + tplane * dt.z};
      vi inside;
      if (k.cornea_sphere) {
        const V3 qc = Sub(q, k.cornea_center);
        inside = Dot(qc, qc) < k.cornea_r * k.cornea_r;
      } else {
        const V3 w = Sub(q, k.cornea_apex);
        const vf z = -Dot(w, k.cornea_axis_out);
        inside = (Dot(w, w) + k.cornea_q * z * z - 2 * k.cornea_r * z < 0) & (z > 0);
      }
      const V3 qi = Sub(q, k.iris_center);
      const vf r_iris = Sqrt(Dot(qi, qi));
      const vi on_iris_plane = cornea & plane_ok & inside & (r_iris < k.visible_iris_r);
      const vf transmit = 1 - Fresnel(cos_i, k.n_cornea);
      const V3 qp = Sub(q, k.pupil_center);
      const vf r_pupil = Sqrt(Dot(qp, qp));
      const vi pupil = on_iris_plane & (r_pupil < k.pupil_r);
      const vi iris = on_iris_plane & ~pupil;
      const vi limbus = cornea & ~on_iris_plane;
      const V3 axis{Splat(k.optical_axis.x), Splat(k.optical_axis.y), Splat(k.optical_axis.z)};
      vf rad = Splat(0);
      if (Any(on_iris_plane)) {
        const vf light = Diffuse(k, q, axis) + k.ambient;
        vf albedo = Splat(k.pupil_albedo);
        if (Any(iris)) {
          const vf theta = Atan2(Dot(qi, k.eye_y), Dot(qi, k.eye_x));
          const vf rho = (r_pupil - k.pupil_r) / (k.iris_r - k.pupil_r);
          const vf t = SampleIris(k, iris, rho, theta);
          albedo = iris ? k.iris_albedo * (1 + k.iris_contrast * (t - 1)) : albedo;
        }
        rad = albedo * light;
      }
      if (Any(limbus)) {
        const float albedo = 0.35f * (k.iris_albedo + k.sclera_albedo) * 0.5f;
        const vf lr = albedo * (Diffuse(k, p, n) + k.ambient);
        rad = limbus ? lr : rad;
      }
      rad = rad * transmit * lid_shadow;
      radiance = cornea ? rad : radiance;
      material = pupil ? static_cast<int>(Material::kPupil) : material;
      material = iris ? static_cast<int>(Material::kIris) : material;
      material = limbus ? static_cast<int>(Material::kLimbus) : material;
    }
    if (Any(sclera)) {
      const V3 p = Mul(te, d);
      const V3 r = Sub(p, k.c);
      const V3 n = Mul(Splat(1 / k.eyeball_r), r);
      const vf axial = Dot(r, k.optical_axis);
      const vf dist_limbus = Max(Splat(0), k.limbus_axial - axial) * (k.eyeball_r / k.limbus_r);
      const vf ex = Dot(r, k.eye_x), ey = Dot(r, k.eye_y);
      const vf vessels = SampleTile(k.detail, k.detail_size, sclera, ex * 9 + 31, ey * 9 + 17);
      vf albedo = k.sclera_albedo * (1 - 0.35f * ExpNeg(dist_limbus * (1 / 0.8f))) *
                  (1 - 0.06f * k.skin_contrast * Max(Splat(0), vessels));
      albedo *= 1 - 0.15f * Smooth01((Abs(X) / k.canthus_x - 0.6f) * (1 / 0.4f));
      const vf rad = albedo * (Diffuse(k, p, n) + k.ambient) * lid_shadow;
      radiance = sclera ? rad : radiance;
      material = sclera ? static_cast<int>(Material::kSclera) : material;
    }
  }

  // Lashes over the surface.
  const vi lashed = lash_cov > 0;
  if (Any(lashed)) {
    const V3 back = Mul(-1 / Sqrt(d2), d);
    const vf lash = k.lash_albedo * (Diffuse(k, p_shell, back) + k.ambient);
    radiance = lashed ? (1 - lash_cov) * radiance + lash_cov * lash : radiance;
  }

  std::memcpy(radiance_out, &radiance, sizeof radiance);
  for (int i = 0; i < L; ++i) material_out[i] = static_cast<uint8_t>(material[i]);
}

}  // namespace purkinje::sim::PURKINJE_PACKET_NS
