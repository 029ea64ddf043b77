#include "core/detect/ransac_ellipse.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>

namespace purkinje {
namespace {

using Conic = Eigen::Matrix<double, 6, 1>;

// An ellipse with its conic (eq 3.12, inside negative) and the eq 3.15 scale alpha.
struct Model {
  Ellipse e;
  Conic q;
  double alpha = 1;
};

Model MakeModel(const Ellipse& e) {
  Model m{e, e.Conic(), 1.0};
  // alpha: EOF2 of a point 1 px outside a vertex at semi-axis s is (2s + 1) / (2s + 2) for the
  // centred conic x^2/a^2 + y^2/b^2 - 1; alpha maps the mean over the major and minor vertex
  // to 1 px (eq 3.15).
  const double va = (2 * e.a + 1) / (2 * e.a + 2), vb = (2 * e.b + 1) / (2 * e.b + 2);
  m.alpha = 2.0 / (va + vb);
  return m;
}

Eigen::Vector2d ConicGradient(const Conic& q, const Eigen::Vector2d& p) {
  return {2 * q[0] * p.x() + q[1] * p.y() + q[3], q[1] * p.x() + 2 * q[2] * p.y() + q[4]};
}

// eq 3.14-3.15: alpha * Q / |grad Q|.
double Error(const Model& m, const Eigen::Vector2d& p) {
  const Conic& q = m.q;
  const double x = p.x(), y = p.y();
  const double v = q[0] * x * x + q[1] * x * y + q[2] * y * y + q[3] * x + q[4] * y + q[5];
  const double g = ConicGradient(q, p).norm();
  if (!(g > 0)) return std::numeric_limits<double>::infinity();
  return m.alpha * v / g;
}

std::vector<int> Inliers(const Model& m, const std::vector<Eigen::Vector2d>& pts, double max_err,
                         const std::vector<int>* subset = nullptr) {
  std::vector<int> out;
  const int n = subset ? static_cast<int>(subset->size()) : static_cast<int>(pts.size());
  for (int k = 0; k < n; ++k) {
    const int i = subset ? (*subset)[k] : k;
    if (std::abs(Error(m, pts[i])) < max_err) out.push_back(i);
  }
  return out;
}

std::optional<Ellipse> FitIndices(const std::vector<Eigen::Vector2d>& pts,
                                  const std::vector<int>& idx) {
  std::vector<Eigen::Vector2d> sel;
  sel.reserve(idx.size());
  for (const int i : idx) sel.push_back(pts[i]);
  return FitEllipse(sel);
}

bool Plausible(const Ellipse& e, const RansacInput& in, const RansacParams& p) {
  if (!std::isfinite(e.cx) || !std::isfinite(e.a) || !std::isfinite(e.b)) return false;
  if (in.prior_center_px && (e.Center() - *in.prior_center_px).norm() > p.max_center_jump_px)
    return false;
  if (2 * e.b < p.min_axis_px) return false;
  if (in.roi_size.area() > 0 &&
      std::numbers::pi * e.a * e.b > p.max_area_fraction_of_roi * in.roi_size.area())
    return false;
  return true;
}

// Fig 3.20: points that are inliers to the ellipse of the dark blob around the candidate.
std::optional<Ellipse> IntensityRefined(const Ellipse& cand, const RansacInput& in,
                                        const RansacParams& p) {
  const cv::Mat& img = in.gray8;
  if (img.empty()) return std::nullopt;
  cv::Mat region(img.size(), CV_8UC1, cv::Scalar(0));
  Ellipse grown = cand;
  grown.a *= std::sqrt(p.refinement_area_scale);
  grown.b *= std::sqrt(p.refinement_area_scale);
  cv::ellipse(region, grown.ToRotatedRect(), cv::Scalar(255), cv::FILLED);
  if (cv::countNonZero(region) == 0) return std::nullopt;
  const double mu = cv::mean(img, region)[0];
  cv::Mat dark;
  cv::threshold(img, dark, mu, 255, cv::THRESH_BINARY_INV);  // pupil (below mu) -> white
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(dark, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const cv::Point2f c(static_cast<float>(cand.cx), static_cast<float>(cand.cy));
  int best = -1;
  double best_d = 1e300;
  for (size_t i = 0; i < contours.size(); ++i) {
    if (contours[i].size() < 5) continue;
    const double d = -cv::pointPolygonTest(contours[i], c, true);  // < 0 inside
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return std::nullopt;
  std::vector<Eigen::Vector2d> cpts;
  for (const auto& q : contours[best]) cpts.emplace_back(q.x, q.y);
  const std::optional<Ellipse> q_contour = FitEllipse(cpts);
  if (!q_contour) return std::nullopt;
  const std::vector<int> idx = Inliers(MakeModel(*q_contour), in.points_px, p.inlier_error_px);
  if (idx.size() < 5) return std::nullopt;
  return FitIndices(in.points_px, idx);  // Q_refined
}

}  // namespace

double EllipseErrorPx(const Ellipse& e, const Eigen::Vector2d& p) { return Error(MakeModel(e), p); }

double EllipseSupport(const Ellipse& e, const std::vector<Eigen::Vector2d>& pts,
                      const std::vector<Eigen::Vector2d>& grads, const std::vector<int>& idx) {
  // eq 3.16: sum over inliers of the unit conic normal dotted with the image gradient.
  const Conic q = e.Conic();
  double s = 0;
  for (const int i : idx) {
    const Eigen::Vector2d n = ConicGradient(q, pts[i]);
    const double nn = n.norm();
    if (nn > 0) s += n.dot(grads[i]) / nn;
  }
  return s;
}

std::optional<RansacResult> FitEllipseRansac(const RansacInput& in, const RansacParams& p) {
  const std::vector<Eigen::Vector2d>& pts = in.points_px;
  const int n = static_cast<int>(pts.size());
  if (n < 5 || in.gradients.size() != pts.size()) return std::nullopt;
  std::mt19937_64 rng(p.seed);
  const double stop_count = p.early_stop_inlier_fraction * n;

  std::optional<RansacResult> best;
  int it = 0;
  bool stopped = false;
  for (; it < p.iterations && !stopped; ++it) {
    // 5 distinct indices; rng() % n keeps the draw identical across standard libraries.
    int s[5];
    for (int k = 0; k < 5; ++k) {
      bool dup;
      do {
        s[k] = static_cast<int>(rng() % static_cast<unsigned>(n));
        dup = false;
        for (int j = 0; j < k; ++j) dup |= s[j] == s[k];
      } while (dup);
    }
    const std::optional<Ellipse> e5 = FitIndices(pts, {s[0], s[1], s[2], s[3], s[4]});
    if (!e5 || !Plausible(*e5, in, p)) continue;  // early rejection: centre and size
    // Early rejection, eq 3.13: with Q < 0 inside, grad Q points outward, as does the image
    // gradient of a dark pupil; grad Q . grad I <= 0 at any sample point rejects the fit.
    const Conic q5 = e5->Conic();
    bool agree = true;
    for (const int i : s) agree &= ConicGradient(q5, pts[i]).dot(in.gradients[i]) > 0;
    if (!agree) continue;

    Ellipse cand = *e5;
    if (p.intensity_refinement) {
      const std::optional<Ellipse> refined = IntensityRefined(cand, in, p);
      if (!refined || !Plausible(*refined, in, p)) continue;
      cand = *refined;
    }
    const std::vector<int> in1 = Inliers(MakeModel(cand), pts, p.inlier_error_px);
    if (in1.size() < 5) continue;
    const std::optional<Ellipse> refit = FitIndices(pts, in1);  // refit on the inliers
    if (!refit || !Plausible(*refit, in, p)) continue;
    std::vector<int> in2 = Inliers(MakeModel(*refit), pts, p.inlier_error_px);
    if (in2.size() < 5) continue;
    const double support = EllipseSupport(*refit, pts, in.gradients, in2);
    const double count = static_cast<double>(in2.size());
    if (!best || support > best->support) {
      best = RansacResult{*refit, std::move(in2), support, 0, 0, false};
    }
    if (count >= stop_count) stopped = true;  // early termination at 90 % inliers
  }
  if (!best) return std::nullopt;
  best->iterations = it;
  best->early_stopped = stopped;
  // Polish the winner: refit on its inliers, re-select them with the (possibly tighter)
  // polish band, repeat.
  const double polish_px =
      p.polish_inlier_error_px > 0 ? p.polish_inlier_error_px : p.inlier_error_px;
  for (int k = 0; k < p.final_refits; ++k) {
    const std::optional<Ellipse> e = FitIndices(pts, best->inliers);
    if (!e || !Plausible(*e, in, p)) break;
    std::vector<int> idx =
        Inliers(MakeModel(*e), pts, k + 1 < p.final_refits ? polish_px : p.inlier_error_px);
    if (idx.size() < 5) break;
    best->ellipse = *e;
    best->inliers = std::move(idx);
  }
  best->support = EllipseSupport(best->ellipse, pts, in.gradients, best->inliers);
  best->mean_gradient = best->support / static_cast<double>(best->inliers.size());
  return best;
}

}  // namespace purkinje
