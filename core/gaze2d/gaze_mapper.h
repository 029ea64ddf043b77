// The interface every 2D gaze mapping implements, so that the thesis polynomial and stronger
// mappings are calibrated and judged by the same protocol (gaze_calibration.h).
//
// A mapper turns one eye's features in one frame (pupil and glints, image px) into a point of
// gaze on that eye's screen (screen px). It is fitted from calibration points: each a target
// position with the frames selected for it. Map() returns nullopt when the frame lacks the
// features the mapping needs or the mapper is not fitted; it never guesses.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/gaze2d/eye_features.h"

namespace purkinje {

/// One calibration target and the frames kept for it by sample selection.
struct CalibrationPoint {
  Eigen::Vector2d target_px = Eigen::Vector2d::Zero();
  std::vector<EyeFeatures> frames;
};

struct MapperFitReport {
  bool ok = false;
  std::string failure;          // why the fit failed (when !ok)
  double condition_number = 0;  // of the fit's linear system or Jacobian, when known
  std::string details;          // e.g. chosen ridge lambda, fitted eye parameters
};

class GazeMapper {
 public:
  virtual ~GazeMapper() = default;
  /// Stable name written to calibration files, e.g. "polynomial", "guestrin".
  virtual std::string Kind() const = 0;
  /// Fits (or refits) from calibration points; on failure the mapper stays unfitted.
  virtual MapperFitReport Fit(const std::vector<CalibrationPoint>& points) = 0;
  virtual bool IsFitted() const = 0;
  /// Screen point of gaze (px) or nullopt (features missing, not fitted, no solution).
  virtual std::optional<Eigen::Vector2d> Map(const EyeFeatures& frame) const = 0;
  /// Options and fitted state, enough for MapperFromJson to rebuild an identical mapper.
  virtual nlohmann::json ToJson() const = 0;
  /// An unfitted copy with the same options (for cross-validation and repeated protocols).
  virtual std::unique_ptr<GazeMapper> CloneUnfitted() const = 0;
};

}  // namespace purkinje
