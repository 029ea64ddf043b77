#include "sim/eye/eye_geometry.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace purkinje::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

Eigen::Matrix3d RotationFromVector(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

// Rotation vector (axis * angle) of the shortest rotation taking unit z to unit d: its axis
// z x d lies in the xy plane, so it is a Listing rotation.
Eigen::Vector3d ListingVectorFromZ(const Eigen::Vector3d& d) {
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(d);
  const double s = axis.norm();
  const double angle = std::atan2(s, d.z());
  if (s < 1e-15) return Eigen::Vector3d::Zero();
  return axis / s * angle;
}

}  // namespace

Eigen::Vector3d GazeDirectionHead(double yaw_deg, double pitch_deg) {
  const double yaw = yaw_deg * kDegToRad, pitch = pitch_deg * kDegToRad;
  // +x right, +y down, +z forward; pitch up is -y.
  return Eigen::Vector3d(std::sin(yaw) * std::cos(pitch), -std::sin(pitch),
                         std::cos(yaw) * std::cos(pitch));
}

Eigen::Vector3d VisualAxisEye(const EyeAnatomy& anatomy, EyeSide side) {
  // Nasal is head -x for the right eye and +x for the left eye (mirror per side).
  const double nasal_sign = side == EyeSide::kRight ? -1.0 : 1.0;
  const double kh = anatomy.kappa_horizontal_deg * kDegToRad;
  const double kv = anatomy.kappa_vertical_deg * kDegToRad;
  return Eigen::Vector3d(nasal_sign * std::sin(kh) * std::cos(kv), -std::sin(kv),
                         std::cos(kh) * std::cos(kv));
}

Eigen::Matrix3d ListingRotation(const Eigen::Vector3d& v_eye, const Eigen::Vector3d& target) {
  if (target.z() < std::cos(150.0 * kDegToRad))
    throw std::invalid_argument("ListingRotation: gaze direction points backwards");
  // Unknowns: the rotation vector w = (wx, wy, 0). Residual: R(w) v - t expressed in two
  // directions orthogonal to t. Newton with a central-difference Jacobian; the start
  // (rotation z->t composed with the inverse of z->v, to first order) is within a few
  // hundredths of a radian of the answer for kappa-sized offsets.
  const Eigen::Vector3d t = target.normalized();
  Eigen::Vector3d e1 = t.cross(Eigen::Vector3d::UnitX());
  if (e1.norm() < 0.1) e1 = t.cross(Eigen::Vector3d::UnitY());
  e1.normalize();
  const Eigen::Vector3d e2 = t.cross(e1).normalized();
  auto residual = [&](const Eigen::Vector2d& w) {
    const Eigen::Vector3d r = RotationFromVector({w.x(), w.y(), 0}) * v_eye - t;
    return Eigen::Vector2d(r.dot(e1), r.dot(e2));
  };
  const Eigen::Vector3d w0 = ListingVectorFromZ(t) - ListingVectorFromZ(v_eye.normalized());
  Eigen::Vector2d w(w0.x(), w0.y());
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d f = residual(w);
    if (f.norm() < 1e-14) break;
    constexpr double h = 1e-7;
    Eigen::Matrix2d J;
    J.col(0) =
        (residual(w + Eigen::Vector2d(h, 0)) - residual(w - Eigen::Vector2d(h, 0))) / (2 * h);
    J.col(1) =
        (residual(w + Eigen::Vector2d(0, h)) - residual(w - Eigen::Vector2d(0, h))) / (2 * h);
    w -= J.lu().solve(f);
  }
  return RotationFromVector({w.x(), w.y(), 0});
}

EyePose ComputeEyePose(const EyeRig& rig, const EyeAnatomy& a, EyeSide side,
                       const EyeState& state) {
  if (a.cornea_radius_mm <= 0 || a.eyeball_radius_mm <= 0 || a.iris_radius_mm <= 0)
    throw std::invalid_argument(
        "EyeAnatomy: cornea_radius_mm, eyeball_radius_mm and "
        "iris_radius_mm must be positive");
  if (a.cornea_center_to_rotation_mm + a.cornea_radius_mm <= a.eyeball_radius_mm)
    throw std::invalid_argument(
        "EyeAnatomy: cornea does not protrude from the eyeball (cornea_center_to_rotation_mm + "
        "cornea_radius_mm <= eyeball_radius_mm)");
  if (a.pupil_center_to_cornea_center_mm <= 0 ||
      a.pupil_center_to_cornea_center_mm >= a.cornea_radius_mm)
    throw std::invalid_argument(
        "EyeAnatomy: pupil_center_to_cornea_center_mm must lie in (0, cornea_radius_mm)");
  if (state.pupil_diameter_mm <= 0 || state.pupil_diameter_mm >= 2 * a.iris_radius_mm)
    throw std::invalid_argument("EyeState: pupil_diameter_mm must lie in (0, 2 iris_radius_mm)");

  EyePose p;
  // Head slip: the head (with the eye) moves by head_offset_mm in the nominal head frame.
  p.T_cam_from_head = rig.T_cam_from_head * Eigen::Translation3d(state.head_offset_mm);
  const Eigen::Vector3d v_eye = VisualAxisEye(a, side);
  p.R_head_from_eye =
      ListingRotation(v_eye, GazeDirectionHead(state.gaze_yaw_deg, state.gaze_pitch_deg));
  p.R_cam_from_eye = p.T_cam_from_head.linear() * p.R_head_from_eye;
  p.rotation_center_mm = p.T_cam_from_head.translation();
  p.optical_axis = p.R_cam_from_eye.col(2);
  p.visual_axis = p.R_cam_from_eye * v_eye;
  const double nasal_sign = side == EyeSide::kRight ? -1.0 : 1.0;
  p.nasal_cam = p.R_cam_from_eye.col(0) * nasal_sign;

  const double D = a.cornea_center_to_rotation_mm, K = a.pupil_center_to_cornea_center_mm;
  p.cornea_radius_mm = a.cornea_radius_mm;
  p.eyeball_radius_mm = a.eyeball_radius_mm;
  p.cornea_center_mm = p.rotation_center_mm + D * p.optical_axis;
  p.iris_center_mm = p.cornea_center_mm + K * p.optical_axis;
  p.pupil_radius_mm = 0.5 * state.pupil_diameter_mm;
  p.pupil_center_mm =
      p.iris_center_mm + a.pupil_shift_mm_per_mm * state.pupil_diameter_mm * p.nasal_cam;
  const double Re = a.eyeball_radius_mm, Rc = a.cornea_radius_mm, Q = a.cornea_asphericity_q;
  p.cornea_asphericity_q = Q;
  double limbus_depth_mm = 0;  // behind the apex, which is D + Rc from the rotation centre
  if (Q == 0) {
    // Limbus: |x| = Re and |x - D z| = Rc  =>  z = (Re^2 - Rc^2 + D^2) / (2 D).
    p.limbus_axial_mm = (Re * Re - Rc * Rc + D * D) / (2 * D);
    const double r2 = Re * Re - p.limbus_axial_mm * p.limbus_axial_mm;
    if (r2 <= 0) throw std::invalid_argument("EyeAnatomy: cornea and eyeball spheres do not meet");
    p.limbus_radius_mm = std::sqrt(r2);
    limbus_depth_mm = D + Rc - p.limbus_axial_mm;
  } else {
    if (!(Q > -5 && Q < 5))
      throw std::invalid_argument("EyeAnatomy: cornea_asphericity_q must lie in (-5, 5)");
    const auto z = ConicLimbusDepth(Rc, Q, D, Re);
    if (!z)
      throw std::invalid_argument(
          "EyeAnatomy: the conic cornea (cornea_asphericity_q) does not meet the eyeball sphere "
          "on its front half");
    limbus_depth_mm = *z;
    p.limbus_axial_mm = D + Rc - *z;
    p.limbus_radius_mm = std::sqrt(2 * Rc * *z - (1 + Q) * *z * *z);
  }
  p.cornea = CorneaSurface(p.cornea_center_mm, p.optical_axis, Rc, Q, limbus_depth_mm);
  if (D + K >= p.limbus_axial_mm + Rc)
    throw std::invalid_argument("EyeAnatomy: iris plane lies in front of the corneal apex");
  return p;
}

}  // namespace purkinje::sim
