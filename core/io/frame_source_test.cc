#include "core/io/frame_source.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace purkinje {
namespace {
namespace fs = std::filesystem;

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string operator/(const std::string& f) const { return (path_ / f).string(); }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

TEST(FrameSource, EyeSideFromName) {
  EXPECT_EQ(EyeSideFromFileName("frame_000012_left.png"), "left");
  EXPECT_EQ(EyeSideFromFileName("/a/b/frame_000012_RIGHT.PNG"), "right");
  EXPECT_EQ(EyeSideFromFileName("frame_000012.png"), "");
  EXPECT_EQ(EyeSideFromFileName("leftover.png"), "");
}

TEST(FrameSource, DirectorySkipsCorruptFilesAndKeepsOrder) {
  TempDir dir("purkinje_frames");
  for (int i : {2, 0, 3}) {
    cv::Mat img(48, 64, CV_8UC3, cv::Scalar(10 * i, 10 * i, 10 * i));
    for (const char* side : {"left", "right"}) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%06d_%s.png", i, side);
      ASSERT_TRUE(cv::imwrite(dir / name, img));
    }
  }
  // frame 1 is corrupt: a PNG header followed by garbage; plus a truncated copy of frame 2.
  {
    std::ofstream(dir / "frame_000001_left.png", std::ios::binary) << "\x89PNG\r\n\x1a\nnot really";
    std::ifstream in(dir / "frame_000002_right.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir / "frame_000004_right.png", std::ios::binary)
        << bytes.substr(0, bytes.size() / 3);
  }
  std::ofstream(dir / "truth.jsonl") << "{}\n";

  ImageDirectorySource all(dir.str());
  EXPECT_EQ(all.file_count(), 8u);
  std::vector<std::string> names;
  while (auto f = all.Next()) {
    EXPECT_EQ(f->gray.type(), CV_8UC1);
    EXPECT_EQ(f->index, static_cast<int64_t>(names.size()));
    names.push_back(f->name + ":" + f->eye);
  }
  const std::vector<std::string> want = {
      "frame_000000_left.png:left", "frame_000000_right.png:right",
      "frame_000002_left.png:left", "frame_000002_right.png:right",
      "frame_000003_left.png:left", "frame_000003_right.png:right"};
  EXPECT_EQ(names, want);
  EXPECT_EQ(all.stats().delivered, 6);
  EXPECT_EQ(all.stats().skipped_corrupt, 2);
  EXPECT_EQ(all.skipped_files(),
            (std::vector<std::string>{"frame_000001_left.png", "frame_000004_right.png"}));

  ImageDirectorySource left(dir.str(), "left");
  int n = 0;
  while (auto f = left.Next()) {
    EXPECT_EQ(f->eye, "left");
    ++n;
  }
  EXPECT_EQ(n, 3);
  EXPECT_EQ(left.stats().skipped_corrupt, 1);
}

TEST(FrameSource, MissingInputsAreClearErrors) {
  EXPECT_THROW(ImageDirectorySource("/nonexistent/purkinje"), std::runtime_error);
  try {
    OpenFrameSource("/nonexistent/video.avi");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/video.avi"), std::string::npos);
  }
}

TEST(FrameSource, VideoFile) {
  TempDir dir("purkinje_video");
  const std::string path = dir / "eye.avi";
  {
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(64, 48),
                      true);
    if (!w.isOpened()) GTEST_SKIP() << "no MJPG writer in this OpenCV build";
    for (int i = 0; i < 5; ++i)
      w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(40 * i, 40 * i, 40 * i)));
  }
  auto src = OpenFrameSource(path, "left");
  int n = 0;
  while (auto f = src->Next()) {
    EXPECT_EQ(f->gray.size(), cv::Size(64, 48));
    EXPECT_EQ(f->eye, "left");
    EXPECT_NEAR(f->gray.at<uint8_t>(10, 10), 40 * n, 6);
    ++n;
  }
  EXPECT_EQ(n, 5);
}

// A camera that delivers `good` frames, then fails `outage` reads and `failed_opens` reopen
// attempts, then works again.
class FlakyCamera : public cv::VideoCapture {
 public:
  FlakyCamera(int good, int failed_opens, int total)
      : good_(good), failed_opens_(failed_opens), total_(total) {}
  bool isOpened() const override { return open_; }
  bool open(int, int) override {
    ++open_calls;
    open_ = open_calls > failed_opens_;
    return open_;
  }
  void release() override { open_ = false; }
  bool read(cv::OutputArray image) override {
    if (!open_) return false;
    if (delivered_ == good_ && !dropped_) {  // the USB link drops once
      dropped_ = true;
      return false;
    }
    if (delivered_ >= total_) return false;
    cv::Mat(48, 64, CV_8UC3, cv::Scalar(delivered_, delivered_, delivered_)).copyTo(image);
    ++delivered_;
    return true;
  }
  int open_calls = 0;

 private:
  int good_, failed_opens_, total_;
  bool open_ = true, dropped_ = false;
  int delivered_ = 0;
};

TEST(FrameSource, CameraIsReopenedWithBackoffAfterALoss) {
  CameraSourceOptions o;
  o.first_backoff = std::chrono::milliseconds(1);
  o.max_backoff = std::chrono::milliseconds(4);
  o.max_reopen_attempts = 5;
  o.eye = "right";
  auto cam = std::make_unique<FlakyCamera>(3, 2, 6);
  FlakyCamera* raw = cam.get();
  CameraSource src(std::move(cam), 0, o);
  std::vector<int> values;
  while (auto f = src.Next()) {
    EXPECT_EQ(f->eye, "right");
    EXPECT_EQ(f->gray.type(), CV_8UC1);
    values.push_back(f->gray.at<uint8_t>(0, 0));
  }
  // 3 frames, the loss, 2 failed reopens, a good one, 3 more frames; then the camera opens
  // but never delivers again: after 5 failed reads the source gives up (no endless retry).
  EXPECT_EQ(values, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(src.stats().delivered, 6);
  EXPECT_EQ(raw->open_calls, 3 + 5);
  EXPECT_EQ(src.stats().reopens, 1 + 5);
}

TEST(FrameSource, ToGray8) {
  EXPECT_EQ(ToGray8(cv::Mat(4, 4, CV_16UC1, cv::Scalar(65535))).at<uint8_t>(0, 0), 255);
  EXPECT_EQ(ToGray8(cv::Mat(4, 4, CV_8UC4)).type(), CV_8UC1);
  EXPECT_TRUE(ToGray8(cv::Mat(4, 4, CV_32FC1)).empty());
}

}  // namespace
}  // namespace purkinje
