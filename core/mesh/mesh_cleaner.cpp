#include "core/mesh/mesh_cleaner.h"

#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>

namespace specscan::core {
namespace {

struct PositionKey {
  double x, y, z;
  bool operator==(const PositionKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    // Hash the bit patterns: only exactly equal positions are joined (+0.0 and -0.0 compare equal but hash
    // differently, so they are canonicalised first).
    auto bits = [](double d) {
      if (d == 0.0) d = 0.0;
      uint64_t b;
      std::memcpy(&b, &d, sizeof(b));
      return b;
    };
    uint64_t h = bits(k.x) * 0x9E3779B97F4A7C15ULL;
    h ^= bits(k.y) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    h ^= bits(k.z) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    return static_cast<size_t>(h);
  }
};

}  // namespace

Result<CleanReport> validateAndClean(Mesh& mesh) {
  CleanReport report;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite())
      return Error(ErrorCode::kCorruptData,
                   "vertex " + std::to_string(i) + " has a NaN or infinite coordinate: the file is corrupt");
  }
  const int vertexCount = static_cast<int>(mesh.vertices.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= vertexCount)
        return Error(ErrorCode::kCorruptData, "triangle " + std::to_string(t) + " refers to vertex " +
                                                  std::to_string(tri[k]) + " of " +
                                                  std::to_string(vertexCount));
    }
  }

  // Join vertices at identical positions: formats with per-face normals (STL, many OBJ) repeat every corner.
  std::vector<int> remap(mesh.vertices.size());
  std::unordered_map<PositionKey, int, PositionHash> seen;
  seen.reserve(mesh.vertices.size());
  std::vector<Eigen::Vector3d> unique;
  unique.reserve(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    auto [it, inserted] = seen.emplace(PositionKey{v.x(), v.y(), v.z()}, static_cast<int>(unique.size()));
    if (inserted)
      unique.push_back(v);
    else
      ++report.mergedVertices;
    remap[i] = it->second;
  }

  std::vector<Eigen::Vector3i> kept;
  kept.reserve(mesh.triangles.size());
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3i t(remap[tri[0]], remap[tri[1]], remap[tri[2]]);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++report.droppedDegenerate;
      continue;
    }
    const Eigen::Vector3d e0 = unique[t[1]] - unique[t[0]];
    const Eigen::Vector3d e1 = unique[t[2]] - unique[t[0]];
    const Eigen::Vector3d e2 = unique[t[2]] - unique[t[1]];
    const double longest2 = std::max({e0.squaredNorm(), e1.squaredNorm(), e2.squaredNorm()});
    // Collinear corners: the height over the longest edge is below 1e-10 of its length.
    if (e0.cross(e1).norm() <= 2e-10 * longest2) {
      ++report.droppedDegenerate;
      continue;
    }
    kept.push_back(t);
  }
  if (kept.empty())
    return Error(ErrorCode::kEmpty, "no usable triangle: all " + std::to_string(mesh.triangles.size()) +
                                        " triangles are degenerate (zero area or repeated corners)");

  // Drop vertices no triangle uses, keeping the original order.
  std::vector<int> used(unique.size(), -1);
  std::vector<Eigen::Vector3d> compact;
  compact.reserve(unique.size());
  for (auto& t : kept) {
    for (int k = 0; k < 3; ++k) {
      if (used[t[k]] < 0) {
        used[t[k]] = static_cast<int>(compact.size());
        compact.push_back(unique[t[k]]);
      }
      t[k] = used[t[k]];
    }
  }
  report.removedUnused = unique.size() - compact.size();
  mesh.vertices = std::move(compact);
  mesh.triangles = std::move(kept);
  mesh.computeNormals();
  return report;
}

}  // namespace specscan::core
