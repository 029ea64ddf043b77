#include "sim/participant/gaze_frame_io.h"

#include <fmt/format.h>

namespace purkinje::sim {
namespace {

std::string Opt(const std::optional<Eigen::Vector2d>& v, int i) {
  return v ? fmt::format("{:.4f}", (*v)[i]) : std::string();
}

nlohmann::json EyeJson(const EyeState& s, const std::optional<Eigen::Vector2d>& gaze_px) {
  nlohmann::json j = {
      {"gaze_yaw_deg", s.gaze_yaw_deg},
      {"gaze_pitch_deg", s.gaze_pitch_deg},
      {"pupil_diameter_mm", s.pupil_diameter_mm},
      {"blink", s.blink},
      {"head_offset_mm", {s.head_offset_mm.x(), s.head_offset_mm.y(), s.head_offset_mm.z()}},
      {"gaze_velocity_deg_s", {s.gaze_velocity_deg_s.x(), s.gaze_velocity_deg_s.y()}},
  };
  j["gaze_px"] = gaze_px ? nlohmann::json{gaze_px->x(), gaze_px->y()} : nlohmann::json(nullptr);
  return j;
}

}  // namespace

std::string GazeFramesCsv(const std::vector<GazeFrame>& frames) {
  std::string out =
      "frame,t_s,label,target_index,target_x_px,target_y_px,right_target_x_px,right_target_y_px";
  for (const char* eye : {"left", "right"})
    for (const char* col :
         {"yaw_deg", "pitch_deg", "pupil_diameter_mm", "blink", "head_x_mm", "head_y_mm",
          "head_z_mm", "velocity_yaw_deg_s", "velocity_pitch_deg_s", "gaze_x_px", "gaze_y_px"})
      out += fmt::format(",{}_{}", eye, col);
  out += '\n';
  for (const GazeFrame& f : frames) {
    const auto right_target = f.TargetPx(EyeSide::kRight);
    out += fmt::format("{},{:.6f},{},{},{},{},{},{}", f.index, f.time_s, ToString(f.label),
                       f.target_index, Opt(f.target_px, 0), Opt(f.target_px, 1),
                       Opt(right_target, 0), Opt(right_target, 1));
    for (EyeSide side : {EyeSide::kLeft, EyeSide::kRight}) {
      const EyeState& s = f.eye(side);
      out += fmt::format(",{:.6f},{:.6f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},{},{}",
                         s.gaze_yaw_deg, s.gaze_pitch_deg, s.pupil_diameter_mm, s.blink,
                         s.head_offset_mm.x(), s.head_offset_mm.y(), s.head_offset_mm.z(),
                         s.gaze_velocity_deg_s.x(), s.gaze_velocity_deg_s.y(),
                         Opt(f.gaze_px(side), 0), Opt(f.gaze_px(side), 1));
    }
    out += '\n';
  }
  return out;
}

std::string RendererTrajectoryCsv(const std::vector<GazeFrame>& frames, EyeSide side) {
  std::string out = "t_s,yaw_deg,pitch_deg,pupil_diameter_mm,blink\n";
  for (const GazeFrame& f : frames) {
    const EyeState& s = f.eye(side);
    out += fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", f.time_s, s.gaze_yaw_deg,
                       s.gaze_pitch_deg, s.pupil_diameter_mm, s.blink);
  }
  return out;
}

nlohmann::json GazeFrameToJson(const GazeFrame& f) {
  nlohmann::json j = {{"frame", f.index},
                      {"t_s", f.time_s},
                      {"label", ToString(f.label)},
                      {"target_index", f.target_index},
                      {"left", EyeJson(f.left, f.gaze_px_left)},
                      {"right", EyeJson(f.right, f.gaze_px_right)}};
  auto px = [](const std::optional<Eigen::Vector2d>& v) {
    return v ? nlohmann::json{v->x(), v->y()} : nlohmann::json(nullptr);
  };
  j["target_px"] = px(f.target_px);
  j["target_px_right"] = px(f.TargetPx(EyeSide::kRight));
  return j;
}

}  // namespace purkinje::sim
