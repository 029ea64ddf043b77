// The one place where `purkinje track` reads a hardware scene (scenes/hardware/*.yaml, parsed
// by sim/scene/eye_rig_loader.h) to get what the tracker needs of it: the LED ids and the
// expected glint template for one eye. Adapt only this file if the scene format changes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/detect/glint_projection.h"
#include "core/detect/glint_template.h"

namespace purkinje::app {

struct SceneGlintLayout {
  std::string scene_name;
  std::vector<std::string> led_ids;             // rig order
  std::optional<GlintTemplate> glint_template;  // nullopt: fewer than 2 LEDs project
};

/// Loads `scene_path` and projects the LEDs of the `eye` ("left"/"right") rig onto a cornea
/// in primary position. Throws ConfigError naming file:line:field for a bad scene file and
/// std::invalid_argument for an unknown eye.
SceneGlintLayout LoadSceneGlintLayout(const std::string& scene_path, const std::string& eye,
                                      const CorneaSphere& cornea);

}  // namespace purkinje::app
