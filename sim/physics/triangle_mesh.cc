#include "sim/physics/triangle_mesh.h"

#include <Eigen/Geometry>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

namespace nasgrasp {

Eigen::Vector3f TriangleMesh::Min() const {
  if (vertices.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f lo = vertices.front();
  for (const auto& v : vertices) lo = lo.cwiseMin(v);
  return lo;
}

Eigen::Vector3f TriangleMesh::Max() const {
  if (vertices.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f hi = vertices.front();
  for (const auto& v : vertices) hi = hi.cwiseMax(v);
  return hi;
}

std::vector<TriangleMesh> LoadTriangleMeshParts(const std::string& path,
                                                const Eigen::Vector3f& scale) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error(path + ": mesh file not found");
  }
  if (std::filesystem::is_directory(path)) throw std::runtime_error(path + ": is a folder");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error(path + ": cannot read mesh: " + importer.GetErrorString());
  }
  std::vector<TriangleMesh> parts;
  std::function<void(const aiNode*, const aiMatrix4x4&)> visit = [&](const aiNode* node,
                                                                      const aiMatrix4x4& parent) {
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* part = scene->mMeshes[node->mMeshes[m]];
      TriangleMesh mesh;
      for (unsigned v = 0; v < part->mNumVertices; ++v) {
        const aiVector3D p = transform * part->mVertices[v];
        mesh.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
      }
      for (unsigned f = 0; f < part->mNumFaces; ++f) {
        const aiFace& face = part->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no surface
        for (int k = 0; k < 3; ++k) mesh.indices.push_back(face.mIndices[k]);
      }
      if (mesh.triangle_count() > 0) parts.push_back(std::move(mesh));
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], transform);
  };
  visit(scene->mRootNode, aiMatrix4x4());
  if (parts.empty()) throw std::runtime_error(path + ": mesh holds no triangles");
  return parts;
}

TriangleMesh LoadTriangleMesh(const std::string& path, const Eigen::Vector3f& scale) {
  TriangleMesh merged;
  for (const TriangleMesh& part : LoadTriangleMeshParts(path, scale)) {
    const auto base = static_cast<std::uint32_t>(merged.vertices.size());
    merged.vertices.insert(merged.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (std::uint32_t i : part.indices) merged.indices.push_back(base + i);
  }
  return merged;
}

void WriteStl(const std::string& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  out << "solid nasgrasp\n";
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3f& a = mesh.vertices[mesh.indices[3 * t]];
    const Eigen::Vector3f& b = mesh.vertices[mesh.indices[3 * t + 1]];
    const Eigen::Vector3f& c = mesh.vertices[mesh.indices[3 * t + 2]];
    const Eigen::Vector3f ab = b - a, ac = c - a;
    const Eigen::Vector3f n = ab.cross(ac).normalized();
    out << " facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n  outer loop\n";
    for (const auto* v : {&a, &b, &c}) out << "   vertex " << v->x() << ' ' << v->y() << ' ' << v->z() << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid nasgrasp\n";
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot write the STL file");
}

}  // namespace nasgrasp
