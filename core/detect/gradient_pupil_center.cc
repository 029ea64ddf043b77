#include "core/detect/gradient_pupil_center.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace purkinje {
namespace {

// The sub-sampled image with its thresholded unit gradients and the weight image.
struct GradientField {
  std::vector<float> x, y, gx, gy;  // positions (sub-sampled px) and unit gradients
  cv::Mat weight;                   // CV_32F, inverted smoothed intensity in [0, 1]
  double sx = 1, sy = 1;            // sub-sampled size / input size, per axis
};

std::optional<GradientField> BuildField(const cv::Mat& gray8, const GradientParams& p) {
  if (gray8.empty() || gray8.type() != CV_8UC1) return std::nullopt;
  const int w = std::max(1, static_cast<int>(std::lround(gray8.cols * p.scale)));
  const int h = std::max(1, static_cast<int>(std::lround(gray8.rows * p.scale)));
  if (w < 8 || h < 8) return std::nullopt;
  cv::Mat small;
  cv::resize(gray8, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);  // eq 3.10: a = scale
  cv::Mat f;
  small.convertTo(f, CV_32F);

  GradientField field;
  field.sx = static_cast<double>(w) / gray8.cols;
  field.sy = static_cast<double>(h) / gray8.rows;
  // Central differences inside, one-sided at the border (as in Timm & Barth's implementation
  // notes): the gradient g_i of eq 3.3.
  cv::Mat gx(h, w, CV_32F), gy(h, w, CV_32F), mag(h, w, CV_32F);
  for (int r = 0; r < h; ++r) {
    const float* row = f.ptr<float>(r);
    const float* up = f.ptr<float>(std::max(r - 1, 0));
    const float* dn = f.ptr<float>(std::min(r + 1, h - 1));
    const float dy_div = (r == 0 || r == h - 1) ? 1.f : 2.f;
    for (int c = 0; c < w; ++c) {
      const int cl = std::max(c - 1, 0), cr = std::min(c + 1, w - 1);
      const float dx = (row[cr] - row[cl]) / static_cast<float>(cr - cl);
      const float dy = (dn[c] - up[c]) / dy_div;
      gx.at<float>(r, c) = dx;
      gy.at<float>(r, c) = dy;
      mag.at<float>(r, c) = std::sqrt(dx * dx + dy * dy);
    }
  }
  // eq 3.9: only gradients with magnitude above mu_g + k sigma_g (k = -0.3) take part.
  cv::Scalar mu, sigma;
  cv::meanStdDev(mag, mu, sigma);
  const double thres = mu[0] + p.gradient_threshold_sigma * sigma[0];
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const float m = mag.at<float>(r, c);
      if (m <= thres || m <= 1e-6f) continue;
      field.x.push_back(static_cast<float>(c));
      field.y.push_back(static_cast<float>(r));
      field.gx.push_back(gx.at<float>(r, c) / m);
      field.gy.push_back(gy.at<float>(r, c) / m);
    }
  }
  if (field.x.empty()) return std::nullopt;
  // w_c: the normalised inverse of the (lightly smoothed) intensity, so dark centres win.
  cv::Mat blurred;
  cv::GaussianBlur(f, blurred, cv::Size(3, 3), 0);
  field.weight = (255.0 - blurred) / 255.0;
  return field;
}

double SampleBilinear(const cv::Mat& m, double x, double y) {
  x = std::clamp(x, 0.0, m.cols - 1.0);
  y = std::clamp(y, 0.0, m.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), m.cols - 2 < 0 ? 0 : m.cols - 2);
  const int y0 = std::min(static_cast<int>(y), m.rows - 2 < 0 ? 0 : m.rows - 2);
  const int x1 = std::min(x0 + 1, m.cols - 1), y1 = std::min(y0 + 1, m.rows - 1);
  const double ax = x - x0, ay = y - y0;
  return (1 - ay) * ((1 - ax) * m.at<float>(y0, x0) + ax * m.at<float>(y0, x1)) +
         ay * ((1 - ax) * m.at<float>(y1, x0) + ax * m.at<float>(y1, x1));
}

// eq 3.2: f(c) = w_c / N sum_i (d_i^T g_i)^2.
double Objective(const GradientField& f, double cx, double cy) {
  double sum = 0;
  const size_t n = f.x.size();
  for (size_t i = 0; i < n; ++i) {
    const double dx = f.x[i] - cx, dy = f.y[i] - cy;
    const double nn = dx * dx + dy * dy;
    if (nn < 1e-12) continue;
    const double e = dx * f.gx[i] + dy * f.gy[i];
    sum += e * e / nn;
  }
  return SampleBilinear(f.weight, cx, cy) * sum / static_cast<double>(n);
}

// eq 3.5-3.6: df/dc = 2/N sum ((x_i - c) e_i^2 - g_i e_i n_i^2) / n_i^4. The weight w_c is
// treated as locally constant: it scales the gradient but not its direction, and the ascent
// only uses the direction (eq 3.8 steps along it).
Eigen::Vector2d ObjectiveGradient(const GradientField& f, double cx, double cy) {
  double sx = 0, sy = 0;
  const size_t n = f.x.size();
  for (size_t i = 0; i < n; ++i) {
    const double dx = f.x[i] - cx, dy = f.y[i] - cy;
    const double n2 = dx * dx + dy * dy;
    if (n2 < 1e-12) continue;
    const double e = dx * f.gx[i] + dy * f.gy[i];
    const double inv_n4 = 1.0 / (n2 * n2);
    sx += (dx * e * e - f.gx[i] * e * n2) * inv_n4;
    sy += (dy * e * e - f.gy[i] * e * n2) * inv_n4;
  }
  return {2 * sx / n, 2 * sy / n};
}

// Sub-sampled -> input pixel coordinates. eq 3.10 reads c_r = c / a + 1 / (2a), which places
// pixel centres at half-integers; our frame has pixel centres at integers (OpenCV), so the
// same mapping becomes c_r = (c + 1/2) / a - 1/2.
Eigen::Vector2d ToInput(const GradientField& f, double x, double y) {
  return {(x + 0.5) / f.sx - 0.5, (y + 0.5) / f.sy - 0.5};
}
Eigen::Vector2d ToSmall(const GradientField& f, const Eigen::Vector2d& p) {
  return {(p.x() + 0.5) * f.sx - 0.5, (p.y() + 0.5) * f.sy - 0.5};
}

cv::Mat DenseSmall(const GradientField& f, const cv::Size& small) {
  cv::Mat map(small, CV_32F);
  for (int r = 0; r < small.height; ++r)
    for (int c = 0; c < small.width; ++c)
      map.at<float>(r, c) = static_cast<float>(Objective(f, c, r));
  return map;
}

}  // namespace

std::optional<GradientCenterResult> GradientPupilCenter(
    const cv::Mat& gray8, const std::optional<Eigen::Vector2d>& start_px, const GradientParams& p) {
  const std::optional<GradientField> field = BuildField(gray8, p);
  if (!field) return std::nullopt;
  const GradientField& f = *field;
  const double max_x = f.weight.cols - 1.0, max_y = f.weight.rows - 1.0;

  Eigen::Vector2d c(max_x / 2, max_y / 2);
  if (start_px) {
    c = ToSmall(f, *start_px);
  } else if (p.search_mode_dense_start) {
    // Dense f(c) on a grid of at most ~1024 candidates (stride > 1 only for ROIs larger than
    // 128x128 input px at a = 0.25); the ascent then refines the best one.
    const int w = f.weight.cols, h = f.weight.rows;
    const int stride = std::max(1, static_cast<int>(std::ceil(std::sqrt(w * h / 1024.0))));
    double best_f = -1;
    for (int r = stride / 2; r < h; r += stride) {
      for (int col = stride / 2; col < w; col += stride) {
        const double v = Objective(f, col, r);
        if (v > best_f) {
          best_f = v;
          c = {col, r};
        }
      }
    }
  } else {
    c = {max_x / 2, max_y / 2};
  }
  c = {std::clamp(c.x(), 0.0, max_x), std::clamp(c.y(), 0.0, max_y)};

  // eq 3.8 step sizes s_k = 10^(lo + k (hi - lo) / (K - 1)), in sub-sampled pixels along the
  // unit ascent direction. The thesis' steps (10^0.001 .. 10^0.5) are only meaningful as
  // lengths in pixels (Appendix A gives them in pixels); multiplying the raw gradient, whose
  // magnitude is ~1/radius, would move the centre by a fraction of a pixel and stop at once.
  std::vector<double> steps(p.step_count);
  for (int k = 0; k < p.step_count; ++k) {
    const double t = p.step_count > 1 ? static_cast<double>(k) / (p.step_count - 1) : 0.0;
    steps[k] = std::pow(10.0, p.min_step_log10 + t * (p.max_step_log10 - p.min_step_log10));
  }

  GradientCenterResult out;
  out.gradient_count = static_cast<int>(f.x.size());
  double fc = Objective(f, c.x(), c.y());
  // One ascent (eq 3.8) with the steps scaled by `factor`; returns false when out of iterations.
  auto ascend = [&](double factor) {
    for (;;) {
      if (out.iterations >= p.max_iterations) return false;
      ++out.iterations;
      const Eigen::Vector2d g = ObjectiveGradient(f, c.x(), c.y());
      const double gn = g.norm();
      if (!(gn > 0)) return true;
      const Eigen::Vector2d dir = g / gn;
      // The candidate with the greatest f(c) becomes c_0; staying put is a candidate too, so
      // the ascent is monotone and ends when no step improves (a move of 0 < convergence_px).
      Eigen::Vector2d best_c = c;
      double best_f = fc;
      for (const double s : steps) {
        Eigen::Vector2d cand = c + factor * s * dir;
        cand = {std::clamp(cand.x(), 0.0, max_x), std::clamp(cand.y(), 0.0, max_y)};
        const double fv = Objective(f, cand.x(), cand.y());
        if (fv > best_f) {
          best_f = fv;
          best_c = cand;
        }
      }
      const double moved = (best_c - c).norm();
      c = best_c;
      fc = best_f;
      if (moved < factor * p.convergence_px) return true;
    }
  };
  // The thesis' ascent ends within about one sub-sampled pixel (1/scale input px) of the
  // maximum. Beyond the thesis, continue with the steps halved until the largest is below
  // refine_to_step_px, which brings the rough centre to ~1 input px for little cost.
  double factor = 1.0;
  const double largest = steps.empty() ? 0.0 : steps.back();
  while (ascend(factor) && p.refine_to_step_px > 0 && largest * factor / 2 >= p.refine_to_step_px)
    factor /= 2;
  out.center_px = ToInput(f, c.x(), c.y());
  out.objective = fc;
  return out;
}

cv::Mat GradientObjectiveMap(const cv::Mat& gray8, const GradientParams& p) {
  const std::optional<GradientField> field = BuildField(gray8, p);
  if (!field) return {};
  const cv::Mat small = DenseSmall(*field, field->weight.size());
  cv::Mat full;
  cv::resize(small, full, gray8.size(), 0, 0, cv::INTER_LINEAR);
  return full;
}

}  // namespace purkinje
