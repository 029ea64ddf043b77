// The 2D gaze calibration procedure (thesis 3.5) and calibration files.
//
// RunGazeCalibration: frames recorded per target -> sample selection
// (calibration_sample_selection.h) -> fit the mapper -> residuals per target -> ACCEPT, or
// REFUSE with a reason. A refused calibration carries no mapper, so it cannot be used by
// mistake. Reasons: too few valid samples for too many targets, too few usable targets, the
// fit failed (ill-conditioned, under-determined, no solution), mean or per-target residual
// above its limit (screen px). Limits are in scenes/tracker/gaze2d.yaml (calibration).
//
// Files: JSON {"format": "purkinje.gaze2d.calibration", "version": 1, "eye", "kind",
// "mapper": {...}, "residuals": {...}}. Loading a file that is unreadable, of another format or
// version, or has a missing/mistyped field throws CalibrationFileError naming the file and the
// field.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/yaml_config.h"
#include "core/gaze2d/calibration_sample_selection.h"
#include "core/gaze2d/calibration_targets.h"
#include "core/gaze2d/gaze_mapper.h"

namespace purkinje {

struct CalibrationOptions {
  SampleSelectionOptions selection;
  int min_samples_per_target = 10;         // after selection
  double min_valid_target_fraction = 0.8;  // of the layout's targets
  double max_mean_residual_px = 30;        // mean over targets of the per-target mean error
  double max_target_residual_px = 60;

  /// Reads {selection: {...}, min_samples_per_target, min_valid_target_fraction,
  /// max_mean_residual_px, max_target_residual_px}; throws ConfigError naming the field.
  static CalibrationOptions FromConfig(const ConfigNode& node);
};

/// Frames of one eye recorded while one target was shown (timestamps may extend beyond the
/// target's interval; selection uses the interval).
struct TargetRecording {
  TargetPresentation target;
  std::vector<EyeFeatures> frames;
};

struct TargetCalibrationReport {
  int index = 0;
  Eigen::Vector2d target_px = Eigen::Vector2d::Zero();
  int frames = 0;
  SampleSelection selection;
  bool used = false;       // enough samples after selection
  double residual_px = 0;  // mean |map(frame) - target| over kept frames (if used & fitted)
};

struct GazeCalibration {
  bool accepted = false;
  std::string refusal_reason;  // empty when accepted
  std::vector<TargetCalibrationReport> targets;
  MapperFitReport fit;
  double mean_residual_px = 0;
  double max_residual_px = 0;
  std::unique_ptr<GazeMapper> mapper;  // only when accepted
};

/// Runs the procedure with an unfitted mapper (taken over; returned inside the result only if
/// the calibration is accepted).
GazeCalibration RunGazeCalibration(const std::vector<TargetRecording>& recordings,
                                   std::unique_ptr<GazeMapper> mapper,
                                   const CalibrationOptions& options);

class CalibrationFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes an accepted calibration; throws std::logic_error for a refused one and
/// CalibrationFileError when the file cannot be written.
void SaveGazeCalibration(const std::string& path, const GazeCalibration& calibration, EyeSide eye);

struct LoadedGazeCalibration {
  EyeSide eye = EyeSide::kLeft;
  std::unique_ptr<GazeMapper> mapper;  // fitted
  double mean_residual_px = 0;
  double max_residual_px = 0;
};

/// Reads a calibration file; throws CalibrationFileError ("<path>: <what>").
LoadedGazeCalibration LoadGazeCalibration(const std::string& path);

/// Rebuilds a mapper of any known kind from its ToJson(); throws std::runtime_error.
std::unique_ptr<GazeMapper> MapperFromJson(const nlohmann::json& j);

}  // namespace purkinje
