// A hash grid over indexed points, for the planner's fixed-radius neighbour searches (gap fill, coverage
// bookkeeping). One implementation so every stage finds neighbours the same way.
#pragma once

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/voxel_key.h"

namespace specscan::core {

/// Buckets point indices into cubes of edge `cell` (metres, > 0). A search of radius r <= cell visits the
/// 27 cubes around the query; larger radii visit ceil(r / cell) rings. Holds a reference to the points: they
/// must outlive the grid and stay unchanged. Not thread-safe for insert(); const queries are.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3d>& points, double cell) : points_(points), cell_(cell) {}

  /// Indexes points[i] (i a valid index into the points).
  void insert(int i) { grid_[voxelOf(points_[static_cast<size_t>(i)], cell_)].push_back(i); }
  void insertAll() {
    for (size_t i = 0; i < points_.size(); ++i) insert(static_cast<int>(i));
  }
  template <typename Indices>
  void insertAll(const Indices& indices) {
    for (int i : indices) insert(i);
  }

  bool empty() const { return grid_.empty(); }
  double cell() const { return cell_; }

  /// Calls f(i) for every indexed point in the cubes within `rings` cubes of q's (1: the 27 around it),
  /// without a distance test; f returns false to stop the search early.
  template <typename F>
  bool forEachInRings(const Eigen::Vector3d& q, int rings, F&& f) const {
    const VoxelKey k = voxelOf(q, cell_);
    for (std::int64_t dx = -rings; dx <= rings; ++dx)
      for (std::int64_t dy = -rings; dy <= rings; ++dy)
        for (std::int64_t dz = -rings; dz <= rings; ++dz) {
          const auto it = grid_.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == grid_.end()) continue;
          for (int i : it->second)
            if (!f(i)) return false;
        }
    return true;
  }

  /// Calls f(i) for every indexed point within `radius` of q (inclusive); f returns false to stop early.
  /// Returns false when stopped.
  template <typename F>
  bool forEachWithin(const Eigen::Vector3d& q, double radius, F&& f) const {
    const int rings = radius <= cell_ ? 1 : static_cast<int>(std::ceil(radius / cell_));
    const double r2 = radius * radius;
    return forEachInRings(q, rings, [&](int i) {
      if ((points_[static_cast<size_t>(i)] - q).squaredNorm() > r2) return true;
      return f(i);
    });
  }

  /// Whether any indexed point lies within `radius` of q.
  bool anyWithin(const Eigen::Vector3d& q, double radius) const {
    return !forEachWithin(q, radius, [](int) { return false; });
  }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  double cell_;
  std::unordered_map<VoxelKey, std::vector<int>, VoxelKeyHash> grid_;
};

}  // namespace specscan::core
