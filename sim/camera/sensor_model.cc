#include "sim/camera/sensor_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>

namespace purkinje::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Mean electrons above which shot noise is drawn as a Gaussian (see ExposeSensor).
constexpr double kGaussianShotNoiseAbove = 64.0;

// Random numbers from std::mt19937_64 (its output sequence is fixed by the C++ standard) with
// our own transforms, so the same seed gives the same bytes with any standard library.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  // Uniform in (0, 1): 53 random bits, never exactly 0.
  double Uniform() { return ((engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  // Standard normal by the Box-Muller transform (pairs, the second one cached).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(Uniform()));
    const double phi = 2.0 * kPi * Uniform();
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi);
  }
  // Poisson variate with mean mu >= 0. Small means: Knuth's product of uniforms (exact).
  // Larger means: Hormann's transformed rejection with squeeze (PTRS, 1993), exact as well.
  int64_t Poisson(double mu) {
    if (mu <= 0) return 0;
    if (mu < 10) {
      const double limit = std::exp(-mu);
      int64_t k = 0;
      double p = Uniform();
      while (p > limit) {
        p *= Uniform();
        ++k;
      }
      return k;
    }
    const double smu = std::sqrt(mu);
    const double b = 0.931 + 2.53 * smu;
    const double a = -0.059 + 0.02483 * b;
    const double inv_alpha = 1.1239 + 1.1328 / (b - 3.4);
    const double vr = 0.9277 - 3.6224 / (b - 2);
    const double log_mu = std::log(mu);
    for (;;) {
      const double u = Uniform() - 0.5;
      const double v = Uniform();
      const double us = 0.5 - std::abs(u);
      const double kf = std::floor((2 * a / us + b) * u + mu + 0.43);
      if (us >= 0.07 && v <= vr) return static_cast<int64_t>(kf);
      if (kf < 0 || (us < 0.013 && v > us)) continue;
      if (std::log(v) + std::log(inv_alpha) - std::log(a / (us * us) + b) <=
          -mu + kf * log_mu - std::lgamma(kf + 1))
        return static_cast<int64_t>(kf);
    }
  }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

void CheckSettings(const SensorSettings& s) {
  const SensorModel& m = s.model;
  if (!(m.full_well_electrons > 0) || !(m.f_number > 0) || !(m.exposure_ms > 0) ||
      !(m.pixel_pitch_um > 0) || !(m.gain > 0) || !(m.read_noise_electrons >= 0) ||
      !(s.sensitivity_e_per_um2_ms > 0))
    throw std::invalid_argument(
        "sensor settings: full_well, f_number, exposure, pixel pitch, gain and sensitivity "
        "must be positive, read noise non-negative");
  if (m.raw_bits < 8 || m.raw_bits > 16)
    throw std::invalid_argument(
        fmt::format("sensor settings: raw_bits {} not in [8, 16]", m.raw_bits));
}

}  // namespace

uint64_t MixSeed(uint64_t seed, uint64_t a, uint64_t b, uint64_t c) {
  auto mix = [](uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  uint64_t h = mix(seed);
  h = mix(h ^ a);
  h = mix(h ^ b);
  return mix(h ^ c);
}

double MeanElectrons(double irradiance, const SensorSettings& s) {
  const SensorModel& m = s.model;
  // Image-side irradiance of a lens ~ scene radiance / N^2; a pixel of pitch p collects over
  // p^2 for the exposure time.
  return irradiance * s.sensitivity_e_per_um2_ms * m.pixel_pitch_um * m.pixel_pitch_um *
         m.exposure_ms / (m.f_number * m.f_number);
}

SensorImage ExposeSensor(const cv::Mat& irradiance, const SensorSettings& s, uint64_t seed) {
  if (irradiance.empty() || irradiance.type() != CV_32FC1)
    throw std::invalid_argument("ExposeSensor: expected a non-empty CV_32FC1 irradiance image");
  CheckSettings(s);
  const SensorModel& m = s.model;
  const double e_per_unit = MeanElectrons(1.0, s);
  const double raw_max = std::ldexp(1.0, m.raw_bits) - 1.0;
  const double to_signal = m.gain / m.full_well_electrons;
  SensorImage out;
  out.raw.create(irradiance.size(), CV_16UC1);
  out.image.create(irradiance.size(), CV_8UC1);
  Rng rng(MixSeed(seed, 0x5e4503ULL));
  const double read_var = m.read_noise_electrons * m.read_noise_electrons;
  for (int r = 0; r < irradiance.rows; ++r) {
    const float* in = irradiance.ptr<float>(r);
    uint16_t* raw = out.raw.ptr<uint16_t>(r);
    uint8_t* img = out.image.ptr<uint8_t>(r);
    for (int c = 0; c < irradiance.cols; ++c) {
      double e_in = in[c];
      if (!std::isfinite(e_in) || e_in < 0) {
        ++out.invalid_pixels;
        e_in = 0;
      }
      double e = e_in * e_per_unit;
      if (m.noise) {
        if (e < kGaussianShotNoiseAbove) {
          e = static_cast<double>(rng.Poisson(e)) + m.read_noise_electrons * rng.Normal();
        } else {
          // Shot + read noise as one Gaussian of the same variance: at >= 64 e- the Poisson's
          // skewness (1/sqrt(mu) <= 0.125) is negligible next to 8-12 bit quantisation, and one
          // draw is ~4x faster than an exact Poisson plus a normal.
          e += std::sqrt(e + read_var) * rng.Normal();
        }
        e = std::max(e, 0.0);  // the ADC offset is removed; no negative charge
      }
      bool saturated = false;
      if (e > m.full_well_electrons) {
        e = m.full_well_electrons;
        saturated = true;
      }
      const double v = e * to_signal;
      const double raw_v = std::min(std::nearbyint(v * raw_max), raw_max);
      const double img_v = std::min(std::nearbyint(v * 255.0), 255.0);
      if (v * raw_max >= raw_max) saturated = true;
      raw[c] = static_cast<uint16_t>(raw_v);
      img[c] = static_cast<uint8_t>(img_v);
      out.saturated_pixels += saturated ? 1 : 0;
    }
  }
  return out;
}

double BlurCircleDiameterMm(double f, double n, double focus, double d) {
  if (!(f > 0) || !(n > 0) || !(focus > f) || !(d > f))
    throw std::invalid_argument(
        fmt::format("BlurCircleDiameterMm: need f > 0, N > 0, distances > f (f {}, N {}, "
                    "focus {}, object {})",
                    f, n, focus, d));
  // Thin lens: the object at d images at v = f d / (d - f); the sensor sits at v_f for the
  // focus distance. The cone of aperture A = f / N gives c = A |v - v_f| / v, which reduces to
  // A f |d - d_f| / (d (d_f - f)).
  const double aperture_mm = f / n;
  return aperture_mm * f * std::abs(d - focus) / (d * (focus - f));
}

cv::Mat DiscKernel(double diameter_px) {
  if (!(diameter_px >= 1.0)) return cv::Mat::ones(1, 1, CV_32F);
  const double radius = diameter_px / 2.0;
  const int half = static_cast<int>(std::ceil(radius - 0.5 + 1e-9));
  const int size = 2 * half + 1;
  cv::Mat k(size, size, CV_32F);
  constexpr int kSub = 4;
  double sum = 0;
  for (int y = -half; y <= half; ++y)
    for (int x = -half; x <= half; ++x) {
      int inside = 0;
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
          const double px = x - 0.5 + (sx + 0.5) / kSub;
          const double py = y - 0.5 + (sy + 0.5) / kSub;
          inside += (px * px + py * py <= radius * radius) ? 1 : 0;
        }
      const double w = static_cast<double>(inside) / (kSub * kSub);
      k.at<float>(y + half, x + half) = static_cast<float>(w);
      sum += w;
    }
  k /= sum;
  return k;
}

cv::Mat LineKernel(const Eigen::Vector2d& extent_px) {
  const double length = extent_px.norm();
  if (!(length >= 0.5)) return cv::Mat::ones(1, 1, CV_32F);
  const int half = static_cast<int>(std::ceil(
                       std::max(std::abs(extent_px.x()), std::abs(extent_px.y())) / 2.0)) +
                   1;
  const int size = 2 * half + 1;
  cv::Mat k = cv::Mat::zeros(size, size, CV_32F);
  // Sample the segment symmetrically about the centre so the kernel is point-symmetric.
  const int steps = std::max(2, static_cast<int>(std::ceil(length * 8)));
  for (int i = 0; i < steps; ++i) {
    const double t = (i + 0.5) / steps - 0.5;
    const double px = t * extent_px.x() + half, py = t * extent_px.y() + half;
    const int x0 = static_cast<int>(std::floor(px)), y0 = static_cast<int>(std::floor(py));
    const double fx = px - x0, fy = py - y0;
    k.at<float>(y0, x0) += static_cast<float>((1 - fx) * (1 - fy));
    k.at<float>(y0, x0 + 1) += static_cast<float>(fx * (1 - fy));
    k.at<float>(y0 + 1, x0) += static_cast<float>((1 - fx) * fy);
    k.at<float>(y0 + 1, x0 + 1) += static_cast<float>(fx * fy);
  }
  k /= cv::sum(k)[0];
  return k;
}

cv::Mat ApplyPsf(const cv::Mat& irradiance, const cv::Mat& kernel) {
  if (irradiance.empty() || irradiance.type() != CV_32FC1)
    throw std::invalid_argument("ApplyPsf: expected a non-empty CV_32FC1 image");
  if (kernel.empty() || kernel.rows % 2 == 0 || kernel.cols % 2 == 0)
    throw std::invalid_argument("ApplyPsf: kernel must be non-empty with odd size");
  if (kernel.rows == 1 && kernel.cols == 1) return irradiance.clone();
  cv::Mat out;
  // filter2D correlates; flip the kernel to convolve (PSFs here are symmetric anyway).
  cv::Mat flipped;
  cv::flip(kernel, flipped, -1);
  cv::filter2D(irradiance, out, CV_32F, flipped, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  return out;
}

Eigen::Vector2d MotionBlurExtentPx(const EyeRig& rig, const Eigen::Vector3d& pupil_cam,
                                   const Eigen::Vector3d& rotation_cam,
                                   const Eigen::Vector2d& velocity_deg_s) {
  const double exposure_s = rig.sensor.exposure_ms * 1e-3;
  const Eigen::Vector3d omega_head(velocity_deg_s.y() * kPi / 180.0,
                                   velocity_deg_s.x() * kPi / 180.0, 0.0);
  const Eigen::Vector3d omega_cam = rig.T_cam_from_head.linear() * omega_head;
  const double angle = omega_cam.norm() * exposure_s;
  if (angle < 1e-12) return Eigen::Vector2d::Zero();
  const Eigen::AngleAxisd half_turn(angle / 2, omega_cam.normalized());
  const Eigen::Vector3d r = pupil_cam - rotation_cam;
  const auto a = rig.camera.Project(rotation_cam + half_turn.inverse() * r);
  const auto b = rig.camera.Project(rotation_cam + half_turn * r);
  if (!a || !b) return Eigen::Vector2d::Zero();
  return *b - *a;
}

}  // namespace purkinje::sim
