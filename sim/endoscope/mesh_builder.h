// Procedural triangle meshes for the endoscope scene assets, written as Wavefront OBJ + MTL
// (read back with assimp by the scene renderer). Millimetres, object frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace purkinje::sim {

/// Phong material, written to MTL as Kd/Ks/Ka/Ke/Ns. Colours are linear RGB in [0, 1].
struct PhongMaterial {
  std::string name;
  Eigen::Vector3d diffuse = Eigen::Vector3d::Constant(0.8);
  Eigen::Vector3d specular = Eigen::Vector3d::Constant(0.1);
  Eigen::Vector3d ambient = Eigen::Vector3d::Constant(1.0);  // multiplies the scene ambient light
  Eigen::Vector3d emissive = Eigen::Vector3d::Zero();        // added unlit (markers)
  double shininess = 20.0;
};

/// A mesh under construction: triangles grouped by material, each vertex with its normal.
class MeshBuilder {
 public:
  /// Adds (or selects) a material; subsequent primitives use it.
  void UseMaterial(const PhongMaterial& material);

  /// A convex hexahedron with flat faces: corners 0-3 are one face and 4-7 the opposite one,
  /// corner i+4 joined to corner i (e.g. an axis-aligned box or a tapered jaw).
  void AddHexahedron(const std::array<Eigen::Vector3d, 8>& corners);
  /// Axis-aligned box [lo, hi] transformed by `T_object_from_box`.
  void AddBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
              const Eigen::Isometry3d& T_object_from_box = Eigen::Isometry3d::Identity());
  /// Closed cylinder from p0 to p1 (smooth sides, flat caps).
  void AddCylinder(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius_mm,
                   int segments = 32);
  /// UV sphere with smooth normals.
  void AddSphere(const Eigen::Vector3d& centre, double radius_mm, int stacks = 16, int slices = 32);
  /// One flat triangle; its normal follows the right-hand rule a->b->c.
  void AddTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
  /// One triangle with given (unit) vertex normals, for smooth surfaces (height fields).
  void AddTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& na, const Eigen::Vector3d& nb, const Eigen::Vector3d& nc);

  size_t triangle_count() const;

  /// Writes `<dir>/<name>.obj` and `<dir>/<name>.mtl` with fixed-precision numbers (same mesh,
  /// same bytes). Throws std::runtime_error naming the file when it cannot be written.
  void WriteObj(const std::string& dir, const std::string& name) const;

 private:
  struct Vertex {
    Eigen::Vector3d p, n;
  };
  struct Group {
    PhongMaterial material;
    std::vector<std::array<Vertex, 3>> triangles;
  };
  Group& current();
  std::vector<Group> groups_;
  int current_ = -1;
};

}  // namespace purkinje::sim
