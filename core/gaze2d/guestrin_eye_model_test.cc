#include "core/gaze2d/guestrin_eye_model.h"

#include <gtest/gtest.h>

#include "core/gaze2d/guestrin_test_setup.h"

namespace purkinje {
namespace {

TEST(GuestrinEyeModel, ForwardFeaturesArePlausible) {
  const auto setup = testing::ConsoleLikeSetup();
  const GuestrinEyeParams eye{7.8, 4.2, 5.0, 1.5};
  const auto c = testing::CorneaCenterCam(setup);
  EXPECT_NEAR(c.norm(), std::hypot(26.0, 50.0), 1e-9);
  const auto f = guestrin::SynthesizeFeatures(setup, eye, c, {319.5, 239.5});
  ASSERT_TRUE(f.pupil_px);
  ASSERT_EQ(f.glints_px.size(), 2u);
  ASSERT_TRUE(f.glints_px[0] && f.glints_px[1]);
  // Glints a couple of tens of px apart (LEDs 28 mm apart seen in a 7.8 mm convex mirror).
  const double sep = (*f.glints_px[0] - *f.glints_px[1]).norm();
  EXPECT_GT(sep, 10);
  EXPECT_LT(sep, 40);
  EXPECT_LT((*f.pupil_px - *f.glints_px[0]).norm(), 80);
}

TEST(GuestrinEyeModel, InverseRecoversTheTargetExactly) {
  const auto setup = testing::ConsoleLikeSetup();
  const GuestrinEyeParams eye{7.6, 4.4, -4.5, 2.0};
  for (const Eigen::Vector3d& delta : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, -2, 0),
                                       Eigen::Vector3d(0, 0, 8), Eigen::Vector3d(-2, 1, -6)}) {
    const auto c = testing::CorneaCenterCam(setup, delta);
    for (double tx : {60.0, 320.0, 580.0})
      for (double ty : {50.0, 240.0, 430.0}) {
        const Eigen::Vector2d target(tx, ty);
        const auto f = guestrin::SynthesizeFeatures(setup, eye, c, target);
        ASSERT_TRUE(f.pupil_px && f.glints_px[0] && f.glints_px[1])
            << tx << "," << ty << " p" << f.pupil_px.has_value() << " g0 "
            << f.glints_px[0].has_value() << " g1 " << f.glints_px[1].has_value();
        const auto c_est = guestrin::EstimateCorneaCenter(setup, f, eye.R_mm);
        ASSERT_TRUE(c_est);
        EXPECT_LT((*c_est - c).norm(), 1e-5);
        const auto pog = guestrin::EstimatePointOfGaze(setup, f, eye);
        ASSERT_TRUE(pog);
        EXPECT_LT((*pog - target).norm(), 1e-4) << "delta " << delta.transpose();
      }
  }
}

TEST(GuestrinEyeModel, NeedsTwoGlints) {
  const auto setup = testing::ConsoleLikeSetup();
  const GuestrinEyeParams eye;
  auto f = guestrin::SynthesizeFeatures(setup, eye, testing::CorneaCenterCam(setup), {320, 240});
  f.glints_px[1].reset();
  EXPECT_FALSE(guestrin::EstimateCorneaCenter(setup, f, eye.R_mm));
  EXPECT_FALSE(guestrin::EstimatePointOfGaze(setup, f, eye));
}

}  // namespace
}  // namespace purkinje
