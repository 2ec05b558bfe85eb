#include "sim/render/render_meshes.h"

#include <Eigen/Geometry>
#include <cmath>

namespace nasgrasp::internal {
namespace {

void Push(VertexSoup* soup, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  soup->insert(soup->end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

void Triangle(VertexSoup* soup, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
              const Eigen::Vector3f& c) {
  Eigen::Vector3f n = (b - a).cross(c - a);
  if (n.norm() > 0) n.normalize();
  Push(soup, a, n);
  Push(soup, b, n);
  Push(soup, c, n);
}

}  // namespace

VertexSoup UnitBox() {
  VertexSoup soup;
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {-1.0f, 1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = side;
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * 0.5f;
      const Eigen::Vector3f v = Eigen::Vector3f::Unit((axis + 2) % 3) * 0.5f * side;
      const Eigen::Vector3f c = n * 0.5f;
      Triangle(&soup, c - u - v, c + u - v, c + u + v);
      Triangle(&soup, c - u - v, c + u + v, c - u + v);
    }
  }
  return soup;
}

VertexSoup UnitCylinder(int segments) {
  VertexSoup soup;
  const Eigen::Vector3f top(0, 0, 0.5f), bottom(0, 0, -0.5f);
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * static_cast<float>(M_PI) * i / segments;
    const float a1 = 2.0f * static_cast<float>(M_PI) * (i + 1) / segments;
    const Eigen::Vector3f r0(std::cos(a0), std::sin(a0), 0), r1(std::cos(a1), std::sin(a1), 0);
    // Smooth side: normals along the radius.
    Push(&soup, r0 + bottom, r0);
    Push(&soup, r1 + bottom, r1);
    Push(&soup, r1 + top, r1);
    Push(&soup, r0 + bottom, r0);
    Push(&soup, r1 + top, r1);
    Push(&soup, r0 + top, r0);
    Triangle(&soup, top, r0 + top, r1 + top);
    Triangle(&soup, bottom, r1 + bottom, r0 + bottom);
  }
  return soup;
}

VertexSoup UnitSphere(int stacks, int slices) {
  VertexSoup soup;
  auto point = [&](int i, int j) {
    const float theta = static_cast<float>(M_PI) * i / stacks;
    const float phi = 2.0f * static_cast<float>(M_PI) * j / slices;
    return Eigen::Vector3f(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                           std::cos(theta));
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const Eigen::Vector3f a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                            d = point(i, j + 1);
      for (const auto& p : {a, b, c, a, c, d}) Push(&soup, p, p);
    }
  }
  return soup;
}

VertexSoup FlatShaded(const TriangleMesh& mesh) {
  VertexSoup soup;
  soup.reserve(mesh.indices.size() * 6);
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    Triangle(&soup, mesh.vertices[mesh.indices[t]], mesh.vertices[mesh.indices[t + 1]],
             mesh.vertices[mesh.indices[t + 2]]);
  }
  return soup;
}

}  // namespace nasgrasp::internal
