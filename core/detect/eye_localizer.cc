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
  const int k = std::max(3, static_cast<int>(std::lround(params_.dark_blob_diameter_px * s)) | 1);
  if (region.width * s < k || region.height * s < k) return std::nullopt;
  cv::Mat small, mean;
  cv::resize(gray(region), small, cv::Size(), s, s, cv::INTER_AREA);
  // Mean over a pupil-sized box: lashes and lid creases are darker than the pupil in places
  // but much thinner, so they lose against the pupil at this kernel size.
  cv::boxFilter(small, mean, CV_32F, cv::Size(k, k), cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
  const int m = k / 2;  // ignore the border where the box is mostly replicated pixels
  const cv::Rect inner(m, m, mean.cols - 2 * m, mean.rows - 2 * m);
  if (inner.width <= 0 || inner.height <= 0) return std::nullopt;
  double min_v = 0;
  cv::Point min_loc;
  cv::minMaxLoc(mean(inner), &min_v, nullptr, &min_loc);
  // Median of the down-scaled region as the reference "not pupil" level.
  std::vector<uint8_t> v(small.begin<uint8_t>(), small.end<uint8_t>());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  if (v[v.size() / 2] - min_v < params_.min_contrast) return std::nullopt;
  // A pupil larger than the kernel gives a plateau of near-minimal means; its centre, not
  // its first pixel, is the pupil guess. Plateau: the connected region around the minimum
  // within 10 % of the contrast of it.
  const double median = v[v.size() / 2];
  cv::Mat mask = mean(inner) <= min_v + 0.1 * (median - min_v);
  cv::Mat labels, stats, centroids;
  cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const int label = labels.at<int>(min_loc);
  const double cu = centroids.at<double>(label, 0), cv_ = centroids.at<double>(label, 1);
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
