#include "core/gaze2d/calibration_targets.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace purkinje {

Eigen::Vector2d PercentToScreenPx(const Eigen::Vector2d& percent, const ScreenGeometry& screen) {
  // Edges of the screen are at -0.5 and size-0.5 in the pixel-centre convention.
  return {percent.x() / 100.0 * screen.width_px - 0.5,
          percent.y() / 100.0 * screen.height_px - 0.5};
}

std::optional<int> TargetSequence::TargetAt(double t_s) const {
  for (size_t i = 0; i < targets.size(); ++i)
    if (t_s >= targets[i].onset_s && t_s < targets[i].offset_s) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<double> TargetSequence::RadiusPxAt(double t_s) const {
  const auto i = TargetAt(t_s);
  if (!i) return std::nullopt;
  const double dt = t_s - targets[*i].onset_s;
  if (shrink_duration_s <= 0 || dt >= shrink_duration_s) return radius_end_px;
  return radius_start_px + (radius_end_px - radius_start_px) * (dt / shrink_duration_s);
}

namespace {
std::vector<Eigen::Vector2d> ReadLayout(const ConfigNode& node) {
  if (!node.IsSequence() || node.Size() == 0)
    node.Fail("expected a non-empty list of [x, y] percent");
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < node.Size(); ++i) {
    const ConfigNode p = node.At(i);
    const auto v = p.AsNumbers(2);
    p.Checked(v[0], 0.0, 100.0);
    p.Checked(v[1], 0.0, 100.0);
    out.emplace_back(v[0], v[1]);
  }
  return out;
}

TargetSequence MakeSequence(const std::vector<Eigen::Vector2d>& layout_percent,
                            const ScreenGeometry& screen, double seconds_per_target,
                            double start_s) {
  TargetSequence seq;
  double t = start_s;
  for (size_t i = 0; i < layout_percent.size(); ++i) {
    TargetPresentation p;
    p.index = static_cast<int>(i);
    p.position_px = PercentToScreenPx(layout_percent[i], screen);
    p.onset_s = t;
    p.offset_s = t + seconds_per_target;
    t = p.offset_s;
    seq.targets.push_back(p);
  }
  return seq;
}
}  // namespace

Gaze2dProtocol Gaze2dProtocol::FromConfig(const ConfigNode& root) {
  Gaze2dProtocol p;
  p.screen = ScreenGeometry::FromConfig(root["screen"]);
  const ConfigNode cal = root["calibration"];
  p.calibration_seconds_per_target =
      cal["seconds_per_target"].Checked(cal.Get<double>("seconds_per_target"), 0.1, 60.0);
  p.target_radius_start_px =
      cal["target_radius_start_px"].Checked(cal.Get<double>("target_radius_start_px"), 0.0, 500.0);
  p.target_radius_end_px =
      cal["target_radius_end_px"].Checked(cal.Get<double>("target_radius_end_px"), 0.0, 500.0);
  p.shrink_duration_s = cal["shrink_duration_s"].Checked(cal.Get<double>("shrink_duration_s"), 0.0,
                                                         p.calibration_seconds_per_target);
  const ConfigNode layouts = cal["layouts"];
  if (!layouts.IsMap()) layouts.Fail("expected a map from point count to a list of positions");
  for (const auto& kv : layouts.yaml()) {
    const std::string key = kv.first.as<std::string>();
    const ConfigNode node = layouts[key];
    int n = 0;
    try {
      n = std::stoi(key);
    } catch (const std::exception&) {
      node.Fail(fmt::format("layout key '{}' is not a point count", key));
    }
    auto layout = ReadLayout(node);
    if (static_cast<int>(layout.size()) != n)
      node.Fail(fmt::format("layout '{}' has {} positions", key, layout.size()));
    p.calibration_layouts_percent[n] = std::move(layout);
  }
  const ConfigNode test = root["test"];
  p.test_seconds_per_target =
      test["seconds_per_target"].Checked(test.Get<double>("seconds_per_target"), 0.1, 60.0);
  p.test_layout_percent = ReadLayout(test["layout"]);
  return p;
}

Gaze2dProtocol Gaze2dProtocol::LoadFile(const std::string& path) {
  return FromConfig(ConfigNode::LoadFile(path));
}

TargetSequence Gaze2dProtocol::CalibrationSequence(int point_count, double start_s) const {
  const auto it = calibration_layouts_percent.find(point_count);
  if (it == calibration_layouts_percent.end())
    throw std::invalid_argument(
        fmt::format("no {}-point calibration layout in the protocol", point_count));
  TargetSequence seq = MakeSequence(it->second, screen, calibration_seconds_per_target, start_s);
  seq.radius_start_px = target_radius_start_px;
  seq.radius_end_px = target_radius_end_px;
  seq.shrink_duration_s = shrink_duration_s;
  return seq;
}

TargetSequence Gaze2dProtocol::TestSequence(double start_s) const {
  TargetSequence seq = MakeSequence(test_layout_percent, screen, test_seconds_per_target, start_s);
  seq.radius_start_px = seq.radius_end_px = target_radius_end_px;
  return seq;
}

std::vector<int> Gaze2dProtocol::CalibrationSizes() const {
  std::vector<int> out;
  for (const auto& kv : calibration_layouts_percent) out.push_back(kv.first);
  return out;
}

}  // namespace purkinje
