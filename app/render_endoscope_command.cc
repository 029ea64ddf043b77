// `purkinje render-endoscope --scene scenes/endoscope/default.yaml --object board1 --out DIR`:
// renders the stereo endoscope view of a scene for a person to look at. Writes
//   DIR/left.png, DIR/right.png      the two console screens (8-bit, as rendered)
//   DIR/stereo_pair.png              side by side (left | right)
//   DIR/annotated_pair.png           the pair with each landmark's true projection marked
//   DIR/depth_left.png               the left depth map, near = bright (for looking at)
//   DIR/landmarks.json               every visible landmark: world position, both projections
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "app/command_registry.h"
#include "sim/endoscope/endoscope_scene.h"
#include "sim/endoscope/scene_renderer.h"

namespace purkinje::app {
namespace {

struct RenderEndoscopeOptions {
  std::string scene = "scenes/endoscope/default.yaml";
  std::vector<std::string> objects;
  std::string out;
};

void Write(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
}

int RunRenderEndoscope(const RenderEndoscopeOptions& o) {
  const sim::EndoscopeScene scene = sim::EndoscopeScene::LoadFile(o.scene);
  auto created = sim::SceneRenderer::Create(scene);
  if (auto* error = std::get_if<std::string>(&created)) {
    spdlog::error("cannot create the renderer: {}", *error);
    return 1;
  }
  auto& renderer = *std::get<std::unique_ptr<sim::SceneRenderer>>(created);
  if (!o.objects.empty()) renderer.ShowOnly(o.objects);
  spdlog::info("rendering {} with {}", o.scene, renderer.GlDescription());
  const sim::StereoFrame frame = renderer.Render();

  std::filesystem::create_directories(o.out);
  Write(o.out + "/left.png", frame.left_bgr);
  Write(o.out + "/right.png", frame.right_bgr);
  cv::Mat pair;
  cv::hconcat(frame.left_bgr, frame.right_bgr, pair);
  Write(o.out + "/stereo_pair.png", pair);

  cv::Mat depth8(frame.left_depth_mm.size(), CV_8UC1, cv::Scalar(0));
  double lo = 0, hi = 0;
  cv::minMaxLoc(frame.left_depth_mm, nullptr, &hi);
  lo = hi;
  for (int v = 0; v < depth8.rows; ++v) {
    for (int u = 0; u < depth8.cols; ++u) {
      const float z = frame.left_depth_mm.at<float>(v, u);
      if (z > 0) lo = std::min(lo, static_cast<double>(z));
    }
  }
  for (int v = 0; v < depth8.rows; ++v) {
    for (int u = 0; u < depth8.cols; ++u) {
      const float z = frame.left_depth_mm.at<float>(v, u);
      if (z > 0)
        depth8.at<uchar>(v, u) = cv::saturate_cast<uchar>(255 - 200 * (z - lo) / (hi - lo + 1e-9));
    }
  }
  Write(o.out + "/depth_left.png", depth8);

  nlohmann::json marks = nlohmann::json::array();
  cv::Mat left = frame.left_bgr.clone(), right = frame.right_bgr.clone();
  const int width = frame.left_bgr.cols;
  for (const std::string& name : renderer.ObjectNames()) {
    const bool shown = o.objects.empty()
                           ? [&] {
                               for (const auto& s : scene.objects)
                                 if (s.name == name) return s.visible;
                               return false;
                             }()
                           : std::find(o.objects.begin(), o.objects.end(), name) != o.objects.end();
    if (!shown) continue;
    for (const auto& [lm, p_obj] : renderer.ObjectLandmarks(name)) {
      const Eigen::Vector3d p = *renderer.LandmarkWorld(name, lm);
      const sim::StereoProjection proj = renderer.ProjectWorld(p);
      nlohmann::json j = {{"object", name},
                          {"landmark", lm},
                          {"world_mm", {p.x(), p.y(), p.z()}},
                          {"depth_left_mm", proj.p_left_mm.z()}};
      auto draw = [&](cv::Mat& img, const std::optional<Eigen::Vector2d>& uv, const char* key) {
        if (!uv) return;
        j[key] = {uv->x(), uv->y()};
        cv::drawMarker(img, cv::Point(cvRound(uv->x()), cvRound(uv->y())), cv::Scalar(0, 255, 0),
                       cv::MARKER_CROSS, 7, 1);
      };
      draw(left, proj.left_px, "left_px");
      draw(right, proj.right_px, "right_px");
      marks.push_back(j);
    }
  }
  cv::hconcat(left, right, pair);
  cv::putText(pair, "left", {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {255, 255, 255}, 1);
  cv::putText(pair, "right", {width + 8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {255, 255, 255}, 1);
  Write(o.out + "/annotated_pair.png", pair);
  std::ofstream(o.out + "/landmarks.json") << marks.dump(2) << "\n";
  spdlog::info("wrote {}/stereo_pair.png ({} landmarks)", o.out, marks.size());
  return 0;
}

CommandRegistrar reg("render-endoscope", "Render the stereo endoscope view of a scene to PNGs",
                     [](CLI::App& c) -> CommandRun {
                       auto o = std::make_shared<RenderEndoscopeOptions>();
                       c.add_option("--scene", o->scene, "Endoscope scene YAML")
                           ->capture_default_str()
                           ->check(CLI::ExistingFile);
                       c.add_option("--object", o->objects,
                                    "Object(s) to show (repeatable); default: the scene's "
                                    "visible objects");
                       c.add_option("--out", o->out, "Output folder")->required();
                       return [o] { return RunRenderEndoscope(*o); };
                     });

}  // namespace
}  // namespace purkinje::app
