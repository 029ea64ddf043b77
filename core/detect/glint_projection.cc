#include "core/detect/glint_projection.h"

namespace purkinje {

CorneaSphere LoadCorneaSphere(const ConfigNode& root) {
  CorneaSphere c;
  const ConfigNode g = root["glint"];
  if (g.Has("template_cornea_center_head_mm")) {
    const ConfigNode n = g["template_cornea_center_head_mm"];
    const std::vector<double> v = n.AsNumbers(3);
    for (int i = 0; i < 3; ++i) c.center_head_mm[i] = n.Checked(v[i], -100, 100);
  }
  if (g.Has("template_pupil_center_head_mm")) {
    const ConfigNode n = g["template_pupil_center_head_mm"];
    const std::vector<double> v = n.AsNumbers(3);
    for (int i = 0; i < 3; ++i) c.pupil_center_head_mm[i] = n.Checked(v[i], -100, 100);
  }
  if (g.Has("template_cornea_radius_mm")) {
    c.radius_mm =
        g["template_cornea_radius_mm"].Checked(g.Get<double>("template_cornea_radius_mm"), 1, 50);
  }
  return c;
}

std::optional<Eigen::Vector3d> SpecularPointCam(const Eigen::Isometry3d& T_cam_from_head,
                                                const Eigen::Vector3d& led_head_mm,
                                                const CorneaSphere& cornea) {
  const Eigen::Vector3d c = T_cam_from_head * cornea.center_head_mm;
  const Eigen::Vector3d l = T_cam_from_head * led_head_mm;
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const double r = cornea.radius_mm;
  if ((l - c).norm() <= r || (o - c).norm() <= r) return std::nullopt;
  // Fixed point: P = c + r n, n = bisector of P->L and P->O. Starts at the bisector seen from
  // the centre; converges in a few steps because |L - c|, |O - c| >> r.
  Eigen::Vector3d n = ((l - c).normalized() + (o - c).normalized()).normalized();
  Eigen::Vector3d p = c + r * n;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d n_new = ((l - p).normalized() + (o - p).normalized()).normalized();
    const Eigen::Vector3d p_new = c + r * n_new;
    const double moved = (p_new - p).norm();
    p = p_new;
    n = n_new;
    if (moved < 1e-9) break;
  }
  if (n.dot(o - p) <= 0 || n.dot(l - p) <= 0) return std::nullopt;
  return p;
}

std::optional<GlintTemplate> ProjectGlintTemplate(const CameraIntrinsics& camera,
                                                  const Eigen::Isometry3d& T_cam_from_head,
                                                  const std::vector<std::string>& ids,
                                                  const std::vector<Eigen::Vector3d>& leds_head_mm,
                                                  const CorneaSphere& cornea) {
  if (ids.size() != leds_head_mm.size()) return std::nullopt;
  std::vector<std::string> kept_ids;
  std::vector<Eigen::Vector2d> px;
  for (size_t i = 0; i < ids.size(); ++i) {
    const auto p = SpecularPointCam(T_cam_from_head, leds_head_mm[i], cornea);
    if (!p) continue;
    const auto uv = camera.Project(*p);
    if (!uv || !camera.Contains(*uv)) continue;
    kept_ids.push_back(ids[i]);
    px.push_back(*uv);
  }
  std::optional<GlintTemplate> t = GlintTemplate::FromPositions(kept_ids, px);
  const auto pupil = camera.Project(T_cam_from_head * cornea.pupil_center_head_mm);
  if (t && pupil) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : px) mean += p / static_cast<double>(px.size());
    t->set_glints_minus_pupil_px(mean - *pupil);
  }
  return t;
}

std::optional<double> ExpectedGlintRadiusPx(const CameraIntrinsics& camera,
                                            const Eigen::Isometry3d& T_cam_from_head,
                                            const Eigen::Vector3d& led_head_mm,
                                            double led_radius_mm, const CorneaSphere& cornea) {
  if (!(led_radius_mm > 0) || !(cornea.radius_mm > 0)) return std::nullopt;
  const double d = (led_head_mm - cornea.center_head_mm).norm() - cornea.radius_mm;
  const double z = (T_cam_from_head * cornea.center_head_mm).z();
  if (!(d > 0) || !(z > 0)) return std::nullopt;
  const double f = 0.5 * cornea.radius_mm;  // convex mirror focal length
  const double image_radius_mm = led_radius_mm * f / (d + f);
  return 0.5 * (camera.fx_px + camera.fy_px) * image_radius_mm / z;
}

}  // namespace purkinje
