#include "sim/physics/convex_parts.h"

#include <LinearMath/btConvexHullComputer.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"

namespace nasgrasp {
namespace {

using Points = std::vector<Eigen::Vector3f>;
constexpr float kPi = static_cast<float>(M_PI);

}  // namespace

Points Join(std::initializer_list<Points> sets) {
  Points out;
  for (const auto& s : sets) out.insert(out.end(), s.begin(), s.end());
  return out;
}

// A hollow, open-topped vessel (cup, mug, glass): wall segments between two radius profiles plus
// a bottom disc. Radii may differ at the bottom and the top (a frustum).
void AddVessel(std::vector<TriangleMesh>* parts, float r_bottom, float r_top, float height,
               float wall, float bottom, int segments) {
  parts->push_back(ConvexHullMesh(Join({RingPoints(r_bottom, 0.0f, 24),
                                        RingPoints(r_bottom + (r_top - r_bottom) * bottom / height,
                                                   bottom, 24)})));
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
    Points p;
    for (float a : {a0, a1}) {
      for (auto [z, r] : {std::pair{bottom, r_bottom + (r_top - r_bottom) * bottom / height},
                          std::pair{height, r_top}}) {
        for (float rr : {r, r - wall}) p.emplace_back(rr * std::cos(a), rr * std::sin(a), z);
      }
    }
    parts->push_back(ConvexHullMesh(p));
  }
}

// A tube swept along a curve lying flat on the table (banana, ring): convex segments between
// consecutive circular cross-sections.
void AddSweptTube(std::vector<TriangleMesh>* parts, const std::function<Eigen::Vector3f(float)>& centre,
                  const std::function<float(float)>& radius, float z_scale, int segments,
                  int ring_points) {
  for (int i = 0; i < segments; ++i) {
    Points p;
    for (int end = 0; end < 2; ++end) {
      const float s = static_cast<float>(i + end) / segments;
      const float ds = 1e-3f;
      const Eigen::Vector3f c = centre(s);
      Eigen::Vector3f tangent = (centre(std::min(1.0f, s + ds)) - centre(std::max(0.0f, s - ds)));
      tangent.z() = 0;
      tangent.normalize();
      const Eigen::Vector3f side(-tangent.y(), tangent.x(), 0.0f);
      for (int k = 0; k < ring_points; ++k) {
        const float a = 2 * kPi * k / ring_points;
        p.push_back(c + radius(s) * (std::cos(a) * side + z_scale * std::sin(a) * Eigen::Vector3f::UnitZ()));
      }
    }
    parts->push_back(ConvexHullMesh(p));
  }
}

namespace {

using ShapeTable = std::map<std::string, std::function<std::vector<TriangleMesh>()>>;

std::vector<TriangleMesh> BottleParts() {
  // Body, shoulder and neck as three parts: body and neck are exact cylinders, which
  // sim/physics/round_fit.h turns into Bullet cylinders (a neck grasp on a 24-sided hull slipped;
  // docs/physics.md), the shoulder a frustum hull.
  return std::vector<TriangleMesh>{
      ConvexHullMesh(Join({RingPoints(0.032f, 0, 32), RingPoints(0.032f, 0.14f, 32)})),
      ConvexHullMesh(Join({RingPoints(0.032f, 0.14f, 32), RingPoints(0.016f, 0.18f, 32)})),
      ConvexHullMesh(Join({RingPoints(0.016f, 0.18f, 32), RingPoints(0.016f, 0.235f, 32)}))};
}

std::vector<TriangleMesh> MugParts() {
  std::vector<TriangleMesh> parts;
  AddVessel(&parts, 0.037f, 0.037f, 0.095f, 0.005f, 0.008f, 12);
  // The handle: three bars on the +X side.
  parts.push_back(ConvexHullMesh(BoxPoints({0.035f, -0.006f, 0.075f}, {0.065f, 0.006f, 0.085f})));
  parts.push_back(ConvexHullMesh(BoxPoints({0.055f, -0.006f, 0.02f}, {0.065f, 0.006f, 0.085f})));
  parts.push_back(ConvexHullMesh(BoxPoints({0.035f, -0.006f, 0.02f}, {0.065f, 0.006f, 0.03f})));
  return parts;
}

std::vector<TriangleMesh> BananaParts() {
  std::vector<TriangleMesh> parts;
  AddSweptTube(
      &parts,
      [](float s) {
        const float a = (s - 0.5f) * 1.6f;  // 92 degrees of arc, radius 0.11 m
        return Eigen::Vector3f(0.11f * std::sin(a), 0.11f * (1 - std::cos(a)) - 0.03f, 0.018f);
      },
      [](float s) { return 0.018f * (0.45f + 0.55f * std::sin(kPi * s)); }, 1.0f, 8, 12);
  return parts;
}

std::vector<TriangleMesh> HammerParts() {
  // The handle lies along X; the head stands at its end.
  std::vector<TriangleMesh> parts;
  Points handle;
  for (float x : {-0.09f, 0.06f}) {
    for (int k = 0; k < 16; ++k) {
      const float a = 2 * kPi * k / 16;
      handle.emplace_back(x, 0.014f * std::cos(a), 0.014f + 0.014f * std::sin(a));
    }
  }
  parts.push_back(ConvexHullMesh(handle));
  parts.push_back(ConvexHullMesh(BoxPoints({0.06f, -0.055f, 0.0f}, {0.09f, 0.045f, 0.03f})));
  return parts;
}

std::vector<TriangleMesh> BallParts() {
  Points p;
  for (int i = 0; i <= 12; ++i) {
    for (int j = 0; j < 24; ++j) {
      const float t = kPi * i / 12, f = 2 * kPi * j / 24;
      p.emplace_back(0.0325f * std::sin(t) * std::cos(f), 0.0325f * std::sin(t) * std::sin(f),
                     0.0325f + 0.0325f * std::cos(t));
    }
  }
  return std::vector<TriangleMesh>{ConvexHullMesh(p)};
}

std::vector<TriangleMesh> ToyBlockParts() {
  std::vector<TriangleMesh> parts;
  parts.push_back(ConvexHullMesh(BoxPoints({-0.024f, -0.024f, 0}, {0.024f, 0.024f, 0.048f})));
  // LEGO-like studs on top.
  for (float x : {-0.012f, 0.012f}) {
    for (float y : {-0.012f, 0.012f}) {
      parts.push_back(ConvexHullMesh(Join({RingPoints(0.006f, 0.048f, 12, x, y), RingPoints(0.006f, 0.054f, 12, x, y)})));
    }
  }
  return parts;
}

// The ten rigid targets.
ShapeTable TargetShapes() {
  return {
      {"carton", [] {  // a small carton: grasped across its 5 cm side
         return std::vector<TriangleMesh>{ConvexHullMesh(BoxPoints({-0.025f, -0.035f, 0}, {0.025f, 0.035f, 0.10f}))};
       }},
      {"can", [] {
         return std::vector<TriangleMesh>{ConvexHullMesh(Join({RingPoints(0.033f, 0, 32), RingPoints(0.033f, 0.12f, 32)}))};
       }},
      {"bottle", BottleParts},
      {"mug", MugParts},
      {"banana", BananaParts},
      {"hammer", HammerParts},
      {"ball", BallParts},
      {"remote", [] {
         return std::vector<TriangleMesh>{ConvexHullMesh(BoxPoints({-0.09f, -0.025f, 0}, {0.09f, 0.025f, 0.022f}))};
       }},
      {"toy_block", ToyBlockParts},
      {"cup", [] {
         std::vector<TriangleMesh> parts;
         AddVessel(&parts, 0.028f, 0.038f, 0.09f, 0.003f, 0.005f, 12);
         return parts;
       }},
  };
}

// The transparent unseen object and the three adversarial distractors.
ShapeTable UnseenAndDistractorShapes() {
  return {
      {"glass", [] {
         std::vector<TriangleMesh> parts;
         AddVessel(&parts, 0.030f, 0.033f, 0.11f, 0.003f, 0.01f, 12);
         return parts;
       }},
      {"thin_plate", [] {  // adversarial: a 5 mm elliptical plate, thin edges only
         Points p;
         for (int i = 0; i < 32; ++i) {
           const float a = 2 * kPi * i / 32;
           for (float z : {0.0f, 0.005f}) p.emplace_back(0.06f * std::cos(a), 0.03f * std::sin(a), z);
         }
         return std::vector<TriangleMesh>{ConvexHullMesh(p)};
       }},
      {"ring", [] {  // adversarial: strong curvature and a hole
         std::vector<TriangleMesh> parts;
         AddSweptTube(
             &parts,
             [](float s) {
               const float a = 2 * kPi * s;
               return Eigen::Vector3f(0.03f * std::cos(a), 0.03f * std::sin(a), 0.01f);
             },
             [](float) { return 0.01f; }, 1.0f, 12, 12);
         return parts;
       }},
      {"star", [] {  // adversarial: deep concavities between five arms
         std::vector<TriangleMesh> parts;
         Points core;
         for (int k = 0; k < 5; ++k) {
           const float a = 2 * kPi * k / 5 + kPi / 5;
           for (float z : {0.0f, 0.03f}) core.emplace_back(0.018f * std::cos(a), 0.018f * std::sin(a), z);
         }
         parts.push_back(ConvexHullMesh(core));
         for (int k = 0; k < 5; ++k) {
           const float a = 2 * kPi * k / 5;
           const float b0 = a - kPi / 5, b1 = a + kPi / 5;
           Points arm;
           for (float z : {0.0f, 0.03f}) {
             arm.emplace_back(0.045f * std::cos(a), 0.045f * std::sin(a), z);
             arm.emplace_back(0.018f * std::cos(b0), 0.018f * std::sin(b0), z);
             arm.emplace_back(0.018f * std::cos(b1), 0.018f * std::sin(b1), z);
           }
           parts.push_back(ConvexHullMesh(arm));
         }
         return parts;
       }},
  };
}

const ShapeTable& Shapes() {
  static const ShapeTable shapes = [] {
    ShapeTable all = TargetShapes();
    all.merge(UnseenAndDistractorShapes());
    return all;
  }();
  return shapes;
}

}  // namespace

std::vector<Eigen::Vector3f> RingPoints(float radius, float z, int segments, float cx, float cy) {
  Points p;
  for (int i = 0; i < segments; ++i) {
    const float a = 2 * kPi * i / segments;
    p.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a), z);
  }
  return p;
}

std::vector<Eigen::Vector3f> BoxPoints(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  Points p;
  for (int i = 0; i < 8; ++i) {
    p.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  }
  return p;
}

TriangleMesh ConvexHullMesh(const std::vector<Eigen::Vector3f>& points) {
  btConvexHullComputer hull;
  hull.compute(points.data()->data(), sizeof(Eigen::Vector3f), static_cast<int>(points.size()),
               0.0f, 0.0f);
  if (hull.faces.size() < 4) throw std::invalid_argument("convex hull of the points has no volume");
  TriangleMesh mesh;
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const btVector3& v = hull.vertices[i];
    mesh.vertices.emplace_back(v.x(), v.y(), v.z());
  }
  for (int f = 0; f < hull.faces.size(); ++f) {
    // Walk the face's edge loop and fan-triangulate it.
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    std::vector<std::uint32_t> loop;
    const btConvexHullComputer::Edge* edge = first;
    do {
      loop.push_back(static_cast<std::uint32_t>(edge->getSourceVertex()));
      edge = edge->getNextEdgeOfFace();
    } while (edge != first);
    for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
      mesh.indices.insert(mesh.indices.end(), {loop[0], loop[k], loop[k + 1]});
    }
  }
  return mesh;
}

void WriteObjParts(const std::string& path, const std::vector<TriangleMesh>& parts) {
  std::ostringstream out;
  out << std::setprecision(9);  // floats read back exactly
  {
    out << "# nasgrasp procedural mesh: one convex part per object group, metres, Z up\n";
    std::size_t base = 1;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      out << "o part_" << p << "\n";
      for (const auto& v : parts[p].vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
      for (std::size_t t = 0; t + 2 < parts[p].indices.size(); t += 3) {
        out << "f " << base + parts[p].indices[t] << " " << base + parts[p].indices[t + 1] << " "
            << base + parts[p].indices[t + 2] << "\n";
      }
      base += parts[p].vertices.size();
    }
  }
  WriteFileAtomically(path, out.str());
}

std::vector<TriangleMesh> MakeShapeParts(const std::string& name) {
  const auto& shapes = Shapes();
  const auto found = shapes.find(name);
  if (found == shapes.end()) {
    std::string valid;
    for (const auto& [key, make] : shapes) valid += (valid.empty() ? "" : ", ") + key;
    throw std::invalid_argument("unknown procedural shape '" + name + "' (valid: " + valid + ")");
  }
  return found->second();
}

std::vector<std::string> ProceduralShapeNames() {
  std::vector<std::string> names;
  for (const auto& [key, make] : Shapes()) names.push_back(key);
  return names;
}

}  // namespace nasgrasp
