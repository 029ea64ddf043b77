// The 3D gaze study end to end on 2 participants with rendered endoscope images: summary.json
// has every key and its figures equal a direct computation from the CSV of every sample; the
// tip-localisation error is measured; same seed, same result; bad config.
#include "eval/gaze3d/gaze3d_study.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace purkinje::eval {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> ReadCsv(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(f, line);  // header
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

class Gaze3dStudyRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("purkinje_gaze3d_study_" + std::to_string(::getpid())));
    Gaze3dStudyOptions o;
    o.participants = 2;
    o.seed = 3;
    o.out_dir = dir_->string();
    o.samples_per_target = 12;
    o.checkerboard_depths = 3;  // 18 rendered calibration views instead of 30 (test time)
    // Only the hand-eye condition the study uses (marker_free, study.yaml) is run here (test
    // time); the bead and the joint localiser are tested in rendered_tool_*_test.cc.
    o.all_hand_eye_conditions = false;
    o.plots = std::system("gnuplot --version > /dev/null 2>&1") == 0;
    plots_ = o.plots;
    rc_ = RunGaze3dStudy(o);
    std::ifstream f(*dir_ / "summary.json");
    summary_ = new nlohmann::json(nlohmann::json::parse(f));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete summary_;
  }
  static fs::path* dir_;
  static nlohmann::json* summary_;
  static int rc_;
  static bool plots_;
};
fs::path* Gaze3dStudyRun::dir_ = nullptr;
nlohmann::json* Gaze3dStudyRun::summary_ = nullptr;
int Gaze3dStudyRun::rc_ = -1;
bool Gaze3dStudyRun::plots_ = false;

TEST_F(Gaze3dStudyRun, WritesEveryFileAndKey) {
  ASSERT_EQ(rc_, 0);
  for (const char* f : {"index.html", "samples.csv", "per_participant.csv", "depth_test.csv",
                        "hand_eye.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(*dir_ / f)) << f;
  if (plots_) {
    EXPECT_GT(fs::file_size(*dir_ / "fig_4_11.png"), 1000u);
    EXPECT_GT(fs::file_size(*dir_ / "fig_4_12.png"), 1000u);
  }
  const auto& j = *summary_;
  EXPECT_EQ(j["participants"], 2);
  for (const std::string m : {"one_step", "two_step", "ray_map", "ray_map_dt"})
    for (const std::string t : {"manual", "automated", "combined"}) {
      ASSERT_TRUE(j["methods"][m][t].contains("mean_mm")) << m << " " << t;
      ASSERT_TRUE(j["methods"][m][t].contains("sd_mm")) << m << " " << t;
      EXPECT_GT(j["methods"][m][t]["mean_mm"].get<double>(), 0.0);
    }
  for (const std::string k :
       {"one_step_manual_gt_automated", "two_step_manual_gt_automated",
        "ray_map_manual_gt_automated", "one_step_gt_two_step", "two_step_gt_ray_map",
        "one_step_gt_ray_map", "ray_map_dt_manual_gt_automated", "two_step_gt_ray_map_dt",
        "ray_map_gt_ray_map_dt"}) {
    ASSERT_TRUE(j["t_tests"].contains(k)) << k;
    ASSERT_FALSE(j["t_tests"][k].is_null()) << k;
    for (const char* f : {"t", "df", "p_one_sided", "significant"})
      EXPECT_TRUE(j["t_tests"][k].contains(f)) << k << "." << f;
  }
  EXPECT_EQ(j["t_tests"]["one_step_manual_gt_automated"]["df"], 1);
  EXPECT_EQ(j["t_tests"]["one_step_gt_two_step"]["df"], 3);  // manual + automated pooled
  for (const std::string p : {"psm1", "psm2"}) {
    EXPECT_EQ(j["hand_eye"][p]["positions"], 30);
    // Goal of issue 5: hand-eye <= 0.5 mm with the tips located in rendered images.
    EXPECT_LT(j["hand_eye"][p]["transform_error_mm"].get<double>(), 0.5);
    const auto& tip = j["tip_localisation"]["hand_eye_" + p];
    const auto& hc = j["hand_eye_conditions"]["marker_free"][p];
    EXPECT_EQ(hc["positions"], 30);
    EXPECT_EQ(hc["transform_error_mm"], j["hand_eye"][p]["transform_error_mm"]);
    EXPECT_GE(tip["found"].get<int>(), 30);
    EXPECT_GT(tip["rms_px"].get<double>(), 0.0);  // a measured error, not an assumed one
    EXPECT_LT(tip["rms_px"].get<double>(), 0.5);
    EXPECT_GT(j["hand_eye"][p]["residual_mm"].get<double>(), 0.0);
  }
  for (const std::string z : {"90", "75", "60"})
    EXPECT_TRUE(j["depth_test"]["per_depth"].contains(z)) << z;
  EXPECT_TRUE(j["depth_test"].contains("mean_mm"));
  EXPECT_TRUE(j["depth_test"].contains("sd_mm"));
  EXPECT_TRUE(j["tip_localisation"].contains("calibration_positions"));
  EXPECT_EQ(j["calibration_tool_source"], "images");
  EXPECT_EQ(j["hand_eye"]["condition"], "marker_free");
  EXPECT_EQ(j["depth_perception"], "population");
  EXPECT_TRUE(j["hand_eye_conditions"]["marker_free"].contains("transform_error_le_0_5_mm"));
  // 3 checkerboard depths x 6 placements rendered; every board found.
  EXPECT_EQ(j["endoscope_calibration"]["views_used"].get<int>(), 18);
  EXPECT_EQ(j["endoscope_calibration"]["views_skipped"].get<int>(), 0);
  EXPECT_LT(j["endoscope_calibration"]["fx_error_px"].get<double>(), 2.0);
  EXPECT_LT(j["endoscope_calibration"]["rms_stereo_px"].get<double>(), 0.5);
  size_t in_conditions = 0;
  for (const std::string c : {"accurate", "inaccurate"}) {
    const auto& jc = j["conditions"]["depth_perception"][c];
    in_conditions += jc["participants"].size();
    for (const std::string m : {"one_step", "two_step", "ray_map", "ray_map_dt"})
      EXPECT_EQ(jc["methods"][m]["combined"]["n"].get<size_t>(), 2 * jc["participants"].size());
  }
  EXPECT_EQ(in_conditions, 2u);
  ASSERT_EQ(j["scene_images"].size(), 2u);
  for (const auto& f : j["scene_images"]) {
    EXPECT_GT(fs::file_size(*dir_ / f.get<std::string>()), 10000u) << f;
    std::ifstream html(*dir_ / "index.html");
    const std::string text((std::istreambuf_iterator<char>(html)),
                           std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("src='" + f.get<std::string>() + "'"), std::string::npos) << f;
  }
}

TEST_F(Gaze3dStudyRun, FiguresMatchADirectComputationFromTheSamples) {
  ASSERT_EQ(rc_, 0);
  const auto rows = ReadCsv(*dir_ / "samples.csv");
  const int invalid = (*summary_)["invalid_samples"];
  EXPECT_EQ(static_cast<int>(rows.size()) + invalid, 2 * 2 * 4 * 9 * 12);
  // [method][test][participant] -> (sum, n)
  std::map<std::string, std::map<std::string, std::map<int, std::pair<double, int>>>> acc;
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 13u);
    const Eigen::Vector3d truth(std::stod(r[5]), std::stod(r[6]), std::stod(r[7]));
    const Eigen::Vector3d est(std::stod(r[8]), std::stod(r[9]), std::stod(r[10]));
    const double err = std::stod(r[11]);
    EXPECT_NEAR(err, (est - truth).norm(), 1e-6);
    auto& a = acc[r[2]][r[1]][std::stoi(r[0])];
    a.first += err;
    ++a.second;
  }
  std::map<std::string, std::map<std::string, std::vector<double>>> pp;
  for (const std::string m : {"one_step", "two_step", "ray_map", "ray_map_dt"})
    for (const std::string t : {"manual", "automated"}) {
      ASSERT_EQ(acc[m][t].size(), 2u);
      for (const auto& [who, a] : acc[m][t]) pp[m][t].push_back(a.first / a.second);
      double mean = 0.5 * (pp[m][t][0] + pp[m][t][1]);
      double sd = std::abs(pp[m][t][0] - pp[m][t][1]) / std::sqrt(2.0);
      EXPECT_NEAR((*summary_)["methods"][m][t]["mean_mm"].get<double>(), mean, 1e-6) << m << t;
      EXPECT_NEAR((*summary_)["methods"][m][t]["sd_mm"].get<double>(), sd, 1e-6) << m << t;
    }
  for (const std::string m : {"one_step", "two_step", "ray_map", "ray_map_dt"}) {
    const auto t = PairedTTestGreater(pp[m]["manual"], pp[m]["automated"]);
    ASSERT_TRUE(t);
    const auto& js = (*summary_)["t_tests"][m + "_manual_gt_automated"];
    EXPECT_NEAR(js["t"].get<double>(), t->t, 1e-5) << m;
    EXPECT_NEAR(js["p_one_sided"].get<double>(), t->p_one_sided, 1e-6) << m;
  }
  auto both = [&](const std::string& m) {
    std::vector<double> v = pp[m]["manual"];
    v.insert(v.end(), pp[m]["automated"].begin(), pp[m]["automated"].end());
    return v;
  };
  const auto t12 = PairedTTestGreater(both("one_step"), both("two_step"));
  ASSERT_TRUE(t12);
  EXPECT_NEAR((*summary_)["t_tests"]["one_step_gt_two_step"]["t"].get<double>(), t12->t, 1e-5);
  const auto [cm, cs] = MeanSd(both("ray_map"));
  EXPECT_NEAR((*summary_)["methods"]["ray_map"]["combined"]["mean_mm"].get<double>(), cm, 1e-6);
  EXPECT_NEAR((*summary_)["methods"]["ray_map"]["combined"]["sd_mm"].get<double>(), cs, 1e-6);

  const auto depth = ReadCsv(*dir_ / "depth_test.csv");
  ASSERT_EQ(depth.size(), 6u);  // 2 participants x 3 depths
  std::vector<double> d;
  for (const auto& r : depth) d.push_back(std::stod(r[2]));
  const auto [dm, ds] = MeanSd(d);
  EXPECT_NEAR((*summary_)["depth_test"]["mean_mm"].get<double>(), dm, 1e-6);
  EXPECT_NEAR((*summary_)["depth_test"]["sd_mm"].get<double>(), ds, 1e-6);
}

TEST(Gaze3dStudy, SameSeedSameResult) {
  Gaze3dStudyOptions o;
  o.participants = 1;
  o.seed = 9;
  o.samples_per_target = 4;
  // Fewer renders (test time): 6 checkerboard views, 6 hand-eye positions per arm, the 3D
  // calibration through the hand-eye (no renders at the calibration holds), no figures.
  o.scene_images = false;
  o.checkerboard_depths = 1;
  o.hand_eye_positions = 6;
  o.calibration_tool_source = "hand_eye";
  o.all_hand_eye_conditions = false;
  const auto a = RunGaze3dStudyInMemory(o), b = RunGaze3dStudyInMemory(o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i)
    EXPECT_EQ(a.samples[i].estimate_mm, b.samples[i].estimate_mm);
  EXPECT_EQ(a.hand_eye[1].transform_error_mm, b.hand_eye[1].transform_error_mm);
  EXPECT_EQ(a.hand_eye[0].tip.mean_px, b.hand_eye[0].tip.mean_px);
  o.seed = 10;
  const auto c = RunGaze3dStudyInMemory(o);
  EXPECT_NE(a.depth_test[0].error_mm, c.depth_test[0].error_mm);
}

TEST(Gaze3dStudyConfig, MissingFieldIsNamed) {
  const std::string yaml =
      "samples_per_target: 30\n"
      "calibration_board_mm: [[0, 0, 80], [5, 0, 90], [0, 5, 70]]\n"
      "test_board_mm: [[0, 0, 80], [5, 0, 90], [0, 5, 70]]\n"
      "manual: {placement_sd_mm: 1.0, tool_tremor_sd_mm: 0.1}\n";
  try {
    Gaze3dStudyConfig::FromConfig(ConfigNode::LoadString(yaml, "study.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("head_shift_pg_sd_px"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace purkinje::eval
