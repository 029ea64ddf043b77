// The eye scene of one frame, prepared for ray tracing (everything in the camera frame, mm),
// and the per-ray tracer shared by the renderer (radiance) and the ground truth (visibility).
//
// Surfaces, front to back: optional spectacle lens (two refracting spherical/flat surfaces in
// a dark frame), eyelashes (thin curves on a shell just in front of the lids), skin: the face
// (a paraboloid bowl face_depth_mm in front of the rotation centre, rising towards the camera
// with face_curvature_per_mm) united with the lid surface (a sphere
// about the rotation centre, lid_clearance_mm beyond the corneal apex) that has the palpebral
// fissure cut out; behind the fissure the globe: sclera sphere united with the corneal cap
// (sphere or conicoid up to the limbus, cornea_surface.h),
// refraction at the cornea into index n, then the iris plane with the pupil aperture.
// Shading: Lambertian near-IR from each LED (inverse square, cos^m emission cone) + ambient.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/eye/eye_geometry.h"
#include "sim/eye/eye_types.h"
#include "sim/eye/procedural_texture.h"

namespace purkinje::sim {

enum class Material : uint8_t {
  kFace = 0,
  kLid,
  kSclera,
  kIris,
  kPupil,
  kLimbus,   // seen through the cornea beyond the iris root
  kCanthus,  // inside the fissure but off the globe (caruncle, deep canthus)
  kFrame,    // spectacle frame
};

struct SceneLight {
  std::string id;
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();  // camera frame
  Eigen::Vector3d direction = Eigen::Vector3d(0, 0, 1);   // emission axis, camera frame
  double intensity = 1;
  double radius_mm = 1.5;
  double cone_exponent = 1;           // cos^m, m from the half-intensity angle
  std::array<float, 257> cone_lut{};  // cos^m sampled on cos in [0, 1]
  double Cone(double cos_e) const {
    if (cos_e <= 0) return 0;
    const double x = cos_e * 256;
    const int i = static_cast<int>(x);
    if (i >= 256) return cone_lut[256];
    const double t = x - i;
    return (1 - t) * cone_lut[i] + t * cone_lut[i + 1];
  }
};

/// A spherical (or flat, radius 0) refracting/reflecting surface of a spectacle lens.
struct LensSurface {
  Eigen::Vector3d vertex_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // head +z in the camera frame
  double radius_mm = 0;                             // signed, see SpectacleLens
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
  /// Hit of the ray o + t d with the surface cap around the vertex; nullopt on a miss.
  std::optional<double> Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const;
  Eigen::Vector3d Normal(const Eigen::Vector3d& p) const;  // unit, towards +axis
};

struct PreparedLens {
  LensSurface front, back;  // front faces the camera
  double n = 1.5;
  double reflectance = 0.04;
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();  // back vertex (the tilt pivot)
  // Lens axes in the camera frame: aperture x / y and the surface axis z (head axes rotated by
  // the face-form and pantoscopic angles; exactly hx, hy, hz when both are 0).
  Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX(), y_axis = Eigen::Vector3d::UnitY();
  Eigen::Vector3d z_axis = Eigen::Vector3d::UnitZ();
  double half_width_mm = 25, half_height_mm = 17;
  double frame_width_mm = 2.5;  // rim band width
  double rim_depth_mm = 0;      // rim depth behind the front vertex plane (0: flat band)
  /// True when p (camera frame, mm) lies inside the aperture in the lens plane's coordinates.
  bool InAperture(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d local = p - center_mm;
    return std::abs(local.dot(x_axis)) <= half_width_mm &&
           std::abs(local.dot(y_axis)) <= half_height_mm;
  }
};

struct Lash {
  // Polyline root -> mid -> tip in lid coordinates (X, Y) (see EyeScene), width at the root
  // (same units), and bounding box.
  double x0, y0, x1, y1, x2, y2, width;
  double min_x, max_x, min_y, max_y;
};

struct EyeScene {
  EyePose pose;
  std::vector<SceneLight> leds;
  double light_scale = 1;  // normalisation: white Lambertian at focus distance -> 0.5
  double ambient = 0.02;
  double focal_px = 433;

  // Head axes in the camera frame (with head slip) and lid coordinates: a point p maps to
  // X = (p - c).hx / |p - c|, Y = -(p - c).hy / |p - c| (sines of the direction from the
  // rotation centre c; Y up).
  Eigen::Vector3d hx, hy, hz;
  double lid_radius_mm = 13.8;
  double canthus_x = 0.9;    // |X| of the canthi
  double temporal_sign = 1;  // +1 if temporal is +X
  double canthal_tilt = 0;   // Y rise of the temporal canthus
  double lid_skew = 1;       // scales the nasal/temporal asymmetry of the margins
  double skin_contrast = 1;
  double lid_top = 0.3, lid_bottom = -0.4;  // signed Y of the margins at X = 0 above the line
  double face_depth_mm = 5;
  double face_curvature = 0.012;  // per mm
  // The camera centre in head axes about the rotation centre ((0 - c).h{x,y,z}, mm) and the
  // constant term of the face-bowl quadratic for rays from it: precomputed per frame.
  double face_cam_x = 0, face_cam_y = 0, face_cam_z = 0, face_cam_c = 0;

  // Lashes on the shell of radius lash_radius_mm.
  double lash_radius_mm = 15.3;
  std::vector<Lash> lashes;
  // Lashes by cell of a grid over lid coordinates (X, Y) in [kLashGridMin, kLashGridMax]^2
  // (points beyond it in Y fall in the edge cells): cell (cx, cy) = cy * kLashCellsX + cx lists
  // lash_cell_items[lash_cell_start[c] .. lash_cell_start[c + 1]), the lashes whose bounding
  // box overlaps it, in lash order. Most cells are empty, so most rays skip the lashes at once.
  static constexpr int kLashCellsX = 256, kLashCellsY = 192;
  static constexpr double kLashGridMin = -1.2, kLashGridMax = 1.2;
  static int LashCellX(double X) {
    const int b =
        static_cast<int>((X - kLashGridMin) / (kLashGridMax - kLashGridMin) * kLashCellsX);
    return b < 0 ? 0 : (b >= kLashCellsX ? kLashCellsX - 1 : b);
  }
  static int LashCellY(double Y) {
    const int b =
        static_cast<int>((Y - kLashGridMin) / (kLashGridMax - kLashGridMin) * kLashCellsY);
    return b < 0 ? 0 : (b >= kLashCellsY ? kLashCellsY - 1 : b);
  }
  std::vector<int> lash_cell_start, lash_cell_items;
  double shell_cos2 = -1;  // cos^2 of the lash shell's angular radius seen from the camera
  double lash_albedo = 0.08;
  double lash_footprint = 0.002;  // lid-coordinate units per pixel at the lashes

  // Anatomy.
  double n_cornea = 1.3375;
  double iris_radius_mm = 5.9;
  double iris_albedo = 0.45, sclera_albedo = 0.75, skin_albedo = 0.6, pupil_albedo = 0.02;
  double iris_contrast = 1;
  bool mascara = false;
  double posterior_lens_depth_mm = 7.2, posterior_lens_radius_mm = 6.0;
  double posterior_lens_reflectance = 0.001;
  std::optional<PreparedLens> lens;
  std::shared_ptr<const EyeTextures> tex;

  double UpperLidY(double X) const;
  double LowerLidY(double X) const;
};

/// Builds the scene. Throws std::invalid_argument on unusable rig/anatomy/state.
EyeScene PrepareEyeScene(const EyeRig& rig, const EyeAnatomy& anatomy, EyeSide side,
                         const EyeState& state, const RenderOptions& options);

/// Result of tracing one camera ray.
struct RayHit {
  double radiance = 0;
  Material material = Material::kFace;
  double lash_coverage = 0;   // 0..1, eyelash opacity in front of the surface
  bool through_lens = false;  // passed through the spectacle lens
  bool on_cornea = false;     // entered the globe through the cornea
};

/// Traces the camera ray with direction `d` (camera frame, need not be unit) from the camera
/// centre. When `shade` is false only the geometry (material, coverage) is computed.
RayHit TraceRay(const EyeScene& scene, const Eigen::Vector3d& d, const RenderOptions& options,
                bool shade = true);

/// Cheap skin shading: true when the camera ray `d` (no spectacles) cannot reach the lash
/// shell, which contains lids, lashes and globe, so it can only see the face skin.
/// (Inline: the renderer calls it for every pixel.)
inline bool RayMissesEyeRegion(const EyeScene& scene, const Eigen::Vector3d& d) {
  if (scene.lens || scene.shell_cos2 < 0) return false;
  const Eigen::Vector3d& c = scene.pose.rotation_center_mm;
  const double dc = d.dot(c);
  return !(dc > 0 && dc * dc > scene.shell_cos2 * d.squaredNorm() * c.squaredNorm());
}
/// Face skin seen along camera ray `d`: lighting (diffuse + ambient) and texture coordinates
/// (head-frame x, y in mm). Both vary slowly, so the renderer may interpolate them between
/// sparse samples and evaluate only the texture per pixel (FaceRadiance).
struct FaceSample {
  bool hit = false;
  double light = 0, x_mm = 0, y_mm = 0;
};
FaceSample FaceShading(const EyeScene& scene, const Eigen::Vector3d& d);
/// (Inline: the renderer calls it for most pixels.)
inline double FaceRadiance(const EyeScene& scene, const FaceSample& f) {
  if (!f.hit) return 0;
  const float tx = scene.tex->skin.Sample(f.x_mm * kSkinTexelsPerMm, f.y_mm * kSkinTexelsPerMm);
  const float fine =
      scene.tex->detail.Sample(f.x_mm * kDetailTexelsPerMm, f.y_mm * kDetailTexelsPerMm);
  return scene.skin_albedo *
         (1 + scene.skin_contrast * (kFaceSkinWeight * tx + kSkinDetailWeight * fine)) * f.light;
}

/// Eyelash opacity (0..1) at lid coordinates (X, Y) on the lash shell (see EyeScene): the
/// box-filtered coverage of the lashes by a pixel footprint, 0 off the lashes.
double LashCoverage(const EyeScene& scene, double X, double Y);

/// Diffuse irradiance term (normalised) at p with unit normal n, without ambient.
double DiffuseLight(const EyeScene& scene, const Eigen::Vector3d& p, const Eigen::Vector3d& n);

/// Ray after the spectacle lens (refracted through both surfaces), or the input ray when the
/// scene has no lens or the ray misses it. `material_frame` is set when it hits the frame.
struct LensPassage {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::UnitZ();
  bool through_lens = false;
  bool frame = false;
  bool valid = true;  // false on total internal reflection
};
LensPassage PassLens(const EyeScene& scene, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& direction);
/// The same for a ray leaving the eye (back surface first), e.g. a reflected glint ray.
LensPassage PassLensOutward(const EyeScene& scene, const Eigen::Vector3d& origin,
                            const Eigen::Vector3d& direction);

}  // namespace purkinje::sim
