// Geometric and topological statistics of a mesh, as `specscan-cli info` and the status bar show them.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>

#include "core/mesh/mesh.h"

namespace specscan::core {

struct MeshStats {
  size_t vertices = 0;
  size_t triangles = 0;
  double areaM2 = 0.0;
  Eigen::AlignedBox3d bounds;      ///< metres
  size_t degenerateTriangles = 0;  ///< zero-area triangles still in the mesh
  size_t boundaryEdges = 0;        ///< edges used by exactly one triangle (open boundary)
  size_t nonManifoldEdges = 0;     ///< edges used by three or more triangles
  size_t inconsistentEdges = 0;    ///< edges whose two triangles traverse them in the same direction
  bool watertight = false;         ///< every edge shared by exactly two consistently oriented triangles
  double volumeM3 = 0.0;  ///< signed volume (positive for outward normals); meaningful when watertight
};

/// O(triangles log triangles). Pure function; thread-safe.
MeshStats computeMeshStats(const Mesh& mesh);

}  // namespace specscan::core
