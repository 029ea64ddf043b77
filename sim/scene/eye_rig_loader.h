// Hardware scene files (scenes/hardware/*.yaml): one stereo eye-tracker version of thesis
// Table 3.1 / section 3.2, turned into one EyeRig per eye.
//
// A file describes the RIGHT eye's camera and LEDs in the right eye's head frame (mm,
// sim/eye/eye_types.h); the left eye's rig is its mirror image about the subject's midline
// (x -> -x in each eye's own head frame). The camera pose is a position plus a look-at point
// and a roll, converted to T_cam_from_head. Intrinsics are derived from the sensor: effective
// pixel pitch = native pitch x output scale, f_px = focal_length_mm / pitch.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/config/yaml_config.h"
#include "sim/eye/eye_types.h"

namespace purkinje::sim {

/// Camera facts from the file that the renderer does not need but reports and the sensor
/// model do.
struct CameraHardware {
  std::string model;   // e.g. "Leopard Imaging LI-OV580-OV7251ST ..."
  std::string sensor;  // e.g. "OV7251"
  std::string format;  // MJPEG / YUV / RAW (Table 3.1)
  int native_width_px = 0, native_height_px = 0;
  double native_pixel_pitch_um = 0;
  double output_scale = 1;  // native pixels per output pixel
  /// Electrons per um^2 of pixel per ms of exposure for relative irradiance 1 at F/1 (folds
  /// LED power and quantum efficiency at the LED wavelength). See sim/camera/sensor_model.h.
  double sensitivity_e_per_um2_ms = 0;
};

/// A stereo hardware version: both eyes' rigs (each in its own eye's head frame).
struct StereoScene {
  std::string name;
  std::string description;
  std::string source_file;
  double interpupillary_distance_mm = 63;
  CameraHardware hardware;
  EyeRig left;
  EyeRig right;
  const EyeRig& Rig(EyeSide side) const { return side == EyeSide::kLeft ? left : right; }
};

/// Camera pose from a position, a look-at target (both head frame, mm) and a roll about the
/// optical axis (deg, clockwise in the image). Before roll the image +y axis is the head's +y
/// (down) projected perpendicular to the optical axis. Returns nullopt if the target equals
/// the position or the view is parallel to head +y (no defined image orientation).
std::optional<Eigen::Isometry3d> LookAtCameraPose(const Eigen::Vector3d& position_head_mm,
                                                  const Eigen::Vector3d& look_at_head_mm,
                                                  double roll_deg);

/// Mirror image of a right-eye rig for the left eye (x -> -x for camera pose and LEDs). The
/// intrinsics, sensor and LED ids are kept.
EyeRig MirrorRig(const EyeRig& rig);

/// Parses a hardware scene. Throws purkinje::ConfigError naming file:line and the field for
/// any missing, mistyped or out-of-range value.
StereoScene ParseStereoScene(const ConfigNode& root);
/// Loads and parses `path` (see ParseStereoScene).
StereoScene LoadStereoScene(const std::string& path);

}  // namespace purkinje::sim
