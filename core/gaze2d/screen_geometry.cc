#include "core/gaze2d/screen_geometry.h"

namespace purkinje {

ScreenGeometry ScreenGeometry::FromConfig(const ConfigNode& node) {
  ScreenGeometry s;
  s.width_px = node.Get<int>("width_px");
  s.height_px = node.Get<int>("height_px");
  node["width_px"].Checked(s.width_px, 16, 100000);
  node["height_px"].Checked(s.height_px, 16, 100000);
  s.width_mm = node["width_mm"].Checked(node.Get<double>("width_mm"), 1.0, 10000.0);
  s.height_mm = node["height_mm"].Checked(node.Get<double>("height_mm"), 1.0, 10000.0);
  s.viewing_distance_mm =
      node["viewing_distance_mm"].Checked(node.Get<double>("viewing_distance_mm"), 10.0, 10000.0);
  return s;
}

}  // namespace purkinje
