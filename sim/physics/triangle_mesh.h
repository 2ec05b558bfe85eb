#pragma once
// Triangle meshes read from OBJ/STL/PLY files through assimp, shared by physics and rendering.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace nasgrasp {

/// An indexed triangle mesh in metres, in the frame of the shape that owns it.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;  ///< [m]
  std::vector<std::uint32_t> indices;     ///< 3 per triangle, counter-clockwise seen from outside

  std::size_t triangle_count() const { return indices.size() / 3; }
  /// Axis-aligned bounds [m]; zero vectors for an empty mesh.
  Eigen::Vector3f Min() const;
  Eigen::Vector3f Max() const;
};

/// Reads every triangle of every mesh in `path` (merged, node transforms applied) and scales the
/// vertices by `scale` (per axis).
/// @throws std::runtime_error naming the file when it is missing, unreadable or holds no triangles.
TriangleMesh LoadTriangleMesh(const std::string& path,
                              const Eigen::Vector3f& scale = Eigen::Vector3f::Ones());

/// The meshes of `path` one by one (an OBJ object group, an STL solid, ...), scaled.
/// @throws std::runtime_error as LoadTriangleMesh.
std::vector<TriangleMesh> LoadTriangleMeshParts(const std::string& path,
                                                const Eigen::Vector3f& scale = Eigen::Vector3f::Ones());

/// Writes `mesh` as ASCII STL (one solid). @throws std::runtime_error naming the file when it
/// cannot be written.
void WriteStl(const std::string& path, const TriangleMesh& mesh);

}  // namespace nasgrasp
