// Integer cell coordinates of a uniform 3D grid, for hash-grid neighbour searches.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace specscan::core {

struct VoxelKey {
  std::int64_t x = 0, y = 0, z = 0;
  bool operator==(const VoxelKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

/// For std::unordered_map<VoxelKey, ...>: large odd multipliers spread neighbouring cells.
struct VoxelKeyHash {
  size_t operator()(const VoxelKey& k) const {
    return static_cast<size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};

/// The cell of edge `cell` (> 0, metres) holding point p. Pure function.
inline VoxelKey voxelOf(const Eigen::Vector3d& p, double cell) {
  return VoxelKey{static_cast<std::int64_t>(std::floor(p.x() / cell)),
                  static_cast<std::int64_t>(std::floor(p.y() / cell)),
                  static_cast<std::int64_t>(std::floor(p.z() / cell))};
}

}  // namespace specscan::core
