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
