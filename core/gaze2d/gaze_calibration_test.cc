#include "core/gaze2d/gaze_calibration.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/gaze2d/regression_gaze_mapper.h"

namespace purkinje {
namespace {

const std::string kTracker = std::string(PURKINJE_SOURCE_DIR) + "/scenes/tracker/gaze2d.yaml";
const std::string kProtocol = std::string(PURKINJE_SOURCE_DIR) + "/scenes/protocol/gaze2d.yaml";

// A synthetic subject for the regression tests: the pupil-glint vector is a smooth, mildly
// non-linear function of the gaze target (inverse of a known polynomial-like relation), the
// glints sit still, frames arrive at 100 Hz with Gaussian feature noise, and the eye arrives
// at the target 0.25 s after onset (before that it is on its way from the previous one).
struct SyntheticSubject {
  double noise_px = 0.2;
  uint32_t seed = 1;
  Eigen::Vector2d Vector(const Eigen::Vector2d& target_px) const {
    const Eigen::Vector2d u = (target_px - Eigen::Vector2d(320, 240)) / 320.0;
    return {18.0 * u.x() + 1.5 * u.x() * u.y() + 0.8 * u.y() * u.y(),
            14.0 * u.y() + 1.0 * u.x() * u.x() - 0.6 * u.x() * u.y() + 2.0};
  }
  std::vector<TargetRecording> Record(const TargetSequence& seq) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, noise_px);
    std::vector<TargetRecording> out;
    Eigen::Vector2d prev = Eigen::Vector2d(320, 240);
    for (const auto& t : seq.targets) {
      TargetRecording r;
      r.target = t;
      const int frames = static_cast<int>(std::lround((t.offset_s - t.onset_s) * 100));
      for (int k = 0; k < frames; ++k) {
        const double ts = t.onset_s + 0.01 * k + 0.005;  // mid-frame, away from boundaries
        const double a = std::min(1.0, (ts - t.onset_s) / 0.25);
        const Eigen::Vector2d look = prev + a * (t.position_px - prev);
        EyeFeatures f;
        f.timestamp_s = ts;
        const Eigen::Vector2d g0(300 + n(rng), 250 + n(rng)), g1(324 + n(rng), 251 + n(rng));
        f.glints_px = {g0, g1};
        f.pupil_px = Eigen::Vector2d(g0 + Vector(look) + Eigen::Vector2d(n(rng), n(rng)));
        r.frames.push_back(f);
      }
      prev = t.position_px;
      out.push_back(std::move(r));
    }
    return out;
  }
};

class GazeCalibrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto root = ConfigNode::LoadFile(kTracker);
    options_ = CalibrationOptions::FromConfig(root["calibration"]);
    thesis_ = RegressionMapperOptions::FromConfig(root["mappings"]["thesis_polynomial"]);
    protocol_ = Gaze2dProtocol::LoadFile(kProtocol);
  }
  std::unique_ptr<GazeMapper> Thesis() const {
    return std::make_unique<RegressionGazeMapper>(thesis_);
  }
  CalibrationOptions options_;
  RegressionMapperOptions thesis_;
  Gaze2dProtocol protocol_;
};

TEST_F(GazeCalibrationTest, AcceptsCleanNinePointCalibrationAndMapsTestTargets) {
  SyntheticSubject subject;
  const auto rec = subject.Record(protocol_.CalibrationSequence(9));
  const auto cal = RunGazeCalibration(rec, Thesis(), options_);
  ASSERT_TRUE(cal.accepted) << cal.refusal_reason;
  ASSERT_TRUE(cal.mapper);
  // Per-frame residual: feature noise 0.2 px on pupil and g0 at a gain of ~18-23 screen px
  // per vector px gives ~5-7 px per frame; the fit itself adds little.
  EXPECT_LT(cal.mean_residual_px, 8.0);
  for (const auto& t : cal.targets) {
    EXPECT_TRUE(t.used);
    // 2.5 s at 100 Hz; selection keeps [0.8, 2.4) s = 160 frames minus rare outliers.
    EXPECT_GE(t.selection.kept.size(), 150u);
    EXPECT_EQ(t.selection.outside_window, 90);
  }
  // Test targets (not calibrated) are mapped within a few px: noise 0.2 px on a ~20 px/px gain.
  SyntheticSubject test_subject{0.2, 2};
  const auto test = test_subject.Record(protocol_.TestSequence());
  double err = 0;
  int n = 0;
  for (const auto& r : test)
    for (size_t i = 100; i < r.frames.size(); ++i) {
      const auto p = cal.mapper->Map(r.frames[i]);
      ASSERT_TRUE(p);
      err += (*p - r.target.position_px).norm();
      ++n;
    }
  EXPECT_LT(err / n, 8.0);
}

TEST_F(GazeCalibrationTest, RefusesWhenTooFewValidSamples) {
  SyntheticSubject subject;
  auto rec = subject.Record(protocol_.CalibrationSequence(9));
  // Three targets lose the pupil 0.85 s after onset (the subject closes the eye): only 5 valid
  // frames remain after the 0.8 s settle time, fewer than the 10 required.
  for (int k : {1, 4, 7})
    for (auto& f : rec[k].frames)
      if (f.timestamp_s - rec[k].target.onset_s > 0.85) f.pupil_px.reset();
  const auto cal = RunGazeCalibration(rec, Thesis(), options_);
  EXPECT_FALSE(cal.accepted);
  EXPECT_FALSE(cal.mapper);
  EXPECT_NE(cal.refusal_reason.find("too few valid targets: 6 of 9"), std::string::npos)
      << cal.refusal_reason;
  EXPECT_FALSE(cal.targets[1].used);
  EXPECT_TRUE(cal.targets[0].used);
  // One weak target of nine is tolerated (fraction 0.8 -> 8 needed).
  auto rec2 = subject.Record(protocol_.CalibrationSequence(9));
  for (auto& f : rec2[4].frames) f.pupil_px.reset();
  const auto cal2 = RunGazeCalibration(rec2, Thesis(), options_);
  EXPECT_TRUE(cal2.accepted) << cal2.refusal_reason;
  EXPECT_FALSE(cal2.targets[4].used);
}

TEST_F(GazeCalibrationTest, RefusesLargeResiduals) {
  SyntheticSubject subject;
  auto rec = subject.Record(protocol_.CalibrationSequence(16));
  // At target 6 the subject looked at a point 150 px away the whole time: no smooth map
  // through all 16 targets explains it, so the residual there is large.
  for (auto& f : rec[6].frames)
    *f.pupil_px += subject.Vector(rec[6].target.position_px + Eigen::Vector2d(150, 0)) -
                   subject.Vector(rec[6].target.position_px);
  const auto cal = RunGazeCalibration(rec, Thesis(), options_);
  EXPECT_FALSE(cal.accepted);
  EXPECT_FALSE(cal.mapper);
  EXPECT_NE(cal.refusal_reason.find("large residual"), std::string::npos) << cal.refusal_reason;
  EXPECT_GT(cal.max_residual_px, options_.max_target_residual_px);
}

// The selection feature uses the glint centroid, so a target whose frames all lack the thesis
// mapping's reference glint g0 is "used" but cannot be mapped: the refusal names that target
// instead of reporting an infinite residual.
TEST_F(GazeCalibrationTest, RefusesTargetWhoseFramesLackTheReferenceGlint) {
  SyntheticSubject subject;
  auto rec = subject.Record(protocol_.CalibrationSequence(9));
  for (auto& f : rec[3].frames) f.glints_px[0].reset();
  const auto cal = RunGazeCalibration(rec, Thesis(), options_);
  EXPECT_FALSE(cal.accepted);
  EXPECT_NE(cal.refusal_reason.find("target #3: none of its"), std::string::npos)
      << cal.refusal_reason;
}

TEST_F(GazeCalibrationTest, RefusesIllConditionedFit) {
  SyntheticSubject subject;
  auto rec = subject.Record(protocol_.CalibrationSequence(9));
  // The subject stared at one point throughout: every target has the same vector.
  const Eigen::Vector2d v = subject.Vector({320, 240});
  for (auto& r : rec)
    for (auto& f : r.frames) f.pupil_px = *f.glints_px[0] + v;
  const auto cal = RunGazeCalibration(rec, Thesis(), options_);
  EXPECT_FALSE(cal.accepted);
  EXPECT_NE(cal.refusal_reason.find("ill-conditioned"), std::string::npos) << cal.refusal_reason;
}

TEST_F(GazeCalibrationTest, SaveLoadRoundTripAndCorruptFiles) {
  SyntheticSubject subject;
  const auto rec = subject.Record(protocol_.CalibrationSequence(9));
  for (auto opts : {thesis_, RegressionMapperOptions::RidgeCubic()}) {
    const auto cal =
        RunGazeCalibration(rec, std::make_unique<RegressionGazeMapper>(opts), options_);
    ASSERT_TRUE(cal.accepted) << cal.refusal_reason;
    const auto dir = std::filesystem::temp_directory_path() / "purkinje_gaze2d_cal_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "right.json").string();
    SaveGazeCalibration(path, cal, EyeSide::kRight);
    const auto loaded = LoadGazeCalibration(path);
    EXPECT_EQ(loaded.eye, EyeSide::kRight);
    EXPECT_EQ(loaded.mapper->Kind(), "polynomial");
    EXPECT_DOUBLE_EQ(loaded.mean_residual_px, cal.mean_residual_px);
    for (const auto& r : rec)
      for (size_t i = 0; i < r.frames.size(); i += 37) {
        const auto a = cal.mapper->Map(r.frames[i]);
        const auto b = loaded.mapper->Map(r.frames[i]);
        ASSERT_TRUE(a && b);
        EXPECT_NEAR((*a - *b).norm(), 0.0, 1e-9);
      }

    // Corruptions: truncated JSON, missing field, wrong version, wrong kind.
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto write = [&](const std::string& name, const std::string& body) {
      const std::string p = (dir / name).string();
      std::ofstream(p) << body;
      return p;
    };
    auto expect_error = [&](const std::string& p, const std::string& needle) {
      try {
        LoadGazeCalibration(p);
        ADD_FAILURE() << "expected CalibrationFileError for " << p;
      } catch (const CalibrationFileError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(p), std::string::npos) << what;
        EXPECT_NE(what.find(needle), std::string::npos) << what;
      }
    };
    expect_error(write("trunc.json", text.substr(0, text.size() / 2)), "not valid JSON");
    auto j = nlohmann::json::parse(text);
    j["mapper"]["map"].erase("coefficients");
    expect_error(write("missing.json", j.dump()), "mapper.map.coefficients");
    j = nlohmann::json::parse(text);
    j["version"] = 99;
    expect_error(write("version.json", j.dump()), "version");
    j = nlohmann::json::parse(text);
    j["kind"] = "guestrin";
    expect_error(write("kind.json", j.dump()), "mapper.kind");
    j = nlohmann::json::parse(text);
    j["mapper"]["map"]["coefficients"][2][1] = "x";
    expect_error(write("type.json", j.dump()), "mapper.map.coefficients[2][1]");
    expect_error((dir / "does_not_exist.json").string(), "cannot open");
  }
  // A refused calibration cannot be saved.
  GazeCalibration refused;
  refused.refusal_reason = "test";
  EXPECT_THROW(SaveGazeCalibration("/tmp/x.json", refused, EyeSide::kLeft), std::logic_error);
}

TEST_F(GazeCalibrationTest, RidgeCubicChoosesLambdaByCrossValidation) {
  SyntheticSubject subject{0.3, 5};
  const auto rec = subject.Record(protocol_.CalibrationSequence(5));
  // 5 targets, 10 cubic terms: only regularisation makes this usable.
  auto ridge = std::make_unique<RegressionGazeMapper>(RegressionMapperOptions::RidgeCubic());
  auto* raw = ridge.get();
  const auto cal = RunGazeCalibration(rec, std::move(ridge), options_);
  ASSERT_TRUE(cal.accepted) << cal.refusal_reason;
  EXPECT_GT(raw->chosen_lambda(), 0.0);
  EXPECT_NE(cal.fit.details.find("LOTO-CV"), std::string::npos);
}

}  // namespace
}  // namespace purkinje
