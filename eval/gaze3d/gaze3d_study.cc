#include "eval/gaze3d/gaze3d_study.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "core/calib/hand_eye_calibration.h"
#include "core/gaze3d/gaze3d_config.h"
#include "core/gaze3d/gaze3d_estimator.h"
#include "core/gaze3d/one_step_calibration.h"
#include "core/gaze3d/quadratic_pg_map.h"
#include "core/gaze3d/ray_gaze_estimator.h"
#include "core/gaze3d/two_step_calibration.h"
#include "core/stereo/stereo_rig.h"
#include "sim/dvrk/psm_kinematics.h"
#include "sim/gaze3d/synthetic_participant.h"

namespace purkinje::eval {
namespace {

using sim::FixationSamples;
using sim::Gaze3dSession;
using sim::SyntheticParticipant;

std::vector<Eigen::Vector3d> ReadPoints(const ConfigNode& list) {
  if (!list.IsSequence()) throw ConfigError(list.Where() + ": expected a list of [x, y, z]");
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < list.Size(); ++i) {
    const auto v = list.At(i).AsNumbers(3);
    out.emplace_back(v[0], v[1], v[2]);
  }
  if (out.size() < 3) throw ConfigError(list.Where() + ": need at least 3 positions");
  return out;
}

Eigen::Isometry3d ReadArmPose(const ConfigNode& n) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(n.Get<double>("rotation_x_rad"), Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(n.Get<double>("rotation_y_rad"), Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  const auto t = n["translation_mm"].AsNumbers(3);
  T.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return T;
}

// Moving average over the last `window` PG samples of one fixation (the disparity filter window
// of scenes/gaze3d/default.yaml, 3.6.6), applied identically for every method.
std::vector<StereoPgVectors> Smooth(const std::vector<StereoPgVectors>& pg, int window) {
  std::vector<StereoPgVectors> out;
  std::deque<StereoPgVectors> w;
  for (const auto& s : pg) {
    w.push_back(s);
    if (static_cast<int>(w.size()) > window) w.pop_front();
    StereoPgVectors m;
    for (const auto& v : w) {
      m.left_px += v.left_px / static_cast<double>(w.size());
      m.right_px += v.right_px / static_cast<double>(w.size());
    }
    out.push_back(m);
  }
  return out;
}

// Hand-eye calibration of one PSM (3.6.3): the tool's last distal joint (the thesis' tool point)
// at `positions` random joint states that put it 60-120 mm in front of the endoscope and inside
// both images, located in both images with Gaussian noise.
HandEyeFigure RunHandEye(const StereoRig& rig, const sim::PsmKinematics& psm,
                         const Eigen::Isometry3d& T_true, const Gaze3dStudyConfig& cfg,
                         unsigned seed, Eigen::Isometry3d* T_est) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> yaw(-0.5, 0.5), pitch(-0.5, 0.5), ins(80, 200),
      wrist(-0.6, 0.6);
  std::normal_distribution<double> n(0.0, cfg.hand_eye_tip_noise_px);
  std::vector<HandEyeObservation> obs;
  for (int tries = 0; static_cast<int>(obs.size()) < cfg.hand_eye_positions && tries < 100000;
       ++tries) {
    sim::PsmJoints q;
    q.yaw_rad = yaw(rng);
    q.pitch_rad = pitch(rng);
    q.insertion_mm = ins(rng);
    q.roll_rad = wrist(rng);
    q.wrist_pitch_rad = wrist(rng);
    q.wrist_yaw_rad = wrist(rng);
    if (!psm.WithinLimits(q)) continue;
    const Eigen::Vector3d p_psm = psm.RcmFromWrist(q).translation();
    const Eigen::Vector3d p_endo = T_true * p_psm;
    if (p_endo.z() < cfg.hand_eye_min_depth_mm || p_endo.z() > cfg.hand_eye_max_depth_mm) continue;
    const auto ul = rig.ProjectLeft(p_endo), ur = rig.ProjectRight(p_endo);
    if (!ul || !ur || !rig.left.Contains(*ul) || !rig.right.Contains(*ur)) continue;
    HandEyeObservation o;
    o.p_psm_mm = p_psm;
    o.uv_left_px = *ul + Eigen::Vector2d(n(rng), n(rng));
    o.uv_right_px = *ur + Eigen::Vector2d(n(rng), n(rng));
    obs.push_back(o);
  }
  if (static_cast<int>(obs.size()) < cfg.hand_eye_positions)
    throw std::runtime_error("hand-eye: could not place the tool at enough positions in view");
  const auto res = CalibrateHandEye(rig, obs);
  if (!res) throw std::runtime_error("hand-eye calibration failed");
  HandEyeFigure f;
  f.positions = static_cast<int>(obs.size());
  f.tip_noise_px = cfg.hand_eye_tip_noise_px;
  for (const auto& o : obs)
    f.transform_error_mm +=
        (res->T_endoscope_from_psm * o.p_psm_mm - T_true * o.p_psm_mm).norm() / obs.size();
  f.residual_mm = res->mean_error_mm;
  f.rms_reprojection_px = res->rms_reprojection_px;
  *T_est = res->T_endoscope_from_psm;
  return f;
}

// Manual test boards (4.3): the participant drives the tool to each label; see study.yaml
// `manual` for the model (placement error, tremor during the hold, head shift between holds).
std::vector<FixationSamples> ManualBoard(const SyntheticParticipant& who,
                                         const std::vector<Eigen::Vector3d>& targets,
                                         const Gaze3dStudyConfig& cfg, int samples,
                                         std::mt19937& rng) {
  std::normal_distribution<double> place(0.0, cfg.manual_placement_sd_mm),
      tremor(0.0, cfg.manual_tool_tremor_sd_mm), head(0.0, cfg.manual_head_shift_pg_sd_px),
      scatter(0.0, who.population().depth_scatter_sd_mm);
  std::vector<FixationSamples> out;
  for (const auto& label : targets) {
    FixationSamples f;
    f.p_tool_endoscope_mm = label + Eigen::Vector3d(place(rng), place(rng), place(rng));
    const Eigen::Vector2d head_pg(head(rng), head(rng));  // shifts both eyes' PG alike
    const double depth_error = who.depth_bias_mm() + scatter(rng);
    for (int k = 0; k < samples; ++k) {
      const Eigen::Vector3d p =
          f.p_tool_endoscope_mm + Eigen::Vector3d(tremor(rng), tremor(rng), tremor(rng));
      StereoPgVectors pg = who.Measure(who.LookAt(p, depth_error, rng), rng, true);
      pg.left_px += head_pg;
      pg.right_px += head_pg;
      f.pg.push_back(pg);
    }
    out.push_back(f);
  }
  return out;
}

// One participant's test (manual or automated): fit the three methods on the calibration board
// and evaluate them on the test board; appends the sample rows, returns per-method mean errors.
std::map<std::string, double> EvaluateSession(const StereoRig& rig, const Gaze3dConfig& g3,
                                              const Gaze3dSession& s, int participant,
                                              const std::string& test, Gaze3dStudyResult* out) {
  const int window = g3.disparity_window;
  std::vector<Eigen::Vector2d> gl, gr, tl;
  for (size_t t = 0; t < s.calib2d_targets_px.size(); ++t)
    for (const auto& pg : Smooth(s.calib2d_pg[t], window)) {
      gl.push_back(pg.left_px);
      gr.push_back(pg.right_px);
      tl.push_back(s.calib2d_targets_px[t]);
    }
  const auto map_l = QuadraticPgMap::Fit(gl, tl), map_r = QuadraticPgMap::Fit(gr, tl);
  if (!map_l || !map_r)
    throw std::runtime_error(
        fmt::format("participant {} {}: 2D calibration failed", participant, test));
  auto pog2d = [&](const StereoPgVectors& pg) {
    return StereoPog{map_l->Apply(pg.left_px), map_r->Apply(pg.right_px)};
  };
  std::vector<StereoPog> cal_pog;
  std::vector<StereoPgVectors> cal_pg;
  std::vector<Eigen::Vector3d> cal_tool, cal_tool_handeye;
  for (const auto& f : s.calibration)
    for (const auto& pg : Smooth(f.pg, window)) {
      cal_pg.push_back(pg);
      cal_pog.push_back(pog2d(pg));
      cal_tool.push_back(f.p_tool_endoscope_mm);
      // The one-step calibration sees the tip through the calibrated hand-eye transform.
      cal_tool_handeye.push_back(s.T_endoscope_est_from_true * f.p_tool_endoscope_mm);
    }
  std::string why;
  const auto two = CalibrateTwoStep(cal_pog, cal_tool, g3, &why);
  if (!two) throw std::runtime_error("two-step calibration failed: " + why);
  const auto one = CalibrateOneStep(rig, cal_pg, cal_tool_handeye, g3, &why);
  if (!one) throw std::runtime_error("one-step calibration failed: " + why);
  const auto ray = RayGazeEstimator::Calibrate(rig, cal_pog, cal_tool, g3, &why);
  if (!ray) throw std::runtime_error("ray estimator calibration failed: " + why);
  const ThesisGaze3dEstimator two_est(rig, g3, two->depth), one_est(rig, g3, one->depth);

  std::map<std::string, double> sum;
  std::map<std::string, int> count;
  for (size_t t = 0; t < s.test.size(); ++t) {
    const auto& f = s.test[t];
    const auto smooth = Smooth(f.pg, window);
    for (size_t k = 0; k < smooth.size(); ++k) {
      const auto& pg = smooth[k];
      const std::optional<Gaze3dEstimate> est[3] = {
          one_est.Estimate(one->Pog(pg)), two_est.Estimate(pog2d(pg)), ray->Estimate(pog2d(pg))};
      for (int m = 0; m < 3; ++m) {
        const std::string& method = Gaze3dMethods()[m];
        if (!est[m]) {
          ++out->invalid_samples;
          continue;
        }
        Gaze3dSampleRow r;
        r.participant = participant;
        r.test = test;
        r.method = method;
        r.target = static_cast<int>(t);
        r.sample = static_cast<int>(k);
        r.truth_mm = f.p_tool_endoscope_mm;
        r.estimate_mm = est[m]->p_endoscope_mm;
        r.error_mm = (r.estimate_mm - r.truth_mm).norm();
        r.depth_clamped = est[m]->depth_clamped;
        out->samples.push_back(r);
        sum[method] += r.error_mm;
        ++count[method];
      }
    }
  }
  std::map<std::string, double> mean;
  for (const auto& method : Gaze3dMethods()) {
    if (count[method] == 0)
      throw std::runtime_error(
          fmt::format("participant {} {}: no valid {} estimate", participant, test, method));
    mean[method] = sum[method] / count[method];
  }
  return mean;
}

std::vector<double> Concat(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c = a;
  c.insert(c.end(), b.begin(), b.end());
  return c;
}

}  // namespace

Gaze3dStudyConfig Gaze3dStudyConfig::FromConfig(const ConfigNode& root) {
  Gaze3dStudyConfig c;
  c.samples_per_target =
      static_cast<int>(root.Checked(root.Get<int>("samples_per_target"), 1, 10000));
  c.calibration_board_mm = ReadPoints(root["calibration_board_mm"]);
  c.test_board_mm = ReadPoints(root["test_board_mm"]);
  const ConfigNode m = root["manual"];
  c.manual_placement_sd_mm = m.Checked(m.Get<double>("placement_sd_mm"), 0, 50);
  c.manual_tool_tremor_sd_mm = m.Checked(m.Get<double>("tool_tremor_sd_mm"), 0, 50);
  c.manual_head_shift_pg_sd_px = m.Checked(m.Get<double>("head_shift_pg_sd_px"), 0, 50);
  const ConfigNode h = root["hand_eye"];
  c.hand_eye_positions = static_cast<int>(h.Checked(h.Get<int>("positions"), 3, 1000));
  c.hand_eye_tip_noise_px = h.Checked(h.Get<double>("tip_noise_px"), 0, 100);
  const auto range = h["depth_range_mm"].AsNumbers(2);
  c.hand_eye_min_depth_mm = h.Checked(range[0], 1, 1000);
  c.hand_eye_max_depth_mm = h.Checked(range[1], c.hand_eye_min_depth_mm, 1000);
  c.T_endoscope_from_psm[0] = ReadArmPose(h["psm1"]);
  c.T_endoscope_from_psm[1] = ReadArmPose(h["psm2"]);
  const ConfigNode d = root["depth_test"];
  c.depth_test_depths_mm = d["depths_mm"].AsNumbers();
  for (double z : c.depth_test_depths_mm) d.Checked(z, 10, 300);
  c.depth_test_lateral_offset_mm = d.Checked(d.Get<double>("lateral_offset_mm"), 0, 100);
  c.depth_test_lateral_sd_mm = d.Checked(d.Get<double>("lateral_sd_mm"), 0, 50);
  return c;
}

std::pair<double, double> MeanSd(const std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  double mean = 0;
  for (double x : v) mean += x / v.size();
  if (v.size() < 2) return {mean, 0.0};
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / (v.size() - 1))};
}

Gaze3dStudyResult RunGaze3dStudyInMemory(const Gaze3dStudyOptions& o) {
  if (o.participants < 1) throw std::invalid_argument("--participants must be at least 1");
  const std::string& sc = o.scenes_dir;
  const StereoRig rig = LoadStereoRig(ConfigNode::LoadFile(sc + "/endoscope/stereo_default.yaml"));
  const Gaze3dConfig g3 = Gaze3dConfig::LoadFile(sc + "/gaze3d/default.yaml");
  const sim::ParticipantPopulation pop = sim::ParticipantPopulation::FromConfig(
      ConfigNode::LoadFile(sc + "/gaze3d/participants.yaml"));
  Gaze3dStudyConfig cfg =
      Gaze3dStudyConfig::FromConfig(ConfigNode::LoadFile(sc + "/gaze3d/study.yaml"));
  if (o.samples_per_target > 0) cfg.samples_per_target = o.samples_per_target;
  // Both arms carry instruments with the same wrist (thesis: large needle driver on PSM 1,
  // pro-grasp on PSM 2); the hand-eye uses the last distal joint, so one kinematic file serves.
  const sim::PsmKinematics psm =
      sim::PsmKinematics::LoadFile(sc + "/dvrk/psm_large_needle_driver.yaml");

  Gaze3dStudyResult r;
  r.participants = o.participants;
  r.seed = o.seed;
  // Seeds: one stream per purpose, derived from the study seed.
  Eigen::Isometry3d T_est[2];
  for (int a = 0; a < 2; ++a)
    r.hand_eye[a] =
        RunHandEye(rig, psm, cfg.T_endoscope_from_psm[a], cfg, o.seed * 7919u + 11u * a, &T_est[a]);
  // Maps a true endoscope-frame point to where the tracker believes it is through arm a.
  Eigen::Isometry3d T_est_from_true[2];
  for (int a = 0; a < 2; ++a) T_est_from_true[a] = T_est[a] * cfg.T_endoscope_from_psm[a].inverse();

  sim::Gaze3dSessionOptions sopt;
  sopt.samples_per_target = cfg.samples_per_target;
  for (int i = 0; i < o.participants; ++i) {
    const unsigned pseed = o.seed * 1000003u + 17u * static_cast<unsigned>(i);
    const SyntheticParticipant who = SyntheticParticipant::Sample(pop, rig, pseed);
    std::mt19937 rng(pseed + 5u);

    // Depth-perception test (4.6): plate end at each depth; PSM 1 placed at the perceived
    // depth (participant bias + scatter along the line of sight) with a lateral hand error.
    std::normal_distribution<double> scatter(0.0, pop.depth_scatter_sd_mm),
        lateral(0.0, cfg.depth_test_lateral_sd_mm);
    for (double z : cfg.depth_test_depths_mm) {
      const Eigen::Vector3d plate(cfg.depth_test_lateral_offset_mm, 0.0, z);
      const Eigen::Vector3d c = 0.5 * rig.RightCentreMm();
      const Eigen::Vector3d v = (plate - c).normalized();
      const double dz = who.depth_bias_mm() + scatter(rng);
      const Eigen::Vector3d tip = plate + dz * v + Eigen::Vector3d(lateral(rng), lateral(rng), 0);
      // eq 4.2 / 4.3 are evaluated from each arm's kinematics, mapped through its hand-eye.
      const double err = (T_est_from_true[0] * tip - T_est_from_true[1] * plate).norm();
      r.depth_test.push_back({i, z, err});
    }

    // Automated test: preset trajectory, the tool exactly at the labels (SimulateSession).
    Gaze3dSession autom = sim::SimulateSession(who, rig, cfg.calibration_board_mm,
                                               cfg.test_board_mm, sopt, pseed + 1000u);
    autom.T_endoscope_est_from_true = T_est_from_true[0];
    // Manual test: its own 2D calibration (SimulateSession's), then operator-driven boards.
    Gaze3dSession manual = sim::SimulateSession(who, rig, cfg.calibration_board_mm,
                                                cfg.test_board_mm, sopt, pseed + 2000u);
    manual.calibration =
        ManualBoard(who, cfg.calibration_board_mm, cfg, cfg.samples_per_target, rng);
    manual.test = ManualBoard(who, cfg.test_board_mm, cfg, cfg.samples_per_target, rng);
    manual.T_endoscope_est_from_true = T_est_from_true[0];

    for (const auto& [test, session] :
         {std::pair<std::string, const Gaze3dSession*>{"manual", &manual},
          std::pair<std::string, const Gaze3dSession*>{"automated", &autom}}) {
      const auto mean = EvaluateSession(rig, g3, *session, i, test, &r);
      for (const auto& [method, e] : mean) r.per_participant_mm[method][test].push_back(e);
    }
  }

  // Paired one-sided t-tests (4.7).
  auto& pp = r.per_participant_mm;
  for (const auto& m : Gaze3dMethods())
    r.t_tests[m + "_manual_gt_automated"] = PairedTTestGreater(pp[m]["manual"], pp[m]["automated"]);
  auto both = [&](const std::string& m) { return Concat(pp[m]["manual"], pp[m]["automated"]); };
  r.t_tests["one_step_gt_two_step"] = PairedTTestGreater(both("one_step"), both("two_step"));
  r.t_tests["two_step_gt_ray_map"] = PairedTTestGreater(both("two_step"), both("ray_map"));
  r.t_tests["one_step_gt_ray_map"] = PairedTTestGreater(both("one_step"), both("ray_map"));
  return r;
}

}  // namespace purkinje::eval
