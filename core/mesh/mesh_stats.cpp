#include "core/mesh/mesh_stats.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace specscan::core {

MeshStats computeMeshStats(const Mesh& mesh) {
  MeshStats s;
  s.vertices = mesh.vertices.size();
  s.triangles = mesh.triangles.size();
  s.bounds = mesh.bounds();

  // Each directed edge as (min, max, direction bit); sorting groups the uses of one undirected edge.
  std::vector<uint64_t> edges;
  edges.reserve(mesh.triangles.size() * 3);
  double volume6 = 0.0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const auto& a = mesh.vertices[tri[0]];
    const auto& b = mesh.vertices[tri[1]];
    const auto& c = mesh.vertices[tri[2]];
    const double twiceArea = (b - a).cross(c - a).norm();
    s.areaM2 += 0.5 * twiceArea;
    if (twiceArea == 0.0) ++s.degenerateTriangles;
    volume6 += a.dot(b.cross(c));
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = static_cast<uint32_t>(tri[k]);
      const uint32_t v = static_cast<uint32_t>(tri[(k + 1) % 3]);
      const uint64_t lo = std::min(u, v), hi = std::max(u, v);
      // 31 bits per index leave one bit for the direction; 2^31 vertices is far above any mesh limit.
      edges.push_back((lo << 33) | (hi << 1) | (u < v ? 1u : 0u));
    }
  }
  s.volumeM3 = volume6 / 6.0;
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    int forward = 0;
    while (j < edges.size() && (edges[j] >> 1) == (edges[i] >> 1)) {
      forward += static_cast<int>(edges[j] & 1u);
      ++j;
    }
    const size_t uses = j - i;
    if (uses == 1)
      ++s.boundaryEdges;
    else if (uses > 2)
      ++s.nonManifoldEdges;
    else if (forward != 1)
      ++s.inconsistentEdges;
    i = j;
  }
  s.watertight =
      s.triangles > 0 && s.boundaryEdges == 0 && s.nonManifoldEdges == 0 && s.inconsistentEdges == 0;
  return s;
}

}  // namespace specscan::core
