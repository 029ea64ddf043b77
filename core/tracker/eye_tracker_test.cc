#include "core/tracker/eye_tracker.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/detect/glint_test_util.h"

namespace purkinje {
namespace {

// A minimal stand-in for the pupil detectors (which are tested on their own): the largest
// dark region (< 60) in the ROI, ellipse-fitted. It lets these tests drive the state machine
// with exactly known pupils.
class DarkRegionDetector : public PupilDetector {
 public:
  explicit DarkRegionDetector(double confidence = 0.9) : confidence_(confidence) {}
  std::optional<PupilDetection> Detect(const cv::Mat& gray, const cv::Rect& roi, const PupilPrior&,
                                       const cv::Mat&, PupilDebug* debug,
                                       PupilRejection*) const override {
    ++calls;
    if (debug) debug->roi = roi;
    cv::Mat bin = gray(roi) < 60;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(bin, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
    const std::vector<cv::Point>* best = nullptr;
    for (const auto& c : contours)
      if (c.size() >= 20 && (!best || cv::contourArea(c) > cv::contourArea(*best))) best = &c;
    if (!best) return std::nullopt;
    PupilDetection d;
    d.ellipse = Ellipse::FromRotatedRect(cv::fitEllipse(*best)).Normalised();
    d.center_px = d.ellipse.Center();
    d.diameter_px = 2 * d.ellipse.a;
    d.confidence = confidence_;
    return d;
  }
  std::string Name() const override { return "dark-region"; }
  mutable int calls = 0;

 private:
  double confidence_;
};

const std::vector<Eigen::Vector2d> kLayout = {{0, 0}, {-14, 3}, {15, 4}};

cv::Mat EyeFrame(const Eigen::Vector2d& pupil, const Eigen::Vector2d& glint0,
                 const std::vector<int>& visible = {0, 1, 2}) {
  std::vector<Eigen::Vector2d> g;
  for (int k : visible) g.push_back(glint0 + kLayout[k]);
  return testing::SyntheticEye({640, 480}, pupil, 25, g);
}

cv::Mat Blank() { return cv::Mat(480, 640, CV_8U, cv::Scalar(120)); }

TrackerParams Params() {
  TrackerParams p = LoadTrackerParams(ConfigNode::LoadFile("scenes/tracker/default.yaml"));
  return p;
}

TEST(EyeTracker, LoadsParams) {
  const TrackerParams p = Params();
  EXPECT_EQ(p.rough_roi_px, cv::Size(120, 80));
  EXPECT_EQ(p.fine_roi_px, cv::Size(120, 120));
  EXPECT_EQ(p.lost_frames_before_cascade, 5);
  EXPECT_DOUBLE_EQ(p.blink_min_confidence, 0.2);
  EXPECT_EQ(p.glint.roi_height_px, 80);
}

TEST(EyeTracker, SearchTrackBlinkLostAndReacquire) {
  DarkRegionDetector det;
  TrackerParams params = Params();
  params.search_on_track_loss = false;  // the thesis' state machine
  EyeTracker tr(params, det, GlintTemplate::FromPositions({"c", "n", "t"}, kLayout));

  // Frame 0: search mode finds the eye, the pupil and all three glints via the template.
  const Eigen::Vector2d p0(300, 240), g0(301.4, 246.2);
  auto r = tr.Process(EyeFrame(p0, g0));
  EXPECT_TRUE(r.search_mode);
  ASSERT_TRUE(r.locate_method);
  EXPECT_EQ(r.state, TrackState::kTracking);
  ASSERT_TRUE(r.pupil);
  EXPECT_LT((r.pupil->center_px - p0).norm(), 0.5);
  EXPECT_DOUBLE_EQ(r.confidence, 0.9);
  ASSERT_EQ(r.glints.size(), 3u);
  EXPECT_TRUE(r.missing_glints.empty());
  EXPECT_EQ(r.glint_method, GlintMatch::Method::kTemplate);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(r.glints[k].led, std::string(1, "cnt"[k]));
    EXPECT_LT((r.glints[k].px - (g0 + kLayout[k])).norm(), 0.2);
    EXPECT_EQ(r.pupil_glint_px[k].led, r.glints[k].led);
    EXPECT_LT((r.pupil_glint_px[k].px - (r.pupil->center_px - r.glints[k].px)).norm(), 1e-12);
  }
  EXPECT_GT(r.ms.total_ms, 0);
  EXPECT_GE(r.ms.total_ms, r.ms.localize_ms + r.ms.pupil_ms + r.ms.glint_ms - 1e-9);

  // Frame 1: tracking mode (fine ROI around the last pupil, no localiser), frame matching.
  const Eigen::Vector2d p1 = p0 + Eigen::Vector2d(4, -2), g1 = g0 + Eigen::Vector2d(1, 0.5);
  r = tr.Process(EyeFrame(p1, g1));
  EXPECT_FALSE(r.search_mode);
  EXPECT_FALSE(r.locate_method);
  EXPECT_EQ(r.pupil_roi.size(), cv::Size(120, 120));
  EXPECT_EQ(r.state, TrackState::kTracking);
  EXPECT_EQ(r.glint_method, GlintMatch::Method::kPreviousFrame);
  EXPECT_EQ(r.glints.size(), 3u);

  // Lids closed: 5 blink frames in tracking mode, then search mode (localiser) again.
  for (int i = 0; i < 5; ++i) {
    r = tr.Process(Blank());
    EXPECT_EQ(r.state, TrackState::kBlink) << i;
    EXPECT_FALSE(r.search_mode);
    EXPECT_FALSE(r.pupil);
    EXPECT_EQ(r.confidence, 0);
    EXPECT_EQ(r.missing_glints.size(), 3u);
  }
  r = tr.Process(Blank());
  EXPECT_TRUE(r.search_mode);
  EXPECT_EQ(r.state, TrackState::kLost);  // no eye at all for the localiser
  r = tr.Process(Blank());
  EXPECT_TRUE(r.search_mode);
  EXPECT_EQ(r.state, TrackState::kLost);

  // The eye comes back elsewhere with the nasal glint occluded: search mode re-acquires it
  // and the template search identifies the two remaining glints.
  const Eigen::Vector2d p2(360, 262), g2(362, 270);
  r = tr.Process(EyeFrame(p2, g2, {0, 2}));
  EXPECT_TRUE(r.search_mode);
  EXPECT_EQ(r.state, TrackState::kTracking);
  ASSERT_TRUE(r.pupil);
  EXPECT_LT((r.pupil->center_px - p2).norm(), 0.5);
  ASSERT_EQ(r.glints.size(), 2u);
  EXPECT_EQ(r.glints[0].led, "c");
  EXPECT_EQ(r.glints[1].led, "t");
  EXPECT_EQ(r.missing_glints, std::vector<std::string>{"n"});
}

// Beyond the thesis: a tracking-mode miss searches the same frame, so a pupil that jumped out
// of the fine ROI (saccade, head slip, a new sequence) is found at once, not 5 frames later.
TEST(EyeTracker, SearchOnTrackLossFindsAJumpedPupil) {
  DarkRegionDetector det;
  ASSERT_TRUE(Params().search_on_track_loss);  // the default
  EyeTracker tr(Params(), det, GlintTemplate::FromPositions({"c", "n", "t"}, kLayout));
  auto r = tr.Process(EyeFrame({200, 240}, {201.4, 246.2}));
  ASSERT_EQ(r.state, TrackState::kTracking);
  // 240 px to the right: outside the 120x120 fine ROI around the last pupil.
  const Eigen::Vector2d p1(440, 250);
  r = tr.Process(EyeFrame(p1, {441.4, 256.2}));
  EXPECT_TRUE(r.search_mode);
  EXPECT_TRUE(r.locate_method);
  EXPECT_EQ(r.state, TrackState::kTracking);
  ASSERT_TRUE(r.pupil);
  EXPECT_LT((r.pupil->center_px - p1).norm(), 0.5);
  EXPECT_EQ(r.glints.size(), 3u);
  // Lids closed: still a blink (tracking-mode gap) although the search ran and found no eye.
  r = tr.Process(Blank());
  EXPECT_TRUE(r.search_mode);
  EXPECT_EQ(r.state, TrackState::kBlink);
  EXPECT_FALSE(r.pupil);
}

TEST(EyeTracker, LowConfidenceCountsAsNoPupil) {
  DarkRegionDetector weak(0.1);
  EyeTracker tr(Params(), weak, std::nullopt);
  const auto r = tr.Process(EyeFrame({300, 240}, {303, 250}));
  EXPECT_EQ(weak.calls, 1);
  EXPECT_FALSE(r.pupil);
  EXPECT_EQ(r.state, TrackState::kSearching);  // the eye was found, the pupil not confirmed
}

TEST(EyeTracker, TemplateFromFirstFrameWhenSceneGivesOnlyIds) {
  DarkRegionDetector det;
  EyeTracker tr(Params(), det, std::nullopt, {"L1", "L2"});
  const Eigen::Vector2d p(320, 240);
  // Three candidates: no template yet, nothing identified.
  auto r =
      tr.Process(testing::SyntheticEye({640, 480}, p, 25, {{310, 250}, {332, 251}, {320, 230}}));
  EXPECT_FALSE(tr.glint_template());
  EXPECT_EQ(r.missing_glints, (std::vector<std::string>{"L1", "L2"}));
  // Exactly two: they define the template, ordered by u.
  r = tr.Process(testing::SyntheticEye({640, 480}, p, 25, {{333, 251}, {311, 250}}));
  ASSERT_TRUE(tr.glint_template());
  ASSERT_EQ(r.glints.size(), 2u);
  EXPECT_EQ(r.glints[0].led, "L1");
  EXPECT_NEAR(r.glints[0].px.x(), 311, 0.2);
  EXPECT_EQ(r.glints[1].led, "L2");
  EXPECT_NEAR(r.glints[1].px.x(), 333, 0.2);
}

// Two LEDs whose glints (r = 2.2 px) lie 3.7 px apart merge into one region (hardware v1).
// With the template's expected glint radius the tracker offers the region split and the
// template match identifies both glints; without it neither is identified (one candidate).
TEST(EyeTracker, MergedGlintPairIsSplitAndIdentified) {
  DarkRegionDetector det;
  const Eigen::Vector2d pupil(320, 240), g1(306.2, 251.3), g2(309.9, 250.9);
  const cv::Mat img = testing::SaturatedGlintEye(pupil, 30, {g1, g2}, 2.2);
  auto tmpl = GlintTemplate::FromPositions({"a", "b"}, {{100, 100}, {103.7, 99.6}});
  ASSERT_TRUE(tmpl);
  {
    EyeTracker plain(Params(), det, tmpl);
    const EyeFrameResult r = plain.Process(img);
    ASSERT_TRUE(r.pupil);
    EXPECT_TRUE(r.glints.empty());
    EXPECT_EQ(r.glint_candidates, 1);
  }
  tmpl->set_expected_glint_radius_px(2.2);
  EyeTracker tr(Params(), det, tmpl);
  for (int frame = 0; frame < 2; ++frame) {  // template search, then the frame match
    const EyeFrameResult r = tr.Process(img);
    ASSERT_TRUE(r.pupil);
    ASSERT_EQ(r.glints.size(), 2u) << frame;
    EXPECT_EQ(r.glint_candidates, 2);
    EXPECT_EQ(r.glints[0].led, "a");
    EXPECT_LT((r.glints[0].px - g1).norm(), 0.65) << frame;
    EXPECT_LT((r.glints[1].px - g2).norm(), 0.65) << frame;
    EXPECT_EQ(*r.glint_method,
              frame == 0 ? GlintMatch::Method::kTemplate : GlintMatch::Method::kPreviousFrame);
  }
}

TEST(EyeTracker, BadFramesAreGapsNotCrashes) {
  DarkRegionDetector det;
  EyeTracker tr(Params(), det, std::nullopt);
  auto r = tr.Process(cv::Mat());
  EXPECT_EQ(r.state, TrackState::kLost);
  r = tr.Process(EyeFrame({300, 240}, {303, 250}));
  EXPECT_EQ(r.state, TrackState::kTracking);
  r = tr.Process(cv::Mat(480, 640, CV_32F));
  EXPECT_EQ(r.state, TrackState::kBlink);
  EXPECT_EQ(det.calls, 1);
}

}  // namespace
}  // namespace purkinje

#include "core/detect/testing/synthetic_eye.h"

namespace purkinje {
namespace {

// The real pipeline: the final detector of the pupil branch inside the tracker, on a moving
// synthetic eye with a 3-frame blink.
TEST(EyeTracker, FinalDetectorOnSyntheticSequence) {
  const ConfigNode root = ConfigNode::LoadFile("scenes/tracker/default.yaml");
  const auto det = MakePupilDetector("final", LoadPupilParams(root));
  const SyntheticEyeSpec first = TypicalEyeSpec();
  // Template from the first frame's glint layout, as a hand-labelled reference frame would.
  EyeTracker tr(LoadTrackerParams(root), *det,
                GlintTemplate::FromPositions({"n", "m", "t"}, first.glints_px));
  std::vector<double> pupil_err, glint_err;
  int blinks = 0, frame_matched = 0;
  for (int f = 0; f < 24; ++f) {
    SyntheticEyeSpec s = TypicalEyeSpec(300 + 2.1 * f, 236 + 8 * std::sin(0.4 * f));
    const bool closed = f >= 10 && f < 13;
    if (closed) s.upper_lid_apex_y_px = 330;  // the lid covers the iris entirely
    const EyeFrameResult r = tr.Process(RenderSyntheticEye(s, 50 + f));
    if (closed) {
      EXPECT_EQ(r.state, TrackState::kBlink) << f;
      blinks += r.state == TrackState::kBlink;
      continue;
    }
    ASSERT_EQ(r.state, TrackState::kTracking) << f;
    ASSERT_TRUE(r.pupil);
    EXPECT_EQ(r.search_mode, f == 0) << f;
    pupil_err.push_back((r.pupil->center_px - s.pupil.Center()).norm());
    ASSERT_EQ(r.glints.size(), 3u) << f;
    frame_matched += r.glint_method == GlintMatch::Method::kPreviousFrame;
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(r.glints[k].led, std::string(1, "nmt"[k]));
      glint_err.push_back((r.glints[k].px - s.glints_px[k]).norm());
    }
  }
  std::sort(pupil_err.begin(), pupil_err.end());
  std::sort(glint_err.begin(), glint_err.end());
  EXPECT_EQ(blinks, 3);
  EXPECT_LT(pupil_err[pupil_err.size() / 2], 0.25);
  EXPECT_LT(pupil_err.back(), 1.0);
  EXPECT_LT(glint_err.back(), 0.2);
  // After a blink the glints come back by template search; otherwise by frame matching.
  EXPECT_EQ(frame_matched, 19);
  std::printf("pupil error median %.3f max %.3f px; glint error median %.3f max %.3f px\n",
              pupil_err[pupil_err.size() / 2], pupil_err.back(), glint_err[glint_err.size() / 2],
              glint_err.back());
}

}  // namespace
}  // namespace purkinje
