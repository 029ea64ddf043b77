// An endoscope scene file (scenes/endoscope/*.yaml): the stereo endoscope, the light at its tip,
// render settings and the objects with their poses. See scenes/endoscope/default.yaml.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/config/yaml_config.h"
#include "sim/endoscope/stereo_endoscope.h"

namespace purkinje::sim {

/// Phong lighting from one point light at the endoscope tip (the endoscope's light guide).
struct EndoscopeLight {
  Eigen::Vector3d position_endoscope_mm = Eigen::Vector3d(2.5, 0, 0);  // endoscope frame
  double ambient = 0.12;                // ambient light, multiplies each material's Ka
  double intensity = 1.0;               // diffuse+specular gain at reference_distance_mm
  double reference_distance_mm = 75.0;  // irradiance falls off as (reference / distance)^2
};

struct EndoscopeRenderSettings {
  int supersample = 3;  // samples per pixel per axis (odd: the centre sample is the pixel centre)
  // Each render pixel is the mean of jitter x jitter point samples (one pass each), i.e. the
  // undistorted render is area-sampled before it is resampled through the distortion; without
  // it, edges are quantised to the render grid and corner positions are biased.
  int jitter = 1;
  double near_mm = 1.0;
  double far_mm = 2000.0;
  Eigen::Vector3d background_rgb = Eigen::Vector3d(0.05, 0.03, 0.03);  // linear RGB, [0, 1]
};

struct SceneObjectSpec {
  std::string name;
  std::string mesh_path;  // OBJ (or any assimp format); landmarks from <stem>_landmarks.yaml
  Eigen::Isometry3d T_world_from_object = Eigen::Isometry3d::Identity();
  bool visible = true;
};

struct EndoscopeScene {
  StereoEndoscope endoscope;
  EndoscopeLight light;
  EndoscopeRenderSettings render;
  std::vector<SceneObjectSpec> objects;

  /// Loads a scene file. Mesh paths are resolved against `assets_dir`, itself relative to the
  /// scene file's folder. Object poses are `pose: {frame: world|endoscope, rotvec_deg,
  /// translation_mm}` (frame endoscope means the pose is T_endoscope_from_object). Throws
  /// ConfigError naming file, line and field.
  static EndoscopeScene LoadFile(const std::string& path);
  static EndoscopeScene FromConfig(const ConfigNode& root, const std::string& base_dir);
};

}  // namespace purkinje::sim
