// Stage 6 of planning: the order in which the patches are scanned (§III.C, nearest neighbour, then 2-opt).
#pragma once

#include <vector>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/planning/patch_planner.h"

namespace specscan::core {

struct Tour {
  std::vector<int> order;  ///< patch indices in scan order
  std::vector<char>
      reversed;  ///< per position in `order`: 1 when the patch is scanned from its end to its start
  double nearestNeighbourTransferM = 0.0;  ///< transfers of the paper's nearest-neighbour region order
  double transferM = 0.0;                  ///< transfers of the final (2-opt improved) order
  double scanM = 0.0;                      ///< sum of the patches' pass lengths
  int twoOptMoves = 0;
};

struct TourParams {
  bool twoOpt = true;        ///< improve the nearest-neighbour order with 2-opt (patches may be reversed)
  int maxTwoOptPasses = 50;  ///< stop after this many full passes
};

/// Orders patches: regions by the paper's nearest-neighbour rule (the next region is the unvisited one whose
/// nearest pass start is closest to where the camera is), patches inside a region by nearest neighbour too;
/// then 2-opt over the whole sequence, reversing passes where that shortens the transfers. Distances are
/// Euclidean between camera positions (the paper's chi). Deterministic. kInvalidArgument for no patches;
/// kCancelled. Thread-safe.
Result<Tour> planTour(const std::vector<Patch>& patches, const TourParams& params = {},
                      JobContext* job = nullptr);

/// Camera pose at the first / last line of the patch at position k of the tour, honouring `reversed`.
Eigen::Isometry3d tourStartPose(const std::vector<Patch>& patches, const Tour& tour, size_t k);
Eigen::Isometry3d tourEndPose(const std::vector<Patch>& patches, const Tour& tour, size_t k);

}  // namespace specscan::core
