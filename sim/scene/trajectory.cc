#include "sim/scene/trajectory.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace purkinje::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

double Lerp(double a, double b, double w) { return a + (b - a) * w; }

// Minimum-jerk position profile on [0, 1].
double MinimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return std::clamp(s * s * s * (10 - 15 * s + 6 * s * s), 0.0, 1.0);
}

}  // namespace

Trajectory::Trajectory(std::vector<TrajectorySample> samples) : samples_(std::move(samples)) {
  if (samples_.empty()) throw std::invalid_argument("trajectory has no samples");
  for (size_t i = 0; i < samples_.size(); ++i) {
    const TrajectorySample& s = samples_[i];
    if (i > 0 && !(s.t_s > samples_[i - 1].t_s))
      throw std::invalid_argument(
          fmt::format("trajectory sample {}: t_s {} not after {}", i, s.t_s, samples_[i - 1].t_s));
    if (!(std::abs(s.yaw_deg) <= 60) || !(std::abs(s.pitch_deg) <= 60))
      throw std::invalid_argument(fmt::format("trajectory sample {}: gaze ({}, {}) deg beyond 60",
                                              i, s.yaw_deg, s.pitch_deg));
    if (!(s.pupil_diameter_mm >= 1 && s.pupil_diameter_mm <= 10))
      throw std::invalid_argument(fmt::format(
          "trajectory sample {}: pupil_diameter_mm {} outside [1, 10]", i, s.pupil_diameter_mm));
    if (!(s.blink >= 0 && s.blink <= 1))
      throw std::invalid_argument(
          fmt::format("trajectory sample {}: blink {} outside [0, 1]", i, s.blink));
  }
}

TrajectorySample Trajectory::At(double t) const {
  if (t <= samples_.front().t_s) {
    TrajectorySample s = samples_.front();
    s.t_s = t;
    return s;
  }
  if (t >= samples_.back().t_s) {
    TrajectorySample s = samples_.back();
    s.t_s = t;
    return s;
  }
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                                   [](double v, const TrajectorySample& s) { return v < s.t_s; });
  const TrajectorySample& b = *it;
  const TrajectorySample& a = *(it - 1);
  const double w = (t - a.t_s) / (b.t_s - a.t_s);
  TrajectorySample s;
  s.t_s = t;
  s.yaw_deg = Lerp(a.yaw_deg, b.yaw_deg, w);
  s.pitch_deg = Lerp(a.pitch_deg, b.pitch_deg, w);
  s.pupil_diameter_mm = Lerp(a.pupil_diameter_mm, b.pupil_diameter_mm, w);
  s.blink = Lerp(a.blink, b.blink, w);
  return s;
}

Eigen::Vector2d Trajectory::GazeVelocityDegS(double t) const {
  constexpr double h = 0.5e-3;
  const TrajectorySample a = At(t - h), b = At(t + h);
  return {(b.yaw_deg - a.yaw_deg) / (2 * h), (b.pitch_deg - a.pitch_deg) / (2 * h)};
}

EyeState Trajectory::StateAt(double t) const {
  const TrajectorySample s = At(t);
  EyeState state;
  state.gaze_yaw_deg = s.yaw_deg;
  state.gaze_pitch_deg = s.pitch_deg;
  state.pupil_diameter_mm = s.pupil_diameter_mm;
  state.blink = s.blink;
  state.gaze_velocity_deg_s = GazeVelocityDegS(t);
  return state;
}

Trajectory ParseTrajectoryCsv(const std::string& text, const std::string& source) {
  static const std::array<std::string, 5> kColumns = {"t_s", "yaw_deg", "pitch_deg",
                                                      "pupil_diameter_mm", "blink"};
  std::stringstream in(text);
  std::string line;
  int line_no = 0;
  std::array<int, 5> index{-1, -1, -1, -1, -1};
  size_t header_size = 0;
  bool have_header = false;
  std::vector<TrajectorySample> samples;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(t);
    if (!have_header) {
      for (size_t c = 0; c < cells.size(); ++c) {
        const auto it = std::find(kColumns.begin(), kColumns.end(), cells[c]);
        if (it == kColumns.end())
          throw std::invalid_argument(
              fmt::format("{}:{}: unknown column '{}' (expected t_s, yaw_deg, pitch_deg, "
                          "pupil_diameter_mm, blink)",
                          source, line_no, cells[c]));
        index[it - kColumns.begin()] = static_cast<int>(c);
      }
      for (size_t k = 0; k < kColumns.size(); ++k)
        if (index[k] < 0)
          throw std::invalid_argument(
              fmt::format("{}:{}: header lacks column '{}'", source, line_no, kColumns[k]));
      header_size = cells.size();
      have_header = true;
      continue;
    }
    if (cells.size() != header_size)
      throw std::invalid_argument(fmt::format("{}:{}: expected {} columns, got {}", source, line_no,
                                              header_size, cells.size()));
    std::array<double, 5> v{};
    for (size_t k = 0; k < kColumns.size(); ++k) {
      const std::string& cell = cells[index[k]];
      size_t used = 0;
      double x = 0;
      try {
        x = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cell.size() || !std::isfinite(x))
        throw std::invalid_argument(fmt::format("{}:{}: column '{}': expected a number, got '{}'",
                                                source, line_no, kColumns[k], cell));
      v[k] = x;
    }
    TrajectorySample s{v[0], v[1], v[2], v[3], v[4]};
    try {
      // Validate this row on its own so the error carries the line number.
      Trajectory check({s});
      if (!samples.empty() && !(s.t_s > samples.back().t_s))
        throw std::invalid_argument(fmt::format("t_s {} not after {}", s.t_s, samples.back().t_s));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}:{}: {}", source, line_no, e.what()));
    }
    samples.push_back(s);
  }
  if (!have_header) throw std::invalid_argument(fmt::format("{}: empty trajectory file", source));
  if (samples.empty()) throw std::invalid_argument(fmt::format("{}: no data rows", source));
  return Trajectory(std::move(samples));
}

Trajectory LoadTrajectoryCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("cannot open trajectory file '{}'", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseTrajectoryCsv(ss.str(), path);
}

std::string TrajectoryToCsv(const Trajectory& trajectory) {
  std::string out = "t_s,yaw_deg,pitch_deg,pupil_diameter_mm,blink\n";
  for (const TrajectorySample& s : trajectory.samples())
    out += fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", s.t_s, s.yaw_deg, s.pitch_deg,
                       s.pupil_diameter_mm, s.blink);
  return out;
}

Trajectory DefaultTrajectory() {
  struct Fixation {
    double yaw_deg, pitch_deg, duration_s;
  };
  // Targets spread over the console screens (about +-15 deg horizontally, +-10 vertically).
  const std::vector<Fixation> fixations = {{0, 0, 0.30},   {12, 6, 0.35},  {-10, 4, 0.30},
                                           {-8, -9, 0.40}, {14, -6, 0.25}, {0, 0, 0.30}};
  constexpr double kDt = 1e-3;
  constexpr double kBlinkStart = 1.2, kBlinkLength = 0.2;
  std::vector<TrajectorySample> samples;
  double t = 0;
  auto emit = [&](double yaw, double pitch) {
    TrajectorySample s;
    s.t_s = t;
    // Fixational drift: a slow 0.1 deg wander (deterministic).
    s.yaw_deg = yaw + 0.1 * std::sin(2 * kPi * 1.3 * t);
    s.pitch_deg = pitch + 0.1 * std::cos(2 * kPi * 0.9 * t);
    s.pupil_diameter_mm = 4.0 + 0.5 * std::sin(2 * kPi * 0.4 * t);
    // Blink: lid closes in 40 % of the blink (fast), stays, reopens more slowly.
    const double u = (t - kBlinkStart) / kBlinkLength;
    if (u > 0 && u < 1) {
      s.blink = u < 0.35 ? MinimumJerk(u / 0.35)
                         : (u < 0.45 ? 1.0 : 1.0 - MinimumJerk((u - 0.45) / 0.55));
    }
    samples.push_back(s);
    t += kDt;
  };
  for (size_t i = 0; i < fixations.size(); ++i) {
    const Fixation& f = fixations[i];
    const int n_fix = static_cast<int>(std::lround(f.duration_s / kDt));
    for (int k = 0; k < n_fix; ++k) emit(f.yaw_deg, f.pitch_deg);
    if (i + 1 == fixations.size()) break;
    const Fixation& g = fixations[i + 1];
    const double amplitude = std::hypot(g.yaw_deg - f.yaw_deg, g.pitch_deg - f.pitch_deg);
    const double duration_s = (2.2 * amplitude + 21.0) * 1e-3;  // main sequence (Carpenter)
    const int n_sac = static_cast<int>(std::lround(duration_s / kDt));
    for (int k = 0; k < n_sac; ++k) {
      const double w = MinimumJerk((k + 0.5) / n_sac);
      emit(Lerp(f.yaw_deg, g.yaw_deg, w), Lerp(f.pitch_deg, g.pitch_deg, w));
    }
  }
  return Trajectory(std::move(samples));
}

}  // namespace purkinje::sim
