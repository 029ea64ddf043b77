#include "app/track_scene.h"

#include <stdexcept>

#include "sim/scene/eye_rig_loader.h"

namespace purkinje::app {

SceneGlintLayout LoadSceneGlintLayout(const std::string& scene_path, const std::string& eye,
                                      const CorneaSphere& cornea) {
  if (eye != "left" && eye != "right")
    throw std::invalid_argument("eye must be left or right, got '" + eye + "'");
  const sim::StereoScene scene = sim::LoadStereoScene(scene_path);
  const sim::EyeRig& rig = scene.Rig(eye == "left" ? sim::EyeSide::kLeft : sim::EyeSide::kRight);
  SceneGlintLayout out;
  out.scene_name = scene.name;
  std::vector<Eigen::Vector3d> pos;
  for (const auto& led : rig.leds) {
    out.led_ids.push_back(led.id);
    pos.push_back(led.position_head_mm);
  }
  out.glint_template =
      ProjectGlintTemplate(rig.camera, rig.T_cam_from_head, out.led_ids, pos, cornea);
  return out;
}

}  // namespace purkinje::app
