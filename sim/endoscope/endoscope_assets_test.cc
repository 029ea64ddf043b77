#include "sim/endoscope/endoscope_assets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace purkinje::sim {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The committed assets are exactly what the generator writes (so they are reproducible and
// the landmarks match the geometry).
TEST(EndoscopeAssets, CommittedFilesMatchTheGenerator) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / "purkinje_endoscope_assets_test").string();
  std::filesystem::remove_all(dir);
  const std::vector<std::string> files = WriteEndoscopeAssets(dir);
  EXPECT_EQ(files.size(), 30u);
  for (const std::string& f : files) {
    const std::string name = std::filesystem::path(f).filename().string();
    const std::string committed = std::string(PURKINJE_SOURCE_DIR) + "/assets/endoscope/" + name;
    ASSERT_TRUE(std::filesystem::exists(committed)) << committed;
    EXPECT_TRUE(Slurp(f) == Slurp(committed))
        << name << " differs: run `purkinje generate-endoscope-assets --out assets/endoscope`";
  }
  std::filesystem::remove_all(dir);
}

TEST(EndoscopeAssets, LandmarksDescribeTheThesisObjects) {
  const auto assets = BuildEndoscopeAssets();
  auto find = [&](const std::string& name) -> const EndoscopeAsset& {
    for (const auto& a : assets)
      if (a.name == name) return a;
    throw std::runtime_error(name);
  };
  auto landmark = [](const EndoscopeAsset& a, const std::string& n) {
    for (const auto& [k, p] : a.landmarks)
      if (k == n) return p;
    throw std::runtime_error(n);
  };
  // eq 4.2: the needle driver tip is 10 mm along z from the end-most joint.
  EXPECT_EQ(landmark(find("large_needle_driver"), "tip"), Eigen::Vector3d(0, 0, 10));
  // eq 4.3: the end of the depth-test plate.
  EXPECT_EQ(landmark(find("depth_plate"), "plate_end"), Eigen::Vector3d(-50, 0, 22));
  // Fig 4.8: nine targets in 3 rows and 3 columns at (at least 5) different heights.
  for (const char* board : {"test_board_1", "test_board_2"}) {
    const auto& a = find(board);
    ASSERT_EQ(a.landmarks.size(), 9u);
    std::set<double> heights;
    for (const auto& [k, p] : a.landmarks) heights.insert(p.z());
    EXPECT_GE(heights.size(), 5u) << board;
  }
  EXPECT_EQ(find("checkerboard").landmarks.size(),
            static_cast<size_t>(kCheckerboard.inner_cols() * kCheckerboard.inner_rows()));
  EXPECT_EQ(find("peg_board").landmarks.size(), 12u);
  for (const auto& a : assets) EXPECT_GT(a.mesh.triangle_count(), 10u) << a.name;
}

}  // namespace
}  // namespace purkinje::sim
