// Stage 2 of planning: keep the points of the exterior surface, drop the ones inside the part.
#pragma once

#include <vector>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/planning/surface_sampler.h"

namespace specscan::core {

enum class ExteriorMode {
  kLineEjection,  ///< the paper's eqs. 1-3: lines from the centroid, farthest point per line
  kRayCast,       ///< exact: a point is exterior when some ray from its outer side escapes the mesh
};

struct ExteriorParams {
  ExteriorMode mode = ExteriorMode::kRayCast;
  // Line ejection: lines on a (theta, phi) sphere grid; a point is on a line when the angle between q_i and
  // the line is below lineToleranceRad (eq. 3 compares cos of that angle).
  int polarSteps = 180;
  int azimuthSteps = 360;
  double lineToleranceRad = 0.0087;  ///< 0.5 degree
  // Ray cast: directions tried per point over the hemisphere around the triangle's outward normal.
  int raysPerPoint = 64;
  uint64_t seed = 1;
};

/// Indices (ascending, no duplicates) into samples.points of the exterior points.
/// kInvalidArgument for bad parameters, kEmpty when no point is kept, kCancelled. Thread-safe; uses all
/// cores.
Result<std::vector<int>> filterExterior(const Mesh& mesh, const SurfaceSamples& samples,
                                        const ExteriorParams& params, JobContext* job = nullptr);

}  // namespace specscan::core
