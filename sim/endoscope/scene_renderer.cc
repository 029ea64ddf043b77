#include "sim/endoscope/scene_renderer.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <assimp/Importer.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace purkinje::sim {

struct SceneRenderer::GpuMesh {
  struct Part {
    unsigned vao = 0, vbo = 0, ebo = 0;
    int index_count = 0;
    Eigen::Vector3f kd, ks, ka, ke;
    float ns = 1;
  };
  std::vector<Part> parts;
};

// Per camera: the undistorted supersampled render's pinhole intrinsics and the inverse maps.
struct SceneRenderer::CameraPipeline {
  CameraIntrinsics output;                // the camera as configured (with distortion)
  double fx = 0, fy = 0, cx = 0, cy = 0;  // undistorted render, supersampled pixels
  int width = 0, height = 0;              // render size
  cv::Mat map_x, map_y;                   // (ss*H) x (ss*W): output sub-sample -> render px
  cv::Mat map_xy, map_frac;               // the same in cv::remap's fixed-point form
  cv::Mat depth_map_x, depth_map_y;       // H x W: output pixel centre -> render px
};

namespace {

constexpr const char* kVertexShader = R"(#version 330
layout(location = 0) in vec3 a_position_mm;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_T_cam_from_object;
uniform mat3 u_R_cam_from_object;
uniform mat4 u_projection;
out vec3 v_position_cam_mm;
out vec3 v_normal_cam;
void main() {
  vec4 p = u_T_cam_from_object * vec4(a_position_mm, 1.0);
  v_position_cam_mm = p.xyz;
  v_normal_cam = u_R_cam_from_object * a_normal;
  gl_Position = u_projection * p;
}
)";

// Phong with a point light at the endoscope tip; alpha carries the camera-frame depth (mm).
constexpr const char* kFragmentShader = R"(#version 330
in vec3 v_position_cam_mm;
in vec3 v_normal_cam;
uniform vec3 u_kd;
uniform vec3 u_ks;
uniform vec3 u_ka;
uniform vec3 u_ke;
uniform float u_ns;
uniform vec3 u_light_cam_mm;
uniform float u_ambient;
uniform float u_intensity;
uniform float u_reference_distance_mm;
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal_cam);
  vec3 v = normalize(-v_position_cam_mm);
  if (dot(n, v) < 0.0) n = -n;
  vec3 l = u_light_cam_mm - v_position_cam_mm;
  float d = length(l);
  l /= d;
  float attenuation = u_intensity * (u_reference_distance_mm * u_reference_distance_mm) / (d * d);
  float diffuse = max(dot(n, l), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(reflect(-l, n), v), 0.0), u_ns) : 0.0;
  vec3 c = u_ka * u_ambient + attenuation * (u_kd * diffuse + u_ks * specular) + u_ke;
  frag = vec4(clamp(c, 0.0, 1.0), v_position_cam_mm.z);
}
)";

// Inverts CameraIntrinsics::Distort by Newton's method with the analytic Jacobian, starting
// from `guess`. Returns false when it does not converge to 1e-12 (then the sample is left
// outside the render and reads as background).
bool UndistortNewton(const CameraIntrinsics& c, const Eigen::Vector2d& xy_d, Eigen::Vector2d* xy) {
  const BrownConrady& k = c.dist;
  Eigen::Vector2d p = *xy;
  for (int it = 0; it < 30; ++it) {
    const double x = p.x(), y = p.y(), r2 = x * x + y * y;
    const double radial = 1 + r2 * (k.k1 + r2 * (k.k2 + r2 * k.k3));
    const double dR = k.k1 + r2 * (2 * k.k2 + 3 * k.k3 * r2);  // d radial / d r2
    const Eigen::Vector2d f = c.Distort(p) - xy_d;
    if (f.squaredNorm() < 1e-26) break;
    Eigen::Matrix2d J;
    J(0, 0) = radial + 2 * x * x * dR + 2 * k.p1 * y + 6 * k.p2 * x;
    J(0, 1) = 2 * x * y * dR + 2 * k.p1 * x + 2 * k.p2 * y;
    J(1, 0) = J(0, 1);
    J(1, 1) = radial + 2 * y * y * dR + 6 * k.p1 * y + 2 * k.p2 * x;
    p -= J.inverse() * f;
  }
  *xy = p;
  return (c.Distort(p) - xy_d).norm() < 1e-12;
}

// OpenCV pixel convention (pixel centres at integers, row 0 at the top) to clip space: NDC
// x = -1 is the left edge of pixel 0 (u = -0.5). Image row 0 goes to NDC y = -1, GL's bottom
// row, which is row 0 of OSMesa's buffer, so the buffer reads top-first without a flip. Depth
// maps camera z in [near, far] to NDC [-1, 1]; w_clip = z.
Eigen::Matrix4f ProjectionMatrix(double fx, double fy, double cx, double cy, int width, int height,
                                 double n, double f) {
  const double W = width, H = height;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2 * fx / W;
  P(0, 2) = (2 * cx + 1 - W) / W;
  P(1, 1) = 2 * fy / H;
  P(1, 2) = (2 * cy + 1 - H) / H;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2 * f * n / (f - n);
  P(3, 2) = 1;
  return P.cast<float>();
}

}  // namespace

SceneRenderer::~SceneRenderer() {
  if (!ctx_) return;
  const GlApi& gl = ctx_->gl();
  ctx_->MakeCurrent();
  for (auto& m : meshes_) {
    for (auto& part : m->parts) {
      gl.glDeleteVertexArrays(1, &part.vao);
      gl.glDeleteBuffers(1, &part.vbo);
      gl.glDeleteBuffers(1, &part.ebo);
    }
  }
  if (program_) gl.glDeleteProgram(program_);
}

std::variant<std::unique_ptr<SceneRenderer>, std::string> SceneRenderer::Create(
    const EndoscopeScene& scene) {
  std::unique_ptr<SceneRenderer> r(new SceneRenderer());
  std::string error;
  if (!r->Init(scene, &error)) return error;
  for (const auto& spec : scene.objects) r->AddObject(spec);
  return r;
}

bool SceneRenderer::Init(const EndoscopeScene& scene, std::string* error) {
  endoscope_ = scene.endoscope;
  light_ = scene.light;
  settings_ = scene.render;
  for (int i = 0; i < 2; ++i) {
    pipelines_[i] = std::make_unique<CameraPipeline>();
    BuildPipeline(i == 0 ? endoscope_.left : endoscope_.right, pipelines_[i].get());
    if (pipelines_[i]->width > 8192 || pipelines_[i]->height > 8192) {
      *error = fmt::format(
          "render buffer {}x{} too large (distortion too strong or supersample "
          "too high)",
          pipelines_[i]->width, pipelines_[i]->height);
      return false;
    }
  }
  // Both cameras render at the larger of the two sizes (each with its own principal point), so
  // the context's buffer is allocated once and never resized between the left and right view.
  const int width = std::max(pipelines_[0]->width, pipelines_[1]->width);
  const int height = std::max(pipelines_[0]->height, pipelines_[1]->height);
  for (auto& p : pipelines_) {
    p->width = width;
    p->height = height;
  }
  auto created =
      OsmesaContext::Create(pipelines_[0]->width, pipelines_[0]->height, OsmesaPixelType::kFloat32);
  if (auto* e = std::get_if<std::string>(&created)) {
    *error = *e;
    return false;
  }
  ctx_ = std::move(std::get<std::unique_ptr<OsmesaContext>>(created));
  const GlApi& gl = ctx_->gl();

  auto compile = [&](GLenum type, const char* src) -> unsigned {
    const unsigned s = gl.glCreateShader(type);
    gl.glShaderSource(s, 1, &src, nullptr);
    gl.glCompileShader(s);
    GLint ok = 0;
    gl.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {0};
      gl.glGetShaderInfoLog(s, sizeof(log), nullptr, log);
      *error = std::string("shader compile failed: ") + log;
      return 0;
    }
    return s;
  };
  const unsigned vs = compile(GL_VERTEX_SHADER, kVertexShader);
  if (!vs) return false;
  const unsigned fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  if (!fs) return false;
  program_ = gl.glCreateProgram();
  gl.glAttachShader(program_, vs);
  gl.glAttachShader(program_, fs);
  gl.glLinkProgram(program_);
  gl.glDeleteShader(vs);
  gl.glDeleteShader(fs);
  GLint ok = 0;
  gl.glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.glGetProgramInfoLog(program_, sizeof(log), nullptr, log);
    *error = std::string("shader link failed: ") + log;
    return false;
  }
  return true;
}

void SceneRenderer::BuildPipeline(const CameraIntrinsics& c, CameraPipeline* p) const {
  const int ss = settings_.supersample;
  p->output = c;
  const int W = c.width_px, H = c.height_px, SW = ss * W, SH = ss * H;
  // Undistorted normalised coordinates of every output sub-sample (row-major), warm-starting
  // Newton from the previous sample.
  std::vector<Eigen::Vector2d> xy(static_cast<size_t>(SW) * SH);
  std::vector<unsigned char> valid(xy.size(), 0);
  double min_x = std::numeric_limits<double>::max(), max_x = -min_x, min_y = min_x, max_y = -min_x;
  auto undistort_row = [&](double v, int n, double step, double start, Eigen::Vector2d* out,
                           unsigned char* ok) {
    Eigen::Vector2d guess((start - c.cx_px) / c.fx_px, (v - c.cy_px) / c.fy_px);
    for (int i = 0; i < n; ++i) {
      const double u = start + i * step;
      const Eigen::Vector2d xy_d((u - c.cx_px) / c.fx_px, (v - c.cy_px) / c.fy_px);
      Eigen::Vector2d sol = guess;
      bool good = UndistortNewton(c, xy_d, &sol);
      if (!good) {
        sol = xy_d;  // retry from the distorted point itself
        good = UndistortNewton(c, xy_d, &sol);
      }
      out[i] = sol;
      ok[i] = good;
      if (good) guess = sol;
    }
  };
  for (int j = 0; j < SH; ++j) {
    const double v = (j + 0.5) / ss - 0.5;  // output pixel coordinate of this sub-sample row
    undistort_row(v, SW, 1.0 / ss, 0.5 / ss - 0.5, &xy[static_cast<size_t>(j) * SW],
                  &valid[static_cast<size_t>(j) * SW]);
  }
  for (size_t i = 0; i < xy.size(); ++i) {
    if (!valid[i]) continue;
    min_x = std::min(min_x, xy[i].x());
    max_x = std::max(max_x, xy[i].x());
    min_y = std::min(min_y, xy[i].y());
    max_y = std::max(max_y, xy[i].y());
  }
  // Render intrinsics: same focal length at ss x resolution, field of view covering every
  // sample with a margin of 3 render pixels for the bilinear footprint.
  const double margin = 3.0;
  p->fx = ss * c.fx_px;
  p->fy = ss * c.fy_px;
  p->cx = -min_x * p->fx + margin;
  p->cy = -min_y * p->fy + margin;
  p->width = static_cast<int>(std::ceil((max_x - min_x) * p->fx + 2 * margin)) + 1;
  p->height = static_cast<int>(std::ceil((max_y - min_y) * p->fy + 2 * margin)) + 1;

  p->map_x.create(SH, SW, CV_32FC1);
  p->map_y.create(SH, SW, CV_32FC1);
  for (int j = 0; j < SH; ++j) {
    float* mx = p->map_x.ptr<float>(j);
    float* my = p->map_y.ptr<float>(j);
    for (int i = 0; i < SW; ++i) {
      const size_t k = static_cast<size_t>(j) * SW + i;
      mx[i] = valid[k] ? static_cast<float>(p->fx * xy[k].x() + p->cx) : -100.0f;
      my[i] = valid[k] ? static_cast<float>(p->fy * xy[k].y() + p->cy) : -100.0f;
    }
  }
  // Converted once: cv::remap would otherwise convert the float maps on every call (the
  // interpolation is the same, 1/32-pixel fixed point, either way).
  cv::convertMaps(p->map_x, p->map_y, p->map_xy, p->map_frac, CV_16SC2);
  p->depth_map_x.create(H, W, CV_32FC1);
  p->depth_map_y.create(H, W, CV_32FC1);
  std::vector<Eigen::Vector2d> row(W);
  std::vector<unsigned char> row_ok(W);
  for (int j = 0; j < H; ++j) {
    undistort_row(j, W, 1.0, 0.0, row.data(), row_ok.data());
    for (int i = 0; i < W; ++i) {
      p->depth_map_x.at<float>(j, i) =
          row_ok[i] ? static_cast<float>(p->fx * row[i].x() + p->cx) : -100.0f;
      p->depth_map_y.at<float>(j, i) =
          row_ok[i] ? static_cast<float>(p->fy * row[i].y() + p->cy) : -100.0f;
    }
  }
}

int SceneRenderer::LoadMesh(const std::string& path) {
  if (auto it = mesh_by_path_.find(path); it != mesh_by_path_.end()) return it->second;
  Assimp::Importer importer;
  const aiScene* sc = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_GenNormals);
  if (sc == nullptr || (sc->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || sc->mRootNode == nullptr ||
      sc->mNumMeshes == 0) {
    throw std::runtime_error(fmt::format("cannot load mesh '{}': {}", path,
                                         sc ? "no meshes" : importer.GetErrorString()));
  }
  const GlApi& gl = ctx_->gl();
  ctx_->MakeCurrent();
  auto mesh = std::make_unique<GpuMesh>();
  for (unsigned mi = 0; mi < sc->mNumMeshes; ++mi) {
    const aiMesh* m = sc->mMeshes[mi];
    if (!m->HasNormals() || m->mNumFaces == 0) continue;
    std::vector<float> vertices;
    vertices.reserve(m->mNumVertices * 6);
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      const aiVector3D& n = m->mNormals[v];
      vertices.insert(vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    std::vector<unsigned> indices;
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      if (m->mFaces[f].mNumIndices != 3) continue;  // points/lines after triangulation
      for (int k = 0; k < 3; ++k) indices.push_back(m->mFaces[f].mIndices[k]);
    }
    GpuMesh::Part part;
    const aiMaterial* mat = sc->mMaterials[m->mMaterialIndex];
    auto color = [&](const char* key, unsigned type, unsigned idx, Eigen::Vector3f fallback) {
      aiColor3D c;
      if (mat->Get(key, type, idx, c) != AI_SUCCESS) return fallback;
      return Eigen::Vector3f(c.r, c.g, c.b);
    };
    part.kd = color(AI_MATKEY_COLOR_DIFFUSE, Eigen::Vector3f::Constant(0.8f));
    part.ks = color(AI_MATKEY_COLOR_SPECULAR, Eigen::Vector3f::Zero());
    part.ka = color(AI_MATKEY_COLOR_AMBIENT, part.kd);
    part.ke = color(AI_MATKEY_COLOR_EMISSIVE, Eigen::Vector3f::Zero());
    float ns = 1.0f;
    if (mat->Get(AI_MATKEY_SHININESS, ns) != AI_SUCCESS || ns < 1.0f) ns = 1.0f;
    part.ns = ns;
    part.index_count = static_cast<int>(indices.size());
    gl.glGenVertexArrays(1, &part.vao);
    gl.glBindVertexArray(part.vao);
    gl.glGenBuffers(1, &part.vbo);
    gl.glBindBuffer(GL_ARRAY_BUFFER, part.vbo);
    gl.glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(),
                    GL_STATIC_DRAW);
    gl.glGenBuffers(1, &part.ebo);
    gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, part.ebo);
    gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(unsigned), indices.data(),
                    GL_STATIC_DRAW);
    gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.glEnableVertexAttribArray(0);
    gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                             reinterpret_cast<void*>(3 * sizeof(float)));
    gl.glEnableVertexAttribArray(1);
    gl.glBindVertexArray(0);
    mesh->parts.push_back(part);
  }
  if (mesh->parts.empty()) throw std::runtime_error("mesh '" + path + "' has no triangles");
  meshes_.push_back(std::move(mesh));
  mesh_by_path_[path] = static_cast<int>(meshes_.size()) - 1;
  return static_cast<int>(meshes_.size()) - 1;
}

void SceneRenderer::AddObject(const SceneObjectSpec& spec) {
  if (index_.count(spec.name)) throw std::runtime_error("object '" + spec.name + "' exists");
  Object o;
  o.spec = spec;
  o.mesh = LoadMesh(spec.mesh_path);
  std::filesystem::path lm = spec.mesh_path;
  lm.replace_filename(lm.stem().string() + "_landmarks.yaml");
  if (std::filesystem::exists(lm)) {
    const ConfigNode root = ConfigNode::LoadFile(lm.string());
    const ConfigNode marks = root["landmarks"];
    for (const auto& kv : marks.yaml()) {
      const std::string key = kv.first.as<std::string>();
      const std::vector<double> v = marks[key].AsNumbers(3);
      o.landmarks.push_back({key, Eigen::Vector3d(v[0], v[1], v[2])});
    }
  }
  index_[spec.name] = objects_.size();
  objects_.push_back(std::move(o));
}

SceneRenderer::Object& SceneRenderer::Find(const std::string& name) {
  auto it = index_.find(name);
  if (it == index_.end()) throw std::out_of_range("no object named '" + name + "' in the scene");
  return objects_[it->second];
}
const SceneRenderer::Object& SceneRenderer::Find(const std::string& name) const {
  return const_cast<SceneRenderer*>(this)->Find(name);
}

void SceneRenderer::SetPose(const std::string& name, const Eigen::Isometry3d& T) {
  Find(name).spec.T_world_from_object = T;
}
Eigen::Isometry3d SceneRenderer::Pose(const std::string& name) const {
  return Find(name).spec.T_world_from_object;
}
void SceneRenderer::SetVisible(const std::string& name, bool visible) {
  Find(name).spec.visible = visible;
}
void SceneRenderer::ShowOnly(const std::vector<std::string>& names) {
  for (const auto& n : names) Find(n);  // validate first
  for (auto& o : objects_) o.spec.visible = false;
  for (const auto& n : names) Find(n).spec.visible = true;
}
std::vector<std::string> SceneRenderer::ObjectNames() const {
  std::vector<std::string> out;
  for (const auto& o : objects_) out.push_back(o.spec.name);
  return out;
}
const Landmarks& SceneRenderer::ObjectLandmarks(const std::string& name) const {
  return Find(name).landmarks;
}

std::optional<Eigen::Vector3d> SceneRenderer::LandmarkWorld(const std::string& object,
                                                            const std::string& landmark) const {
  auto it = index_.find(object);
  if (it == index_.end()) return std::nullopt;
  const Object& o = objects_[it->second];
  for (const auto& [name, p] : o.landmarks) {
    if (name == landmark) return o.spec.T_world_from_object * p;
  }
  return std::nullopt;
}

void SceneRenderer::SetEndoscopePose(const Eigen::Isometry3d& T_endoscope_from_world) {
  endoscope_.T_endoscope_from_world = T_endoscope_from_world;
}

std::string SceneRenderer::GlDescription() const {
  return ctx_->renderer() + ", OpenGL " + ctx_->version();
}

StereoFrame SceneRenderer::Render() {
  StereoFrame f;
  RenderCamera(EndoscopeCamera::kLeft, &f.left_bgr, &f.left_depth_mm);
  RenderCamera(EndoscopeCamera::kRight, &f.right_bgr, &f.right_depth_mm);
  return f;
}

void SceneRenderer::RenderCamera(EndoscopeCamera camera, cv::Mat* bgr, cv::Mat* depth_mm) {
  const CameraPipeline& p = *pipelines_[camera == EndoscopeCamera::kLeft ? 0 : 1];
  const Eigen::Isometry3d T_cam_from_world = camera == EndoscopeCamera::kLeft
                                                 ? endoscope_.T_left_from_world()
                                                 : endoscope_.T_right_from_world();
  const Eigen::Isometry3d T_cam_from_endoscope =
      T_cam_from_world * endoscope_.T_endoscope_from_world.inverse();
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  if (ctx_->width_px() != p.width || ctx_->height_px() != p.height) {
    if (!ctx_->Resize(p.width, p.height, &error)) throw std::runtime_error(error);
  } else if (!ctx_->MakeCurrent()) {
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  const Eigen::Vector3d& bg = settings_.background_rgb;
  const int n_jitter = settings_.jitter;
  const int passes = n_jitter * n_jitter;
  const cv::Mat buffer(p.height, p.width, CV_32FC4,
                       const_cast<float*>(ctx_->float_pixels().data()));
  cv::Mat sum, first;
  for (int pass = 0; pass < passes; ++pass) {
    // Pass k samples the scene at render coordinate (i + dx, j + dy): shifting the principal
    // point by -d moves the picture by -d.
    const double dx = (pass % n_jitter + 0.5) / n_jitter - 0.5;
    const double dy = (pass / n_jitter + 0.5) / n_jitter - 0.5;
    DrawPass(p, T_cam_from_world, T_cam_from_endoscope, dx, dy);
    if (passes == 1) break;  // use the buffer in place, no copies
    if (pass == 0) {
      buffer.copyTo(first);
      buffer.copyTo(sum);
    } else {
      sum += buffer;
    }
  }
  if (passes == 1) {
    first = buffer;
  } else {
    sum *= 1.0 / passes;
  }
  const cv::Mat& rgbz = passes == 1 ? buffer : sum;
  const auto t1 = std::chrono::steady_clock::now();
  // Colour: the jitter-averaged (area-sampled) render; alpha is camera z in mm, taken from the
  // first pass only (averaging depths across an edge would invent surfaces).
  const cv::Scalar background(bg.x(), bg.y(), bg.z(), 0.0);
  cv::Mat samples, averaged, rgb8, depth_rgbz;
  cv::remap(rgbz, samples, p.map_xy, p.map_frac, cv::INTER_LINEAR, cv::BORDER_CONSTANT, background);
  cv::resize(samples, averaged, cv::Size(p.output.width_px, p.output.height_px), 0, 0,
             cv::INTER_AREA);
  averaged.convertTo(rgb8, CV_8UC4, 255.0);  // alpha (depth) is discarded below
  cv::cvtColor(rgb8, *bgr, cv::COLOR_RGBA2BGR);
  // The first pass sampled render coordinate x at its pixel x - d0.
  const double d0 = 0.5 / n_jitter - 0.5;
  cv::remap(first, depth_rgbz, p.depth_map_x - d0, p.depth_map_y - d0, cv::INTER_NEAREST,
            cv::BORDER_CONSTANT, background);
  depth_mm->create(p.output.height_px, p.output.width_px, CV_32FC1);
  const int from_to[] = {3, 0};
  cv::mixChannels(&depth_rgbz, 1, depth_mm, 1, from_to, 1);
  const auto t2 = std::chrono::steady_clock::now();
  spdlog::debug("endoscope render {}x{}: GL {:.1f} ms, distort+resample {:.1f} ms", p.width,
                p.height, std::chrono::duration<double, std::milli>(t1 - t0).count(),
                std::chrono::duration<double, std::milli>(t2 - t1).count());
}

void SceneRenderer::DrawPass(const CameraPipeline& p, const Eigen::Isometry3d& T_cam_from_world,
                             const Eigen::Isometry3d& T_cam_from_endoscope, double dx_px,
                             double dy_px) {
  const GlApi& gl = ctx_->gl();
  const Eigen::Vector3d& bg = settings_.background_rgb;
  gl.glViewport(0, 0, p.width, p.height);
  gl.glClearColor(bg.x(), bg.y(), bg.z(), 0.0f);  // alpha 0: no surface (depth 0)
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glDisable(GL_CULL_FACE);
  gl.glDisable(GL_BLEND);
  gl.glDisable(GL_DITHER);
  gl.glUseProgram(program_);
  auto loc = [&](const char* name) { return gl.glGetUniformLocation(program_, name); };
  const Eigen::Matrix4f P = ProjectionMatrix(p.fx, p.fy, p.cx - dx_px, p.cy - dy_px, p.width,
                                             p.height, settings_.near_mm, settings_.far_mm);
  gl.glUniformMatrix4fv(loc("u_projection"), 1, GL_FALSE, P.data());  // Eigen is column-major
  const Eigen::Vector3f light = (T_cam_from_endoscope * light_.position_endoscope_mm).cast<float>();
  gl.glUniform3fv(loc("u_light_cam_mm"), 1, light.data());
  gl.glUniform1f(loc("u_ambient"), static_cast<float>(light_.ambient));
  gl.glUniform1f(loc("u_intensity"), static_cast<float>(light_.intensity));
  gl.glUniform1f(loc("u_reference_distance_mm"), static_cast<float>(light_.reference_distance_mm));
  for (const Object& o : objects_) {
    if (!o.spec.visible) continue;
    const Eigen::Isometry3d T = T_cam_from_world * o.spec.T_world_from_object;
    const Eigen::Matrix4f M = T.matrix().cast<float>();
    const Eigen::Matrix3f R = T.linear().cast<float>();  // rigid: normals rotate with R
    gl.glUniformMatrix4fv(loc("u_T_cam_from_object"), 1, GL_FALSE, M.data());
    gl.glUniformMatrix3fv(loc("u_R_cam_from_object"), 1, GL_FALSE, R.data());
    for (const auto& part : meshes_[o.mesh]->parts) {
      gl.glUniform3fv(loc("u_kd"), 1, part.kd.data());
      gl.glUniform3fv(loc("u_ks"), 1, part.ks.data());
      gl.glUniform3fv(loc("u_ka"), 1, part.ka.data());
      gl.glUniform3fv(loc("u_ke"), 1, part.ke.data());
      gl.glUniform1f(loc("u_ns"), part.ns);
      gl.glBindVertexArray(part.vao);
      gl.glDrawElements(GL_TRIANGLES, part.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }
  gl.glBindVertexArray(0);
  gl.glFinish();
  if (const GLenum e = gl.glGetError(); e != GL_NO_ERROR) {
    throw std::runtime_error(fmt::format("OpenGL error 0x{:x} while rendering", e));
  }
}

}  // namespace purkinje::sim
