// Ray casting against a triangle mesh through Embree (BVH), shared by planning, simulation and mapping.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "core/common/result.h"
#include "core/mesh/mesh.h"

namespace specscan::core {

struct RayHit {
  bool hit = false;
  double distance = 0.0;  ///< metres along the (unit) direction
  int triangle = -1;
  double u = 0.0,
         v = 0.0;  ///< barycentric coordinates of the hit in the triangle (point = (1-u-v) a + u b + v c)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// An acceleration structure over one mesh. Building is O(n log n); queries are thread-safe and may run
/// concurrently from any number of threads. Single precision inside (Embree): distances are good to ~1e-7 of
/// the scene size.
class RayCaster {
 public:
  /// kEmpty for an empty mesh, kInternal when Embree cannot build (out of memory).
  static Result<RayCaster> build(const Mesh& mesh);

  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  ~RayCaster();

  /// Nearest hit along origin + t * direction for t in [tNear, tFar]; `direction` need not be unit length
  /// (it is normalised; distance is in metres).
  RayHit intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double tNear = 0.0,
                   double tFar = 1e30) const;
  /// True when anything lies on the segment; cheaper than intersect().
  bool occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double tNear = 0.0,
                double tFar = 1e30) const;

 private:
  struct Impl;
  explicit RayCaster(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace specscan::core
