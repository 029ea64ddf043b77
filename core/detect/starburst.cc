#include "core/detect/starburst.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace purkinje {
namespace {

float Bilinear(const cv::Mat& m, double x, double y) {
  // Caller guarantees 0 <= x <= cols-1, 0 <= y <= rows-1.
  const int x0 = std::min(static_cast<int>(x), m.cols - 2);
  const int y0 = std::min(static_cast<int>(y), m.rows - 2);
  const float ax = static_cast<float>(x - x0), ay = static_cast<float>(y - y0);
  const float* r0 = m.ptr<float>(y0);
  const float* r1 = m.ptr<float>(y0 + 1);
  return (1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x0 + 1]) +
         ay * ((1 - ax) * r1[x0] + ax * r1[x0 + 1]);
}

bool Inside(const cv::Mat& m, const Eigen::Vector2d& p) {
  return p.x() >= 0 && p.y() >= 0 && p.x() <= m.cols - 1 && p.y() <= m.rows - 1;
}

struct Candidate {
  double r = 0;
  double step = 0;
  bool pupil_side = true;  // the level just inside is close to the pupil's (see below)
};

}  // namespace

std::optional<StarburstResult> FindStarburstPoints(const cv::Mat& gray8,
                                                   const Eigen::Vector2d& center_px,
                                                   const std::optional<double>& prev_major_px,
                                                   const cv::Mat& glint_mask,
                                                   const StarburstParams& p, bool keep_images) {
  if (gray8.empty() || gray8.type() != CV_8UC1 || gray8.cols < 3 || gray8.rows < 3)
    return std::nullopt;
  if (!Inside(gray8, center_px)) return std::nullopt;
  if (!glint_mask.empty() && (glint_mask.size() != gray8.size() || glint_mask.type() != CV_8UC1))
    return std::nullopt;

  StarburstResult out;
  // Per-thread scratch images, reused across calls: allocating and freeing ~0.3 MB per frame
  // makes glibc trim and re-fault the heap, which cost more than the whole stage (measured
  // 1.5 ms vs 0.2 ms CPU per call). They never leave this function; results are copies.
  thread_local struct { cv::Mat opened, filtered_f, filtered8, edges, mask, user_mask; } ws;
  // Noise reduction (fig 3.17): the open removes bright specks smaller than the kernel (glints,
  // eyelash highlights) and leaves a convex dark pupil unchanged; then a Gaussian.
  const cv::Mat* opened = &gray8;  // never written: the caller's image stays untouched
  if (p.open_kernel_px > 1) {
    const cv::Mat k =
        cv::getStructuringElement(cv::MORPH_RECT, cv::Size(p.open_kernel_px, p.open_kernel_px));
    cv::morphologyEx(gray8, ws.opened, cv::MORPH_OPEN, k);
    opened = &ws.opened;
  }
  // Beyond the thesis: stretch the ROI's contrast so that its 1st..99th intensity percentiles
  // span 0..255 (gain clamped to [1, max_contrast_gain]; glints are < 1 % of the ROI). The
  // Canny thresholds of Appendix A are absolute; in a dark image (hardware v1 with a dark iris:
  // pupil 1, iris 15, sclera 65 grey levels) the pupil edge stays below them and only the
  // limbus is found. Gradients handed on are divided by the gain, so they stay in grey levels.
  double gain = 1.0, offset = 0.0;
  if (p.normalize_contrast) {
    int hist[256] = {0};
    for (int r = 0; r < opened->rows; ++r) {
      const auto* row = opened->ptr<std::uint8_t>(r);
      for (int c = 0; c < opened->cols; ++c) ++hist[row[c]];
    }
    const double n = static_cast<double>(opened->total());
    int lo = 0, hi = 255;
    for (double acc = 0; lo < 255 && (acc += hist[lo]) < 0.01 * n;) ++lo;
    for (double acc = 0; hi > 0 && (acc += hist[hi]) < 0.01 * n;) --hi;
    if (hi - lo >= p.min_contrast_range) {  // a flat ROI (closed lid) is left alone
      gain = std::clamp(255.0 / (hi - lo), 1.0, p.max_contrast_gain);
      offset = -gain * lo;
      if (gain == 1.0) offset = 0.0;
    }
  }
  opened->convertTo(ws.filtered_f, CV_32F, gain, offset);
  if (p.gaussian_sigma_px > 0)
    cv::GaussianBlur(ws.filtered_f, ws.filtered_f, cv::Size(0, 0), p.gaussian_sigma_px);
  const cv::Mat& filtered_f = ws.filtered_f;
  filtered_f.convertTo(ws.filtered8, CV_8U);
  cv::Canny(ws.filtered8, ws.edges, p.canny_low, p.canny_high);

  // eq 3.11: thres_glint = mu_im + k sigma_im, clamped to the configured range.
  cv::Scalar mu, sigma;
  cv::meanStdDev(gray8, mu, sigma);
  out.glint_threshold = std::clamp(mu[0] + p.glint_threshold_sigma * sigma[0],
                                   p.glint_threshold_min, p.glint_threshold_max);
  cv::threshold(gray8, ws.mask, out.glint_threshold, 255, cv::THRESH_BINARY);
  if (!glint_mask.empty()) {
    cv::compare(glint_mask, 0, ws.user_mask, cv::CMP_NE);
    cv::bitwise_or(ws.mask, ws.user_mask, ws.mask);
  }
  if (p.glint_dilate_px > 0) {
    const int k = 2 * p.glint_dilate_px + 1;
    cv::dilate(ws.mask, ws.mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }
  ws.edges.setTo(0, ws.mask);
  const cv::Mat& edges = ws.edges;
  if (keep_images) {
    out.filtered = ws.filtered8.clone();
    out.edges = ws.edges.clone();
  }
  // Image gradient at a point: central differences of the filtered image (bilinear).
  auto gradient_at = [&](const Eigen::Vector2d& q) {
    const double x0 = std::max(q.x() - 1, 0.0), x1 = std::min(q.x() + 1, gray8.cols - 1.0);
    const double y0 = std::max(q.y() - 1, 0.0), y1 = std::min(q.y() + 1, gray8.rows - 1.0);
    return Eigen::Vector2d(
        (Bilinear(filtered_f, x1, q.y()) - Bilinear(filtered_f, x0, q.y())) / (x1 - x0),
        (Bilinear(filtered_f, q.x(), y1) - Bilinear(filtered_f, q.x(), y0)) / (y1 - y0));
  };

  // Beyond the thesis (pupil_side_max_fraction > 0): the pupil's own grey level, the 25th
  // percentile of the filtered image in a 9x9 window at the centre (glints are brighter and
  // smaller than a quarter of it). A pupil edge has the pupil on its inner side; the limbus of
  // a dark iris, the stronger step on such eyes, has the iris there.
  double pupil_level = 0;
  const double side_px = std::max(2.0, 2 * p.gaussian_sigma_px);
  if (p.pupil_side_max_fraction > 0) {
    std::vector<float> win;
    const int cx = static_cast<int>(std::lround(center_px.x()));
    const int cy = static_cast<int>(std::lround(center_px.y()));
    for (int y = std::max(0, cy - 4); y <= std::min(gray8.rows - 1, cy + 4); ++y)
      for (int x = std::max(0, cx - 4); x <= std::min(gray8.cols - 1, cx + 4); ++x)
        win.push_back(filtered_f.at<float>(y, x));
    std::nth_element(win.begin(), win.begin() + win.size() / 4, win.end());
    pupil_level = win[win.size() / 4];
  }

  out.ray_length_px = prev_major_px && *prev_major_px > 0 ? p.ray_length_factor * *prev_major_px
                                                          : p.max_ray_length_px;
  const int max_r = static_cast<int>(std::floor(out.ray_length_px));
  std::vector<StarburstPoint> points;
  for (int k = 0; k < p.ray_count; ++k) {
    const double th = 2 * std::numbers::pi * k / p.ray_count;
    const Eigen::Vector2d dir(std::cos(th), std::sin(th));
    std::vector<Candidate> cands;
    int last_r = -10;
    cv::Point last_pix(-1, -1), ray_pix(-1, -1);
    int r = 1;
    for (; r <= max_r; ++r) {
      const Eigen::Vector2d x = center_px + r * dir;
      const Eigen::Vector2d xp = center_px + (r + 1) * dir, xm = center_px + (r - 1) * dir;
      if (!Inside(gray8, xp)) break;
      const cv::Point pix(static_cast<int>(std::lround(x.x())),
                          static_cast<int>(std::lround(x.y())));
      const cv::Point prev = ray_pix;
      ray_pix = pix;
      // An 8-connected Canny edge can pass between two diagonal ray pixels; on a diagonal move
      // also test the two pixels beside the move.
      bool hit = edges.at<std::uint8_t>(pix) != 0;
      if (!hit && prev.x >= 0 && prev.x != pix.x && prev.y != pix.y)
        hit = edges.at<std::uint8_t>(prev.y, pix.x) || edges.at<std::uint8_t>(pix.y, prev.x);
      if (!hit) continue;
      // One crossing of a 1-px Canny edge can light up two consecutive samples of a slanted
      // ray; count a crossing once.
      if (pix == last_pix || r - last_r < 2) continue;
      // Positive intensity step x_{r+1} - x_{r-1} > 0: dark inside, brighter outside.
      const double step =
          Bilinear(filtered_f, xp.x(), xp.y()) - Bilinear(filtered_f, xm.x(), xm.y());
      if (step <= 0) continue;
      Candidate cand{static_cast<double>(r), step, true};
      if (p.pupil_side_max_fraction > 0) {
        // Inner and outer level 2 sigma either side of the crossing: the inner one must be
        // within pupil_side_max_fraction of the jump (outer - pupil level) above the pupil.
        const Eigen::Vector2d xi = center_px + std::max(0.0, r - side_px) * dir;
        const Eigen::Vector2d xo = center_px + (r + side_px) * dir;
        if (Inside(gray8, xo)) {
          const double in = Bilinear(filtered_f, xi.x(), xi.y()) - pupil_level;
          const double jump = Bilinear(filtered_f, xo.x(), xo.y()) - pupil_level;
          cand.pupil_side = in <= p.pupil_side_max_fraction * jump;
          // Beyond the thesis: a lash over the pupil is bright for a few px and then the
          // pupil again; the pupil edge (iris, lid, limbus) stays bright beyond it.
          const Eigen::Vector2d xl = center_px + (r + p.lash_width_px) * dir;
          if (p.lash_width_px > 0 && cand.pupil_side && Inside(gray8, xl) &&
              Bilinear(filtered_f, xl.x(), xl.y()) - pupil_level <=
                  p.pupil_side_max_fraction * jump)
            continue;  // a lash crossing: not a candidate, the ray goes on
        }
      }
      cands.push_back(cand);
      out.candidates_px.push_back(x);
      last_r = r;
      last_pix = pix;
      if (static_cast<int>(cands.size()) >= p.candidates_per_ray) break;
    }
    out.ray_ends_px.push_back(center_px + std::min(r, max_r) * dir);
    if (cands.empty()) continue;
    // Thesis: the candidate with the larger intensity step. Option: the first one from the
    // centre (the pupil edge of a dark pupil even when the limbus step is stronger).
    // Beyond the thesis: with pupil_side_max_fraction > 0 the stronger of the candidates with
    // the pupil on their inner side, when there is one (the thesis rule otherwise).
    const bool any_pupil_side =
        std::any_of(cands.begin(), cands.end(), [](const Candidate& c) { return c.pupil_side; });
    const Candidate best =
        p.prefer_first_candidate
            ? cands.front()
            : *std::max_element(cands.begin(), cands.end(),
                                [&](const Candidate& a, const Candidate& b) {
                                  if (any_pupil_side && a.pupil_side != b.pupil_side)
                                    return !a.pupil_side;  // a pupil-side candidate ranks higher
                                  return a.step < b.step;
                                });
    double r_sub = best.r;
    if (p.subpixel_refinement) {
      // Beyond the thesis: move to the maximum of the directional derivative along the ray
      // (central differences of the filtered image, sampled every px within +-2 px) and refine
      // it by a parabola through the maximum and its neighbours.
      auto deriv = [&](double t) {
        const Eigen::Vector2d a = center_px + (t + 1) * dir, b = center_px + (t - 1) * dir;
        if (t - 1 < 0 || !Inside(gray8, a) || !Inside(gray8, b)) return -1e9;
        return 0.5 * (Bilinear(filtered_f, a.x(), a.y()) - Bilinear(filtered_f, b.x(), b.y()));
      };
      double best_t = best.r, best_d = deriv(best.r);
      for (int dt = -2; dt <= 2; ++dt) {
        const double d = deriv(best.r + dt);
        if (d > best_d) {
          best_d = d;
          best_t = best.r + dt;
        }
      }
      const double dm = deriv(best_t - 1), dp = deriv(best_t + 1);
      const double denom = dm - 2 * best_d + dp;
      if (dm > -1e8 && dp > -1e8 && denom < 0) {
        const double off = 0.5 * (dm - dp) / denom;
        r_sub = best_t + std::clamp(off, -0.5, 0.5);
      } else {
        r_sub = best_t;
      }
    }
    StarburstPoint sp;
    sp.position_px = center_px + r_sub * dir;
    sp.step = best.step;
    sp.ray = k;
    sp.gradient = gradient_at(sp.position_px) / gain;
    sp.step /= gain;
    points.push_back(sp);
  }

  // Drop the top and bottom shares of the feature points (smallest and largest image row),
  // where the eyelids cut the pupil (fig 3.19).
  std::vector<size_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return points[a].position_px.y() < points[b].position_px.y();
  });
  const size_t n = order.size();
  const size_t top = static_cast<size_t>(std::floor(n * p.drop_top_fraction));
  const size_t bottom = static_cast<size_t>(std::floor(n * p.drop_bottom_fraction));
  if (top + bottom < n) {
    std::vector<size_t> kept(order.begin() + top, order.end() - bottom);
    std::sort(kept.begin(), kept.end());  // back to ray order
    for (const size_t i : kept) out.points.push_back(points[i]);
  }
  return out;
}

}  // namespace purkinje
