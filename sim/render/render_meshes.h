#pragma once
// Triangle soups for drawing: unit primitives (scaled per shape by the model matrix) and flat-
// shaded copies of loaded meshes. Positions and normals interleaved, 6 floats per vertex.

#include <vector>

#include "sim/physics/triangle_mesh.h"

namespace nasgrasp::internal {

/// [N*6] float: x, y, z, nx, ny, nz per vertex, 3 vertices per triangle.
using VertexSoup = std::vector<float>;

VertexSoup UnitBox();                          ///< [-0.5, 0.5]^3
VertexSoup UnitCylinder(int segments = 32);    ///< radius 1, height 1 along Z, centred
VertexSoup UnitSphere(int stacks = 12, int slices = 24);  ///< radius 1
VertexSoup FlatShaded(const TriangleMesh& mesh);

}  // namespace nasgrasp::internal
