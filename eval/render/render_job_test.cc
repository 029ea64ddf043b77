#include "eval/render/render_job.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/io/jsonl_writer.h"
#include "sim/camera/sensor_model.h"

namespace purkinje::eval {
namespace {

namespace fs = std::filesystem;

// A stand-in for the ray tracer: a flat 0.3 background with a dark pupil disc that follows
// the gaze and one saturating glint; seeded texture so that the seed matters.
EyeRenderBackend SyntheticBackend(int corrupt_frame_yaw = 1000) {
  EyeRenderBackend b;
  b.render = [corrupt_frame_yaw](const sim::EyeRig& rig, const sim::EyeAnatomy&, sim::EyeSide,
                                 const sim::EyeState& s, const sim::RenderOptions&, uint64_t seed) {
    sim::EyeRender r;
    if (static_cast<int>(s.gaze_yaw_deg) == corrupt_frame_yaw) {
      r.irradiance = cv::Mat(10, 10, CV_32F, cv::Scalar(0));
      return r;
    }
    r.irradiance = cv::Mat(rig.camera.height_px, rig.camera.width_px, CV_32F, cv::Scalar(0.3));
    r.irradiance.at<float>(0, 0) = static_cast<float>(seed % 1000) * 1e-4f;
    const cv::Point2d c(320 + 5 * s.gaze_yaw_deg, 240 - 5 * s.gaze_pitch_deg);
    cv::circle(r.irradiance, c, 30, cv::Scalar(0.01), -1);
    cv::circle(r.irradiance, c + cv::Point2d(10, 25), 2, cv::Scalar(5.0), -1);
    r.truth.pupil_center_px = {c.x, c.y};
    r.truth.pupil_ellipse = Ellipse{c.x, c.y, 30, 30, 0};
    r.truth.cornea_center_mm = {0, 0, 35};
    r.truth.pupil_center_mm = {0, 0, 31};
    r.truth.rotation_center_mm = {0, 0, 40};
    r.truth.glints.push_back({"g", {c.x + 10, c.y + 25}, true, 2});
    return r;
  };
  b.truth_to_json = [](const sim::EyeTruth& t) {
    return nlohmann::json{{"pupil_center_px", {t.pupil_center_px.x(), t.pupil_center_px.y()}}};
  };
  return b;
}

RenderJobOptions BaseOptions(const std::string& out) {
  RenderJobOptions o;
  o.scene_path = std::string(PURKINJE_SOURCE_DIR) + "/scenes/hardware/v3.yaml";
  o.subject_path = std::string(PURKINJE_SOURCE_DIR) + "/scenes/subjects/default.yaml";
  o.frames = 3;
  o.seed = 11;
  o.out_dir = (fs::temp_directory_path() / out).string();
  fs::remove_all(o.out_dir);
  return o;
}

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RenderJob, WritesImagesRawTruthAndContactSheets) {
  RenderJobOptions o = BaseOptions("purkinje_render_job_a");
  const RenderJobSummary s = RunRenderJob(o, SyntheticBackend());
  EXPECT_EQ(s.images_written, 6);
  EXPECT_EQ(s.corrupt_skipped, 0);
  const fs::path dir(o.out_dir);
  for (const char* f :
       {"frame_000000_left.png", "frame_000002_right.png", "raw/frame_000001_left.png",
        "contact_sheet.png", "contact_sheet_truth.png", "truth.jsonl"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const cv::Mat raw =
      cv::imread((dir / "raw/frame_000000_left.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(raw.type(), CV_16UC1);
  double mx = 0;
  cv::minMaxLoc(raw, nullptr, &mx);
  EXPECT_EQ(mx, 4095);  // the glint saturates the 12-bit range, no more
  const auto truth = ReadJsonl((dir / "truth.jsonl").string());
  ASSERT_EQ(truth.size(), 6u);
  EXPECT_EQ(truth[0]["image"], "frame_000000_left.png");
  EXPECT_EQ(truth[1]["eye"], "right");
  EXPECT_EQ(truth[5]["frame"], 2);
  EXPECT_NEAR(truth[0]["camera"]["fx"].get<double>(), 433.3333, 1e-3);
  EXPECT_EQ(truth[0]["camera"]["dist"].size(), 5u);
  EXPECT_EQ(truth[0]["camera"]["width"], 640);
  EXPECT_TRUE(truth[0].contains("pupil_center_px"));
  EXPECT_EQ(truth[0]["seed"].get<uint64_t>(), sim::MixSeed(11, 0, 0));
  EXPECT_EQ(truth[3]["seed"].get<uint64_t>(), sim::MixSeed(11, 1, 1));
  // Default trajectory at 100 FPS: frame 2 is at t = 0.02 s.
  EXPECT_NEAR(truth[4]["t_s"].get<double>(), 0.02, 1e-12);
}

TEST(RenderJob, SameSeedSameBytes) {
  RenderJobOptions a = BaseOptions("purkinje_render_job_s1");
  RenderJobOptions b = BaseOptions("purkinje_render_job_s2");
  RenderJobOptions c = BaseOptions("purkinje_render_job_s3");
  c.seed = 12;
  for (auto* o : {&a, &b, &c}) {
    o->frames = 2;
    o->eyes = {sim::EyeSide::kRight};
    RunRenderJob(*o, SyntheticBackend());
  }
  for (const char* f : {"frame_000001_right.png", "raw/frame_000001_right.png"}) {
    EXPECT_EQ(Bytes(fs::path(a.out_dir) / f), Bytes(fs::path(b.out_dir) / f)) << f;
    EXPECT_NE(Bytes(fs::path(a.out_dir) / f), Bytes(fs::path(c.out_dir) / f)) << f;
  }
}

TEST(RenderJob, NoiseFreeWithoutBlurIsExactQuantisation) {
  RenderJobOptions o = BaseOptions("purkinje_render_job_exact");
  o.frames = 1;
  o.eyes = {sim::EyeSide::kLeft};
  o.gaze_deg = {{4, -2}};
  o.noise = false;
  o.defocus = false;
  o.motion_blur = false;
  RunRenderJob(o, SyntheticBackend());
  const cv::Mat img =
      cv::imread((fs::path(o.out_dir) / "frame_000000_left.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(img.type(), CV_8UC1);
  // e = E * sensitivity * pitch^2 * exposure / N^2, v = e * gain / full well (scene values).
  const sim::StereoScene scene = sim::LoadStereoScene(o.scene_path);
  const sim::SensorModel& m = scene.left.sensor;
  const double v_bg = 0.3 * scene.hardware.sensitivity_e_per_um2_ms * m.pixel_pitch_um *
                      m.pixel_pitch_um * m.exposure_ms / (m.f_number * m.f_number) * m.gain /
                      m.full_well_electrons;
  ASSERT_LT(v_bg, 1.0);
  EXPECT_EQ(img.at<uint8_t>(400, 100), static_cast<int>(std::nearbyint(v_bg * 255)));
  EXPECT_EQ(img.at<uint8_t>(250, 340), static_cast<int>(std::nearbyint(v_bg / 30 * 255)));
}

TEST(RenderJob, CorruptFramesAreSkippedAndCounted) {
  RenderJobOptions o = BaseOptions("purkinje_render_job_corrupt");
  o.gaze_deg = {{0, 0}, {7, 0}, {2, 0}};
  o.eyes = {sim::EyeSide::kLeft};
  const RenderJobSummary s = RunRenderJob(o, SyntheticBackend(7));
  EXPECT_EQ(s.images_written, 2);
  EXPECT_EQ(s.corrupt_skipped, 1);
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_NE(s.errors[0].find("frame_000001_left.png"), std::string::npos);
  EXPECT_EQ(ReadJsonl(fs::path(o.out_dir) / "truth.jsonl").size(), 2u);
}

TEST(RenderJob, BadOptionsAreRejected) {
  RenderJobOptions o = BaseOptions("purkinje_render_job_bad");
  o.frames = 0;
  EXPECT_THROW(RunRenderJob(o, SyntheticBackend()), std::invalid_argument);
  o.frames = 1;
  o.gaze_deg = {{75, 0}};
  EXPECT_THROW(RunRenderJob(o, SyntheticBackend()), std::invalid_argument);
  o.gaze_deg.clear();
  o.scene_path = "/nonexistent.yaml";
  EXPECT_THROW(RunRenderJob(o, SyntheticBackend()), ConfigError);
}

}  // namespace
}  // namespace purkinje::eval
