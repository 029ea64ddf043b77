// Serialisation of simulated gaze ground truth (sim/participant/gaze_behaviour.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/participant/gaze_behaviour.h"

namespace purkinje::sim {

/// Every field of every frame, one row per frame. Columns: frame, t_s, label, target_index,
/// target_x_px, target_y_px (left screen), right_target_x_px, right_target_y_px (equal to the
/// left unless the target has disparity), then per eye (prefix left_/right_): yaw_deg, pitch_deg,
/// pupil_diameter_mm, blink, head_x_mm, head_y_mm, head_z_mm, velocity_yaw_deg_s,
/// velocity_pitch_deg_s, gaze_x_px, gaze_y_px. Missing values (no target, axis misses the
/// screen plane) are empty cells.
std::string GazeFramesCsv(const std::vector<GazeFrame>& frames);

/// One eye's motion in the renderer's trajectory format (sim/scene/trajectory.h: columns
/// t_s, yaw_deg, pitch_deg, pupil_diameter_mm, blink). That format has no head offset, so
/// head slip is not carried; use GazeFramesCsv / GazeFrameToJson for the full truth.
std::string RendererTrajectoryCsv(const std::vector<GazeFrame>& frames, EyeSide side);

nlohmann::json GazeFrameToJson(const GazeFrame& frame);

}  // namespace purkinje::sim
