// One tracked eye image as the JSON object `purkinje track` writes per line:
//   image, eye, state, confidence, search_mode, locate_method, pupil_center_px [u, v],
//   pupil_ellipse {cx, cy, a, b, angle_deg} (semi-axes, px), pupil_diameter_px,
//   glints [{led, px: [u, v]}], missing_glints [led], pupil_glint_px [{led, px}] (pupil centre
//   minus glint), glint_candidates, glint_method (template | previous_frame), ms (total) and
//   ms_stages {localize, pupil, pupil_rough, pupil_contour, pupil_fit, glint}.
//   pupil_validity {boundary_support, axis_ratio, size_change} with a pupil (final detector);
//   rejected_pupil {ellipse, validity {..., reason}} when the validity checks refused an
//   ellipse and no pupil was found (core/detect/pupil_validity.h).
// Pupil fields are null when no pupil was found; glint_method / locate_method null when unused.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/tracker/eye_tracker.h"

namespace purkinje {

nlohmann::json EyeFrameResultToJson(const std::string& image, const std::string& eye,
                                    const EyeFrameResult& result);

}  // namespace purkinje
