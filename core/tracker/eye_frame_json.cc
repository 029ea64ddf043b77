#include "core/tracker/eye_frame_json.h"

namespace purkinje {

namespace {
nlohmann::json Vec(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }

nlohmann::json EllipseJson(const Ellipse& e) {
  return {{"cx", e.cx}, {"cy", e.cy}, {"a", e.a}, {"b", e.b}, {"angle_deg", e.angle_deg}};
}

nlohmann::json ValidityJson(const PupilValidity& v) {
  nlohmann::json j = {{"boundary_support", v.boundary_support}, {"axis_ratio", v.axis_ratio}};
  j["size_change"] = v.size_change ? nlohmann::json(*v.size_change) : nlohmann::json();
  if (!v.valid) j["reason"] = v.reason;
  return j;
}

}  // namespace

nlohmann::json EyeFrameResultToJson(const std::string& image, const std::string& eye,
                                    const EyeFrameResult& r) {
  nlohmann::json j;
  j["image"] = image;
  j["eye"] = eye;
  j["state"] = ToString(r.state);
  j["confidence"] = r.confidence;
  j["search_mode"] = r.search_mode;
  j["locate_method"] =
      r.locate_method ? nlohmann::json(ToString(*r.locate_method)) : nlohmann::json();
  if (r.pupil) {
    const Ellipse& e = r.pupil->ellipse;
    j["pupil_center_px"] = Vec(r.pupil->center_px);
    j["pupil_ellipse"] = {
        {"cx", e.cx}, {"cy", e.cy}, {"a", e.a}, {"b", e.b}, {"angle_deg", e.angle_deg}};
    j["pupil_diameter_px"] = r.pupil->diameter_px;
    if (r.pupil->validity) j["pupil_validity"] = ValidityJson(*r.pupil->validity);
  } else {
    j["pupil_center_px"] = nullptr;
    j["pupil_ellipse"] = nullptr;
    j["pupil_diameter_px"] = nullptr;
  }
  // An ellipse the validity checks refused in this frame (why the state may be `blink`).
  if (r.rejected_pupil && !r.pupil) {
    j["rejected_pupil"] = {{"ellipse", EllipseJson(r.rejected_pupil->ellipse)},
                           {"validity", ValidityJson(r.rejected_pupil->validity)}};
  }
  j["glints"] = nlohmann::json::array();
  for (const auto& g : r.glints) j["glints"].push_back({{"led", g.led}, {"px", Vec(g.px)}});
  j["missing_glints"] = r.missing_glints;
  j["pupil_glint_px"] = nlohmann::json::array();
  for (const auto& v : r.pupil_glint_px)
    j["pupil_glint_px"].push_back({{"led", v.led}, {"px", Vec(v.px)}});
  j["glint_candidates"] = r.glint_candidates;
  j["glint_method"] = !r.glint_method ? nlohmann::json()
                      : *r.glint_method == GlintMatch::Method::kTemplate
                          ? nlohmann::json("template")
                          : nlohmann::json("previous_frame");
  j["ms"] = r.ms.total_ms;
  j["ms_stages"] = {{"localize", r.ms.localize_ms},
                    {"pupil", r.ms.pupil_ms},
                    {"pupil_rough", r.ms.pupil_stages.rough_ms},
                    {"pupil_contour", r.ms.pupil_stages.contour_ms},
                    {"pupil_fit", r.ms.pupil_stages.fit_ms},
                    {"glint", r.ms.glint_ms}};
  return j;
}

}  // namespace purkinje
