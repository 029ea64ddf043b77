#include "sim/scene/eye_rig_loader.h"

#include <fmt/format.h>

#include <cmath>

namespace purkinje::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Num(const ConfigNode& node, const std::string& key, double lo, double hi) {
  const ConfigNode child = node[key];
  return child.Checked(child.As<double>(), lo, hi);
}

int Int(const ConfigNode& node, const std::string& key, int lo, int hi) {
  const ConfigNode child = node[key];
  const int v = child.As<int>();
  child.Checked(v, lo, hi);
  return v;
}

Eigen::Vector3d Vec3(const ConfigNode& node, const std::string& key, double abs_max) {
  const ConfigNode child = node[key];
  const std::vector<double> v = child.AsNumbers(3);
  for (double x : v) child.Checked(x, -abs_max, abs_max);
  return {v[0], v[1], v[2]};
}

CameraIntrinsics ParseIntrinsics(const ConfigNode& cam, CameraHardware& hw, double& focal_mm,
                                 double& pitch_um) {
  hw.model = cam.Get<std::string>("model");
  hw.sensor = cam.Get<std::string>("sensor");
  hw.format = cam.Get<std::string>("format");
  CameraIntrinsics k;
  k.width_px = Int(cam, "width_px", 16, 8192);
  k.height_px = Int(cam, "height_px", 16, 8192);
  hw.native_width_px = Int(cam, "native_width_px", 16, 20000);
  hw.native_height_px = Int(cam, "native_height_px", 16, 20000);
  hw.native_pixel_pitch_um = Num(cam, "native_pixel_pitch_um", 0.5, 20.0);
  hw.output_scale = Num(cam, "output_scale", 1.0, 16.0);
  // The output window (output size x scale native pixels) must fit on the native array.
  constexpr double kSlack = 1.0;  // rounding of the scale, native px
  if (k.width_px * hw.output_scale > hw.native_width_px + kSlack ||
      k.height_px * hw.output_scale > hw.native_height_px + kSlack)
    cam["output_scale"].Fail(fmt::format(
        "{}x{} output pixels at scale {} need {:.0f}x{:.0f} native pixels, the sensor has {}x{}",
        k.width_px, k.height_px, hw.output_scale, k.width_px * hw.output_scale,
        k.height_px * hw.output_scale, hw.native_width_px, hw.native_height_px));
  pitch_um = hw.native_pixel_pitch_um * hw.output_scale;
  focal_mm = Num(cam, "focal_length_mm", 0.3, 50.0);
  k.fx_px = k.fy_px = focal_mm / (pitch_um * 1e-3);  // square effective pixels
  const ConfigNode pp = cam["principal_point_px"];
  const std::vector<double> c = pp.AsNumbers(2);
  pp.Checked(c[0], -0.5, k.width_px - 0.5);
  pp.Checked(c[1], -0.5, k.height_px - 0.5);
  k.cx_px = c[0];
  k.cy_px = c[1];
  const ConfigNode d = cam["distortion"];
  k.dist.k1 = Num(d, "k1", -1.0, 1.0);
  k.dist.k2 = Num(d, "k2", -1.0, 1.0);
  k.dist.p1 = Num(d, "p1", -0.1, 0.1);
  k.dist.p2 = Num(d, "p2", -0.1, 0.1);
  k.dist.k3 = Num(d, "k3", -1.0, 1.0);
  return k;
}

IrLed ParseLed(const ConfigNode& n) {
  IrLed led;
  led.id = n.Get<std::string>("id");
  if (led.id.empty()) n["id"].Fail("LED id must not be empty");
  led.position_head_mm = Vec3(n, "position_mm", 500.0);
  const Eigen::Vector3d aim = Vec3(n, "aim_at_mm", 500.0);
  const Eigen::Vector3d dir = aim - led.position_head_mm;
  if (dir.norm() < 1e-6) n["aim_at_mm"].Fail("aim point equals the LED position");
  led.direction_head = dir.normalized();
  led.radius_mm = Num(n, "radius_mm", 0.05, 10.0);
  led.radiant_intensity = Num(n, "radiant_intensity", 0.0, 100.0);
  led.half_angle_deg = Num(n, "half_angle_deg", 1.0, 90.0);
  return led;
}

}  // namespace

std::optional<Eigen::Isometry3d> LookAtCameraPose(const Eigen::Vector3d& position,
                                                  const Eigen::Vector3d& target, double roll_deg) {
  const Eigen::Vector3d forward = target - position;
  if (forward.norm() < 1e-9) return std::nullopt;
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d down(0, 1, 0);          // head +y
  const Eigen::Vector3d x_raw = down.cross(z);  // OpenCV: x = y cross z
  if (x_raw.norm() < 1e-9) return std::nullopt;
  Eigen::Vector3d x = x_raw.normalized();
  Eigen::Vector3d y = z.cross(x);
  // Roll: rotate the image axes about +z; positive turns the image content clockwise on screen.
  const double r = roll_deg * kPi / 180.0;
  const Eigen::Vector3d xr = std::cos(r) * x + std::sin(r) * y;
  const Eigen::Vector3d yr = -std::sin(r) * x + std::cos(r) * y;
  Eigen::Matrix3d R_head_from_cam;
  R_head_from_cam.col(0) = xr;
  R_head_from_cam.col(1) = yr;
  R_head_from_cam.col(2) = z;
  Eigen::Isometry3d T_head_from_cam = Eigen::Isometry3d::Identity();
  T_head_from_cam.linear() = R_head_from_cam;
  T_head_from_cam.translation() = position;
  return T_head_from_cam.inverse();
}

EyeRig MirrorRig(const EyeRig& rig) {
  EyeRig out = rig;
  // Mirror S = diag(-1, 1, 1) of the head frame. A mirrored camera keeps a right-handed frame
  // by also mirroring its image x axis: R' = S R S (maps mirrored head points to a camera
  // frame whose x is mirrored), which is again a rotation.
  const Eigen::Matrix3d S = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const Eigen::Isometry3d T_head_from_cam = rig.T_cam_from_head.inverse();
  Eigen::Isometry3d mirrored = Eigen::Isometry3d::Identity();
  mirrored.linear() = S * T_head_from_cam.linear() * S;
  mirrored.translation() = S * T_head_from_cam.translation();
  out.T_cam_from_head = mirrored.inverse();
  for (IrLed& led : out.leds) {
    led.position_head_mm = S * led.position_head_mm;
    led.direction_head = S * led.direction_head;
  }
  out.name = rig.name;
  return out;
}

StereoScene ParseStereoScene(const ConfigNode& root) {
  StereoScene scene;
  scene.source_file = root.file();
  scene.name = root.Get<std::string>("name");
  scene.description = root.GetOr<std::string>("description", "");
  EyeRig rig;
  rig.name = scene.name;
  rig.frame_rate_hz = Num(root, "frame_rate_hz", 1.0, 2000.0);

  double focal_mm = 0, pitch_um = 0;
  rig.camera = ParseIntrinsics(root["camera"], scene.hardware, focal_mm, pitch_um);
  rig.focal_length_mm = focal_mm;

  const ConfigNode cam = root["camera"];
  const ConfigNode s = root["sensor"];
  SensorModel& sm = rig.sensor;
  sm.pixel_pitch_um = pitch_um;
  sm.f_number = Num(cam, "f_number", 0.7, 32.0);
  sm.exposure_ms = Num(s, "exposure_ms", 0.001, 1000.0);
  if (sm.exposure_ms > 1000.0 / rig.frame_rate_hz)
    s["exposure_ms"].Fail(fmt::format("exposure {} ms is longer than the frame period {:.3f} ms",
                                      sm.exposure_ms, 1000.0 / rig.frame_rate_hz));
  sm.full_well_electrons = Num(s, "full_well_electrons", 100.0, 1e7);
  sm.read_noise_electrons = Num(s, "read_noise_electrons", 0.0, 1000.0);
  sm.gain = Num(s, "gain", 0.01, 1000.0);
  sm.raw_bits = Int(s, "raw_bits", 8, 16);
  if (sm.raw_bits != 12 && sm.raw_bits != 16) s["raw_bits"].Fail("raw_bits must be 12 or 16");
  sm.focus_distance_mm = Num(s, "focus_distance_mm", 2.0 * focal_mm, 1e6);
  sm.noise = s.Get<bool>("noise");
  scene.hardware.sensitivity_e_per_um2_ms = Num(s, "sensitivity_e_per_um2_ms", 1e-3, 1e7);

  scene.interpupillary_distance_mm = Num(root["stereo"], "interpupillary_distance_mm", 40.0, 85.0);

  const ConfigNode pose = root["camera_pose"];
  const auto T = LookAtCameraPose(Vec3(pose, "position_mm", 500.0), Vec3(pose, "look_at_mm", 500.0),
                                  Num(pose, "roll_deg", -180, 180));
  if (!T) pose["look_at_mm"].Fail("look-at target equals the position or looks along head +y");
  rig.T_cam_from_head = *T;
  rig.ambient = Num(root, "ambient", 0.0, 1.0);

  const ConfigNode leds = root["leds"];
  if (!leds.IsSequence() || leds.Size() == 0) leds.Fail("expected a non-empty list of LEDs");
  for (size_t i = 0; i < leds.Size(); ++i) {
    IrLed led = ParseLed(leds.At(i));
    for (const IrLed& other : rig.leds)
      if (other.id == led.id) leds.At(i)["id"].Fail(fmt::format("duplicate LED id '{}'", led.id));
    rig.leds.push_back(std::move(led));
  }
  scene.right = rig;
  scene.left = MirrorRig(rig);
  return scene;
}

StereoScene LoadStereoScene(const std::string& path) {
  return ParseStereoScene(ConfigNode::LoadFile(path));
}

}  // namespace purkinje::sim
