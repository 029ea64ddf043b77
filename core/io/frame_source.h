// Sources of 8-bit grey eye images for the tracker: an image directory, a video file or a
// live camera. Next() returns frames in order until the source is exhausted (nullopt).
//
// Bad input never ends a run: an unreadable or corrupt image file is skipped, counted and
// logged; a camera that stops delivering is reported, released and reopened with
// exponential backoff, and only given up after `max_reopen_attempts` failures in a row.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cv {
class VideoCapture;
}

namespace purkinje {

struct Frame {
  cv::Mat gray;       // CV_8UC1 (colour input is converted)
  std::string name;   // file name (directory), "frame_N" (video/camera)
  std::string eye;    // "left"/"right" from a `..._left.png` / `..._right.png` name, else ""
  int64_t index = 0;  // 0-based position among the delivered frames
  double time_s = 0;  // capture time since the source opened (video: position in the file)
};

struct FrameSourceStats {
  int64_t delivered = 0;
  int64_t skipped_corrupt = 0;  // unreadable files / failed decodes
  int64_t reopens = 0;          // camera reconnections
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::optional<Frame> Next() = 0;
  const FrameSourceStats& stats() const { return stats_; }

 protected:
  FrameSourceStats stats_;
};

/// "left"/"right" when the file stem ends in `_left`/`_right` (simulator naming
/// frame_NNNNNN_left.png), else "".
std::string EyeSideFromFileName(const std::string& file_name);

/// Image files (png, jpg, jpeg, bmp, tif, tiff, pgm, ppm; case-insensitive) of a directory,
/// sorted by name; other files (truth.jsonl, ...) are ignored. `eye_filter` "" keeps all,
/// "left"/"right" keeps only images whose name says that side.
class ImageDirectorySource : public FrameSource {
 public:
  /// Throws std::runtime_error naming the directory if it does not exist or is unreadable.
  explicit ImageDirectorySource(const std::string& dir, const std::string& eye_filter = "");
  std::optional<Frame> Next() override;
  size_t file_count() const { return files_.size(); }
  /// Names of the files skipped as corrupt so far.
  const std::vector<std::string>& skipped_files() const { return skipped_; }

 private:
  std::vector<std::string> files_;
  std::vector<std::string> skipped_;
  size_t next_ = 0;
};

/// A video file read with cv::VideoCapture. `eye` labels every frame.
class VideoFileSource : public FrameSource {
 public:
  /// Throws std::runtime_error naming the file if it cannot be opened.
  VideoFileSource(const std::string& path, const std::string& eye = "");
  ~VideoFileSource() override;
  std::optional<Frame> Next() override;

 private:
  std::unique_ptr<cv::VideoCapture> cap_;
  std::string eye_;
  int64_t read_ = 0;
};

struct CameraSourceOptions {
  int max_reopen_attempts = 8;
  std::chrono::milliseconds first_backoff{100};  // doubled after every failed reopen
  std::chrono::milliseconds max_backoff{2000};
  std::string eye;
};

/// A live camera by index. A failed grab is logged; the camera is released and reopened,
/// waiting first_backoff, 2x, 4x ... (capped) before each attempt. After
/// max_reopen_attempts failed reads in a row (whether or not the reopen itself succeeded)
/// the source ends.
class CameraSource : public FrameSource {
 public:
  /// Throws std::runtime_error if the camera cannot be opened at all.
  CameraSource(int index, CameraSourceOptions options = {});
  /// With a given capture object (already opened on `index`), e.g. a test double: its
  /// open/read/release are virtual in cv::VideoCapture.
  CameraSource(std::unique_ptr<cv::VideoCapture> capture, int index,
               CameraSourceOptions options = {});
  ~CameraSource() override;
  std::optional<Frame> Next() override;

 private:
  int index_;
  CameraSourceOptions options_;
  std::unique_ptr<cv::VideoCapture> cap_;
  std::chrono::steady_clock::time_point start_;
};

/// A directory, an all-digit string (camera index), or else a video file.
std::unique_ptr<FrameSource> OpenFrameSource(const std::string& input, const std::string& eye = "");

/// Converts any 8/16-bit 1/3/4-channel image to CV_8UC1; empty Mat for anything else.
cv::Mat ToGray8(const cv::Mat& image);

}  // namespace purkinje
