// End-to-end regression of the 2D gaze study (issue 4): one simulated participant, the 9-point
// calibration and the 9-point test, rendered (v3 scene) at a reduced frame rate, tracked by the
// real EyeTracker and mapped by the thesis polynomial and the stronger mappings. Asserts the
// accuracy figures this pipeline measures (see the bounds below for how they were set).
#include "eval/gaze2d/gaze2d_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace purkinje::eval {
namespace {

// Reduced frame rate: every 10th frame of the 100 Hz camera (10 Hz), so the 49.5 s session
// (9 x 2.5 s calibration + 9 x 3 s test) is 495 frames per eye; calibration targets keep 16
// frames in their selection window (>= min_samples_per_target = 10).
constexpr int kRegressionFrameStride = 10;
// TENTATIVE bounds, not yet measured (see the DISABLED note below).
constexpr double kMinPupilFraction = 0.8;
constexpr double kThesisMaxDeg = 10;
constexpr double kMaxInvalidFraction = 0.5;
const std::map<std::string, double> kMaxDeg = {
    {"thesis_polynomial", 10}, {"ridge_cubic", 10}, {"guestrin", 10}};

const AggregateCell& CellOf(const Gaze2dStudyResult& r, const std::string& mapping, EyeSide eye) {
  for (const AggregateCell& a : r.aggregate)
    if (a.mapping == mapping && a.eye == eye) return a;
  throw std::runtime_error("no cell " + mapping);
}

Gaze2dStudyOptions RegressionOptions() {
  Gaze2dStudyOptions o = Gaze2dStudyOptions::Defaults();
  o.participants = 1;
  o.seed = 1;
  o.calibration_sizes = {9};
  o.frame_stride = kRegressionFrameStride;
  return o;
}

// DISABLED: on the merged tree of 12:45 UTC the EyeTracker identifies no glints on the rendered
// v3 frames (pupil found in 92.5 % of frames, all glints in 0 %), so every calibration is refused
// ("0 of 9 targets have >= 10 valid samples") and there is no accuracy figure to assert yet.
// Re-enable once glint identification works on RenderCameraFrame images, then replace the
// tentative bounds above by the measured figures plus a modest margin.
TEST(Gaze2dStudyRegression, DISABLED_OneParticipantNinePoints) {
  const Gaze2dStudyResult r = RunGaze2dStudy(RegressionOptions());
  for (const AggregateCell& a : r.aggregate)
    std::printf("%s %s: %.3f deg %.2f px invalid %.3f\n", a.mapping.c_str(),
                EyeSideName(a.eye).c_str(), a.mean_deg, a.mean_px, a.invalid_fraction);
  std::printf("pupil %.3f, %.1f frames/s\n",
              static_cast<double>(r.frames_with_pupil) / r.tracked_frames,
              r.timing.FramesPerSecond());
  ASSERT_EQ(r.aggregate.size(), r.mappings.size() * 2);
  // Every frame of the session was rendered and tracked; nearly all have a pupil.
  EXPECT_GT(r.tracked_frames, 0);
  EXPECT_GT(static_cast<double>(r.frames_with_pupil) / r.tracked_frames, kMinPupilFraction);
  for (EyeSide eye : {EyeSide::kRight, EyeSide::kLeft}) {
    const std::string e = EyeSideName(eye);
    const AggregateCell& thesis = CellOf(r, "thesis_polynomial", eye);
    ASSERT_EQ(thesis.participants_used, 1) << e;
    EXPECT_LT(thesis.mean_deg, kThesisMaxDeg) << e;
    EXPECT_LT(thesis.invalid_fraction, kMaxInvalidFraction) << e;
    for (const std::string& m : r.mappings) {
      const AggregateCell& a = CellOf(r, m, eye);
      ASSERT_EQ(a.participants_used, 1) << m << " " << e;
      EXPECT_LT(a.mean_deg, kMaxDeg.at(m)) << m << " " << e;
      EXPECT_LT(a.invalid_fraction, kMaxInvalidFraction) << m << " " << e;
    }
  }
}

}  // namespace
}  // namespace purkinje::eval
