#include "sim/eye/eye_truth.h"

namespace purkinje::sim {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json Glints(const std::vector<GlintTruth>& glints) {
  nlohmann::json a = nlohmann::json::array();
  for (const GlintTruth& g : glints)
    a.push_back({{"led", g.led},
                 {"px", {g.px.x(), g.px.y()}},
                 {"visible", g.visible},
                 {"radius_px", g.radius_px}});
  return a;
}

}  // namespace

nlohmann::json ToJson(const EyeTruth& t) {
  nlohmann::json j;
  j["pupil_center_px"] = {t.pupil_center_px.x(), t.pupil_center_px.y()};
  j["pupil_ellipse"] = {{"cx", t.pupil_ellipse.cx},
                        {"cy", t.pupil_ellipse.cy},
                        {"a", t.pupil_ellipse.a},
                        {"b", t.pupil_ellipse.b},
                        {"angle_deg", t.pupil_ellipse.angle_deg}};
  j["pupil_visible_fraction"] = t.pupil_visible_fraction;
  j["glints"] = Glints(t.glints);
  j["spurious_glints"] = Glints(t.spurious_glints);
  if (!t.fourth_purkinje.empty()) j["fourth_purkinje"] = Glints(t.fourth_purkinje);
  j["cornea_center_mm"] = Vec(t.cornea_center_mm);
  j["cornea_radius_mm"] = t.cornea_radius_mm;
  j["cornea_asphericity_q"] = t.cornea_asphericity_q;
  j["cornea_refractive_index"] = t.cornea_refractive_index;
  j["pupil_center_mm"] = Vec(t.pupil_center_mm);
  j["pupil_diameter_mm"] = t.pupil_diameter_mm;
  nlohmann::json leds = nlohmann::json::array();
  for (const auto& l : t.leds_mm) leds.push_back(Vec(l));
  j["leds_mm"] = leds;
  j["rotation_center_mm"] = Vec(t.rotation_center_mm);
  j["optical_axis"] = Vec(t.optical_axis);
  j["visual_axis"] = Vec(t.visual_axis);
  j["blink"] = t.blink;
  return j;
}

}  // namespace purkinje::sim
