#pragma once
// Meshes the project makes itself: every object is a union of convex parts, each the convex hull
// of a point set, so its collision shape is that union exactly (a convex decomposition made once
// and stored in the OBJ file, one `o` group per part).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/triangle_mesh.h"

namespace nasgrasp {

/// The convex hull of `points` as a closed, outward-oriented triangle mesh.
/// @throws std::invalid_argument when the points span no volume.
TriangleMesh ConvexHullMesh(const std::vector<Eigen::Vector3f>& points);

/// Writes the parts as one OBJ file, one object group per part ("o part_0", ...).
/// @throws std::runtime_error naming the file on failure.
void WriteObjParts(const std::string& path, const std::vector<TriangleMesh>& parts);

/// Point-set helpers for building parts [m]; Z up, the shape's base on z = 0 unless noted.
std::vector<Eigen::Vector3f> RingPoints(float radius, float z, int segments,
                                        float cx = 0.0f, float cy = 0.0f);
std::vector<Eigen::Vector3f> BoxPoints(const Eigen::Vector3f& min, const Eigen::Vector3f& max);

/// The catalogue's procedural shapes by name: carton, can, bottle, mug, banana, hammer, ball, remote,
/// toy_block, cup, thin_plate, ring, star, glass. @throws std::invalid_argument for other names.
std::vector<TriangleMesh> MakeShapeParts(const std::string& name);
/// Every name MakeShapeParts accepts.
std::vector<std::string> ProceduralShapeNames();

}  // namespace nasgrasp
