#include "sim/endoscope/endoscope_assets.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace purkinje::sim {
namespace {

using Eigen::Vector3d;

PhongMaterial Mat(const std::string& name, Vector3d diffuse, double specular, double shininess) {
  PhongMaterial m;
  m.name = name;
  m.diffuse = diffuse;
  m.ambient = diffuse;
  m.specular = Vector3d::Constant(specular);
  m.shininess = shininess;
  return m;
}

const PhongMaterial kShaft = Mat("shaft_black", {0.06, 0.06, 0.07}, 0.35, 40);
const PhongMaterial kMetal = Mat("metal", {0.55, 0.56, 0.58}, 0.6, 60);
const PhongMaterial kMetalDark = Mat("metal_dark", {0.32, 0.33, 0.35}, 0.5, 50);

// Shaft and wrist shared by both instruments (the jaw joint is the origin).
void AddShaftAndWrist(MeshBuilder& m) {
  m.UseMaterial(kShaft);
  m.AddCylinder({0, 0, -220}, {0, 0, -9}, 4.2, 40);
  m.UseMaterial(kMetalDark);
  m.AddCylinder({0, 0, -9}, {0, 0, -1.8}, 3.2, 32);
  m.UseMaterial(kMetal);
  m.AddCylinder({-3.3, 0, 0}, {3.3, 0, 0}, 1.2, 20);  // jaw pin along x
  // Clevis cheeks either side of the jaws.
  m.AddBox({-3.2, -2.2, -2.0}, {-2.4, 2.2, 1.8});
  m.AddBox({2.4, -2.2, -2.0}, {3.2, 2.2, 1.8});
}

// A tapered jaw from z0 to z1: half-widths w0/w1 in x, thickness y from y_in to y_out at z0 and
// y_in to y_tip at z1 (sign of y picks the upper or lower jaw).
void AddJaw(MeshBuilder& m, double z0, double z1, double w0, double w1, double y_in, double y_out,
            double y_tip) {
  m.AddHexahedron({Vector3d(-w0, y_in, z0), Vector3d(w0, y_in, z0), Vector3d(w0, y_out, z0),
                   Vector3d(-w0, y_out, z0), Vector3d(-w1, y_in, z1), Vector3d(w1, y_in, z1),
                   Vector3d(w1, y_tip, z1), Vector3d(-w1, y_tip, z1)});
}

EndoscopeAsset NeedleDriver() {
  EndoscopeAsset a{"large_needle_driver", {}, {}};
  AddShaftAndWrist(a.mesh);
  a.mesh.UseMaterial(kMetal);
  for (double s : {1.0, -1.0}) AddJaw(a.mesh, -1.0, 10.0, 2.2, 0.6, s * 0.08, s * 1.9, s * 0.8);
  // shaft_end: centre of the black shaft's distal end face, where the metal wrist begins (the
  // edge the marker-free localiser finds, scenes/tracker/tool_joint_localizer.yaml).
  a.landmarks = {
      {"jaw_joint", {0, 0, 0}}, {"tip", {0, 0, 10}}, {"shaft_end", {0, 0, -9}}};  // eq 4.2
  return a;
}

EndoscopeAsset ProGrasp() {
  EndoscopeAsset a{"prograsp", {}, {}};
  AddShaftAndWrist(a.mesh);
  a.mesh.UseMaterial(kMetal);
  for (double s : {1.0, -1.0}) {
    const double yi = s * 0.32, yo = s * 1.6;
    AddJaw(a.mesh, -1.0, 3.0, 2.4, 2.4, yi, yo, yo);  // heel
    // Fenestrated jaw: two rails and a rounded-off tip around a window.
    a.mesh.AddHexahedron({Vector3d(-2.4, yi, 3), Vector3d(-1.4, yi, 3), Vector3d(-1.4, yo, 3),
                          Vector3d(-2.4, yo, 3), Vector3d(-1.6, yi, 10.5), Vector3d(-0.7, yi, 10.5),
                          Vector3d(-0.7, yo, 10.5), Vector3d(-1.6, yo, 10.5)});
    a.mesh.AddHexahedron({Vector3d(1.4, yi, 3), Vector3d(2.4, yi, 3), Vector3d(2.4, yo, 3),
                          Vector3d(1.4, yo, 3), Vector3d(0.7, yi, 10.5), Vector3d(1.6, yi, 10.5),
                          Vector3d(1.6, yo, 10.5), Vector3d(0.7, yo, 10.5)});
    AddJaw(a.mesh, 10.5, 12.0, 1.6, 0.9, yi, yo, s * 1.0);
  }
  a.landmarks = {{"jaw_joint", {0, 0, 0}}, {"tip", {0, 0, 12}}};
  return a;
}

EndoscopeAsset DepthPlate() {
  EndoscopeAsset a{"depth_plate", {}, {}};
  a.mesh.UseMaterial(Mat("printed_red", {0.75, 0.16, 0.14}, 0.15, 15));
  a.mesh.AddBox({-2.2, -0.3, 2.0}, {2.2, 0.3, 12.0});     // grasp tab between the jaws
  a.mesh.AddBox({-6.0, -2.0, 12.0}, {2.2, 2.0, 25.0});    // riser
  a.mesh.AddBox({-50.0, -6.0, 19.0}, {-2.0, 6.0, 25.0});  // plate; end face centre (-50,0,22)
  a.landmarks = {{"grasp", {0, 0, 7}}, {"plate_end", {-50, 0, 22}}};  // eq 4.3
  return a;
}

// Seven-segment digit on the x-y plane at height z, centred at c, 5 mm tall (text up = +y).
void AddDigit(MeshBuilder& m, int digit, const Vector3d& c, double z) {
  static const char* kSegments[10] = {"abcdef", "bc",     "abdeg", "abcdg",   "bcfg",
                                      "acdfg",  "acdefg", "abc",   "abcdefg", "abcdfg"};
  const double h = 5.0, w = 3.0, t = 0.7, dz = 0.05;
  auto seg = [&](double u0, double u1, double v0, double v1) {
    m.AddBox({c.x() + u0, c.y() + v0, z}, {c.x() + u1, c.y() + v1, z + dz});
  };
  for (const char* s = kSegments[digit]; *s; ++s) {
    switch (*s) {
      case 'a':
        seg(-w / 2, w / 2, h / 2 - t, h / 2);
        break;
      case 'b':
        seg(w / 2 - t, w / 2, 0, h / 2);
        break;
      case 'c':
        seg(w / 2 - t, w / 2, -h / 2, 0);
        break;
      case 'd':
        seg(-w / 2, w / 2, -h / 2, -h / 2 + t);
        break;
      case 'e':
        seg(-w / 2, -w / 2 + t, -h / 2, 0);
        break;
      case 'f':
        seg(-w / 2, -w / 2 + t, 0, h / 2);
        break;
      case 'g':
        seg(-w / 2, w / 2, -t / 2, t / 2);
        break;
    }
  }
}

// Test board (fig 4.8): 9 labelled posts, row-major from the far-left (+y, -x) corner.
EndoscopeAsset TestBoard(const std::string& name, const double (&xs)[3], const double (&ys)[3],
                         const double (&heights)[9], const Vector3d& base_colour) {
  EndoscopeAsset a{name, {}, {}};
  const double plate_top = 4.0, post = 8.0;
  a.mesh.UseMaterial(Mat(name + "_base", base_colour, 0.1, 10));
  a.mesh.AddBox({-36, -31, 0}, {36, 31, plate_top});
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int k = 3 * r + c;
      const Vector3d top(xs[c], ys[r], plate_top + heights[k]);
      a.mesh.UseMaterial(Mat("post_orange", {0.88, 0.52, 0.14}, 0.1, 10));
      a.mesh.AddBox({top.x() - post / 2, top.y() - post / 2, plate_top},
                    {top.x() + post / 2, top.y() + post / 2, top.z()});
      a.mesh.UseMaterial(Mat("label_white", {0.93, 0.93, 0.9}, 0.05, 10));
      a.mesh.AddBox({top.x() - 3.5, top.y() - 3.5, top.z()},
                    {top.x() + 3.5, top.y() + 3.5, top.z() + 0.05});
      a.mesh.UseMaterial(Mat("label_ink", {0.03, 0.03, 0.03}, 0.05, 10));
      AddDigit(a.mesh, k + 1, top, top.z() + 0.05);
      a.landmarks.push_back({fmt::format("target_{}", k + 1), top});
    }
  }
  return a;
}

EndoscopeAsset Checkerboard() {
  const CheckerboardSpec s = kCheckerboard;
  EndoscopeAsset a{"checkerboard", {}, {}};
  const double q = s.square_mm;
  // Squares span x in [-q, (squares_x - 1) q], y in [-q, (squares_y - 1) q]; a white margin of
  // one square surrounds them (findChessboardCorners needs a quiet zone).
  const double x0 = -q, x1 = (s.squares_x - 1) * q, y0 = -q, y1 = (s.squares_y - 1) * q;
  const PhongMaterial black = Mat("check_black", {0.03, 0.03, 0.03}, 0.02, 5);
  const PhongMaterial white = Mat("check_white", {0.9, 0.9, 0.9}, 0.02, 5);
  for (int j = 0; j < s.squares_y; ++j) {
    for (int i = 0; i < s.squares_x; ++i) {
      a.mesh.UseMaterial((i + j) % 2 == 0 ? black : white);
      const Vector3d p0(x0 + i * q, y0 + j * q, 0), p1(x0 + (i + 1) * q, y0 + (j + 1) * q, 0);
      // Printed face at z = 0, normal -z (towards a camera looking along +z of the board).
      a.mesh.AddTriangle(p0, {p0.x(), p1.y(), 0}, p1);
      a.mesh.AddTriangle(p0, p1, {p1.x(), p0.y(), 0});
    }
  }
  a.mesh.UseMaterial(white);
  auto quad = [&](double xa, double ya, double xb, double yb) {
    a.mesh.AddTriangle({xa, ya, 0}, {xa, yb, 0}, {xb, yb, 0});
    a.mesh.AddTriangle({xa, ya, 0}, {xb, yb, 0}, {xb, ya, 0});
  };
  quad(x0 - q, y0 - q, x1 + q, y0);  // margin above
  quad(x0 - q, y1, x1 + q, y1 + q);  // below
  quad(x0 - q, y0, x0, y1);          // left
  quad(x1, y0, x1 + q, y1);          // right
  a.mesh.UseMaterial(Mat("backing_grey", {0.35, 0.35, 0.37}, 0.05, 5));
  a.mesh.AddBox({x0 - q, y0 - q, 0.02}, {x1 + q, y1 + q, 1.5});
  for (int r = 0; r < s.inner_rows(); ++r) {
    for (int c = 0; c < s.inner_cols(); ++c) {
      a.landmarks.push_back({fmt::format("corner_{}_{}", r, c), Vector3d(c * q, r * q, 0)});
    }
  }
  return a;
}

EndoscopeAsset PegBoard() {
  EndoscopeAsset a{"peg_board", {}, {}};
  a.mesh.UseMaterial(Mat("peg_board_green", {0.14, 0.45, 0.22}, 0.1, 10));
  a.mesh.AddBox({-42, -26, 0}, {42, 26, 5});
  a.mesh.UseMaterial(Mat("peg_white", {0.85, 0.84, 0.8}, 0.2, 20));
  int k = 0;
  for (double y : {15.0, 0.0, -15.0}) {
    for (double x : {-30.0, -10.0, 10.0, 30.0}) {
      a.mesh.AddCylinder({x, y, 5}, {x, y, 23}, 2.0, 24);
      a.landmarks.push_back({fmt::format("peg_{}", ++k), Vector3d(x, y, 23)});
    }
  }
  return a;
}

EndoscopeAsset MarkerSphere() {
  EndoscopeAsset a{"marker_sphere", {}, {}};
  PhongMaterial m = Mat("marker_emissive", {0, 0, 0}, 0, 1);
  m.ambient = Vector3d::Zero();
  m.emissive = Vector3d::Ones();
  a.mesh.UseMaterial(m);
  a.mesh.AddSphere({0, 0, 0}, kMarkerRadiusMm, 16, 32);
  a.landmarks = {{"centre", {0, 0, 0}}};
  return a;
}

// A green bead on the tool's tip (the fiducial core/calib/tool_tip_detector.h locates). Emissive
// like a retro-reflective bead under the coaxial endoscope light: its image is a uniform disc.
EndoscopeAsset TipMarker() {
  EndoscopeAsset a{"tip_marker", {}, {}};
  PhongMaterial m = Mat("tip_marker_green", {0, 0, 0}, 0, 1);
  m.ambient = Vector3d::Zero();
  m.emissive = Vector3d(0.15, 0.95, 0.20);
  a.mesh.UseMaterial(m);
  a.mesh.AddSphere({0, 0, 0}, kTipMarkerRadiusMm, 24, 48);
  a.landmarks = {{"centre", {0, 0, 0}}};
  return a;
}

// Deterministic uniform [0, 1) from a 32-bit Mersenne twister (std::mt19937 is specified
// exactly; std::uniform_real_distribution is not, across standard libraries).
double Uniform01(std::mt19937& rng) { return rng() / 4294967296.0; }

// Tissue behind the instruments (marker-free tool localisation, core/calib/
// tool_joint_localizer.h): a smooth height field (Gaussian bumps, vertex normals from the
// analytic gradient, so the endoscope light makes moving specular highlights like on wet
// mucosa), cells coloured in patches of four mucosa tones, and raised vessels. All tones are
// strongly red (R well above G and B), as tissue under white light is.
EndoscopeAsset Tissue() {
  EndoscopeAsset a{"tissue", {}, {}};
  std::mt19937 rng(20261213u);
  struct Bump {
    double x, y, s, h;
  };
  std::vector<Bump> bumps;
  for (int i = 0; i < 40; ++i) {
    const double x = (2 * Uniform01(rng) - 1) * kTissueHalfSizeMm;
    const double y = (2 * Uniform01(rng) - 1) * kTissueHalfSizeMm;
    const double s = 6.0 + 14.0 * Uniform01(rng);
    const double h = (2 * Uniform01(rng) - 1) * kTissueReliefMm;
    bumps.push_back({x, y, s, h});
  }
  auto height = [&](double x, double y, Vector3d* normal) {
    double z = 0, gx = 0, gy = 0;
    for (const Bump& b : bumps) {
      const double dx = x - b.x, dy = y - b.y;
      const double g = b.h * std::exp(-(dx * dx + dy * dy) / (2 * b.s * b.s));
      z += g;
      gx += -g * dx / (b.s * b.s);
      gy += -g * dy / (b.s * b.s);
    }
    if (normal) *normal = Vector3d(-gx, -gy, 1.0).normalized();
    return z;
  };
  const double phase[4] = {6.283 * Uniform01(rng), 6.283 * Uniform01(rng), 6.283 * Uniform01(rng),
                           6.283 * Uniform01(rng)};
  auto tone = [&](double x, double y) {
    const double v = std::sin(0.11 * x + phase[0]) * std::cos(0.09 * y + phase[1]) +
                     0.6 * std::sin(0.23 * x - 0.17 * y + phase[2]) +
                     0.4 * std::cos(0.31 * y + 0.19 * x + phase[3]);
    return std::clamp(static_cast<int>(std::floor((v + 2.0) / 1.0)), 0, 3);
  };
  const PhongMaterial tones[4] = {Mat("tissue_deep", {0.72, 0.16, 0.14}, 0.45, 35),
                                  Mat("tissue_red", {0.82, 0.24, 0.20}, 0.45, 35),
                                  Mat("tissue_pink", {0.88, 0.36, 0.32}, 0.45, 35),
                                  Mat("tissue_pale", {0.92, 0.48, 0.40}, 0.45, 35)};
  const double cell = 3.0;
  const int n = static_cast<int>(std::lround(2 * kTissueHalfSizeMm / cell));
  auto vertex = [&](int i, int j, Vector3d* nrm) {
    const double x = -kTissueHalfSizeMm + i * cell, y = -kTissueHalfSizeMm + j * cell;
    return Vector3d(x, y, height(x, y, nrm));
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      Vector3d n00, n10, n11, n01;
      const Vector3d p00 = vertex(i, j, &n00), p10 = vertex(i + 1, j, &n10),
                     p11 = vertex(i + 1, j + 1, &n11), p01 = vertex(i, j + 1, &n01);
      a.mesh.UseMaterial(tones[tone(p00.x() + cell / 2, p00.y() + cell / 2)]);
      a.mesh.AddTriangle(p00, p10, p11, n00, n10, n11);
      a.mesh.AddTriangle(p00, p11, p01, n00, n11, n01);
    }
  }
  // Vessels: ribbons 0.8-1.6 mm wide, 0.25 mm above the surface, meandering across the field.
  a.mesh.UseMaterial(Mat("tissue_vessel", {0.45, 0.05, 0.07}, 0.5, 40));
  for (int v = 0; v < 7; ++v) {
    const double y0 = (2 * Uniform01(rng) - 1) * 0.8 * kTissueHalfSizeMm;
    const double amp = 5 + 15 * Uniform01(rng), k = 0.03 + 0.05 * Uniform01(rng);
    const double ph = 6.283 * Uniform01(rng), w = 0.4 + 0.4 * Uniform01(rng);
    const double angle = (Uniform01(rng) - 0.5) * 2.0;
    const Eigen::Rotation2Dd rot(angle);
    auto centre = [&](double s) {
      const Eigen::Vector2d c = rot * Eigen::Vector2d(s, y0 + amp * std::sin(k * s + ph));
      return c;
    };
    const double step = 1.5;
    for (double s = -kTissueHalfSizeMm; s < kTissueHalfSizeMm; s += step) {
      const Eigen::Vector2d c0 = centre(s), c1 = centre(s + step);
      if (std::abs(c0.x()) > kTissueHalfSizeMm - cell ||
          std::abs(c0.y()) > kTissueHalfSizeMm - cell ||
          std::abs(c1.x()) > kTissueHalfSizeMm - cell ||
          std::abs(c1.y()) > kTissueHalfSizeMm - cell)
        continue;
      const Eigen::Vector2d t = (c1 - c0).normalized(), side(-t.y(), t.x());
      Vector3d q[4];
      Vector3d nq[4];
      const Eigen::Vector2d xy[4] = {c0 - w * side, c0 + w * side, c1 + w * side, c1 - w * side};
      for (int m = 0; m < 4; ++m) {
        q[m] = Vector3d(xy[m].x(), xy[m].y(), 0);
        q[m].z() = height(q[m].x(), q[m].y(), &nq[m]) + 0.25;
      }
      a.mesh.AddTriangle(q[0], q[1], q[2], nq[0], nq[1], nq[2]);
      a.mesh.AddTriangle(q[0], q[2], q[3], nq[0], nq[2], nq[3]);
    }
  }
  a.landmarks = {{"centre", {0, 0, height(0, 0, nullptr)}}};
  return a;
}

}  // namespace

std::vector<EndoscopeAsset> BuildEndoscopeAssets() {
  std::vector<EndoscopeAsset> out;
  out.push_back(NeedleDriver());
  out.push_back(ProGrasp());
  out.push_back(DepthPlate());
  out.push_back(TestBoard("test_board_1", {-22, 0, 22}, {18, 0, -18},
                          {6, 14, 10, 18, 4, 12, 8, 20, 16}, {0.2, 0.33, 0.6}));
  out.push_back(TestBoard("test_board_2", {-24, 2, 20}, {20, 2, -16},
                          {12, 5, 19, 9, 15, 7, 21, 11, 3}, {0.45, 0.25, 0.55}));
  out.push_back(Checkerboard());
  out.push_back(PegBoard());
  out.push_back(MarkerSphere());
  out.push_back(TipMarker());
  out.push_back(Tissue());
  return out;
}

std::vector<std::string> WriteEndoscopeAssets(const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  for (const EndoscopeAsset& a : BuildEndoscopeAssets()) {
    a.mesh.WriteObj(dir, a.name);
    written.push_back(dir + "/" + a.name + ".obj");
    written.push_back(dir + "/" + a.name + ".mtl");
    const std::string path = dir + "/" + a.name + "_landmarks.yaml";
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << "# " << a.name << ": named points in the object frame, mm. Generated by\n"
        << "# `purkinje generate-endoscope-assets` (sim/endoscope/endoscope_assets.cc).\n"
        << "landmarks:\n";
    for (const auto& [name, p] : a.landmarks) {
      out << fmt::format("  {}: [{:.4f}, {:.4f}, {:.4f}]\n", name, p.x(), p.y(), p.z());
    }
    if (!out) throw std::runtime_error("failed writing " + path);
    written.push_back(path);
  }
  return written;
}

}  // namespace purkinje::sim
