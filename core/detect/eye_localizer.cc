#include "core/detect/eye_localizer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <stdexcept>

namespace purkinje {

EyeLocalizerParams LoadEyeLocalizerParams(const ConfigNode& root) {
  const ConfigNode t = root["tracker"];
  EyeLocalizerParams p;
  p.cascade_path = t.Get<std::string>("cascade");
  auto opt = [&](const char* key, double& v, double lo, double hi) {
    if (t.Has(key)) v = t[key].Checked(t.Get<double>(key), lo, hi);
  };
  opt("localizer_scale", p.scale, 0.05, 1.0);
  opt("localizer_cascade_min_size_fraction", p.cascade_min_size_fraction, 0.01, 1.0);
  opt("localizer_dark_blob_diameter_px", p.dark_blob_diameter_px, 2, 1000);
  opt("localizer_min_contrast", p.min_contrast, 0, 255);
  return p;
}

std::optional<std::string> ResolveCascadePath(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return name;
  for (const char* dir :
       {"/usr/share/opencv4/haarcascades", "/usr/local/share/opencv4/haarcascades",
        "/usr/share/opencv/haarcascades"}) {
    const fs::path p = fs::path(dir) / fs::path(name).filename();
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return std::nullopt;
}

const char* ToString(EyeLocateMethod m) {
  return m == EyeLocateMethod::kCascade ? "cascade" : "darkest_blob";
}

EyeLocalizer::EyeLocalizer(const EyeLocalizerParams& params)
    : params_(params), cascade_(std::make_unique<cv::CascadeClassifier>()) {
  const auto path = ResolveCascadePath(params.cascade_path);
  if (!path) {
    throw std::runtime_error("eye localiser: Haar cascade '" + params.cascade_path +
                             "' not found (install opencv-data or give a path)");
  }
  if (!cascade_->load(*path)) {
    throw std::runtime_error("eye localiser: cannot load Haar cascade '" + *path + "'");
  }
}

EyeLocalizer::~EyeLocalizer() = default;
EyeLocalizer::EyeLocalizer(EyeLocalizer&&) noexcept = default;
EyeLocalizer& EyeLocalizer::operator=(EyeLocalizer&&) noexcept = default;

std::optional<Eigen::Vector2d> EyeLocalizer::DarkestBlob(const cv::Mat& gray,
                                                         const cv::Rect& region_in) const {
  if (gray.empty() || gray.type() != CV_8UC1) return std::nullopt;
  const cv::Rect region = region_in & cv::Rect(0, 0, gray.cols, gray.rows);
  const double s = params_.scale;
  const int k_min =
      std::max(3, static_cast<int>(std::lround(0.75 * params_.dark_blob_diameter_px * s)) | 1);
  if (region.width * s < k_min || region.height * s < k_min) return std::nullopt;
  cv::Mat small;
  cv::resize(gray(region), small, cv::Size(), s, s, cv::INTER_AREA);
  // Centre-surround contrast: mean of the ring between a pupil-sized box (k) and a box twice
  // its side (2k), minus the mean of the inner box. The pupil is dark *and* surrounded by the
  // brighter iris; lashes and lid creases are thin, and the unlit dark surroundings of a
  // near-eye IR frame are dark but have no bright surround, so neither wins. Several box
  // sizes around the expected pupil diameter, since pupils dilate and distances vary; the
  // best contrast over all sizes wins.
  double best_v = -1;
  int best_m = 0;
  cv::Point best_loc;
  cv::Mat best_score;
  for (const double f : {0.75, 1.0, 1.5, 2.0, 3.0}) {
    const int k =
        std::max(3, static_cast<int>(std::lround(f * params_.dark_blob_diameter_px * s)) | 1);
    const int m = k / 2;  // ignore the border where the box is mostly replicated pixels
    if (small.cols - 2 * m <= 0 || small.rows - 2 * m <= 0) break;
    cv::Mat inner_mean, outer_mean;
    cv::boxFilter(small, inner_mean, CV_32F, cv::Size(k, k), cv::Point(-1, -1), true,
                  cv::BORDER_REPLICATE);
    cv::boxFilter(small, outer_mean, CV_32F, cv::Size(2 * k, 2 * k), cv::Point(-1, -1), true,
                  cv::BORDER_REPLICATE);
    const cv::Mat score = ((4.0 * outer_mean - inner_mean) / 3.0 - inner_mean)(  // ring - inner
        cv::Rect(m, m, small.cols - 2 * m, small.rows - 2 * m));
    double v = 0;
    cv::Point loc;
    cv::minMaxLoc(score, nullptr, &v, nullptr, &loc);
    if (v > best_v) {
      best_v = v;
      best_loc = loc;
      best_m = m;
      best_score = score;
    }
  }
  if (best_v < params_.min_contrast) return std::nullopt;
  // A pupil larger than the kernel gives a plateau of near-maximal scores; its centre, not
  // its first pixel, is the pupil guess. Plateau: the connected region around the maximum
  // scoring at least 90 % of it.
  cv::Mat mask = best_score >= 0.9 * best_v;
  cv::Mat labels, stats, centroids;
  cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const int label = labels.at<int>(best_loc);
  const double cu = centroids.at<double>(label, 0), cv_ = centroids.at<double>(label, 1);
  const int m = best_m;
  // Back to full resolution (pixel centres, as eq 3.10 maps the sub-sampled gradient centre).
  const double us = (cu + m + 0.5) / s - 0.5;
  const double vs = (cv_ + m + 0.5) / s - 0.5;
  return Eigen::Vector2d(region.x + us, region.y + vs);
}

std::optional<EyeLocation> EyeLocalizer::Locate(const cv::Mat& gray) const {
  if (gray.empty() || gray.type() != CV_8UC1) return std::nullopt;
  const double s = params_.scale;
  cv::Mat small;
  cv::resize(gray, small, cv::Size(), s, s, cv::INTER_AREA);
  std::vector<cv::Rect> eyes;
  const int min_side =
      std::max(8, static_cast<int>(small.rows * params_.cascade_min_size_fraction));
  cascade_->detectMultiScale(small, eyes, 1.1, 3, 0, cv::Size(min_side, min_side));
  if (!eyes.empty()) {
    const cv::Rect best =
        *std::max_element(eyes.begin(), eyes.end(),
                          [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
    const cv::Rect box(static_cast<int>(best.x / s), static_cast<int>(best.y / s),
                       static_cast<int>(best.width / s), static_cast<int>(best.height / s));
    const cv::Rect clipped = box & cv::Rect(0, 0, gray.cols, gray.rows);
    if (auto guess = DarkestBlob(gray, clipped)) {
      return EyeLocation{clipped, *guess, EyeLocateMethod::kCascade};
    }
  }
  const cv::Rect all(0, 0, gray.cols, gray.rows);
  if (auto guess = DarkestBlob(gray, all)) {
    return EyeLocation{all, *guess, EyeLocateMethod::kDarkestBlob};
  }
  return std::nullopt;
}

}  // namespace purkinje
