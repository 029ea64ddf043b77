#include "eval/gaze3d/gaze3d_study.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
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

HandEyeFigure RunHandEye(RenderedEndoscope& view, const StereoRig& rig_cal,
                         const sim::PsmKinematics& psm, const Eigen::Isometry3d& T_true,
                         const Gaze3dStudyConfig& cfg, const ToolTipDetectorParams& detector,
                         const ToolJointLocalizerParams& joint, TipLocalisation condition,
                         unsigned seed, Eigen::Isometry3d* T_est) {
  RenderedHandEyeOptions ho;
  ho.positions = cfg.hand_eye_positions;
  ho.max_renders = cfg.hand_eye_max_renders;
  ho.min_depth_mm = cfg.hand_eye_min_depth_mm;
  ho.max_depth_mm = cfg.hand_eye_max_depth_mm;
  ho.localisation = condition;
  ho.joint = joint;
  ho.annotator_sd_px = cfg.annotator_sd_px;
  ho.fit.huber_px = cfg.hand_eye_huber_px;
  if (condition != TipLocalisation::kBead) {
    ho.min_jaw_view_angle_deg = cfg.joint_min_view_angle_deg;
    ho.max_jaw_view_angle_deg = cfg.joint_max_view_angle_deg;
  }
  std::string why;
  const auto res = RunRenderedHandEye(view, rig_cal, psm, T_true, ho, detector, seed, &why);
  if (!res) throw std::runtime_error(std::string("hand-eye (") + ToString(condition) + "): " + why);
  HandEyeFigure f;
  f.condition = ToString(condition);
  f.positions = res->fit.used;
  f.renders = res->renders;
  f.tip = res->tip;
  f.transform_error_mm = res->transform_error_mm;
  f.max_transform_error_mm = res->max_transform_error_mm;
  f.residual_mm = res->fit.mean_error_mm;
  f.rms_reprojection_px = res->fit.rms_reprojection_px;
  for (const auto& o : res->observations) {
    if (o.found) continue;
    if (condition == TipLocalisation::kBead) {
      for (auto fl : {o.failure_left, o.failure_right})
        if (fl != ToolTipFailure::kNone) ++f.failures[ToString(fl)];
    } else if (condition == TipLocalisation::kMarkerFree) {
      for (auto fl : {o.joint_failure_left, o.joint_failure_right})
        if (fl != ToolJointFailure::kNone) ++f.failures[ToString(fl)];
    } else {
      ++f.failures["hidden_or_outside"];
    }
  }
  *T_est = res->fit.T_endoscope_from_psm;
  return f;
}

// Manual test boards (4.3): the participant drives the tool to each label; see study.yaml
// `manual` for the model (placement error, tremor during the hold, head shift between holds).
std::vector<FixationSamples> ManualBoard(const SyntheticParticipant& who,
                                         const std::vector<Eigen::Vector3d>& targets,
                                         const Gaze3dStudyConfig& cfg, int samples,
                                         std::mt19937& rng) {
  // (sd floored at 1e-12: std::normal_distribution needs sd > 0; the same draws are taken
  // whatever the sd, so conditions stay paired.)
  std::normal_distribution<double> place(0.0, std::max(1e-12, cfg.manual_placement_sd_mm)),
      tremor(0.0, std::max(1e-12, cfg.manual_tool_tremor_sd_mm)),
      head(0.0, std::max(1e-12, cfg.manual_head_shift_pg_sd_px)),
      scatter(0.0, std::max(1e-12, who.population().depth_scatter_sd_mm));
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
// `rig` is the tracker's (calibrated) rig; `cal_tool[t]` the tracker's position of the tool at
// calibration target t (nullopt: the tip was not found, the target is left out). Per-target
// mean estimates of each method are returned in *target_means (for the figure-5.3 views).
std::map<std::string, double> EvaluateSession(
    const StereoRig& rig, const Gaze3dConfig& g3, const Gaze3dSession& s,
    const std::vector<std::optional<Eigen::Vector3d>>& cal_tool_tracker, double depth_bias_mm,
    int participant, const std::string& test, Gaze3dStudyResult* out,
    std::map<std::string, std::vector<Eigen::Vector3d>>* target_means) {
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
  // Every method calibrates against the same tracker-side tool positions (never the truth).
  std::vector<Eigen::Vector3d> cal_tool;
  for (size_t t = 0; t < s.calibration.size(); ++t) {
    if (!cal_tool_tracker[t]) continue;
    for (const auto& pg : Smooth(s.calibration[t].pg, window)) {
      cal_pg.push_back(pg);
      cal_pog.push_back(pog2d(pg));
      cal_tool.push_back(*cal_tool_tracker[t]);
    }
  }
  std::string why;
  const auto two = CalibrateTwoStep(cal_pog, cal_tool, g3, &why);
  if (!two) throw std::runtime_error("two-step calibration failed: " + why);
  const auto one = CalibrateOneStep(rig, cal_pg, cal_tool, g3, &why);
  if (!one) throw std::runtime_error("one-step calibration failed: " + why);
  const auto ray = RayGazeEstimator::Calibrate(rig, cal_pog, cal_tool, g3, &why);
  if (!ray) throw std::runtime_error("ray estimator calibration failed: " + why);
  const auto ray_dt = RayGazeEstimator::Calibrate(rig, cal_pog, cal_tool, g3, &why, depth_bias_mm);
  if (!ray_dt) throw std::runtime_error("ray estimator (depth test) calibration failed: " + why);
  const ThesisGaze3dEstimator two_est(rig, g3, two->depth), one_est(rig, g3, one->depth);

  std::map<std::string, double> sum;
  std::map<std::string, int> count;
  for (const auto& m : Gaze3dMethods())
    (*target_means)[m].assign(s.test.size(), Eigen::Vector3d::Zero());
  for (size_t t = 0; t < s.test.size(); ++t) {
    const auto& f = s.test[t];
    std::map<std::string, int> n_t;
    const auto smooth = Smooth(f.pg, window);
    for (size_t k = 0; k < smooth.size(); ++k) {
      const auto& pg = smooth[k];
      const std::optional<Gaze3dEstimate> est[4] = {
          one_est.Estimate(one->Pog(pg)), two_est.Estimate(pog2d(pg)), ray->Estimate(pog2d(pg)),
          ray_dt->Estimate(pog2d(pg))};
      for (int m = 0; m < 4; ++m) {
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
        (*target_means)[method][t] += r.estimate_mm;
        ++n_t[method];
      }
    }
    for (const auto& m : Gaze3dMethods())
      if (n_t[m] > 0) (*target_means)[m][t] /= n_t[m];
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

// A figure-5.3-like view: the left endoscope image (what the left console screen shows) with
// the tool held at the centre target of the test board and the board behind; every test
// target's truth (white cross) and each method's mean estimate over its samples (circles),
// projected through the true endoscope, with a legend.
cv::Mat DrawGazeScene(RenderedEndoscope& view, const StereoRig& truth,
                      const std::vector<FixationSamples>& test,
                      const std::map<std::string, std::vector<Eigen::Vector3d>>& target_means,
                      const Eigen::Vector3d& rcm, const std::string& title, std::mt19937& rng) {
  const size_t shown = test.size() / 2;
  sim::StereoFrame f =
      view.RenderTool(ToolPoseTowards(test[shown].p_tool_endoscope_mm, rcm), true, rng);
  cv::Mat img;
  cv::resize(f.left_bgr, img, cv::Size(), 1.5, 1.5, cv::INTER_CUBIC);
  auto px = [&](const Eigen::Vector3d& p) -> std::optional<cv::Point> {
    const auto uv = truth.ProjectLeft(p);
    if (!uv) return std::nullopt;
    return cv::Point(static_cast<int>(std::lround(1.5 * uv->x() + 0.25)),
                     static_cast<int>(std::lround(1.5 * uv->y() + 0.25)));
  };
  const std::map<std::string, cv::Scalar> colour = {{"one_step", cv::Scalar(60, 60, 255)},
                                                    {"two_step", cv::Scalar(255, 160, 40)},
                                                    {"ray_map", cv::Scalar(0, 230, 255)},
                                                    {"ray_map_dt", cv::Scalar(255, 80, 255)}};
  for (size_t t = 0; t < test.size(); ++t) {
    const auto c = px(test[t].p_tool_endoscope_mm);
    if (!c) continue;
    const int arm = t == shown ? 9 : 6;
    cv::line(img, *c - cv::Point(arm, 0), *c + cv::Point(arm, 0), cv::Scalar(255, 255, 255), 2);
    cv::line(img, *c - cv::Point(0, arm), *c + cv::Point(0, arm), cv::Scalar(255, 255, 255), 2);
    for (const auto& m : Gaze3dMethods()) {
      const auto e = px(target_means.at(m)[t]);
      if (!e) continue;
      cv::line(img, *c, *e, colour.at(m), 1, cv::LINE_AA);
      cv::circle(img, *e, t == shown ? 8 : 5, colour.at(m), 2, cv::LINE_AA);
    }
  }
  int y = 24;
  cv::putText(img, title + " test: truth (+) and mean estimates", cv::Point(10, y),
              cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  for (const auto& m : Gaze3dMethods()) {
    y += 22;
    cv::circle(img, cv::Point(18, y - 5), 6, colour.at(m), 2, cv::LINE_AA);
    const auto d = (target_means.at(m)[shown] - test[shown].p_tool_endoscope_mm).norm();
    cv::putText(img, fmt::format("{}: {:.1f} mm at the held target", m, d), cv::Point(32, y),
                cv::FONT_HERSHEY_SIMPLEX, 0.55, colour.at(m), 1, cv::LINE_AA);
  }
  return img;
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
  c.hand_eye_max_renders =
      static_cast<int>(h.Checked(h.Get<int>("max_renders"), c.hand_eye_positions, 100000));
  const auto range = h["depth_range_mm"].AsNumbers(2);
  c.hand_eye_min_depth_mm = h.Checked(range[0], 1, 1000);
  c.hand_eye_max_depth_mm = h.Checked(range[1], c.hand_eye_min_depth_mm, 1000);
  {
    const ConfigNode conds = h["conditions"];
    if (!conds.IsSequence() || conds.Size() == 0) conds.Fail("expected a non-empty list");
    c.hand_eye_conditions.clear();
    for (size_t i = 0; i < conds.Size(); ++i) {
      const std::string name = conds.At(i).As<std::string>();
      const auto t = ParseTipLocalisation(name);
      if (!t) conds.At(i).Fail("expected bead | marker_free | annotator, got '" + name + "'");
      c.hand_eye_conditions.push_back(*t);
    }
    const std::string used = h.Get<std::string>("tip_localisation");
    const auto t = ParseTipLocalisation(used);
    if (!t)
      h["tip_localisation"].Fail("expected bead | marker_free | annotator, got '" + used + "'");
    c.tip_localisation = *t;
    c.annotator_sd_px = h["annotator_sd_px"].Checked(h.Get<double>("annotator_sd_px"), 0, 100);
    const auto ang = h["joint_view_angle_deg"].AsNumbers(2);
    c.joint_min_view_angle_deg = h["joint_view_angle_deg"].Checked(ang[0], 0, 180);
    c.joint_max_view_angle_deg = h["joint_view_angle_deg"].Checked(ang[1], ang[0], 180);
    c.hand_eye_huber_px = h["huber_px"].Checked(h.Get<double>("huber_px"), 0.01, 100);
  }
  c.T_endoscope_from_psm[0] = ReadArmPose(h["psm1"]);
  c.T_endoscope_from_psm[1] = ReadArmPose(h["psm2"]);
  const ConfigNode d = root["depth_test"];
  c.depth_test_depths_mm = d["depths_mm"].AsNumbers();
  for (double z : c.depth_test_depths_mm) d.Checked(z, 10, 300);
  c.depth_test_lateral_offset_mm = d.Checked(d.Get<double>("lateral_offset_mm"), 0, 100);
  c.depth_test_lateral_sd_mm = d.Checked(d.Get<double>("lateral_sd_mm"), 0, 50);
  const ConfigNode rn = root["rendering"];
  c.endoscope_scene = rn.Get<std::string>("endoscope_scene");
  c.tip_detector = rn.Get<std::string>("tip_detector");
  c.joint_localizer = rn.Get<std::string>("joint_localizer");
  c.image_noise_dn = rn.Checked(rn.Get<double>("image_noise_dn"), 0, 50);
  c.checkerboard_depths_mm = rn["checkerboard_depths_mm"].AsNumbers();
  if (c.checkerboard_depths_mm.empty()) rn["checkerboard_depths_mm"].Fail("need at least 1 depth");
  for (double z : c.checkerboard_depths_mm) rn["checkerboard_depths_mm"].Checked(z, 10, 1000);
  c.calibration_tool_source = root.Get<std::string>("calibration_tool_source");
  if (c.calibration_tool_source != "images" && c.calibration_tool_source != "hand_eye")
    root["calibration_tool_source"].Fail("expected images | hand_eye, got '" +
                                         c.calibration_tool_source + "'");
  c.accurate_depth_perception_max_mm =
      root.Checked(root.Get<double>("accurate_depth_perception_max_mm"), 0, 100);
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
  // The true endoscope (what the console screens show and the renderer draws).
  const StereoRig rig = LoadStereoRig(ConfigNode::LoadFile(sc + "/endoscope/stereo_default.yaml"));
  const Gaze3dConfig g3 = Gaze3dConfig::LoadFile(sc + "/gaze3d/default.yaml");
  sim::ParticipantPopulation pop = sim::ParticipantPopulation::FromConfig(
      ConfigNode::LoadFile(sc + "/gaze3d/participants.yaml"));
  // Depth-perception condition: "perfect" removes the participants' depth-perception error
  // (bias and per-target scatter) and nothing else; same seeds, so the runs are paired.
  if (o.depth_perception == "perfect") {
    pop.depth_bias_sd_mm = 0;
    pop.depth_scatter_sd_mm = 0;
  } else if (o.depth_perception != "population") {
    throw std::invalid_argument("--depth-perception must be population or perfect, got '" +
                                o.depth_perception + "'");
  }
  Gaze3dStudyConfig cfg =
      Gaze3dStudyConfig::FromConfig(ConfigNode::LoadFile(sc + "/gaze3d/study.yaml"));
  if (o.samples_per_target > 0) cfg.samples_per_target = o.samples_per_target;
  if (o.hand_eye_positions > 0) cfg.hand_eye_positions = o.hand_eye_positions;
  if (!o.calibration_tool_source.empty()) {
    if (o.calibration_tool_source != "images" && o.calibration_tool_source != "hand_eye")
      throw std::invalid_argument("calibration tool source must be images or hand_eye");
    cfg.calibration_tool_source = o.calibration_tool_source;
  }
  if (o.checkerboard_depths > 0 &&
      o.checkerboard_depths < static_cast<int>(cfg.checkerboard_depths_mm.size()))
    cfg.checkerboard_depths_mm.resize(o.checkerboard_depths);
  const ConfigNode det_root = ConfigNode::LoadFile(sc + "/" + cfg.tip_detector);
  const ToolTipDetectorParams detector =
      ToolTipDetectorParams::FromConfig(det_root["tool_tip_detector"]);
  const ToolJointLocalizerParams joint_params = ToolJointLocalizerParams::FromConfig(
      ConfigNode::LoadFile(sc + "/" + cfg.joint_localizer)["tool_joint_localizer"]);
  if (!o.tip_localisation.empty()) {
    const auto t = ParseTipLocalisation(o.tip_localisation);
    if (!t)
      throw std::invalid_argument(
          "--tip-localisation must be bead, marker_free or annotator, got '" + o.tip_localisation +
          "'");
    cfg.tip_localisation = *t;
  }
  if (!o.all_hand_eye_conditions) cfg.hand_eye_conditions = {cfg.tip_localisation};
  if (std::find(cfg.hand_eye_conditions.begin(), cfg.hand_eye_conditions.end(),
                cfg.tip_localisation) == cfg.hand_eye_conditions.end())
    cfg.hand_eye_conditions.push_back(cfg.tip_localisation);
  // Both arms carry instruments with the same wrist (thesis: large needle driver on PSM 1,
  // pro-grasp on PSM 2); one kinematic file serves.
  const sim::PsmKinematics psm =
      sim::PsmKinematics::LoadFile(sc + "/dvrk/psm_large_needle_driver.yaml");

  Gaze3dStudyResult r;
  r.participants = o.participants;
  r.seed = o.seed;
  r.accurate_depth_perception_max_mm = cfg.accurate_depth_perception_max_mm;
  r.calibration_tool_source = cfg.calibration_tool_source;
  r.tip_localisation = ToString(cfg.tip_localisation);
  r.depth_perception = o.depth_perception;
  std::string why;
  auto view =
      RenderedEndoscope::Create(sc + "/" + cfg.endoscope_scene, rig, cfg.image_noise_dn, &why);
  if (!view) throw std::runtime_error("cannot create the endoscope renderer: " + why);
  r.gl_renderer = view->GlDescription();

  // Endoscope calibration from rendered checkerboard views (3.6.2): the tracker's rig.
  std::mt19937 render_rng(o.seed * 7907u + 3u);
  const auto cal = CalibrateRenderedEndoscope(*view, cfg.checkerboard_depths_mm, render_rng, &why);
  if (!cal) throw std::runtime_error("endoscope calibration from rendered views failed: " + why);
  r.endoscope_calibration = *cal;
  r.renders += cal->result.views_used + cal->result.views_skipped;
  const StereoRig& rig_cal = cal->result.rig;

  // Seeds: one stream per purpose, derived from the study seed.
  // Each condition draws its own positions from the same seed per arm (the joint conditions
  // share theirs: the annotator clicks on the same poses the marker-free localiser sees).
  Eigen::Isometry3d T_est[2];
  for (TipLocalisation cond : cfg.hand_eye_conditions) {
    for (int a = 0; a < 2; ++a) {
      Eigen::Isometry3d T;
      HandEyeFigure f = RunHandEye(*view, rig_cal, psm, cfg.T_endoscope_from_psm[a], cfg, detector,
                                   joint_params, cond, o.seed * 7919u + 11u * a, &T);
      r.renders += f.renders;
      if (cond == cfg.tip_localisation) {
        r.hand_eye[a] = f;
        T_est[a] = T;
      }
      r.hand_eye_conditions[ToString(cond)].push_back(f);
    }
  }
  // Maps a true endoscope-frame point to where the tracker believes it is through arm a.
  Eigen::Isometry3d T_est_from_true[2];
  for (int a = 0; a < 2; ++a) T_est_from_true[a] = T_est[a] * cfg.T_endoscope_from_psm[a].inverse();
  const Eigen::Vector3d rcm1 = cfg.T_endoscope_from_psm[0].translation();

  // The tracker's tool position at each calibration target of a session.
  std::vector<TipObservation> cal_tips;
  // Noise-free renders of the automated test's preset positions (the same for everyone).
  std::map<std::pair<double, std::pair<double, double>>, sim::StereoFrame> preset_frames;
  auto tracker_tools = [&](const std::vector<FixationSamples>& board, bool preset,
                           std::mt19937& rng) {
    std::vector<std::optional<Eigen::Vector3d>> out;
    for (const auto& f : board) {
      const Eigen::Vector3d& p = f.p_tool_endoscope_mm;
      if (cfg.calibration_tool_source == "hand_eye") {
        out.push_back(T_est_from_true[0] * p);
        continue;
      }
      sim::StereoFrame frame;
      if (preset) {
        const auto key = std::make_pair(p.x(), std::make_pair(p.y(), p.z()));
        auto it = preset_frames.find(key);
        if (it == preset_frames.end()) {
          it = preset_frames.emplace(key, view->RenderToolClean(ToolPoseTowards(p, rcm1), false))
                   .first;
          ++r.renders;
        }
        frame = view->WithNoise(it->second, rng);
      } else {
        frame = view->RenderTool(ToolPoseTowards(p, rcm1), false, rng);
        ++r.renders;
      }
      cal_tips.push_back(LocateTip(*view, frame, f.p_tool_endoscope_mm, detector, rig_cal));
      out.push_back(cal_tips.back().p_triangulated_mm);
      if (!out.back()) ++r.calibration_targets_skipped;
    }
    return out;
  };

  sim::Gaze3dSessionOptions sopt;
  sopt.samples_per_target = cfg.samples_per_target;
  for (int i = 0; i < o.participants; ++i) {
    const unsigned pseed = o.seed * 1000003u + 17u * static_cast<unsigned>(i);
    const SyntheticParticipant who = SyntheticParticipant::Sample(pop, rig, pseed);
    std::mt19937 rng(pseed + 5u);
    std::mt19937 img_rng(pseed + 7u);

    // Depth-perception test (4.6): plate end at each depth; PSM 1 placed at the perceived
    // depth (participant bias + scatter along the line of sight) with a lateral hand error.
    std::normal_distribution<double> scatter(0.0, std::max(1e-12, pop.depth_scatter_sd_mm)),
        lateral(0.0, std::max(1e-12, cfg.depth_test_lateral_sd_mm));
    double depth_sum = 0, bias_sum = 0;
    for (double z : cfg.depth_test_depths_mm) {
      const Eigen::Vector3d plate(cfg.depth_test_lateral_offset_mm, 0.0, z);
      const Eigen::Vector3d c = 0.5 * rig.RightCentreMm();
      const Eigen::Vector3d v = (plate - c).normalized();
      const double dz = who.depth_bias_mm() + scatter(rng);
      const Eigen::Vector3d tip = plate + dz * v + Eigen::Vector3d(lateral(rng), lateral(rng), 0);
      // eq 4.2 / 4.3 are evaluated from each arm's kinematics, mapped through its hand-eye.
      const double err = (T_est_from_true[0] * tip - T_est_from_true[1] * plate).norm();
      r.depth_test.push_back({i, z, err});
      depth_sum += err;
      // Signed depth-perception error as the tracker sees it: the tip's offset from the plate
      // end along the (calibrated) line of sight from the cameras' midpoint.
      const Eigen::Vector3d plate_est = T_est_from_true[1] * plate;
      const Eigen::Vector3d sight = (plate_est - 0.5 * rig_cal.RightCentreMm()).normalized();
      bias_sum += (T_est_from_true[0] * tip - plate_est).dot(sight);
    }
    r.depth_bias_estimate_mm.push_back(bias_sum / cfg.depth_test_depths_mm.size());
    r.depth_perception_mm.push_back(depth_sum / cfg.depth_test_depths_mm.size());
    r.depth_condition.push_back(r.depth_perception_mm.back() <= cfg.accurate_depth_perception_max_mm
                                    ? "accurate"
                                    : "inaccurate");

    // Automated test: preset trajectory, the tool exactly at the labels (SimulateSession).
    Gaze3dSession autom = sim::SimulateSession(who, rig, cfg.calibration_board_mm,
                                               cfg.test_board_mm, sopt, pseed + 1000u);
    // Manual test: its own 2D calibration (SimulateSession's), then operator-driven boards.
    Gaze3dSession manual = sim::SimulateSession(who, rig, cfg.calibration_board_mm,
                                                cfg.test_board_mm, sopt, pseed + 2000u);
    manual.calibration =
        ManualBoard(who, cfg.calibration_board_mm, cfg, cfg.samples_per_target, rng);
    manual.test = ManualBoard(who, cfg.test_board_mm, cfg, cfg.samples_per_target, rng);

    for (const auto& [test, session] :
         {std::pair<std::string, const Gaze3dSession*>{"manual", &manual},
          std::pair<std::string, const Gaze3dSession*>{"automated", &autom}}) {
      const auto tools = tracker_tools(session->calibration, test == "automated", img_rng);
      std::map<std::string, std::vector<Eigen::Vector3d>> target_means;
      const auto mean =
          EvaluateSession(rig_cal, g3, *session, tools, r.depth_bias_estimate_mm.back(), i, test,
                          &r, &target_means);
      for (const auto& [method, e] : mean) r.per_participant_mm[method][test].push_back(e);
      if (o.scene_images && i == 0) {
        r.scene_images.emplace_back(
            "fig_5_3_" + test,
            DrawGazeScene(*view, rig, session->test, target_means, rcm1, test, img_rng));
        ++r.renders;
      }
    }
  }
  r.tip_calibration_positions = SummariseTipErrors(cal_tips);

  // Paired one-sided t-tests (4.7).
  auto& pp = r.per_participant_mm;
  for (const auto& m : Gaze3dMethods())
    r.t_tests[m + "_manual_gt_automated"] = PairedTTestGreater(pp[m]["manual"], pp[m]["automated"]);
  auto both = [&](const std::string& m) { return Concat(pp[m]["manual"], pp[m]["automated"]); };
  r.t_tests["one_step_gt_two_step"] = PairedTTestGreater(both("one_step"), both("two_step"));
  r.t_tests["two_step_gt_ray_map"] = PairedTTestGreater(both("two_step"), both("ray_map"));
  r.t_tests["one_step_gt_ray_map"] = PairedTTestGreater(both("one_step"), both("ray_map"));
  r.t_tests["two_step_gt_ray_map_dt"] = PairedTTestGreater(both("two_step"), both("ray_map_dt"));
  r.t_tests["one_step_gt_ray_map_dt"] = PairedTTestGreater(both("one_step"), both("ray_map_dt"));
  r.t_tests["ray_map_gt_ray_map_dt"] = PairedTTestGreater(both("ray_map"), both("ray_map_dt"));
  return r;
}

}  // namespace purkinje::eval
