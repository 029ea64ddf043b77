#include "eval/tracking/scene_glint_layout.h"

#include <algorithm>
#include <stdexcept>

#include "sim/scene/eye_rig_loader.h"

namespace purkinje::eval {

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
  if (out.glint_template) {
    double r_max = 0;
    for (const auto& led : rig.leds)
      if (const auto r = ExpectedGlintRadiusPx(rig.camera, rig.T_cam_from_head,
                                               led.position_head_mm, led.radius_mm, cornea))
        r_max = std::max(r_max, *r);
    if (r_max > 0) out.glint_template->set_expected_glint_radius_px(r_max);
  }
  return out;
}

}  // namespace purkinje::eval
