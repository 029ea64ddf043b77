#include "core/gaze2d/gaze2d_estimator.h"

#include <stdexcept>

namespace purkinje {

Gaze2dEstimator::Gaze2dEstimator(std::unique_ptr<GazeMapper> mapper, const PogFilterOptions& filter,
                                 const ScreenGeometry& screen)
    : mapper_(std::move(mapper)), filter_(filter), screen_(screen) {
  if (!mapper_ || !mapper_->IsFitted())
    throw std::invalid_argument("Gaze2dEstimator: the mapper is missing or not calibrated");
}

PogEstimate Gaze2dEstimator::Update(const EyeFeatures& frame) {
  ++frames_;
  PogEstimate e;
  e.raw_px = mapper_->Map(frame);
  if (!e.raw_px) {
    ++missing_;
    filter_.Update(std::nullopt);
    return e;
  }
  e.on_screen = screen_.Contains(*e.raw_px);
  if (!e.on_screen) ++offscreen_;
  e.filtered_px = filter_.Update(e.raw_px);
  return e;
}

}  // namespace purkinje
