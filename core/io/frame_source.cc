#include "core/io/frame_source.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <thread>

namespace purkinje {
namespace fs = std::filesystem;

namespace {
std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
bool IsImageFile(const fs::path& p) {
  static const std::vector<std::string> exts = {".png", ".jpg",  ".jpeg", ".bmp",
                                                ".tif", ".tiff", ".pgm",  ".ppm"};
  return std::find(exts.begin(), exts.end(), Lower(p.extension().string())) != exts.end();
}
bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

cv::Mat ToGray8(const cv::Mat& image) {
  if (image.empty()) return {};
  cv::Mat m = image;
  if (m.depth() == CV_16U) m.convertTo(m, CV_8U, 1.0 / 257.0);
  if (m.depth() != CV_8U) return {};
  cv::Mat out;
  switch (m.channels()) {
    case 1:
      return m;
    case 3:
      cv::cvtColor(m, out, cv::COLOR_BGR2GRAY);
      return out;
    case 4:
      cv::cvtColor(m, out, cv::COLOR_BGRA2GRAY);
      return out;
    default:
      return {};
  }
}

std::string EyeSideFromFileName(const std::string& file_name) {
  const std::string stem = Lower(fs::path(file_name).stem().string());
  if (EndsWith(stem, "_left")) return "left";
  if (EndsWith(stem, "_right")) return "right";
  return "";
}

ImageDirectorySource::ImageDirectorySource(const std::string& dir, const std::string& eye_filter) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("image directory '" + dir + "' does not exist");
  fs::directory_iterator it(dir, ec), end;
  if (ec) throw std::runtime_error("cannot read image directory '" + dir + "': " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw std::runtime_error("cannot read image directory '" + dir + "': " + ec.message());
    if (!it->is_regular_file(ec) || !IsImageFile(it->path())) continue;
    if (!eye_filter.empty() && EyeSideFromFileName(it->path().filename().string()) != eye_filter)
      continue;
    files_.push_back(it->path().string());
  }
  std::sort(files_.begin(), files_.end());
}

std::optional<Frame> ImageDirectorySource::Next() {
  while (next_ < files_.size()) {
    const std::string& path = files_[next_++];
    cv::Mat gray;
    try {
      gray = ToGray8(cv::imread(path, cv::IMREAD_UNCHANGED));
    } catch (const cv::Exception& e) {
      gray.release();
    }
    if (gray.empty()) {
      ++stats_.skipped_corrupt;
      skipped_.push_back(fs::path(path).filename().string());
      spdlog::warn("skipping unreadable or corrupt image '{}' ({} skipped so far)", path,
                   stats_.skipped_corrupt);
      continue;
    }
    Frame f;
    f.gray = gray;
    f.name = fs::path(path).filename().string();
    f.eye = EyeSideFromFileName(f.name);
    f.index = stats_.delivered++;
    return f;
  }
  return std::nullopt;
}

VideoFileSource::VideoFileSource(const std::string& path, const std::string& eye)
    : cap_(std::make_unique<cv::VideoCapture>(path)), eye_(eye) {
  if (!cap_->isOpened()) throw std::runtime_error("cannot open video file '" + path + "'");
}
VideoFileSource::~VideoFileSource() = default;

std::optional<Frame> VideoFileSource::Next() {
  while (true) {
    cv::Mat raw;
    if (!cap_->read(raw)) return std::nullopt;  // end of file (or an unrecoverable stream)
    const int64_t n = read_++;
    cv::Mat gray = ToGray8(raw);
    if (gray.empty()) {
      ++stats_.skipped_corrupt;
      spdlog::warn("skipping undecodable video frame {}", n);
      continue;
    }
    Frame f;
    f.gray = gray;
    f.name = "frame_" + std::to_string(n);
    f.eye = eye_;
    f.index = stats_.delivered++;
    f.time_s = cap_->get(cv::CAP_PROP_POS_MSEC) / 1000.0;
    return f;
  }
}

CameraSource::CameraSource(int index, CameraSourceOptions options)
    : index_(index),
      options_(std::move(options)),
      cap_(std::make_unique<cv::VideoCapture>(index)),
      start_(std::chrono::steady_clock::now()) {
  if (!cap_->isOpened()) throw std::runtime_error("cannot open camera " + std::to_string(index));
}
CameraSource::CameraSource(std::unique_ptr<cv::VideoCapture> capture, int index,
                           CameraSourceOptions options)
    : index_(index),
      options_(std::move(options)),
      cap_(std::move(capture)),
      start_(std::chrono::steady_clock::now()) {
  if (!cap_ || !cap_->isOpened())
    throw std::runtime_error("cannot open camera " + std::to_string(index));
}
CameraSource::~CameraSource() = default;

std::optional<Frame> CameraSource::Next() {
  // Failed reads in a row, across reopens: a camera that reopens but never delivers is given
  // up too, not retried forever.
  int failures = 0;
  auto wait = options_.first_backoff;
  while (true) {
    cv::Mat raw;
    if (cap_->isOpened() && cap_->read(raw)) {
      cv::Mat gray = ToGray8(raw);
      if (gray.empty()) {
        ++stats_.skipped_corrupt;
        continue;
      }
      Frame f;
      f.gray = gray;
      f.index = stats_.delivered++;
      f.name = "frame_" + std::to_string(f.index);
      f.eye = options_.eye;
      f.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      return f;
    }
    if (++failures > options_.max_reopen_attempts) {
      spdlog::error("camera {}: no frame after {} reopen attempts; giving up", index_,
                    options_.max_reopen_attempts);
      return std::nullopt;
    }
    spdlog::error("camera {} lost (no frame); reopen attempt {}/{} in {} ms", index_, failures,
                  options_.max_reopen_attempts, wait.count());
    cap_->release();
    std::this_thread::sleep_for(wait);
    wait = std::min(options_.max_backoff, wait * 2);
    if (cap_->open(index_) && cap_->isOpened()) {
      ++stats_.reopens;
      spdlog::info("camera {} reopened", index_);
    }
  }
}

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& input, const std::string& eye) {
  std::error_code ec;
  if (fs::is_directory(input, ec)) return std::make_unique<ImageDirectorySource>(input, eye);
  if (!input.empty() &&
      std::all_of(input.begin(), input.end(), [](unsigned char c) { return std::isdigit(c); })) {
    CameraSourceOptions o;
    o.eye = eye;
    return std::make_unique<CameraSource>(std::stoi(input), o);
  }
  if (!fs::exists(input, ec)) throw std::runtime_error("input '" + input + "' does not exist");
  return std::make_unique<VideoFileSource>(input, eye);
}

}  // namespace purkinje
