// The glint templates `purkinje track` derives from the hardware scenes: every LED of every
// hardware version projects to a glint in the image, close together around the cornea.
#include <gtest/gtest.h>

#include "core/detect/glint_projection.h"
#include "sim/scene/eye_rig_loader.h"

namespace purkinje {
namespace {

std::optional<GlintTemplate> TemplateFor(const sim::EyeRig& rig) {
  std::vector<std::string> ids;
  std::vector<Eigen::Vector3d> pos;
  for (const auto& led : rig.leds) {
    ids.push_back(led.id);
    pos.push_back(led.position_head_mm);
  }
  return ProjectGlintTemplate(
      rig.camera, rig.T_cam_from_head, ids, pos,
      LoadCorneaSphere(ConfigNode::LoadFile("scenes/tracker/default.yaml")));
}

TEST(SceneGlintTemplate, AllHardwareVersionsProjectEveryLed) {
  for (const char* hw : {"v1", "v2", "v3"}) {
    const sim::StereoScene scene =
        sim::LoadStereoScene(std::string("scenes/hardware/") + hw + ".yaml");
    for (const sim::EyeSide side : {sim::EyeSide::kLeft, sim::EyeSide::kRight}) {
      const sim::EyeRig& rig = scene.Rig(side);
      const auto t = TemplateFor(rig);
      ASSERT_TRUE(t) << hw << " " << sim::ToString(side);
      EXPECT_EQ(t->size(), rig.leds.size()) << hw;
      // The cornea centre's image: the glints lie within the 100x80 glint ROI around it.
      const auto c = rig.camera.Project(rig.T_cam_from_head * Eigen::Vector3d(0, 0, 5.3));
      ASSERT_TRUE(c);
      for (size_t k = 0; k < t->size(); ++k) {
        const Eigen::Vector2d d = t->positions_px()[k] - *c;
        EXPECT_LT(std::abs(d.x()), 50) << hw << " " << t->led_ids()[k];
        EXPECT_LT(std::abs(d.y()), 40) << hw << " " << t->led_ids()[k];
        for (size_t j = k + 1; j < t->size(); ++j)
          EXPECT_GT((t->positions_px()[k] - t->positions_px()[j]).norm(), 2.0) << hw;
      }
    }
  }
}

TEST(SceneGlintTemplate, LeftRigIsTheMirrorOfTheRight) {
  const sim::StereoScene scene = sim::LoadStereoScene("scenes/hardware/v3.yaml");
  const auto r = TemplateFor(scene.right), l = TemplateFor(scene.left);
  ASSERT_TRUE(r && l);
  ASSERT_EQ(r->size(), l->size());
  const double cx = scene.right.camera.cx_px;
  for (size_t k = 0; k < r->size(); ++k) {
    // Mirroring head x mirrors image u about the principal point when the camera sits on the
    // eye's vertical plane, as in v3 (up to distortion, which is symmetric too).
    EXPECT_NEAR(r->positions_px()[k].x() - cx, -(l->positions_px()[k].x() - cx), 1e-6);
    EXPECT_NEAR(r->positions_px()[k].y(), l->positions_px()[k].y(), 1e-6);
  }
}

// The expected glint radius (convex-mirror image of the LED disc) against the renderer: the
// truth radii of the benchmark set are ~2.1-2.3 px (v1), ~6.4-6.5 px (v2), ~2.3-2.6 px (v3).
TEST(SceneGlintTemplate, ExpectedGlintRadiusMatchesTheRenderedGlints) {
  const CorneaSphere cornea = LoadCorneaSphere(ConfigNode::LoadFile("scenes/tracker/default.yaml"));
  const std::vector<std::pair<const char*, std::pair<double, double>>> expected = {
      {"v1", {1.6, 2.9}}, {"v2", {5.0, 8.0}}, {"v3", {1.8, 3.2}}};
  for (const auto& [hw, range] : expected) {
    const sim::StereoScene scene =
        sim::LoadStereoScene(std::string("scenes/hardware/") + hw + ".yaml");
    const sim::EyeRig& rig = scene.Rig(sim::EyeSide::kRight);
    for (const auto& led : rig.leds) {
      const auto r = ExpectedGlintRadiusPx(rig.camera, rig.T_cam_from_head, led.position_head_mm,
                                           led.radius_mm, cornea);
      ASSERT_TRUE(r) << hw << " " << led.id;
      EXPECT_GT(*r, range.first) << hw << " " << led.id;
      EXPECT_LT(*r, range.second) << hw << " " << led.id;
    }
  }
  // An LED inside the cornea has no glint.
  EXPECT_FALSE(ExpectedGlintRadiusPx(CameraIntrinsics{}, Eigen::Isometry3d::Identity(),
                                     cornea.center_head_mm, 1.0, cornea));
}

}  // namespace
}  // namespace purkinje
