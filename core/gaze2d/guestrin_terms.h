// Templated geometry of the Guestrin & Eizenman model (guestrin_eye_model.h), shared by the
// per-frame estimates and the Ceres calibration (Jets or doubles). Internal to core/gaze2d.
#pragma once

#include <cmath>

namespace purkinje::guestrin::terms {

template <typename T>
T Dot(const T* a, const T* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Near intersection distance along a unit ray from the camera centre with the sphere
/// (c, R). When the ray misses, the discriminant is clamped so the point of closest approach
/// is used (a smooth residual for the optimiser, never NaN).
template <typename T>
T RaySphereNear(const T* d, const T* c, const T& R) {
  const T b = Dot(d, c);
  T disc = b * b - (Dot(c, c) - R * R);
  if (disc < T(1e-12)) disc = T(1e-12);
  using std::sqrt;
  return b - sqrt(disc);
}

/// Law of reflection residual for one glint (Guestrin eq 4-7): the camera ray d hits the
/// cornea at q; reflected about the normal it must point at the LED. Writes 3 components
/// (difference of unit vectors, ~radians).
template <typename T>
void ReflectionResidual(const T* d, const T* c, const T& R, const T* led, T* res) {
  using std::sqrt;
  const T t = RaySphereNear(d, c, R);
  T q[3], n[3], l[3];
  for (int k = 0; k < 3; ++k) q[k] = t * d[k];
  for (int k = 0; k < 3; ++k) n[k] = (q[k] - c[k]) / R;
  const T dn = Dot(d, n);
  for (int k = 0; k < 3; ++k) l[k] = led[k] - q[k];
  const T ln = sqrt(Dot(l, l));
  for (int k = 0; k < 3; ++k) res[k] = (d[k] - T(2) * dn * n[k]) - l[k] / ln;
}

/// Refraction of the unit direction d at a surface with unit normal n facing the incoming
/// ray (Snell, vector form), eta = n1 / n2. Writes the unit refracted direction.
template <typename T>
void Refract(const T* d, const T* n, double eta, T* out) {
  using std::sqrt;
  const T cosi = -Dot(d, n);
  T k = T(1) - T(eta * eta) * (T(1) - cosi * cosi);
  if (k < T(1e-12)) k = T(1e-12);
  for (int i = 0; i < 3; ++i) out[i] = T(eta) * d[i] + (T(eta) * cosi - sqrt(k)) * n[i];
}

/// Pupil centre from the camera ray d through the pupil image (Guestrin eq 8-12): refract at
/// r on the cornea, walk to the point K from c (the nearer one). Writes p.
template <typename T>
void PupilCenter(const T* d, const T* c, const T& R, const T& K, double refractive_index, T* p) {
  using std::sqrt;
  const T t = RaySphereNear(d, c, R);
  T r[3], n[3], f[3], m[3];
  for (int k = 0; k < 3; ++k) r[k] = t * d[k];
  for (int k = 0; k < 3; ++k) n[k] = (r[k] - c[k]) / R;
  Refract(d, n, 1.0 / refractive_index, f);
  for (int k = 0; k < 3; ++k) m[k] = r[k] - c[k];
  const T mf = Dot(m, f);
  T disc = mf * mf - (Dot(m, m) - K * K);
  if (disc < T(1e-12)) disc = T(1e-12);
  const T s = -mf - sqrt(disc);
  for (int k = 0; k < 3; ++k) p[k] = r[k] + s * f[k];
}

/// Point of gaze in the screen frame (mm, z = 0 plane) of the visual axis from c, the optical
/// axis being c -> p, kappa (alpha, beta) in radians. R_sc / t_sc map camera into screen
/// coordinates (row-major rotation). Returns false when the axis points away from the screen.
template <typename T>
bool PogOnScreen(const T* c, const T* p, const T& alpha, const T& beta, const double* R_sc,
                 const double* t_sc, T* pog_mm) {
  using std::asin;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  T w[3], ws[3], cs[3];
  for (int k = 0; k < 3; ++k) w[k] = p[k] - c[k];
  const T wn = sqrt(Dot(w, w));
  for (int k = 0; k < 3; ++k) w[k] /= wn;
  for (int i = 0; i < 3; ++i) {
    ws[i] = T(R_sc[3 * i]) * w[0] + T(R_sc[3 * i + 1]) * w[1] + T(R_sc[3 * i + 2]) * w[2];
    cs[i] =
        T(R_sc[3 * i]) * c[0] + T(R_sc[3 * i + 1]) * c[1] + T(R_sc[3 * i + 2]) * c[2] + T(t_sc[i]);
  }
  T wy = ws[1];
  if (wy > T(1)) wy = T(1);
  if (wy < T(-1)) wy = T(-1);
  const T theta = atan2(ws[0], ws[2]) + alpha;  // yaw + horizontal kappa
  const T phi = asin(wy) + beta;                // pitch + vertical kappa
  const T v[3] = {cos(phi) * sin(theta), sin(phi), cos(phi) * cos(theta)};
  if (!(v[2] > T(1e-6))) return false;
  const T s = -cs[2] / v[2];
  pog_mm[0] = cs[0] + s * v[0];
  pog_mm[1] = cs[1] + s * v[1];
  return true;
}

}  // namespace purkinje::guestrin::terms
