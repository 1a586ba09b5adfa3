// Area-weighted uniform sampling of a mesh surface (stage 1 of planning).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"

namespace specscan::core {

/// Points on the surface with the triangle each came from (for exact normals and exterior tests).
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;  ///< metres, part frame
  std::vector<int> triangles;           ///< source triangle of each point
  size_t size() const { return points.size(); }
};

struct SamplingParams {
  size_t count = 0;            ///< number of points; used when > 0
  double densityPerMm2 = 0.0;  ///< points per mm^2 of surface; used when count == 0
  uint64_t seed = 1;           ///< same seed, same mesh -> bit-identical cloud on every machine
};

/// Samples uniformly by area: the triangle by its area (binary search in the area prefix sums), the point by
/// uniform barycentric coordinates. Deterministic across platforms (own integer-based RNG conversion).
/// kInvalidArgument when neither count nor density is positive or the result would exceed 50 M points,
/// kEmpty for a zero-area mesh, kCancelled. Thread-safe.
Result<SurfaceSamples> sampleSurface(const Mesh& mesh, const SamplingParams& params,
                                     JobContext* job = nullptr);

/// The same cloud as sampleSurface(), written into `out` (resized; its memory is reused, so a caller that
/// samples several times in a row does not pay for fresh pages each time). `out` is unspecified on error.
Result<void> sampleSurfaceInto(const Mesh& mesh, const SamplingParams& params, SurfaceSamples& out,
                               JobContext* job = nullptr);

/// A small, portable random source: splitmix64-seeded xoshiro256**; doubles in [0, 1) from the top 53 bits.
/// Not thread-safe; one per thread.
class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next();
  double uniform();              ///< [0, 1)
  Eigen::Vector3d unitVector();  ///< uniform on the unit sphere

 private:
  uint64_t s_[4];
};

}  // namespace specscan::core
