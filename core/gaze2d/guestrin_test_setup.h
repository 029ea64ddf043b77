// A console-like geometry for tests of the Guestrin model (used by *_test.cc only): one eye
// 457.2 mm in front of the centre of its 640x480 screen, an eye camera 56 mm from the eye,
// below and in front of it, looking back up at the eye, and two LEDs beside the camera.
#pragma once

#include "core/gaze2d/guestrin_eye_model.h"

namespace purkinje::testing {

inline GuestrinSetup ConsoleLikeSetup() {
  GuestrinSetup s;
  s.camera.fx_px = s.camera.fy_px = 700;
  s.camera.cx_px = 319.5;
  s.camera.cy_px = 239.5;
  s.camera.width_px = 640;
  s.camera.height_px = 480;
  s.screen = ScreenGeometry{};
  // Screen frame: x right, y down, z into the screen. The eye (cornea centre) sits on the
  // screen's central normal at 457.2 mm.
  const Eigen::Vector3d eye_s(319.5 * s.screen.PitchXMm(), 239.5 * s.screen.PitchYMm(),
                              -s.screen.viewing_distance_mm);
  const Eigen::Vector3d cam_s = eye_s + Eigen::Vector3d(0, 26, 50);  // below and in front
  const Eigen::Vector3d z = (eye_s - cam_s).normalized();
  const Eigen::Vector3d x(-1, 0, 0);
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R_screen_from_cam;
  R_screen_from_cam << x, y, z;
  Eigen::Isometry3d T_screen_from_cam = Eigen::Isometry3d::Identity();
  T_screen_from_cam.linear() = R_screen_from_cam;
  T_screen_from_cam.translation() = cam_s;
  s.T_cam_from_screen = T_screen_from_cam.inverse();
  s.leds_cam_mm = {Eigen::Vector3d(-14, -6, 0), Eigen::Vector3d(14, -6, 0)};
  s.nominal_eye_distance_mm = 57;
  return s;
}

/// Cornea centre in the camera frame for the nominal head position, shifted by delta
/// (screen-frame mm: +z towards the screen, i.e. towards the camera).
inline Eigen::Vector3d CorneaCenterCam(
    const GuestrinSetup& s, const Eigen::Vector3d& delta_screen_mm = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d eye_s(319.5 * s.screen.PitchXMm(), 239.5 * s.screen.PitchYMm(),
                              -s.screen.viewing_distance_mm);
  return s.T_cam_from_screen * (eye_s + delta_screen_mm);
}

}  // namespace purkinje::testing
