#pragma once
// Meshes the project makes itself: every object is a union of convex parts, each the convex hull
// of a point set, so its collision shape is that union exactly (a convex decomposition made once
// and stored in the OBJ file, one `o` group per part).

#include <Eigen/Core>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "sim/physics/triangle_mesh.h"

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

/// The points of all sets together.
std::vector<Eigen::Vector3f> Join(std::initializer_list<std::vector<Eigen::Vector3f>> sets);

/// A hollow, open-topped vessel (cup, mug, glass) standing on z = 0: `segments` wall parts
/// `wall` thick between radius r_bottom at the bottom and r_top at `height`, on a bottom disc
/// `bottom` thick.
void AddVessel(std::vector<TriangleMesh>* parts, float r_bottom, float r_top, float height, float wall,
               float bottom, int segments);

/// A tube swept along centre(s), s in [0, 1], lying flat: `segments` convex parts between
/// circular cross-sections of radius(s) (squashed vertically by z_scale), `ring_points` each.
void AddSweptTube(std::vector<TriangleMesh>* parts, const std::function<Eigen::Vector3f(float)>& centre,
                  const std::function<float(float)>& radius, float z_scale, int segments, int ring_points);

/// The catalogue's procedural shapes by name: carton, can, bottle, mug, banana, hammer, ball, remote,
/// toy_block, cup, thin_plate, ring, star, glass. @throws std::invalid_argument for other names.
std::vector<TriangleMesh> MakeShapeParts(const std::string& name);
/// Every name MakeShapeParts accepts.
std::vector<std::string> ProceduralShapeNames();

}  // namespace nasgrasp
