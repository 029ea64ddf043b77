// Per-frame eye features that the 2D gaze stage consumes: the pupil centre and the corneal
// reflections (glints) of one eye in one camera image, with the frame's timestamp.
//
// Units and frames: pixels in the eye camera's image frame (core/camera/camera_model.h);
// seconds on the tracker's clock. Glints are indexed by LED (glints_px[i] is the reflection of
// LED i, nullopt when it was not detected), so the same index means the same light in every
// frame; the detector's matching step (thesis 3.4.3, g0/g1/g2) provides that identity.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace purkinje {

enum class EyeSide { kLeft, kRight };

inline std::string EyeSideName(EyeSide e) { return e == EyeSide::kLeft ? "left" : "right"; }

struct EyeFeatures {
  double timestamp_s = 0;
  std::optional<Eigen::Vector2d> pupil_px;                // pupil centre, nullopt if lost
  std::vector<std::optional<Eigen::Vector2d>> glints_px;  // per LED, nullopt if not seen

  int VisibleGlintCount() const {
    int n = 0;
    for (const auto& g : glints_px) n += g.has_value() ? 1 : 0;
    return n;
  }
};

}  // namespace purkinje
