#include "core/detect/pupil_params.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace purkinje {
namespace {

std::string ReadDefault() {
  std::ifstream f("scenes/tracker/default.yaml");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(PupilParams, LoadsAppendixADefaults) {
  const PupilParams p = LoadPupilParams(ConfigNode::LoadFile("scenes/tracker/default.yaml"));
  EXPECT_EQ(p.roi.rough_px, cv::Size(120, 80));
  EXPECT_EQ(p.roi.fine_px, cv::Size(120, 120));
  EXPECT_DOUBLE_EQ(p.gradient.scale, 0.25);
  EXPECT_EQ(p.gradient.step_count, 10);
  EXPECT_DOUBLE_EQ(p.gradient.min_step_log10, 0.001);
  EXPECT_DOUBLE_EQ(p.gradient.max_step_log10, 0.5);
  EXPECT_DOUBLE_EQ(p.gradient.gradient_threshold_sigma, -0.3);
  EXPECT_EQ(p.starburst.ray_count, 140);
  EXPECT_DOUBLE_EQ(p.starburst.max_ray_length_px, 100);
  EXPECT_DOUBLE_EQ(p.starburst.glint_threshold_min, 200);
  EXPECT_DOUBLE_EQ(p.starburst.glint_threshold_max, 250);
  EXPECT_EQ(p.ransac.iterations, 200);
  EXPECT_DOUBLE_EQ(p.ransac.early_stop_inlier_fraction, 0.9);
  EXPECT_DOUBLE_EQ(p.ransac.inlier_error_px, 3.0);
  EXPECT_DOUBLE_EQ(p.ransac.max_center_jump_px, 30);
  EXPECT_FALSE(p.ransac.intensity_refinement);
  EXPECT_DOUBLE_EQ(p.baseline.dark_fraction, 0.10);
}

std::string ErrorFor(const std::string& from, const std::string& to) {
  std::string text = ReadDefault();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    LoadPupilParams(ConfigNode::LoadString(text, "bad.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PupilParams, ErrorsNameFileLineAndField) {
  const std::string e1 = ErrorFor("ray_count: 140", "ray_count: many");
  EXPECT_NE(e1.find("bad.yaml:"), std::string::npos) << e1;
  EXPECT_NE(e1.find("starburst.ray_count"), std::string::npos) << e1;
  const std::string e2 = ErrorFor("scale: 0.25", "scale: 3");
  EXPECT_NE(e2.find("gradient.scale"), std::string::npos) << e2;
  EXPECT_NE(e2.find("outside"), std::string::npos) << e2;
  const std::string e3 =
      ErrorFor("glint_threshold_clamp: [200, 250]", "glint_threshold_clamp: [250, 200]");
  EXPECT_NE(e3.find("starburst.glint_threshold_clamp"), std::string::npos) << e3;
  const std::string e4 = ErrorFor("  iterations: 200\n", "");
  EXPECT_NE(e4.find("ransac.iterations"), std::string::npos) << e4;
  const std::string e5 = ErrorFor("fine_px: [120, 120]", "fine_px: [120]");
  EXPECT_NE(e5.find("roi.fine_px"), std::string::npos) << e5;
}

}  // namespace
}  // namespace purkinje
