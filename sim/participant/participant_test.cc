#include "sim/participant/participant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace purkinje::sim {
namespace {

std::string DefaultPopulationPath() {
  // Appended step by step: GCC 12 warns (-Warray-bounds, a false positive) on the one-liner.
  std::string path = PURKINJE_SOURCE_DIR;
  path += "/";
  path += kDefaultPopulationFile;
  return path;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  return text.replace(at, from.size(), to);
}

// Thin-lens power (D) of a SpectacleLens from its signed radii (light going eye -> world).
double LensPowerDiopters(const SpectacleLens& s) {
  const double n = s.refractive_index;
  const double f1 = s.back_radius_mm == 0 ? 0.0 : 1000.0 * (n - 1.0) / s.back_radius_mm;
  const double f2 = s.front_radius_mm == 0 ? 0.0 : 1000.0 * (1.0 - n) / s.front_radius_mm;
  return f1 + f2;
}

TEST(PopulationModel, SameSeedSameParticipantIndependentOfCount) {
  const PopulationModel pop = PopulationModel::LoadFile(DefaultPopulationPath());
  const auto many = pop.SampleMany(42, 5);
  ASSERT_EQ(many.size(), 5u);
  EXPECT_EQ(ParticipantToJson(many[3]).dump(), ParticipantToJson(pop.Sample(42, 3)).dump());
  EXPECT_NE(ParticipantToJson(many[3]).dump(), ParticipantToJson(many[2]).dump());
  EXPECT_NE(ParticipantToJson(pop.Sample(43, 3)).dump(), ParticipantToJson(many[3]).dump());
  EXPECT_NE(many[0].left_eye.texture_seed, many[0].right_eye.texture_seed);
}

TEST(PopulationModel, DistributionsMatchTheFile) {
  const PopulationModel pop = PopulationModel::LoadFile(DefaultPopulationPath());
  const int n = 2000;
  int glasses = 0;
  double cornea_sum = 0, kappa_diff_sq = 0, power_sum = 0, latency_sum = 0, blink_sum = 0;
  int power_count = 0;
  for (const Participant& p : pop.SampleMany(7, n)) {
    cornea_sum += p.left_eye.cornea_radius_mm;
    const double dk = p.left_eye.kappa_horizontal_deg - p.right_eye.kappa_horizontal_deg;
    kappa_diff_sq += dk * dk;
    latency_sum += p.behaviour.saccade.latency_mean_s;
    blink_sum += p.behaviour.blink.rate_per_min;
    // Everything stays inside the configured bounds.
    for (EyeSide side : {EyeSide::kLeft, EyeSide::kRight}) {
      const EyeAnatomy& e = p.eye(side);
      ASSERT_GE(e.cornea_radius_mm, 7.0);
      ASSERT_LE(e.cornea_radius_mm, 8.7);
      ASSERT_GE(e.kappa_horizontal_deg, 2.0);
      ASSERT_LE(e.kappa_horizontal_deg, 8.0);
      ASSERT_GE(e.lid_aperture_mm, 7.0);
      ASSERT_GE(p.pupil_diameter_mm(side), 2.5);
      ASSERT_LE(p.pupil_diameter_mm(side), 7.0);
      ASSERT_EQ(e.spectacles.has_value(), p.wears_spectacles());  // glasses cover both eyes
    }
    ASSERT_GE(p.behaviour.blink.rate_per_min, 10.0);
    ASSERT_LE(p.behaviour.blink.rate_per_min, 20.0);
    ASSERT_FALSE(p.behaviour.saccade.main_sequence.Validate().has_value());
    if (p.wears_spectacles()) {
      ++glasses;
      const double power = LensPowerDiopters(*p.left_eye.spectacles);
      ASSERT_GE(power, -8.0 - 1e-9);
      ASSERT_LE(power, 4.0 + 1e-9);
      power_sum += power;
      ++power_count;
      // Front surface convex towards the world (centre of curvature on the eye side).
      ASSERT_LT(p.left_eye.spectacles->front_radius_mm, 0.0);
    }
  }
  EXPECT_NEAR(glasses / double(n), 0.8, 0.03);  // thesis: 4 of 5 wore glasses
  EXPECT_NEAR(cornea_sum / n, 7.8, 0.03);
  // Per-eye kappa deviation eye_sd 0.4 -> sd of the difference about sqrt(2) * 0.4.
  EXPECT_NEAR(std::sqrt(kappa_diff_sq / n), std::sqrt(2.0) * 0.4, 0.06);
  EXPECT_NEAR(power_sum / power_count, -2.0, 0.2);
  EXPECT_NEAR(latency_sum / n, 0.20, 0.005);
  EXPECT_NEAR(blink_sum / n, 15.0, 0.3);
}

// Independent draws of eyeball radius, cornea radius and cornea distance once gave participant
// 1 of seed 1 a sclera 1.1 mm beyond the limbus: it hid the iris edge and every glint. Every
// sampled eye now has its sclera meeting the cornea at or inside the limbus, and the corneal apex
// in front of the sclera.
TEST(PopulationModel, ScleraNeverCoversTheCornea) {
  const PopulationModel pop = PopulationModel::LoadFile(DefaultPopulationPath());
  int capped = 0;
  for (const Participant& p : pop.SampleMany(1, 500))
    for (const EyeAnatomy* a : {&p.left_eye, &p.right_eye}) {
      EXPECT_LE(a->eyeball_radius_mm, MaxScleraRadiusMm(*a) + 1e-12);
      EXPECT_GT(a->cornea_center_to_rotation_mm + a->cornea_radius_mm, a->eyeball_radius_mm);
      capped += a->eyeball_radius_mm == MaxScleraRadiusMm(*a);
    }
  EXPECT_GT(capped, 0);  // the cap is active for part of the population
  // The nominal eye (d 5.0, Rc 7.8, iris 5.9 mm) allows an 11.7 mm sclera.
  EyeAnatomy nominal;
  nominal.cornea_center_to_rotation_mm = 5.0;
  nominal.cornea_radius_mm = 7.8;
  nominal.iris_radius_mm = 5.9;
  EXPECT_NEAR(MaxScleraRadiusMm(nominal), 11.70, 0.01);
}

TEST(PopulationModel, SpectacleFractionIsAParameter) {
  const std::string text =
      Replace(ReadText(DefaultPopulationPath()), "fraction: 0.8", "fraction: 0.0");
  const PopulationModel pop = PopulationModel::FromConfig(ConfigNode::LoadString(text, "p.yaml"));
  for (const Participant& p : pop.SampleMany(1, 200)) ASSERT_FALSE(p.wears_spectacles());
}

TEST(PopulationModel, StaticEyeOffsetFollowsIpd) {
  Participant p;
  p.interpupillary_distance_mm = 67;
  p.seating_offset_mm = Eigen::Vector3d(0.5, -1, 2);
  EXPECT_TRUE(p.StaticEyeOffsetMm(EyeSide::kLeft, 63).isApprox(Eigen::Vector3d(-1.5, -1, 2)));
  EXPECT_TRUE(p.StaticEyeOffsetMm(EyeSide::kRight, 63).isApprox(Eigen::Vector3d(2.5, -1, 2)));
}

TEST(PopulationModel, BadFilesNameFieldAndLine) {
  const std::string good = ReadText(DefaultPopulationPath());
  auto expect_error = [](const std::string& text, const std::string& field) {
    try {
      PopulationModel::FromConfig(ConfigNode::LoadString(text, "pop.yaml"));
      ADD_FAILURE() << "expected ConfigError for " << field;
    } catch (const ConfigError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(field), std::string::npos) << msg;
      EXPECT_NE(msg.find("pop.yaml:"), std::string::npos) << msg;
    }
  };
  expect_error(Replace(good, "cornea_radius_mm: {mean: 7.8", "cornea_radius_mm: {mean: abc"),
               "anatomy.cornea_radius_mm.mean");
  expect_error(Replace(good, "{mean: 7.8, sd: 0.25, min: 7.0", "{mean: 7.8, sd: 0.25, min: 7.9"),
               "anatomy.cornea_radius_mm.mean");
  expect_error(Replace(good, "fraction: 0.8", "fraction: 1.8"), "spectacles.fraction");
  expect_error(Replace(good, "amplitude_constant_deg: 7.0", "amplitude_constant_deg: 15.0"),
               "behaviour.saccade.amplitude_constant_deg");
  expect_error(Replace(good, "latency_range_s: [0.10, 0.30]", "latency_range_s: [0.30, 0.10]"),
               "behaviour.saccade.latency_range_s");
  expect_error(Replace(good, "iris_albedo: {min: 0.25, max: 0.60", "iris_albedo: {max: 0.60"),
               "anatomy.iris_albedo");
}

}  // namespace
}  // namespace purkinje::sim
