// Stage 3 of planning: an outward unit normal for every exterior point.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/planning/surface_sampler.h"

namespace specscan::core {

enum class NormalSource;  // scan_plan.h

/// Whether NormalSource::kMeshInterpolated takes `blend`, the barycentric blend of a triangle's vertex
/// normals at a point (any length), rather than the face normal `face` there: unless the blend is (nearly)
/// zero or leans 60 degrees or more from the face (at sharp edges the face is the better answer).
inline bool blendHolds(const Eigen::Vector3d& blend, const Eigen::Vector3d& face) {
  const double len = blend.norm();
  return len > 1e-9 && blend.dot(face) > 0.5 * len;
}

/// The surface normal of NormalSource::kMeshInterpolated at such a point (unit).
inline Eigen::Vector3d blendOrFaceNormal(const Eigen::Vector3d& blend, const Eigen::Vector3d& face) {
  return blendHolds(blend, face) ? Eigen::Vector3d(blend.normalized()) : face;
}

/// Normals for samples.points[indices[i]]. Mesh-based sources are exact for the CAD surface; kPcl estimates
/// them from the cloud alone (PCL NormalEstimationOMP, k neighbours, 2 threads) as the paper does, then flips
/// each to agree with its source triangle so it points out of the part. kInvalidArgument (k < 3, bad
/// indices), kInternal (PCL failure), kCancelled. Thread-safe.
Result<std::vector<Eigen::Vector3d>> estimateNormals(const Mesh& mesh, const SurfaceSamples& samples,
                                                     const std::vector<int>& indices, NormalSource source,
                                                     int neighbours, JobContext* job = nullptr);

/// estimateNormals() for the mesh sources (kMeshFace, kMeshInterpolated) written into `out` (resized to
/// indices.size(); its memory is reused across calls). kInvalidArgument for kPcl or bad indices, kCancelled.
/// Thread-safe; uses all cores.
Result<void> meshNormalsInto(const Mesh& mesh, const SurfaceSamples& samples, const std::vector<int>& indices,
                             NormalSource source, std::vector<Eigen::Vector3d>& out,
                             JobContext* job = nullptr);

/// PCL's pair as a yardstick for the benchmark: NormalEstimationOMP (k) + RegionGrowing (angle threshold) on
/// the given points. Returns the number of clusters; times in seconds through the out-parameters.
Result<size_t> pclNormalsAndRegionGrowing(const std::vector<Eigen::Vector3d>& points, int neighbours,
                                          double angleThresholdRad, double* normalsSeconds,
                                          double* regionGrowingSeconds);

}  // namespace specscan::core
