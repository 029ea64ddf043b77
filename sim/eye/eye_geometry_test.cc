#include "sim/eye/eye_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/eye/eye_test_fixtures.h"

namespace purkinje::sim {
namespace {

TEST(EyeGeometry, ListingRotationHasAxisInListingPlaneAndHitsTarget) {
  EyeAnatomy a;
  for (EyeSide side : {EyeSide::kLeft, EyeSide::kRight}) {
    const Eigen::Vector3d v = VisualAxisEye(a, side);
    for (double yaw : {-25.0, 0.0, 12.0, 30.0})
      for (double pitch : {-20.0, 0.0, 15.0}) {
        const Eigen::Vector3d g = GazeDirectionHead(yaw, pitch);
        const Eigen::Matrix3d R = ListingRotation(v, g);
        EXPECT_LT((R * v - g).norm(), 1e-12);
        const Eigen::AngleAxisd aa(R);
        if (aa.angle() > 1e-9) {
          EXPECT_NEAR(aa.axis().z(), 0, 1e-9);  // Listing's plane
        }
        EXPECT_NEAR(R.determinant(), 1, 1e-12);
      }
  }
}

TEST(EyeGeometry, KappaIsNasalAndUpAndMirrorsPerEye) {
  EyeAnatomy a;
  a.kappa_horizontal_deg = 5;
  a.kappa_vertical_deg = 1.5;
  const Eigen::Vector3d r = VisualAxisEye(a, EyeSide::kRight), l = VisualAxisEye(a, EyeSide::kLeft);
  EXPECT_LT(r.x(), 0);  // right eye: nose is head -x
  EXPECT_GT(l.x(), 0);
  EXPECT_LT(r.y(), 0);  // up is -y
  EXPECT_NEAR(r.x(), -l.x(), 1e-15);
  EXPECT_NEAR(std::acos(r.z() / std::hypot(r.x(), r.z())) * 180 / M_PI, 5, 1e-9);
  EXPECT_NEAR(std::asin(-r.y()) * 180 / M_PI, 1.5, 1e-9);
}

TEST(EyeGeometry, PoseDistancesFollowTheModel) {
  EyeRig rig = testing::V3Rig();
  EyeAnatomy a = testing::TypicalAnatomy();
  EyeState st;
  st.gaze_yaw_deg = 10;
  st.gaze_pitch_deg = -5;
  st.pupil_diameter_mm = 5;
  const EyePose p = ComputeEyePose(rig, a, EyeSide::kRight, st);
  EXPECT_NEAR((p.cornea_center_mm - p.rotation_center_mm).norm(), a.cornea_center_to_rotation_mm,
              1e-12);
  EXPECT_NEAR((p.iris_center_mm - p.cornea_center_mm).norm(), a.pupil_center_to_cornea_center_mm,
              1e-12);
  EXPECT_NEAR((p.iris_center_mm - p.cornea_center_mm).normalized().dot(p.optical_axis), 1, 1e-12);
  // Pupil shift lies in the iris plane, nasal, sized with the diameter.
  const Eigen::Vector3d shift = p.pupil_center_mm - p.iris_center_mm;
  EXPECT_NEAR(shift.dot(p.optical_axis), 0, 1e-12);
  EXPECT_NEAR(shift.norm(), a.pupil_shift_mm_per_mm * 5, 1e-12);
  // Visual axis in the head frame is the gaze direction.
  const Eigen::Vector3d vis_head = rig.T_cam_from_head.linear().transpose() * p.visual_axis;
  EXPECT_LT((vis_head - GazeDirectionHead(10, -5)).norm(), 1e-12);
  // Limbus circle lies on both spheres.
  const Eigen::Vector3d limbus_axis_pt = p.rotation_center_mm + p.limbus_axial_mm * p.optical_axis;
  EXPECT_NEAR(std::hypot(p.limbus_axial_mm, p.limbus_radius_mm), a.eyeball_radius_mm, 1e-12);
  EXPECT_NEAR(std::hypot((limbus_axis_pt - p.cornea_center_mm).norm(), p.limbus_radius_mm),
              a.cornea_radius_mm, 1e-12);
  // Head slip moves everything with it.
  st.head_offset_mm = {1, -2, 0.5};
  const EyePose q = ComputeEyePose(rig, a, EyeSide::kRight, st);
  EXPECT_LT((q.rotation_center_mm - p.rotation_center_mm -
             rig.T_cam_from_head.linear() * st.head_offset_mm)
                .norm(),
            1e-12);
}

TEST(EyeGeometry, ConicCorneaLimbusLiesOnTheConicoidAndTheSclera) {
  const EyeRig rig = testing::V3Rig();
  EyeState st;
  st.gaze_yaw_deg = -8;
  st.gaze_pitch_deg = 6;
  for (double q : {-0.7, -0.26, 0.2}) {
    EyeAnatomy a = testing::TypicalAnatomy();
    a.cornea_asphericity_q = q;
    const EyePose p = ComputeEyePose(rig, a, EyeSide::kLeft, st);
    const CorneaSurface& c = p.cornea;
    EXPECT_DOUBLE_EQ(c.q(), q);
    EXPECT_LT((c.center_mm() - p.cornea_center_mm).norm(), 1e-12);
    EXPECT_LT((c.apex_mm() - (p.cornea_center_mm + a.cornea_radius_mm * p.optical_axis)).norm(),
              1e-12);
    // A point of the limbus circle: on the sclera sphere and on the conicoid, at the cap's edge.
    const Eigen::Vector3d limbus = p.rotation_center_mm + p.limbus_axial_mm * p.optical_axis +
                                   p.limbus_radius_mm * c.basis_x();
    EXPECT_NEAR((limbus - p.rotation_center_mm).norm(), a.eyeball_radius_mm, 1e-9) << q;
    EXPECT_NEAR(c.Implicit(limbus), 0, 1e-9) << q;
    EXPECT_NEAR(c.Depth(limbus), c.limbus_depth_mm(), 1e-9) << q;
  }
  // Prolate (Q < 0) corneas are flatter towards the periphery: the limbus lies further out.
  EyeAnatomy sphere = testing::TypicalAnatomy(), prolate = sphere;
  prolate.cornea_asphericity_q = -0.26;
  EXPECT_GT(ComputeEyePose(rig, prolate, EyeSide::kLeft, st).limbus_radius_mm,
            ComputeEyePose(rig, sphere, EyeSide::kLeft, st).limbus_radius_mm);
  // A conicoid flaring so much that it never enters the sclera is refused.
  prolate.cornea_asphericity_q = -1.5;
  EXPECT_THROW(ComputeEyePose(rig, prolate, EyeSide::kLeft, st), std::invalid_argument);
}

TEST(EyeGeometry, RejectsBadAnatomy) {
  EyeRig rig = testing::V3Rig();
  EyeAnatomy a;
  a.cornea_radius_mm = 4;  // does not protrude
  EXPECT_THROW(ComputeEyePose(rig, a, EyeSide::kLeft, EyeState{}), std::invalid_argument);
  EyeState st;
  st.pupil_diameter_mm = 13;
  EXPECT_THROW(ComputeEyePose(rig, EyeAnatomy{}, EyeSide::kLeft, st), std::invalid_argument);
}

}  // namespace
}  // namespace purkinje::sim
