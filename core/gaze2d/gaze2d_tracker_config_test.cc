#include "core/gaze2d/gaze2d_tracker_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace purkinje {
namespace {

const std::string kTracker = std::string(PURKINJE_SOURCE_DIR) + "/scenes/tracker/gaze2d.yaml";

TEST(Gaze2dTrackerConfig, LoadsTheShippedFile) {
  const auto c = Gaze2dTrackerConfig::LoadFile(kTracker);
  EXPECT_DOUBLE_EQ(c.calibration.selection.settle_s, 0.8);
  EXPECT_EQ(c.calibration.min_samples_per_target, 10);
  EXPECT_EQ(c.pog_filter.window, 10);
  EXPECT_EQ(c.thesis_polynomial.order, 2);
  EXPECT_EQ(c.thesis_polynomial.glint_reference, GlintReference::kFirst);
  EXPECT_TRUE(c.thesis_polynomial.head_compensation);
  EXPECT_EQ(c.ridge_cubic.order, 3);
  EXPECT_EQ(c.ridge_cubic.lambda_grid.size(), 7u);
  const auto g = c.GuestrinOptions(GuestrinSetup{});
  EXPECT_DOUBLE_EQ(g.initial.R_mm, 7.8);
  EXPECT_DOUBLE_EQ(g.prior_K_sigma_mm, 0.5);
}

TEST(Gaze2dTrackerConfig, BadValueNamesFileLineAndField) {
  std::ifstream in(kTracker);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string needle = "glint_reference: first";
  const size_t pos = text.find(needle);
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, needle.size(), "glint_reference: second");
  const int line = 1 + std::count(text.begin(), text.begin() + pos, '\n');
  try {
    Gaze2dTrackerConfig::FromConfig(ConfigNode::LoadString(text, "gaze2d.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gaze2d.yaml:" + std::to_string(line)), std::string::npos) << what;
    EXPECT_NE(what.find("mappings.thesis_polynomial.glint_reference"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace purkinje
