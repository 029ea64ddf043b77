// Off-screen renderer of the stereo endoscope view: lit meshes (loaded with assimp) seen through
// both cameras of a StereoEndoscope, with exact Brown-Conrady distortion, plus depth maps and the
// ground-truth projection of any point.
//
// How distortion is applied exactly: each camera renders an undistorted pinhole image with the
// same focal length, a larger field of view (covering every undistorted ray of the output image)
// and `supersample`x the resolution. For every sub-pixel sample of the output image the inverse
// mapping (pixel -> distorted normalised coords -> CameraIntrinsics::Undistort -> render pixel)
// is precomputed once and applied with cv::remap; the samples of each output pixel are then
// box-averaged (cv::resize INTER_AREA), i.e. the pixel's area is integrated. With `jitter` > 1
// each render pixel is itself the mean of jitter^2 offset GL passes (area-sampled rather than
// point-sampled), which removes the render-grid quantisation of edges. Depth is sampled
// at the pixel centre with nearest-neighbour, so it is the exact z of the surface hit by the
// pixel-centre ray (up to the render grid spacing).
//
// Shading (fragment shader, per pixel): Phong with one point light at the endoscope tip,
//   c = Ka * ambient + intensity * (d_ref / d)^2 * (Kd max(n.l, 0) + Ks max(r.v, 0)^Ns) + Ke,
// two-sided (normals facing away are flipped), clamped to [0, 1], stored as 8-bit linear RGB.
//
// Determinism: single-threaded llvmpipe (see osmesa_context.h) and a fixed draw order (objects
// in insertion order) give the same bytes for the same inputs on the same machine.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/endoscope/endoscope_assets.h"
#include "sim/endoscope/endoscope_scene.h"
#include "sim/endoscope/osmesa_context.h"
#include "sim/endoscope/stereo_endoscope.h"

namespace purkinje::sim {

/// One stereo pair as the console's two screens show it.
struct StereoFrame {
  cv::Mat left_bgr, right_bgr;            // CV_8UC3, each camera's width_px x height_px
  cv::Mat left_depth_mm, right_depth_mm;  // CV_32FC1: camera-frame z of the surface seen at the
                                          // pixel centre, mm; 0 where no surface is hit
};

enum class EndoscopeCamera { kLeft, kRight };

class SceneRenderer {
 public:
  /// Creates the GL context and shaders for `endoscope` and adds the scene's objects. Returns an
  /// error message when OSMesa cannot create a context or a shader fails; throws
  /// std::runtime_error naming the file when a mesh cannot be loaded.
  static std::variant<std::unique_ptr<SceneRenderer>, std::string> Create(
      const EndoscopeScene& scene);
  ~SceneRenderer();

  /// Adds an object (meshes are loaded once per path). Throws std::runtime_error naming the
  /// file if assimp cannot read it or the name is taken. Landmarks come from
  /// `<mesh stem>_landmarks.yaml` beside the mesh when it exists.
  void AddObject(const SceneObjectSpec& spec);
  bool HasObject(const std::string& name) const { return index_.count(name) > 0; }
  /// Pose and visibility of an object; throw std::out_of_range for an unknown name.
  void SetPose(const std::string& name, const Eigen::Isometry3d& T_world_from_object);
  Eigen::Isometry3d Pose(const std::string& name) const;
  void SetVisible(const std::string& name, bool visible);
  /// Shows only the named objects (all others hidden); throws std::out_of_range on an unknown
  /// name.
  void ShowOnly(const std::vector<std::string>& names);
  std::vector<std::string> ObjectNames() const;

  /// A landmark of an object in the world frame; nullopt when the object or landmark is unknown.
  std::optional<Eigen::Vector3d> LandmarkWorld(const std::string& object,
                                               const std::string& landmark) const;
  const Landmarks& ObjectLandmarks(const std::string& name) const;

  void SetEndoscopePose(const Eigen::Isometry3d& T_endoscope_from_world);
  const StereoEndoscope& endoscope() const { return endoscope_; }
  /// Ground-truth projection of a world point into both images (same model as the render).
  StereoProjection ProjectWorld(const Eigen::Vector3d& p_world_mm) const {
    return endoscope_.ProjectWorld(p_world_mm);
  }

  /// Renders both cameras. Throws std::runtime_error if GL reports an error.
  StereoFrame Render();
  /// Renders one camera into `bgr` (CV_8UC3) and `depth_mm` (CV_32FC1).
  void RenderCamera(EndoscopeCamera camera, cv::Mat* bgr, cv::Mat* depth_mm);

  /// "llvmpipe (...)", GL version: for reports.
  std::string GlDescription() const;

 private:
  struct GpuMesh;
  struct CameraPipeline;
  struct Object {
    SceneObjectSpec spec;
    int mesh = -1;
    Landmarks landmarks;
  };
  SceneRenderer() = default;
  bool Init(const EndoscopeScene& scene, std::string* error);
  void BuildPipeline(const CameraIntrinsics& intrinsics, CameraPipeline* p) const;
  int LoadMesh(const std::string& path);
  // One point-sampled GL pass into the context's buffer, sampling render pixel (i, j) at
  // (i + dx, j + dy).
  void DrawPass(const CameraPipeline& p, const Eigen::Isometry3d& T_cam_from_world,
                const Eigen::Isometry3d& T_cam_from_endoscope, double dx_px, double dy_px);
  Object& Find(const std::string& name);
  const Object& Find(const std::string& name) const;

  std::unique_ptr<OsmesaContext> ctx_;
  StereoEndoscope endoscope_;
  EndoscopeLight light_;
  EndoscopeRenderSettings settings_;
  unsigned program_ = 0;
  std::vector<std::unique_ptr<GpuMesh>> meshes_;
  std::map<std::string, int> mesh_by_path_;
  std::vector<Object> objects_;
  std::map<std::string, size_t> index_;
  std::unique_ptr<CameraPipeline> pipelines_[2];
};

}  // namespace purkinje::sim
