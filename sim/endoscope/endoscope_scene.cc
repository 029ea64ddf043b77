#include "sim/endoscope/endoscope_scene.h"

#include <filesystem>
#include <set>

namespace purkinje::sim {
namespace {

Eigen::Vector3d ReadVector3(const ConfigNode& node) {
  const std::vector<double> v = node.AsNumbers(3);
  return {v[0], v[1], v[2]};
}

}  // namespace

EndoscopeScene EndoscopeScene::LoadFile(const std::string& path) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  return FromConfig(root, std::filesystem::path(path).parent_path().string());
}

EndoscopeScene EndoscopeScene::FromConfig(const ConfigNode& root, const std::string& base_dir) {
  EndoscopeScene s;
  s.endoscope = StereoEndoscope::FromConfig(root["endoscope"]);

  if (root.Has("light")) {
    const ConfigNode l = root["light"];
    s.light.position_endoscope_mm = ReadVector3(l["position_endoscope_mm"]);
    s.light.ambient = l["ambient"].Checked(l.Get<double>("ambient"), 0.0, 1.0);
    s.light.intensity = l["intensity"].Checked(l.Get<double>("intensity"), 0.0, 100.0);
    s.light.reference_distance_mm =
        l["reference_distance_mm"].Checked(l.Get<double>("reference_distance_mm"), 1.0, 1e4);
  }
  if (root.Has("render")) {
    const ConfigNode r = root["render"];
    s.render.supersample = r.GetOr<int>("supersample", s.render.supersample);
    if (s.render.supersample < 1 || s.render.supersample > 8) {
      r["supersample"].Fail("must be in [1, 8]");
    }
    s.render.jitter = r.GetOr<int>("jitter", s.render.jitter);
    if (s.render.jitter < 1 || s.render.jitter > 4) r["jitter"].Fail("must be in [1, 4]");
    s.render.near_mm = r["near_mm"].Checked(r.Get<double>("near_mm"), 0.01, 1e3);
    s.render.far_mm = r["far_mm"].Checked(r.Get<double>("far_mm"), s.render.near_mm * 2, 1e6);
    if (r.Has("background_rgb")) {
      s.render.background_rgb = ReadVector3(r["background_rgb"]);
      for (int i = 0; i < 3; ++i) r["background_rgb"].Checked(s.render.background_rgb[i], 0, 1);
    }
  }

  const std::filesystem::path assets =
      std::filesystem::path(base_dir) / root.Get<std::string>("assets_dir");
  const ConfigNode objects = root["objects"];
  if (!objects.IsSequence()) objects.Fail("expected a list of objects");
  std::set<std::string> names;
  for (size_t i = 0; i < objects.Size(); ++i) {
    const ConfigNode o = objects.At(i);
    SceneObjectSpec spec;
    spec.name = o.Get<std::string>("name");
    if (!names.insert(spec.name).second)
      o["name"].Fail("duplicate object name '" + spec.name + "'");
    spec.mesh_path = (assets / o.Get<std::string>("mesh")).lexically_normal().string();
    if (!std::filesystem::exists(spec.mesh_path)) {
      o["mesh"].Fail("mesh file not found: " + spec.mesh_path);
    }
    spec.visible = o.GetOr<bool>("visible", true);
    const ConfigNode pose = o["pose"];
    const std::string frame = pose.GetOr<std::string>("frame", "world");
    const Eigen::Isometry3d T = ReadRigidTransform(pose);
    if (frame == "world") {
      spec.T_world_from_object = T;
    } else if (frame == "endoscope") {
      spec.T_world_from_object = s.endoscope.T_endoscope_from_world.inverse() * T;
    } else {
      pose["frame"].Fail("expected 'world' or 'endoscope', got '" + frame + "'");
    }
    s.objects.push_back(spec);
  }
  return s;
}

}  // namespace purkinje::sim
