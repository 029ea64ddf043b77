// Run-time 2D point-of-gaze estimation for one eye: a calibrated mapper followed by the POG
// filter of eq 3.28, with counts of the frames that produced no estimate (lost pupil or
// glints, no solution) and of those that fell off the screen. Stateful only through the
// filter window; one instance per eye.
#pragma once

#include <memory>
#include <optional>

#include "core/gaze2d/gaze_mapper.h"
#include "core/gaze2d/pog_filter.h"
#include "core/gaze2d/screen_geometry.h"

namespace purkinje {

struct PogEstimate {
  std::optional<Eigen::Vector2d> raw_px;       // the mapper's estimate (nullopt: none)
  std::optional<Eigen::Vector2d> filtered_px;  // after eq 3.28 (nullopt when raw is)
  bool on_screen = false;                      // raw estimate within the screen
};

class Gaze2dEstimator {
 public:
  /// Takes a fitted mapper; throws std::invalid_argument for a null or unfitted one, so a
  /// refused calibration cannot be run by mistake.
  Gaze2dEstimator(std::unique_ptr<GazeMapper> mapper, const PogFilterOptions& filter,
                  const ScreenGeometry& screen);

  PogEstimate Update(const EyeFeatures& frame);

  int frames() const { return frames_; }
  int missing() const { return missing_; }      // no raw estimate
  int offscreen() const { return offscreen_; }  // raw estimate outside the screen
  int saccade_resets() const { return filter_.reset_count(); }
  const GazeMapper& mapper() const { return *mapper_; }

 private:
  std::unique_ptr<GazeMapper> mapper_;
  PogFilter filter_;
  ScreenGeometry screen_;
  int frames_ = 0, missing_ = 0, offscreen_ = 0;
};

}  // namespace purkinje
