#include "sim/participant/gaze_behaviour.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/participant/main_sequence.h"
#include "sim/participant/seeded_random.h"

namespace purkinje::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kMinSaccadeDeg = 0.05;       // below this no saccade is planned
constexpr double kMinMicrosaccadeDeg = 0.01;  // floor so every microsaccade has a profile
constexpr double kVelocityStepS = 5e-4;       // central difference for gaze velocity
constexpr EyeSide kSides[2] = {EyeSide::kLeft, EyeSide::kRight};

using PxPair = std::array<Eigen::Vector2d, 2>;  // (left screen, right screen)

PxPair Both(const Eigen::Vector2d& px) { return {px, px}; }

enum class SaccadeKind { kPrimary, kCorrective, kLookAwayOut, kLookAwayBack };

struct PlannedSaccade {
  double onset_s = 0;
  PxPair from_px, to_px;
  SaccadeKind kind = SaccadeKind::kPrimary;
  std::optional<SaccadeProfile> profile[2];  // per eye (left, right); empty if amplitude ~ 0
  double end_s = 0;                          // latest end over both eyes
};

struct Blink {
  double onset_s = 0;
  double duration_s = 0;
};

struct Microsaccade {
  double onset_s = 0;
  Eigen::Vector2d jump_deg = Eigen::Vector2d::Zero();  // (yaw, pitch), conjugate
  std::optional<SaccadeProfile> profile;
};

double Smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Lid closure 0..1 of one blink, t seconds after its onset.
double BlinkClosure(const BlinkBehaviour& b, double t, double duration) {
  if (t <= 0 || t >= duration) return 0.0;
  const double close = b.closing_fraction * duration;
  const double shut = b.closed_fraction * duration;
  if (t < close) return Smoothstep(t / close);
  if (t < close + shut) return 1.0;
  return 1.0 - Smoothstep((t - close - shut) / (duration - close - shut));
}

// Exact Ornstein-Uhlenbeck update over dt for a process with stationary sd and time constant.
double OuStep(double x, double dt, double stationary_sd, double tau, SeededRandom& rng) {
  if (stationary_sd <= 0) return 0.0;
  const double a = std::exp(-dt / tau);
  return a * x + stationary_sd * std::sqrt(std::max(0.0, 1.0 - a * a)) * rng.Normal();
}

Eigen::Vector3d Slerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s) {
  const Eigen::Vector3d ua = a.normalized(), ub = b.normalized();
  const double theta = std::atan2(ua.cross(ub).norm(), ua.dot(ub));
  if (theta < 1e-12) return ua;
  return (std::sin((1 - s) * theta) * ua + std::sin(s * theta) * ub) / std::sin(theta);
}

void ValidateSchedule(const std::vector<TargetInterval>& schedule) {
  for (size_t i = 0; i < schedule.size(); ++i) {
    const TargetInterval& t = schedule[i];
    if (!std::isfinite(t.t_start_s) || !std::isfinite(t.t_end_s) || !t.target_px.allFinite() ||
        (t.right_target_px && !t.right_target_px->allFinite()))
      throw std::invalid_argument(fmt::format("schedule entry {}: non-finite value", i));
    if (!(t.t_end_s > t.t_start_s))
      throw std::invalid_argument(fmt::format(
          "schedule entry {}: t_end_s {} is not after t_start_s {}", i, t.t_end_s, t.t_start_s));
    if (i > 0 && t.t_start_s < schedule[i - 1].t_end_s)
      throw std::invalid_argument(fmt::format(
          "schedule entry {}: starts at {} s before entry {} ends at {} s (entries must be "
          "sorted and must not overlap)",
          i, t.t_start_s, i - 1, schedule[i - 1].t_end_s));
  }
}

class GazeSimulator {
 public:
  GazeSimulator(const StereoViewer& viewer, const Participant& p,
                const std::vector<TargetInterval>& schedule, const GazeSimOptions& options,
                uint64_t seed)
      : viewer_(viewer),
        p_(p),
        b_(p.behaviour),
        schedule_(schedule),
        options_(options),
        seed_(seed) {
    for (int e = 0; e < 2; ++e)
      static_offset_[e] =
          p.StaticEyeOffsetMm(kSides[e], viewer.headrest().interpupillary_distance_mm);
    const ViewerScreen& s = viewer.screen(EyeSide::kLeft);
    initial_px_ = options.initial_px.value_or(Eigen::Vector2d(0.5 * s.width_px, 0.5 * s.height_px));
  }

  std::vector<GazeFrame> Run() {
    if (!(options_.frame_rate_hz > 0) || !std::isfinite(options_.frame_rate_hz))
      throw std::invalid_argument("frame_rate_hz must be positive");
    ValidateSchedule(schedule_);
    end_s_ = options_.end_s >= 0
                 ? options_.end_s
                 : (schedule_.empty() ? options_.start_s : schedule_.back().t_end_s);
    if (!(end_s_ > options_.start_s))
      throw std::invalid_argument(
          fmt::format("empty time range [{}, {}) s", options_.start_s, end_s_));
    PlanSaccades();
    PlanBlinks();
    PlanMicrosaccadeOnsets();
    return Sample();
  }

 private:
  // ---- geometry ---------------------------------------------------------------------------
  double AmplitudeDeg(int e, const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return viewer_.AngleBetweenScreenPxDeg(kSides[e], a, b, static_offset_[e]);
  }
  double MeanAmplitudeDeg(const PxPair& a, const PxPair& b) const {
    return 0.5 * (AmplitudeDeg(0, a[0], b[0]) + AmplitudeDeg(1, a[1], b[1]));
  }

  // ---- planning ---------------------------------------------------------------------------
  // Adds a saccade to `to_px` at `onset` (if it is long enough to matter) and returns its end.
  double AddSaccade(double onset, const PxPair& to_px, SaccadeKind kind) {
    PlannedSaccade s;
    s.onset_s = onset;
    s.from_px = current_px_;
    s.to_px = to_px;
    s.kind = kind;
    s.end_s = onset;
    bool any = false;
    for (int e = 0; e < 2; ++e) {
      const double a = AmplitudeDeg(e, s.from_px[e], s.to_px[e]);
      if (a < kMinSaccadeDeg) continue;
      s.profile[e].emplace(b_.saccade.main_sequence, a);
      s.end_s = std::max(s.end_s, onset + s.profile[e]->duration_s());
      any = true;
    }
    if (!any && kind != SaccadeKind::kLookAwayOut && kind != SaccadeKind::kLookAwayBack) {
      return busy_until_;
    }
    saccades_.push_back(s);
    current_px_ = to_px;
    busy_until_ = s.end_s;
    return s.end_s;
  }

  // Landing points of a saccade from current_px_ aimed at `aim_px`: the same (conjugate)
  // error for both eyes, from the gain along and the scatter across the mean displacement.
  PxPair Landing(const PxPair& aim_px, double gain_mean, SeededRandom& rng) {
    const Eigen::Vector2d v = 0.5 * ((aim_px[0] - current_px_[0]) + (aim_px[1] - current_px_[1]));
    const double len = v.norm();
    if (len < 1e-9) return aim_px;
    const Eigen::Vector2d u = v / len;
    const Eigen::Vector2d n(-u.y(), u.x());
    const double gain = rng.Normal(gain_mean, b_.saccade.gain_sd);
    const double perp = rng.Normal(0.0, b_.saccade.landing_scatter_fraction * len);
    const Eigen::Vector2d error = (gain - 1.0) * len * u + perp * n;
    return {aim_px[0] + error, aim_px[1] + error};
  }

  // Saccade towards `aim_px` no sooner than `earliest`, plus a correction if it lands far off;
  // nothing is started at or after `deadline`.
  void SaccadeTo(double earliest, const PxPair& aim_px, double deadline, bool back,
                 SeededRandom& rng) {
    const double onset = std::max(earliest, busy_until_ + b_.saccade.min_intersaccadic_s);
    if (onset >= deadline) return;
    if (MeanAmplitudeDeg(current_px_, aim_px) < b_.saccade.corrective_threshold_deg && !back)
      return;  // already close enough; fixational eye movements take over
    const PxPair land = Landing(aim_px, b_.saccade.gain_mean, rng);
    AddSaccade(onset, land, back ? SaccadeKind::kLookAwayBack : SaccadeKind::kPrimary);
    if (MeanAmplitudeDeg(land, aim_px) > b_.saccade.corrective_threshold_deg) {
      const double onset2 = std::max(busy_until_ + b_.saccade.corrective_latency_s,
                                     busy_until_ + b_.saccade.min_intersaccadic_s);
      if (onset2 < deadline)
        AddSaccade(onset2, Landing(aim_px, 1.0, rng), SaccadeKind::kCorrective);
    }
  }

  Eigen::Vector2d OffScreenPoint(SeededRandom& rng) const {
    const ViewerScreen& s = viewer_.screen(EyeSide::kLeft);
    const LookAwayBehaviour& la = b_.look_away;
    const double m = rng.Uniform(la.margin_min_fraction, la.margin_max_fraction);
    const int edge = static_cast<int>(rng.Uniform() * 4.0) % 4;
    const double along_x = rng.Uniform(0.0, s.width_px), along_y = rng.Uniform(0.0, s.height_px);
    switch (edge) {
      case 0:
        return {-m * s.width_px, along_y};
      case 1:
        return {(1.0 + m) * s.width_px, along_y};
      case 2:
        return {along_x, -m * s.height_px};
      default:
        return {along_x, (1.0 + m) * s.height_px};
    }
  }

  void PlanSaccades() {
    SeededRandom rng(MixSeed(seed_, 1));
    const SaccadeBehaviour& sb = b_.saccade;
    current_px_ = Both(initial_px_);
    busy_until_ = -1e9;
    for (const TargetInterval& t : schedule_) {
      // Draw everything for this target up front so the random stream does not depend on
      // which branches are taken.
      const double latency = rng.TruncatedNormal(sb.latency_mean_s, sb.latency_sd_s,
                                                 sb.latency_min_s, sb.latency_max_s);
      const bool look_away = rng.Bernoulli(b_.look_away.probability_per_target);
      const double dwell = rng.Uniform(b_.look_away.duration_min_s, b_.look_away.duration_max_s);
      const double when = rng.Uniform();
      const PxPair away = Both(OffScreenPoint(rng));
      const double away_latency = rng.TruncatedNormal(sb.latency_mean_s, sb.latency_sd_s,
                                                      sb.latency_min_s, sb.latency_max_s);
      SeededRandom landing_rng(rng.NextU64());

      const PxPair aim = {t.PxOn(EyeSide::kLeft), t.PxOn(EyeSide::kRight)};
      SaccadeTo(t.t_start_s + latency, aim, t.t_end_s, false, landing_rng);
      if (!look_away) continue;
      // Room for: out saccade, dwell, return saccade (+ latency), before the target ends.
      const double out_d = b_.saccade.main_sequence.DurationS(MeanAmplitudeDeg(current_px_, away));
      const double first = busy_until_ + 0.3;
      const double last = t.t_end_s - dwell - 2.0 * out_d - away_latency - 0.3;
      if (last <= first) continue;
      const double onset = first + when * (last - first);
      AddSaccade(onset, away, SaccadeKind::kLookAwayOut);
      SaccadeTo(busy_until_ + dwell, aim, t.t_end_s, true, landing_rng);
    }
  }

  void PlanBlinks() {
    SeededRandom rng(MixSeed(seed_, 2));
    const BlinkBehaviour& bb = b_.blink;
    if (!(bb.rate_per_min > 0)) return;
    const double mean_interval = 60.0 / bb.rate_per_min;
    const double min_interval = std::min(bb.min_interval_s, 0.9 * mean_interval);
    const double rate = 1.0 / (mean_interval - min_interval);
    // Start in the renewal process' steady state: the first onset after a random phase.
    double t = options_.start_s - rng.Uniform(0.0, mean_interval);
    while (true) {
      t += min_interval + rng.Exponential(rate);
      if (t >= end_s_) break;
      Blink blink;
      blink.onset_s = t;
      blink.duration_s = rng.TruncatedNormal(bb.duration_mean_s, bb.duration_sd_s,
                                             bb.duration_min_s, bb.duration_max_s);
      if (t + blink.duration_s > options_.start_s) blinks_.push_back(blink);
    }
  }

  void PlanMicrosaccadeOnsets() {
    SeededRandom rng(MixSeed(seed_, 3));
    const FixationBehaviour& fx = b_.fixation;
    if (!(fx.microsaccade_rate_hz > 0)) return;
    double t = options_.start_s;
    double last = -1e9;
    while (true) {
      t += rng.Exponential(fx.microsaccade_rate_hz);
      if (t >= end_s_) break;
      if (t - last < fx.microsaccade_refractory_s) continue;
      if (InSaccadeOrRefractory(t) || BlinkAt(t) > 0) continue;
      microsaccade_onsets_.push_back(t);
      last = t;
    }
  }

  // ---- lookups ----------------------------------------------------------------------------
  // Index of the last saccade with onset <= t, or -1.
  int SaccadeIndexAt(double t) const {
    const auto it =
        std::upper_bound(saccades_.begin(), saccades_.end(), t,
                         [](double v, const PlannedSaccade& s) { return v < s.onset_s; });
    return static_cast<int>(it - saccades_.begin()) - 1;
  }
  bool InSaccadeOrRefractory(double t) const {
    const int i = SaccadeIndexAt(t + 0.05);  // not just before a saccade either
    if (i < 0) return false;
    const PlannedSaccade& s = saccades_[i];
    return t < s.end_s + b_.fixation.microsaccade_refractory_s;
  }
  double BlinkAt(double t) const {
    const auto it = std::upper_bound(blinks_.begin(), blinks_.end(), t,
                                     [](double v, const Blink& b) { return v < b.onset_s; });
    double c = 0;
    // Blinks never overlap (min interval > duration), but check two to be safe.
    for (auto j = it; j != blinks_.begin() && std::distance(j, it) < 2;) {
      --j;
      c = std::max(c, BlinkClosure(b_.blink, t - j->onset_s, j->duration_s));
    }
    return c;
  }
  Eigen::Vector2d MicrosaccadeOffset(double t) const {
    Eigen::Vector2d o = done_jumps_;
    if (!micro_.empty() && micro_.back().profile && t > micro_.back().onset_s)
      o += micro_.back().jump_deg * micro_.back().profile->Fraction(t - micro_.back().onset_s);
    return o;
  }

  // Eye rotation centre of eye e (head frame offset from nominal) for the current head state.
  // The headrest limits the head's translation (seating + slip); the IPD offset and the
  // head yaw are applied on top of it.
  Eigen::Vector3d EyeOffset(int e) const {
    const Eigen::Vector3d nominal = viewer_.NominalEyeInConsole(kSides[e]);
    const Eigen::Vector3d& lim = viewer_.headrest().slip_limit_mm;
    Eigen::Vector3d head = p_.seating_offset_mm + head_slip_mm_;
    for (int k = 0; k < 3; ++k) head[k] = std::clamp(head[k], -lim[k], lim[k]);
    const Eigen::Vector3d eye_in_head = nominal + static_offset_[e] - p_.seating_offset_mm;
    const Eigen::Vector3d eye_console =
        Eigen::AngleAxisd(head_yaw_deg_ * kDegToRad, Eigen::Vector3d::UnitY()) * eye_in_head + head;
    return eye_console - nominal;
  }

  // Visual-axis angles of eye e at time t from saccades, microsaccade jumps and the blink dip
  // (everything but drift and tremor), for an eye at `offset`.
  GazeAngles SmoothAngles(int e, double t, const Eigen::Vector3d& offset) const {
    const EyeSide side = kSides[e];
    const int i = SaccadeIndexAt(t);
    Eigen::Vector3d dir;
    if (i < 0) {
      dir = viewer_.ScreenPxToHead(side, initial_px_) - offset;
    } else {
      const PlannedSaccade& s = saccades_[i];
      const Eigen::Vector3d to = viewer_.ScreenPxToHead(side, s.to_px[e]) - offset;
      if (s.profile[e] && t < s.onset_s + s.profile[e]->duration_s()) {
        const Eigen::Vector3d from = viewer_.ScreenPxToHead(side, s.from_px[e]) - offset;
        dir = Slerp(from, to, s.profile[e]->Fraction(t - s.onset_s));
      } else {
        dir = to;
      }
    }
    GazeAngles g = GazeAnglesFromDirection(dir);
    const Eigen::Vector2d m = MicrosaccadeOffset(t);
    g.yaw_deg += m.x();
    g.pitch_deg += m.y() - b_.blink.gaze_dip_deg * BlinkAt(t);
    return g;
  }

  // ---- time stepping ----------------------------------------------------------------------
  void AdvanceStates(double t, SeededRandom& rng) {
    const double dt = t - state_time_;
    if (dt <= 0) return;
    const FixationBehaviour& fx = b_.fixation;
    const double drift_sd = fx.drift_deg_per_sqrt_s * std::sqrt(0.5 * fx.drift_time_constant_s);
    for (int e = 0; e < 2; ++e)
      for (int k = 0; k < 2; ++k)
        drift_[e][k] = OuStep(drift_[e][k], dt, drift_sd, fx.drift_time_constant_s, rng);
    const HeadSlipBehaviour& hs = b_.head_slip;
    for (int k = 0; k < 3; ++k)
      head_slip_mm_[k] = OuStep(head_slip_mm_[k], dt, hs.sd_mm[k], hs.time_constant_s, rng);
    head_yaw_deg_ = OuStep(head_yaw_deg_, dt, hs.yaw_sd_deg, hs.time_constant_s, rng);
    hippus_mm_ =
        OuStep(hippus_mm_, dt, b_.pupil.hippus_sd_mm, b_.pupil.hippus_time_constant_s, rng);
    state_time_ = t;
  }

  void InitStates(SeededRandom& rng) {
    const FixationBehaviour& fx = b_.fixation;
    const double drift_sd = fx.drift_deg_per_sqrt_s * std::sqrt(0.5 * fx.drift_time_constant_s);
    for (int e = 0; e < 2; ++e)
      for (int k = 0; k < 2; ++k) drift_[e][k] = drift_sd * rng.Normal();
    for (int k = 0; k < 3; ++k) head_slip_mm_[k] = b_.head_slip.sd_mm[k] * rng.Normal();
    head_yaw_deg_ = b_.head_slip.yaw_sd_deg * rng.Normal();
    hippus_mm_ = b_.pupil.hippus_sd_mm * rng.Normal();
    state_time_ = options_.start_s;
  }

  void StartMicrosaccade(double t, SeededRandom& rng) {
    // Conjugate jump cancelling the mean of both eyes' current fixational offsets.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int e = 0; e < 2; ++e) mean += 0.5 * (drift_[e] + MicrosaccadeOffset(t));
    Microsaccade m;
    m.onset_s = t;
    const double scatter = b_.fixation.microsaccade_scatter_deg;
    m.jump_deg = -mean + Eigen::Vector2d(rng.Normal(0, scatter), rng.Normal(0, scatter));
    if (m.jump_deg.norm() < kMinMicrosaccadeDeg)
      m.jump_deg = m.jump_deg.normalized() * kMinMicrosaccadeDeg;
    if (!m.jump_deg.allFinite()) m.jump_deg = Eigen::Vector2d(kMinMicrosaccadeDeg, 0);
    m.profile.emplace(b_.saccade.main_sequence, m.jump_deg.norm());
    if (!micro_.empty()) done_jumps_ += micro_.back().jump_deg;
    micro_.push_back(m);
  }

  std::vector<GazeFrame> Sample() {
    SeededRandom state_rng(MixSeed(seed_, 4));
    SeededRandom micro_rng(MixSeed(seed_, 5));
    SeededRandom tremor_rng(MixSeed(seed_, 6));
    InitStates(state_rng);
    const double dt = 1.0 / options_.frame_rate_hz;
    const int n_frames = std::max(
        1,
        static_cast<int>(std::ceil((end_s_ - options_.start_s) * options_.frame_rate_hz - 1e-9)));
    std::vector<GazeFrame> frames;
    frames.reserve(n_frames);
    size_t next_micro = 0;
    size_t target = 0;
    Eigen::Vector2d prev_drift[2] = {drift_[0], drift_[1]};
    const double tremor = b_.fixation.tremor_rms_deg;

    for (int k = 0; k < n_frames; ++k) {
      const double t = options_.start_s + k * dt;
      while (next_micro < microsaccade_onsets_.size() && microsaccade_onsets_[next_micro] <= t) {
        AdvanceStates(microsaccade_onsets_[next_micro], state_rng);
        StartMicrosaccade(microsaccade_onsets_[next_micro], micro_rng);
        ++next_micro;
      }
      AdvanceStates(t, state_rng);

      GazeFrame& f = frames.emplace_back();
      f.index = k;
      f.time_s = t;
      const double closure = BlinkAt(t);
      const double pupil_common = hippus_mm_;
      for (int e = 0; e < 2; ++e) {
        const EyeSide side = kSides[e];
        const Eigen::Vector3d offset = EyeOffset(e);
        const GazeAngles smooth = SmoothAngles(e, t, offset);
        EyeState st;
        st.gaze_yaw_deg = smooth.yaw_deg + drift_[e].x() + tremor * tremor_rng.Normal();
        st.gaze_pitch_deg = smooth.pitch_deg + drift_[e].y() + tremor * tremor_rng.Normal();
        st.pupil_diameter_mm = std::clamp(p_.pupil_diameter_mm(side) + pupil_common, 1.5, 9.0);
        st.blink = closure;
        st.head_offset_mm = offset;
        const GazeAngles ahead = SmoothAngles(e, t + kVelocityStepS, offset);
        const GazeAngles behind = SmoothAngles(e, t - kVelocityStepS, offset);
        const Eigen::Vector2d drift_velocity =
            k == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d((drift_[e] - prev_drift[e]) / dt);
        st.gaze_velocity_deg_s =
            Eigen::Vector2d(ahead.yaw_deg - behind.yaw_deg, ahead.pitch_deg - behind.pitch_deg) /
                (2 * kVelocityStepS) +
            drift_velocity;
        prev_drift[e] = drift_[e];
        const auto hit =
            viewer_.ScreenPxForGaze(side, {st.gaze_yaw_deg, st.gaze_pitch_deg}, offset);
        (e == 0 ? f.left : f.right) = st;
        (e == 0 ? f.gaze_px_left : f.gaze_px_right) = hit;
      }
      while (target < schedule_.size() && schedule_[target].t_end_s <= t) ++target;
      if (target < schedule_.size() && schedule_[target].t_start_s <= t) {
        f.target_index = static_cast<int>(target);
        f.target_px = schedule_[target].target_px;
        f.target_px_right = schedule_[target].right_target_px;
      }
      // Label.
      const int si = SaccadeIndexAt(t);
      const bool in_saccade = si >= 0 && t < saccades_[si].end_s;
      const PxPair goal = si >= 0 ? saccades_[si].to_px : Both(initial_px_);
      const bool off_screen = !viewer_.screen(EyeSide::kLeft).Contains(goal[0]) ||
                              !viewer_.screen(EyeSide::kRight).Contains(goal[1]);
      if (closure > 0)
        f.label = GazeLabel::kBlink;
      else if (in_saccade)
        f.label = GazeLabel::kSaccade;
      else if (off_screen)
        f.label = GazeLabel::kLookAway;
      else
        f.label = GazeLabel::kFixating;
    }
    return frames;
  }

  const StereoViewer& viewer_;
  const Participant& p_;
  const Behaviour& b_;
  const std::vector<TargetInterval>& schedule_;
  const GazeSimOptions options_;
  const uint64_t seed_;
  Eigen::Vector3d static_offset_[2];
  Eigen::Vector2d initial_px_;
  double end_s_ = 0;

  // plan
  std::vector<PlannedSaccade> saccades_;
  std::vector<Blink> blinks_;
  std::vector<double> microsaccade_onsets_;
  PxPair current_px_;
  double busy_until_ = 0;

  // running state
  double state_time_ = 0;
  Eigen::Vector2d drift_[2];
  Eigen::Vector3d head_slip_mm_ = Eigen::Vector3d::Zero();
  double head_yaw_deg_ = 0;
  double hippus_mm_ = 0;
  std::vector<Microsaccade> micro_;
  Eigen::Vector2d done_jumps_ = Eigen::Vector2d::Zero();
};

}  // namespace

const char* ToString(GazeLabel label) {
  switch (label) {
    case GazeLabel::kFixating:
      return "fixating";
    case GazeLabel::kSaccade:
      return "saccade";
    case GazeLabel::kBlink:
      return "blink";
    case GazeLabel::kLookAway:
      return "look_away";
  }
  return "unknown";
}

std::vector<GazeFrame> SimulateGaze(const StereoViewer& viewer, const Participant& participant,
                                    const std::vector<TargetInterval>& schedule,
                                    const GazeSimOptions& options, uint64_t seed) {
  return GazeSimulator(viewer, participant, schedule, options, seed).Run();
}

}  // namespace purkinje::sim
