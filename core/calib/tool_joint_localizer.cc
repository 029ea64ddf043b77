#include "core/calib/tool_joint_localizer.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace purkinje {
namespace {

// Bilinear sample of a CV_32F image; nullopt outside.
std::optional<double> Sample(const cv::Mat& img, const Eigen::Vector2d& p) {
  const double x = p.x(), y = p.y();
  if (x < 0 || y < 0 || x > img.cols - 1.001 || y > img.rows - 1.001) return std::nullopt;
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const float* r0 = img.ptr<float>(y0);
  const float* r1 = img.ptr<float>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
         fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  const size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

bool InMask(const cv::Mat& mask, const Eigen::Vector2d& p) {
  const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
  if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) return false;
  return mask.at<unsigned char>(y, x) != 0;
}

// Line a u + b v + c = 0 (a^2 + b^2 = 1) through points (total least squares, Huber IRLS).
struct Line2 {
  Eigen::Vector3d abc = Eigen::Vector3d::Zero();
  double rms = 0;  // robust sd of the residuals, px
};
std::optional<Line2> FitLineRobust(const std::vector<Eigen::Vector2d>& pts, double huber) {
  if (pts.size() < 2) return std::nullopt;
  std::vector<double> w(pts.size(), 1.0);
  Line2 line;
  for (int it = 0; it < 8; ++it) {
    double sw = 0;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < pts.size(); ++i) {
      mean += w[i] * pts[i];
      sw += w[i];
    }
    mean /= sw;
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (size_t i = 0; i < pts.size(); ++i)
      cov += w[i] * (pts[i] - mean) * (pts[i] - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d n = eig.eigenvectors().col(0);  // smallest eigenvalue: the normal
    line.abc = Eigen::Vector3d(n.x(), n.y(), -n.dot(mean));
    std::vector<double> abs_r(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      const double r = std::abs(n.dot(pts[i]) + line.abc.z());
      w[i] = r <= huber ? 1.0 : huber / r;
      abs_r[i] = r;
    }
    // Robust spread (1.4826 x median |residual|): a few edge points displaced by tissue
    // texture at the silhouette do not count as a poor fit; a non-straight edge does.
    line.rms = 1.4826 * Median(abs_r);
  }
  return line;
}

}  // namespace

ToolJointLocalizerParams ToolJointLocalizerParams::FromConfig(const ConfigNode& n) {
  ToolJointLocalizerParams p;
  p.tool_chroma_max_dn =
      n["tool_chroma_max_dn"].Checked(n.Get<double>("tool_chroma_max_dn"), 1, 255);
  p.open_radius_px =
      static_cast<int>(n["open_radius_px"].Checked(n.Get<int>("open_radius_px"), 0, 20));
  p.min_area_px = static_cast<int>(n["min_area_px"].Checked(n.Get<int>("min_area_px"), 1, 1e7));
  p.max_area_fraction = n["max_area_fraction"].Checked(n.Get<double>("max_area_fraction"), 0.01, 1);
  p.min_elongation = n["min_elongation"].Checked(n.Get<double>("min_elongation"), 1, 100);
  p.border_margin_px =
      static_cast<int>(n["border_margin_px"].Checked(n.Get<int>("border_margin_px"), 0, 100));
  p.shaft_radius_mm = n["shaft_radius_mm"].Checked(n.Get<double>("shaft_radius_mm"), 0.1, 50);
  p.wrist_radius_mm =
      n["wrist_radius_mm"].Checked(n.Get<double>("wrist_radius_mm"), 0.1, p.shaft_radius_mm);
  p.shaft_end_to_joint_mm =
      n["shaft_end_to_joint_mm"].Checked(n.Get<double>("shaft_end_to_joint_mm"), 0, 100);
  p.station_step_px = n["station_step_px"].Checked(n.Get<double>("station_step_px"), 0.25, 50);
  p.width_drop_fraction =
      n["width_drop_fraction"].Checked(n.Get<double>("width_drop_fraction"), 0.01, 0.9);
  p.shaft_end_margin_px =
      n["shaft_end_margin_px"].Checked(n.Get<double>("shaft_end_margin_px"), 0, 500);
  p.edge_search_px = n["edge_search_px"].Checked(n.Get<double>("edge_search_px"), 1, 50);
  p.min_edge_points =
      static_cast<int>(n["min_edge_points"].Checked(n.Get<int>("min_edge_points"), 2, 100000));
  p.huber_px = n["huber_px"].Checked(n.Get<double>("huber_px"), 0.01, 100);
  p.max_edge_rms_px = n["max_edge_rms_px"].Checked(n.Get<double>("max_edge_rms_px"), 0.01, 100);
  const auto depth = n["depth_range_mm"].AsNumbers(2);
  p.min_depth_mm = n["depth_range_mm"].Checked(depth[0], 0.1, 10000);
  p.max_depth_mm = n["depth_range_mm"].Checked(depth[1], p.min_depth_mm, 10000);
  p.step_search_mm = n["step_search_mm"].Checked(n.Get<double>("step_search_mm"), 0.1, 100);
  p.level_near_mm = n["level_near_mm"].Checked(n.Get<double>("level_near_mm"), 0, 50);
  p.level_far_mm =
      n["level_far_mm"].Checked(n.Get<double>("level_far_mm"), p.level_near_mm + 0.05, 100);
  p.band_fraction = n["band_fraction"].Checked(n.Get<double>("band_fraction"), 0.01, 1);
  p.min_step_contrast_dn =
      n["min_step_contrast_dn"].Checked(n.Get<double>("min_step_contrast_dn"), 0, 255);
  p.image_margin_px =
      static_cast<int>(n["image_margin_px"].Checked(n.Get<int>("image_margin_px"), 0, 1000));
  return p;
}

const char* ToString(ToolJointFailure f) {
  switch (f) {
    case ToolJointFailure::kNone:
      return "none";
    case ToolJointFailure::kBadImage:
      return "bad_image";
    case ToolJointFailure::kNoTool:
      return "no_tool";
    case ToolJointFailure::kNotElongated:
      return "not_elongated";
    case ToolJointFailure::kBadAxis:
      return "bad_axis";
    case ToolJointFailure::kNoJoint:
      return "no_joint";
    case ToolJointFailure::kOutside:
      return "outside";
  }
  return "unknown";
}

std::optional<ToolJointDetection> LocateToolJoint(const cv::Mat& bgr, const CameraIntrinsics& K,
                                                  const ToolJointLocalizerParams& p,
                                                  ToolJointFailure* failure) {
  auto fail = [&](ToolJointFailure f) -> std::optional<ToolJointDetection> {
    if (failure) *failure = f;
    return std::nullopt;
  };
  if (failure) *failure = ToolJointFailure::kNone;
  if (bgr.empty() || bgr.type() != CV_8UC3 || K.fx_px <= 0 || K.fy_px <= 0)
    return fail(ToolJointFailure::kBadImage);
  const int W = bgr.cols, H = bgr.rows;

  // 1. Chroma and grey (float DN), instrument mask, components.
  cv::Mat chroma(bgr.size(), CV_32F), grey(bgr.size(), CV_32F);
  for (int y = 0; y < H; ++y) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(y);
    float* c = chroma.ptr<float>(y);
    float* g = grey.ptr<float>(y);
    for (int x = 0; x < W; ++x) {
      c[x] = static_cast<float>(in[x][2]) - 0.5f * (static_cast<float>(in[x][1]) + in[x][0]);
      g[x] = (static_cast<float>(in[x][0]) + in[x][1] + in[x][2]) / 3.0f;
    }
  }
  cv::Mat mask = chroma < p.tool_chroma_max_dn;
  if (p.open_radius_px > 0) {
    const cv::Mat k = cv::getStructuringElement(
        cv::MORPH_ELLIPSE, cv::Size(2 * p.open_radius_px + 1, 2 * p.open_radius_px + 1));
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, k);
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = -1, best_area = 0;
  const int m = p.border_margin_px;
  for (int k = 1; k < n; ++k) {
    const int l = stats.at<int>(k, cv::CC_STAT_LEFT), t = stats.at<int>(k, cv::CC_STAT_TOP);
    const int w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    const bool at_border = l <= m || t <= m || l + w >= W - m || t + h >= H - m;
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (at_border && area > best_area) {
      best = k;
      best_area = area;
    }
  }
  if (best < 0 || best_area < p.min_area_px || best_area > p.max_area_fraction * W * H)
    return fail(ToolJointFailure::kNoTool);
  cv::Mat tool = (labels == best);

  // Principal axis of the component; it points from where it enters the border inwards.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero(), border_mean = Eigen::Vector2d::Zero();
  int border_count = 0;
  for (int y = 0; y < H; ++y) {
    const unsigned char* r = tool.ptr<unsigned char>(y);
    for (int x = 0; x < W; ++x) {
      if (!r[x]) continue;
      mean += Eigen::Vector2d(x, y);
      if (x <= m || y <= m || x >= W - 1 - m || y >= H - 1 - m) {
        border_mean += Eigen::Vector2d(x, y);
        ++border_count;
      }
    }
  }
  mean /= best_area;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int y = 0; y < H; ++y) {
    const unsigned char* r = tool.ptr<unsigned char>(y);
    for (int x = 0; x < W; ++x)
      if (r[x]) cov += (Eigen::Vector2d(x, y) - mean) * (Eigen::Vector2d(x, y) - mean).transpose();
  }
  cov /= best_area;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  if (eig.eigenvalues()(0) <= 0 ||
      std::sqrt(eig.eigenvalues()(1) / eig.eigenvalues()(0)) < p.min_elongation ||
      border_count == 0)
    return fail(ToolJointFailure::kNotElongated);
  Eigen::Vector2d e1 = eig.eigenvectors().col(1);
  border_mean /= border_count;
  if (e1.dot(mean - border_mean) < 0) e1 = -e1;
  const Eigen::Vector2d e2(-e1.y(), e1.x());

  // 2. Stations along e1: coarse edges by scanning the mask perpendicularly.
  double s_min = 1e9, s_max = -1e9;
  for (int y = 0; y < H; y += 2) {
    const unsigned char* r = tool.ptr<unsigned char>(y);
    for (int x = 0; x < W; x += 2) {
      if (!r[x]) continue;
      const double s = e1.dot(Eigen::Vector2d(x, y) - mean);
      s_min = std::min(s_min, s);
      s_max = std::max(s_max, s);
    }
  }
  struct Station {
    double s = 0;
    Eigen::Vector2d centre, edge[2];  // coarse edges (last mask pixel), sides -e2 and +e2
    double width = 0;
    bool clipped = false;  // an edge reaches the image border
    bool side_clipped[2] = {false, false};
  };
  std::vector<Station> st;
  const double max_half = std::hypot(W, H);
  for (double s = s_min; s <= s_max; s += p.station_step_px) {
    Station q;
    q.s = s;
    const Eigen::Vector2d c = mean + s * e1;
    if (!InMask(tool, c)) continue;
    bool ok = true;
    for (int side = 0; side < 2 && ok; ++side) {
      const Eigen::Vector2d dir = side == 0 ? Eigen::Vector2d(-e2) : e2;
      double a = 0;
      while (a < max_half && InMask(tool, c + (a + 0.5) * dir)) a += 0.5;
      q.edge[side] = c + a * dir;
      const Eigen::Vector2d e = q.edge[side];
      if (e.x() < m + 2 || e.y() < m + 2 || e.x() > W - 3 - m || e.y() > H - 3 - m) {
        q.clipped = true;
        q.side_clipped[side] = true;
      }
    }
    q.width = (q.edge[1] - q.edge[0]).norm();
    q.centre = 0.5 * (q.edge[0] + q.edge[1]);
    st.push_back(q);
  }
  if (st.size() < 10) return fail(ToolJointFailure::kBadAxis);
  // Shaft end: walking distally, the first station narrower than (1 - drop) x the median width
  // of the unclipped stations before it, and staying so for the next few stations.
  int end_index = -1;
  {
    std::vector<double> before;
    for (size_t i = 0; i < st.size(); ++i) {
      if (!st[i].clipped && before.size() >= 5) {
        const double ref = Median(before);
        bool drop = true;
        for (size_t j = i; j < std::min(st.size(), i + 4); ++j)
          drop = drop && st[j].width < (1 - p.width_drop_fraction) * ref;
        if (drop) {
          end_index = static_cast<int>(i);
          break;
        }
      }
      if (!st[i].clipped) before.push_back(st[i].width);
    }
  }
  if (end_index < 0) return fail(ToolJointFailure::kNoJoint);
  const double s_end = st[end_index].s;

  // 3. Sub-pixel shaft edges (half-chroma crossing across each coarse edge), undistorted.
  const double f_mean = 0.5 * (K.fx_px + K.fy_px);
  std::vector<Eigen::Vector2d> pts[2];  // undistorted normalised coordinates x f_mean
  for (int i = 0; i < end_index; ++i) {
    const Station& q = st[i];
    if (q.s > s_end - p.shaft_end_margin_px) continue;
    for (int side = 0; side < 2; ++side) {
      if (q.side_clipped[side]) continue;
      const Eigen::Vector2d out_dir = side == 0 ? Eigen::Vector2d(-e2) : e2;
      const double L = p.edge_search_px;
      std::vector<double> inner, outer;
      for (double a = -L; a <= -1.5; a += 0.5)
        if (auto v = Sample(chroma, q.edge[side] + a * out_dir)) inner.push_back(*v);
      for (double a = 2.0; a <= L + 1; a += 0.5)
        if (auto v = Sample(chroma, q.edge[side] + a * out_dir)) outer.push_back(*v);
      if (inner.size() < 3 || outer.size() < 3) continue;
      const double lo = Median(inner), hi = Median(outer);
      if (hi - lo < p.tool_chroma_max_dn) continue;  // no tool / tissue contrast here
      const double half = 0.5 * (lo + hi);
      std::optional<double> crossing;
      double prev_a = -L;
      std::optional<double> prev = Sample(chroma, q.edge[side] + prev_a * out_dir);
      for (double a = -L + 0.25; a <= L + 1; a += 0.25) {
        const auto v = Sample(chroma, q.edge[side] + a * out_dir);
        if (v && prev && *prev < half && *v >= half) {
          crossing = prev_a + 0.25 * (half - *prev) / (*v - *prev);
          break;
        }
        prev = v;
        prev_a = a;
      }
      if (!crossing) continue;
      const Eigen::Vector2d uv = q.edge[side] + *crossing * out_dir;
      const Eigen::Vector2d xy_d((uv.x() - K.cx_px) / K.fx_px, (uv.y() - K.cy_px) / K.fy_px);
      pts[side].push_back(f_mean * K.Undistort(xy_d));
    }
  }
  if (static_cast<int>(pts[0].size()) < p.min_edge_points ||
      static_cast<int>(pts[1].size()) < p.min_edge_points)
    return fail(ToolJointFailure::kBadAxis);
  const auto l0 = FitLineRobust(pts[0], p.huber_px), l1 = FitLineRobust(pts[1], p.huber_px);
  if (!l0 || !l1 || l0->rms > p.max_edge_rms_px || l1->rms > p.max_edge_rms_px)
    return fail(ToolJointFailure::kBadAxis);

  // 3D axis from the two tangent planes (normals towards the shaft's interior).
  auto undistorted = [&](const Eigen::Vector2d& uv) {
    const Eigen::Vector2d xy_d((uv.x() - K.cx_px) / K.fx_px, (uv.y() - K.cy_px) / K.fy_px);
    return K.Undistort(xy_d);
  };
  const Eigen::Vector2d inside_xy = undistorted(st[end_index / 2].centre);
  const Eigen::Vector3d inside(inside_xy.x(), inside_xy.y(), 1.0);
  Eigen::Vector3d nrm[2];
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d abc = k == 0 ? l0->abc : l1->abc;
    // a U + b V + c = 0 with U = f x, V = f y  <=>  (a f, b f, c) . (x, y, 1) = 0.
    nrm[k] = Eigen::Vector3d(abc.x() * f_mean, abc.y() * f_mean, abc.z()).normalized();
    if (nrm[k].dot(inside) < 0) nrm[k] = -nrm[k];
  }
  Eigen::Vector3d d = nrm[0].cross(nrm[1]);
  if (d.norm() < 1e-9) return fail(ToolJointFailure::kBadAxis);
  d.normalize();
  Eigen::Matrix<double, 2, 3> A;
  A.row(0) = nrm[0].transpose();
  A.row(1) = nrm[1].transpose();
  const Eigen::Vector3d X0 =
      A.transpose() * (A * A.transpose()).inverse() *
      Eigen::Vector2d(p.shaft_radius_mm, p.shaft_radius_mm);  // min-norm point, perpendicular to d
  auto project = [&](const Eigen::Vector3d& X) { return K.Project(X); };
  // Axis direction towards the jaws: its image must run along e1.
  {
    const auto a = project(X0), b = project(X0 + 10.0 * d);
    if (!a || !b) return fail(ToolJointFailure::kBadAxis);
    if ((*b - *a).dot(e1) < 0) d = -d;
  }
  // Axial coordinate of the axis point closest to a pixel's ray.
  auto axial_at_pixel = [&](const Eigen::Vector2d& uv) {
    const Eigen::Vector2d xy = undistorted(uv);
    const Eigen::Vector3d r = Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
    // Closest points of X0 + t d and lambda r: solve the 2x2 normal equations.
    const double rd = r.dot(d), denom = 1 - rd * rd;
    if (denom < 1e-9) return 0.0;
    return (rd * r.dot(X0) - d.dot(X0)) / denom;
  };
  const double t_end_coarse = axial_at_pixel(st[end_index].centre);

  // 4. Grey profile along the axis' image around the coarse shaft end.
  const double dt = 0.05;
  std::vector<double> ts, g;
  for (double t = t_end_coarse - p.step_search_mm - p.level_far_mm;
       t <= t_end_coarse + p.step_search_mm + p.level_far_mm + 1e-9; t += dt) {
    const Eigen::Vector3d X = X0 + t * d;
    const auto c = project(X), c2 = project(X + 0.5 * d);
    if (!c || !c2 || X.z() <= 0) continue;
    const Eigen::Vector2d along = (*c2 - *c).normalized(), across(-along.y(), along.x());
    const double half_px = p.band_fraction * p.wrist_radius_mm * f_mean / X.z();
    std::vector<double> band;
    for (double a = -half_px; a <= half_px + 1e-9; a += std::max(0.5, half_px / 10))
      if (auto v = Sample(grey, *c + a * across)) band.push_back(*v);
    if (band.size() < 3) continue;
    ts.push_back(t);
    g.push_back(Median(band));
  }
  const int near_n = static_cast<int>(std::lround(p.level_near_mm / dt)),
            far_n = static_cast<int>(std::lround(p.level_far_mm / dt));
  // Step contrast at each candidate: median grey after minus before. A sharp step gives a
  // plateau of near-equal contrast (2 x (far - near) wide); its centre is the step.
  std::vector<double> contrast(g.size(), -1e9), lo_level(g.size(), 0), hi_level(g.size(), 0);
  int best_i = -1;
  double best_contrast = 0;
  for (int i = far_n; i + far_n < static_cast<int>(g.size()); ++i) {
    if (std::abs(ts[i] - t_end_coarse) > p.step_search_mm) continue;
    const std::vector<double> lo(g.begin() + i - far_n, g.begin() + i - near_n + 1),
        hi(g.begin() + i + near_n, g.begin() + i + far_n + 1);
    lo_level[i] = Median(lo);
    hi_level[i] = Median(hi);
    contrast[i] = hi_level[i] - lo_level[i];
    if (contrast[i] > best_contrast) {
      best_contrast = contrast[i];
      best_i = i;
    }
  }
  double best_lo = 0, best_hi = 0;
  if (best_i >= 0) {
    // The shaft-to-wrist step is the most proximal significant one: further along, the
    // clevis (bright metal after the dark wrist) can step more.
    const double significant = std::max(p.min_step_contrast_dn, 0.4 * best_contrast);
    for (int i = 0; i < static_cast<int>(g.size()); ++i)
      if (contrast[i] >= significant) {
        int j = i;
        while (j + 1 < static_cast<int>(g.size()) && contrast[j + 1] >= significant &&
               contrast[j + 1] >= contrast[j])
          ++j;
        best_i = j;  // the first local maximum of that run
        best_contrast = contrast[j];
        break;
      }
    int a = best_i, b = best_i;
    while (a > 0 && contrast[a - 1] >= 0.9 * best_contrast) --a;
    while (b + 1 < static_cast<int>(g.size()) && contrast[b + 1] >= 0.9 * best_contrast) ++b;
    best_i = (a + b) / 2;
    best_lo = lo_level[best_i];
    best_hi = hi_level[best_i];
  }
  if (best_i < 0 || best_contrast < p.min_step_contrast_dn) return fail(ToolJointFailure::kNoJoint);
  // Half-level crossing nearest the best candidate (within the near window).
  const double half = 0.5 * (best_lo + best_hi);
  std::optional<double> t_cross;
  for (int k = 0; k <= far_n && !t_cross; ++k) {
    for (int i : {best_i - k, best_i + k}) {
      if (i < 1 || i >= static_cast<int>(g.size())) continue;
      if (g[i - 1] < half && g[i] >= half) {
        t_cross = ts[i - 1] + (ts[i] - ts[i - 1]) * (half - g[i - 1]) / (g[i] - g[i - 1]);
        break;
      }
    }
  }
  if (!t_cross) return fail(ToolJointFailure::kNoJoint);

  // Rim correction: the step's ray meets the near side of the shaft's (face hidden) or the
  // wrist's (face visible) cylinder at the shaft end; that point's axial coordinate is the
  // shaft end.
  const Eigen::Vector3d P_cross = X0 + *t_cross * d;
  const Eigen::Vector3d ray = P_cross.normalized();
  const bool face_visible = d.dot(ray) < 0;  // the end face's normal (+d) looks at the camera
  const double r_eff = face_visible ? p.wrist_radius_mm : p.shaft_radius_mm;
  const Eigen::Vector3d w = ray - ray.dot(d) * d;  // X0 is perpendicular to d
  const double qa = w.squaredNorm(), qb = -2 * w.dot(X0), qc = X0.squaredNorm() - r_eff * r_eff;
  const double disc = qb * qb - 4 * qa * qc;
  if (qa < 1e-12 || disc < 0) return fail(ToolJointFailure::kNoJoint);
  const double lambda = (-qb - std::sqrt(disc)) / (2 * qa);
  const double t_shaft_end = d.dot(lambda * ray);
  const double t_joint = t_shaft_end + p.shaft_end_to_joint_mm;

  // 5. The joint in the image.
  const Eigen::Vector3d J = X0 + t_joint * d;
  if (J.z() < p.min_depth_mm || J.z() > p.max_depth_mm) return fail(ToolJointFailure::kBadAxis);
  const auto uv = project(J);
  const int im = p.image_margin_px;
  if (!uv || uv->x() < im || uv->y() < im || uv->x() > W - 1 - im || uv->y() > H - 1 - im)
    return fail(ToolJointFailure::kOutside);
  ToolJointDetection out;
  out.uv_px = *uv;
  out.p_axis_mm = X0;
  out.axis_dir = d;
  out.joint_axial_mm = t_joint;
  out.joint_depth_mm = J.z();
  out.step_contrast_dn = best_contrast;
  out.edge_rms_px = std::max(l0->rms, l1->rms);
  out.edge_points = static_cast<int>(pts[0].size() + pts[1].size());
  out.end_face_visible = face_visible;
  out.tool_area_px = best_area;
  return out;
}

}  // namespace purkinje
