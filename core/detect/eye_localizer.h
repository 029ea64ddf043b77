// Step 1 of pupil detection (thesis 3.4.2): where in the frame is the eye?
//
// Two methods, tried in this order:
//  1. OpenCV's pre-trained Haar eye cascade (haarcascade_eye.xml from opencv-data), run on a
//     down-scaled frame. Its largest detection is the eye box; inside it the darkest
//     pupil-sized blob gives the pupil guess (the box centre is not the pupil).
//  2. When the cascade finds nothing, which is common in near-eye frames that are almost all
//     eye (the cascade was trained on eyes in faces), the darkest pupil-sized blob of the
//     whole down-scaled frame; the eye box is then the whole frame.
// Pixels are full-image pixels (core/camera/camera_model.h conventions).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "core/config/yaml_config.h"

namespace cv {
class CascadeClassifier;
}

namespace purkinje {

struct EyeLocalizerParams {
  std::string cascade_path = "haarcascade_eye.xml";  // resolved by ResolveCascadePath
  double scale = 0.25;                               // down-scaling of the frame for both methods
  double cascade_min_size_fraction = 0.2;  // smallest eye box, fraction of the frame height
  double dark_blob_diameter_px = 40;       // expected pupil diameter (full-resolution px)
  double min_contrast = 15;                // blob must be this much darker than the frame median
};

/// Reads `tracker.cascade` and the optional `tracker.localizer_*` keys; throws ConfigError.
EyeLocalizerParams LoadEyeLocalizerParams(const ConfigNode& tracker_root);

/// `name` itself if it is an existing file, else the file of that name in OpenCV's
/// haarcascades directory (/usr/share/opencv4/haarcascades/...). nullopt if neither exists.
std::optional<std::string> ResolveCascadePath(const std::string& name);

enum class EyeLocateMethod { kCascade, kDarkestBlob };
const char* ToString(EyeLocateMethod m);

struct EyeLocation {
  cv::Rect eye_box;  // full-image pixels
  Eigen::Vector2d pupil_guess_px{0, 0};
  EyeLocateMethod method = EyeLocateMethod::kDarkestBlob;
};

class EyeLocalizer {
 public:
  /// Loads the cascade; throws std::runtime_error naming the path if it cannot.
  explicit EyeLocalizer(const EyeLocalizerParams& params);
  ~EyeLocalizer();
  EyeLocalizer(EyeLocalizer&&) noexcept;
  EyeLocalizer& operator=(EyeLocalizer&&) noexcept;

  /// Locates the eye in an 8-bit grey frame. nullopt for an empty/non-CV_8UC1 frame or when
  /// no blob is `min_contrast` darker than the frame (e.g. a closed lid or a blank frame).
  std::optional<EyeLocation> Locate(const cv::Mat& gray) const;

  /// Method 2 alone, inside `region` (full-image pixels); same failure rules.
  std::optional<Eigen::Vector2d> DarkestBlob(const cv::Mat& gray, const cv::Rect& region) const;

  const EyeLocalizerParams& params() const { return params_; }

 private:
  EyeLocalizerParams params_;
  std::unique_ptr<cv::CascadeClassifier> cascade_;
};

}  // namespace purkinje
