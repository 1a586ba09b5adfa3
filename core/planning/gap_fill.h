// Stage 8b of planning: passes for the surface the adaptive-ROI passes leave unseen (coverage gaps).
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/planning/patch_planner.h"
#include "core/planning/region_segmenter.h"

namespace specscan::core {

struct GapFillStats {
  size_t gaps = 0;         ///< uncovered check points given to the stage
  size_t clusters = 0;     ///< gap regions made of them (one new region each)
  size_t patches = 0;      ///< passes added
  size_t points = 0;       ///< check points that joined the planning cloud (gaps and their neighbourhood)
  size_t skippedGaps = 0;  ///< gap points of the clusters left out because their passes exceeded maxPatches
};

/// Plans extra passes for the check points in `gapIndices` (indices into checkPoints / checkNormals, the
/// coverage sample). The gaps are clustered greedily, in index order, by position (within about V_F / 2 of
/// the cluster's seed) and normal (within min(beta, gamma) / 2 of the seed's normal); each cluster takes the
/// check points within `neighbourhoodM` of its members whose normals pass the same test, so its passes
/// reach over the surrounding surface too. Each cluster becomes a new region of `regions` (its points are
/// appended to `points` / `normals` with that label, so every region keeps its gamma bound) and is planned by
/// planPatches(): every added pass satisfies completeness (eq. 6) and normal similarity (eq. 7) over its
/// points by construction. New passes are appended to `patches`. At most `maxPatches` passes are added: the
/// clusters that close the most gaps per pass are taken first, the gaps of the others are counted in
/// skippedGaps (and nothing of them is appended). Deterministic; O(gaps + neighbourhood).
/// kInvalidArgument for sizes that do not match or an index out of range; kCancelled. Thread-safe for
/// different outputs.
Result<GapFillStats> fillCoverageGaps(const std::vector<Eigen::Vector3d>& checkPoints,
                                      const std::vector<Eigen::Vector3d>& checkNormals,
                                      const std::vector<int>& gapIndices, double gammaRad,
                                      double neighbourhoodM, const PatchPlanParams& params,
                                      std::vector<Eigen::Vector3d>& points,
                                      std::vector<Eigen::Vector3d>& normals, Segmentation& regions,
                                      std::vector<Patch>& patches, JobContext* job = nullptr,
                                      size_t maxPatches = std::numeric_limits<size_t>::max());

}  // namespace specscan::core
