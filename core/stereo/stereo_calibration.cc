#include "core/stereo/stereo_calibration.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

namespace purkinje {
namespace {

CameraIntrinsics ToIntrinsics(const cv::Mat& K, const cv::Mat& D, cv::Size size) {
  CameraIntrinsics c;
  c.fx_px = K.at<double>(0, 0);
  c.fy_px = K.at<double>(1, 1);
  c.cx_px = K.at<double>(0, 2);
  c.cy_px = K.at<double>(1, 2);
  c.width_px = size.width;
  c.height_px = size.height;
  const cv::Mat d = D.reshape(1, 1);
  auto at = [&](int i) { return i < d.cols ? d.at<double>(0, i) : 0.0; };
  c.dist = {at(0), at(1), at(2), at(3), at(4)};
  return c;
}

}  // namespace

std::vector<cv::Point3f> CheckerboardObjectPoints(const CheckerboardSpec& spec) {
  std::vector<cv::Point3f> p;
  for (int r = 0; r < spec.inner_rows; ++r)
    for (int c = 0; c < spec.inner_cols; ++c)
      p.emplace_back(static_cast<float>(c * spec.square_mm), static_cast<float>(r * spec.square_mm),
                     0.f);
  return p;
}

std::optional<std::vector<cv::Point2f>> DetectCheckerboard(const cv::Mat& image,
                                                           const CheckerboardSpec& spec,
                                                           int subpix_window_px) {
  if (image.empty()) return std::nullopt;
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = image;
  }
  if (gray.depth() != CV_8U) return std::nullopt;
  std::vector<cv::Point2f> corners;
  const cv::Size pattern(spec.inner_cols, spec.inner_rows);
  const bool found = cv::findChessboardCorners(
      gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  if (!found || corners.size() != static_cast<size_t>(spec.inner_cols * spec.inner_rows))
    return std::nullopt;
  cv::cornerSubPix(gray, corners, cv::Size(subpix_window_px, subpix_window_px), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  return corners;
}

std::optional<StereoCalibrationResult> CalibrateStereoFromCorners(
    const CheckerboardSpec& spec, const std::vector<std::vector<cv::Point2f>>& left_corners,
    const std::vector<std::vector<cv::Point2f>>& right_corners, cv::Size image_size,
    const StereoCalibrationOptions& options, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<StereoCalibrationResult> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (left_corners.size() != right_corners.size()) return fail("left and right view counts differ");
  const size_t expected = static_cast<size_t>(spec.inner_cols * spec.inner_rows);
  const std::vector<cv::Point3f> board = CheckerboardObjectPoints(spec);
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> l, r;
  StereoCalibrationResult out;
  for (size_t i = 0; i < left_corners.size(); ++i) {
    if (left_corners[i].size() != expected || right_corners[i].size() != expected) {
      ++out.views_skipped;
      continue;
    }
    obj.push_back(board);
    l.push_back(left_corners[i]);
    r.push_back(right_corners[i]);
  }
  out.views_used = static_cast<int>(obj.size());
  if (obj.size() < 3)
    return fail("need >= 3 views with the board in both images, have " +
                std::to_string(obj.size()));
  int flags = 0;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  const cv::TermCriteria crit(cv::TermCriteria::COUNT + cv::TermCriteria::EPS,
                              options.max_iterations, 1e-12);
  cv::Mat Kl, Dl, Kr, Dr;
  std::vector<cv::Mat> rv, tv;
  try {
    out.rms_left_px = cv::calibrateCamera(obj, l, image_size, Kl, Dl, rv, tv, flags, crit);
    out.rms_right_px = cv::calibrateCamera(obj, r, image_size, Kr, Dr, rv, tv, flags, crit);
    cv::Mat R, T, E, F;
    // Joint refinement of both cameras and the extrinsics from the per-camera starting point.
    out.rms_stereo_px = cv::stereoCalibrate(obj, l, r, Kl, Dl, Kr, Dr, image_size, R, T, E, F,
                                            flags | cv::CALIB_USE_INTRINSIC_GUESS, crit);
    out.rig.left = ToIntrinsics(Kl, Dl, image_size);
    out.rig.right = ToIntrinsics(Kr, Dr, image_size);
    cv::cv2eigen(R, out.rig.R_right_from_left);
    cv::Mat Td;
    T.convertTo(Td, CV_64F);
    out.rig.t_right_from_left_mm = {Td.at<double>(0), Td.at<double>(1), Td.at<double>(2)};
  } catch (const cv::Exception& e) {
    return fail(std::string("OpenCV calibration failed: ") + e.what());
  }
  return out;
}

std::optional<StereoCalibrationResult> CalibrateStereoFromImages(
    const CheckerboardSpec& spec, const std::vector<cv::Mat>& left_images,
    const std::vector<cv::Mat>& right_images, const StereoCalibrationOptions& options,
    std::string* error) {
  if (left_images.size() != right_images.size() || left_images.empty()) {
    if (error) *error = "need the same, non-zero number of left and right images";
    return std::nullopt;
  }
  const cv::Size size = left_images.front().size();
  std::vector<std::vector<cv::Point2f>> l, r;
  int skipped = 0;
  for (size_t i = 0; i < left_images.size(); ++i) {
    if (left_images[i].size() != size || right_images[i].size() != size) {
      if (error) *error = "image " + std::to_string(i) + " differs in size from the first";
      return std::nullopt;
    }
    const auto cl = DetectCheckerboard(left_images[i], spec, options.subpix_window_px);
    const auto cr = DetectCheckerboard(right_images[i], spec, options.subpix_window_px);
    if (!cl || !cr) {
      ++skipped;
      continue;
    }
    l.push_back(*cl);
    r.push_back(*cr);
  }
  auto res = CalibrateStereoFromCorners(spec, l, r, size, options, error);
  if (res) res->views_skipped += skipped;
  return res;
}

}  // namespace purkinje
