// End to end: scene and subject files -> ray tracer -> blur -> sensor -> files, checked
// against the truth the job writes beside the images.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/io/jsonl_writer.h"
#include "eval/render/render_job.h"

namespace purkinje {
namespace {

namespace fs = std::filesystem;

eval::RenderJobOptions Options(const std::string& scene, const std::string& out) {
  eval::RenderJobOptions o;
  o.scene_path = std::string(PURKINJE_SOURCE_DIR) + "/scenes/hardware/" + scene;
  o.subject_path = std::string(PURKINJE_SOURCE_DIR) + "/scenes/subjects/default.yaml";
  o.out_dir = (fs::temp_directory_path() / out).string();
  fs::remove_all(o.out_dir);
  o.frames = 1;
  o.seed = 5;
  o.gaze_deg = {{0, 0}};
  o.eyes = {sim::EyeSide::kRight};
  return o;
}

// Centroid of the dark pupil blob containing the truth centre, from the 8-bit image.
Eigen::Vector2d DarkBlobCentroid(const cv::Mat& img, const Eigen::Vector2d& seed_px, int thresh) {
  cv::Mat mask = img < thresh;
  cv::Mat labels;
  cv::connectedComponents(mask, labels, 8, CV_32S);
  const int id = labels.at<int>(static_cast<int>(std::lround(seed_px.y())),
                                static_cast<int>(std::lround(seed_px.x())));
  double s = 0, sx = 0, sy = 0;
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c)
      if (id > 0 && labels.at<int>(r, c) == id) {
        s += 1;
        sx += c;
        sy += r;
      }
  return s > 0 ? Eigen::Vector2d(sx / s, sy / s) : Eigen::Vector2d(-1, -1);
}

TEST(RenderPipeline, V3FrameMatchesItsTruth) {
  eval::RenderJobOptions o = Options("v3.yaml", "purkinje_pipeline_v3");
  o.noise = false;
  o.defocus = false;
  o.motion_blur = false;
  const eval::RenderJobSummary s = eval::RunRenderJob(o, eval::DefaultEyeRenderBackend());
  ASSERT_EQ(s.images_written, 1);
  const auto truth = ReadJsonl((fs::path(o.out_dir) / "truth.jsonl").string());
  ASSERT_EQ(truth.size(), 1u);
  const auto& t = truth[0];
  const cv::Mat img =
      cv::imread((fs::path(o.out_dir) / "frame_000000_right.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(img.type(), CV_8UC1);
  // v3 at primary gaze: all three LEDs give visible glints, each saturating its pixel.
  ASSERT_EQ(t["glints"].size(), 3u);
  for (const auto& g : t["glints"]) {
    EXPECT_TRUE(g["visible"].get<bool>()) << g.dump();
    const int u = static_cast<int>(std::lround(g["px"][0].get<double>()));
    const int v = static_cast<int>(std::lround(g["px"][1].get<double>()));
    EXPECT_EQ(img.at<uint8_t>(v, u), 255) << g.dump();
  }
  // The dark pupil is where the truth says (the glints inside it shift the blob centroid a
  // little, hence the 1 px bound; the optics tests hold the 0.1 px figures).
  const Eigen::Vector2d pc(t["pupil_center_px"][0].get<double>(),
                           t["pupil_center_px"][1].get<double>());
  const Eigen::Vector2d blob = DarkBlobCentroid(img, pc + Eigen::Vector2d(0, -6), 25);
  EXPECT_LT((blob - pc).norm(), 1.0) << blob.transpose() << " vs " << pc.transpose();
  // The camera written is the scene's.
  EXPECT_NEAR(t["camera"]["fx"].get<double>(), 1.3 / 3.0e-3, 1e-9);
}

TEST(RenderPipeline, NoisyStereoRunIsDeterministic) {
  eval::RenderJobOptions a = Options("v2.yaml", "purkinje_pipeline_a");
  eval::RenderJobOptions b = Options("v2.yaml", "purkinje_pipeline_b");
  a.eyes = b.eyes = {sim::EyeSide::kLeft, sim::EyeSide::kRight};
  a.gaze_deg = b.gaze_deg = {{8, -3}};
  eval::RunRenderJob(a, eval::DefaultEyeRenderBackend());
  eval::RunRenderJob(b, eval::DefaultEyeRenderBackend());
  for (const char* f : {"frame_000000_left.png", "raw/frame_000000_right.png"}) {
    const cv::Mat x = cv::imread((fs::path(a.out_dir) / f).string(), cv::IMREAD_UNCHANGED);
    const cv::Mat y = cv::imread((fs::path(b.out_dir) / f).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(x.empty());
    EXPECT_EQ(cv::norm(x, y, cv::NORM_INF), 0.0) << f;
  }
  // One truth record per image, each with its own image seed.
  const auto truth = ReadJsonl((fs::path(a.out_dir) / "truth.jsonl").string());
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_EQ(truth[0]["eye"], "left");
  EXPECT_NE(truth[0]["seed"], truth[1]["seed"]);
}

}  // namespace
}  // namespace purkinje
