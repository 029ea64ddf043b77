#include "sim/gaze3d/synthetic_participant.h"

namespace purkinje::sim {
namespace {

Eigen::Matrix<double, 6, 1> Terms(const Eigen::Vector2d& n) {
  Eigen::Matrix<double, 6, 1> t;
  t << n.x() * n.x(), n.x() * n.y(), n.y() * n.y(), n.x(), n.y(), 1.0;
  return t;
}

}  // namespace

ParticipantPopulation ParticipantPopulation::FromConfig(const ConfigNode& root) {
  ParticipantPopulation p;
  const std::vector<double> g = root["pg_gain_px"].AsNumbers(2);
  p.pg_gain_px = {g[0], g[1]};
  p.pg_gain_jitter = root.Checked(root.Get<double>("pg_gain_jitter"), 0, 1);
  p.pg_quadratic_px = root.Checked(root.Get<double>("pg_quadratic_px"), 0, 100);
  p.pg_noise_px = root.Checked(root.Get<double>("pg_noise_px"), 0, 100);
  p.fixation_noise_px = root.Checked(root.Get<double>("fixation_noise_px"), 0, 1000);
  p.conjugate_noise_px = root.Checked(root.Get<double>("conjugate_noise_px"), 0, 1000);
  p.depth_bias_sd_mm = root.Checked(root.Get<double>("depth_bias_sd_mm"), 0, 1000);
  p.depth_scatter_sd_mm = root.Checked(root.Get<double>("depth_scatter_sd_mm"), 0, 1000);
  p.session_pg_drift_px = root.Checked(root.Get<double>("session_pg_drift_px"), 0, 100);
  return p;
}

SyntheticParticipant SyntheticParticipant::Sample(const ParticipantPopulation& pop,
                                                  const StereoRig& rig, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  SyntheticParticipant s;
  s.pop_ = pop;
  s.rig_ = rig;
  for (int e = 0; e < 2; ++e) {
    Eigen::Matrix<double, 2, 6> m = Eigen::Matrix<double, 2, 6>::Zero();
    m(0, 3) = pop.pg_gain_px.x() * (1 + pop.pg_gain_jitter * n01(rng));
    m(1, 4) = pop.pg_gain_px.y() * (1 + pop.pg_gain_jitter * n01(rng));
    m(0, 4) = 0.1 * pop.pg_gain_px.x() * pop.pg_gain_jitter * n01(rng);
    m(1, 3) = 0.1 * pop.pg_gain_px.y() * pop.pg_gain_jitter * n01(rng);
    for (int k = 0; k < 3; ++k)
      for (int r = 0; r < 2; ++r) m(r, k) = pop.pg_quadratic_px * n01(rng);
    m(0, 5) = 3.0 * n01(rng);  // PG vector at the screen centre
    m(1, 5) = -4.0 + 3.0 * n01(rng);
    s.map_[e] = m;
  }
  s.depth_bias_mm_ = pop.depth_bias_sd_mm * n01(rng);
  for (auto& d : s.drift_px_) d = pop.session_pg_drift_px * Eigen::Vector2d(n01(rng), n01(rng));
  return s;
}

Eigen::Vector2d SyntheticParticipant::PgFromScreen(int eye, const Eigen::Vector2d& u) const {
  const CameraIntrinsics& c = eye == 0 ? rig_.left : rig_.right;
  const Eigen::Vector2d n((u.x() - 0.5 * c.width_px) / (0.5 * c.width_px),
                          (u.y() - 0.5 * c.height_px) / (0.5 * c.height_px));
  return map_[eye] * Terms(n);
}

StereoPgVectors SyntheticParticipant::Measure(const StereoPog& pog, std::mt19937& rng,
                                              bool drifted) const {
  std::normal_distribution<double> n(0.0, pop_.pg_noise_px);
  StereoPgVectors pg{PgFromScreen(0, pog.left_px) + Eigen::Vector2d(n(rng), n(rng)),
                     PgFromScreen(1, pog.right_px) + Eigen::Vector2d(n(rng), n(rng))};
  if (drifted) {
    pg.left_px += drift_px_[0];
    pg.right_px += drift_px_[1];
  }
  return pg;
}

StereoPog SyntheticParticipant::LookAt(const Eigen::Vector3d& p, double depth_error_mm,
                                       std::mt19937& rng) const {
  const Eigen::Vector3d c = 0.5 * rig_.RightCentreMm();  // midpoint of the two centres
  const Eigen::Vector3d v = p - c;
  const Eigen::Vector3d perceived = c + v * (v.norm() + depth_error_mm) / v.norm();
  std::normal_distribution<double> conj(0.0, pop_.conjugate_noise_px),
      fix(0.0, pop_.fixation_noise_px);
  const Eigen::Vector2d common(conj(rng), conj(rng));
  StereoPog pog;
  pog.left_px = *rig_.ProjectLeft(perceived) + common + Eigen::Vector2d(fix(rng), fix(rng));
  pog.right_px = *rig_.ProjectRight(perceived) + common + Eigen::Vector2d(fix(rng), fix(rng));
  return pog;
}

StereoPog SyntheticParticipant::LookAtScreen(const Eigen::Vector2d& t, std::mt19937& rng) const {
  std::normal_distribution<double> conj(0.0, pop_.conjugate_noise_px),
      fix(0.0, pop_.fixation_noise_px);
  const Eigen::Vector2d common(conj(rng), conj(rng));
  return {t + common + Eigen::Vector2d(fix(rng), fix(rng)),
          t + common + Eigen::Vector2d(fix(rng), fix(rng))};
}

Gaze3dSession SimulateSession(const SyntheticParticipant& participant, const StereoRig& rig,
                              const std::vector<Eigen::Vector3d>& calib_board,
                              const std::vector<Eigen::Vector3d>& test_board,
                              const Gaze3dSessionOptions& options, unsigned seed) {
  std::mt19937 rng(seed);
  Gaze3dSession s;
  // 2D calibration: 9 targets at 10 / 50 / 90 % of the screen (the 9-point layout of fig 4.4).
  for (double fy : {0.1, 0.5, 0.9})
    for (double fx : {0.1, 0.5, 0.9}) {
      const Eigen::Vector2d t(fx * rig.left.width_px, fy * rig.left.height_px);
      s.calib2d_targets_px.push_back(t);
      std::vector<StereoPgVectors> pg;
      for (int k = 0; k < options.samples_per_target; ++k)
        pg.push_back(participant.Measure(participant.LookAtScreen(t, rng), rng));
      s.calib2d_pg.push_back(pg);
    }
  std::normal_distribution<double> scatter(0.0, participant.population().depth_scatter_sd_mm);
  auto board = [&](const std::vector<Eigen::Vector3d>& targets) {
    std::vector<FixationSamples> out;
    for (const auto& p : targets) {
      FixationSamples f;
      f.p_tool_endoscope_mm = p;
      const double depth_error = participant.depth_bias_mm() + scatter(rng);
      for (int k = 0; k < options.samples_per_target; ++k)
        f.pg.push_back(participant.Measure(participant.LookAt(p, depth_error, rng), rng, true));
      out.push_back(f);
    }
    return out;
  };
  s.calibration = board(calib_board);
  s.test = board(test_board);
  // Hand-eye error: a small rigid motion about the calibration board's centre.
  std::normal_distribution<double> n01(0.0, 1.0);
  Eigen::Vector3d axis(n01(rng), n01(rng), n01(rng)), dir(n01(rng), n01(rng), n01(rng));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : calib_board) centre += p / calib_board.size();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(options.hand_eye_rotation_deg * M_PI / 180, axis.normalized())
          .toRotationMatrix();
  s.T_endoscope_est_from_true.linear() = R;
  s.T_endoscope_est_from_true.translation() =
      centre - R * centre + options.hand_eye_translation_mm * dir.normalized();
  return s;
}

}  // namespace purkinje::sim
