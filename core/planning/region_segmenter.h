// Stage 4 of planning: split the exterior points into regions of similar normal (the paper's Algorithm 1).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/common/job_context.h"
#include "core/common/result.h"

namespace specscan::core {

enum class SegmentationStrategy {
  kPaper,  ///< Algorithm 1 as written: K random unit normals, assign (eq. 5), update (eq. 4), K <- K+1
  kFast,   ///< same guarantee (every point within gamma of its region's mean normal), far fewer passes
};

struct SegmentationParams {
  double gammaRad = 20.0 * 3.14159265358979323846 / 180.0;  ///< must be in (0, pi/2)
  SegmentationStrategy strategy = SegmentationStrategy::kFast;
  uint64_t seed = 1;
  int maxRegions = 5000;  ///< safety stop: kLimitExceeded beyond it
};

struct Segmentation {
  std::vector<int> labels;                   ///< region of each point, 0..regionCount-1
  std::vector<Eigen::Vector3d> meanNormals;  ///< eq. 4, unit
  std::vector<double> maxAngleRad;           ///< max alpha_ij inside each region (< gamma)
  std::vector<int> sizes;                    ///< points per region
  int iterations = 0;                        ///< assignment passes done (for the benchmark)
  int finalK = 0;                            ///< K when the paper strategy converged
  size_t regionCount() const { return meanNormals.size(); }
};

/// Segments unit normals so that every point's angle to its region's mean normal is below gamma.
/// Deterministic for a seed. kInvalidArgument (gamma outside (0, 90) deg, empty input, non-unit normals),
/// kLimitExceeded (more than maxRegions), kCancelled (checked at least every ~50 ms). Thread-safe.
Result<Segmentation> segmentByNormals(const std::vector<Eigen::Vector3d>& normals,
                                      const SegmentationParams& params, JobContext* job = nullptr);

/// Splits every region into its spatially connected pieces (points closer than linkDistance are connected),
/// so a region is one piece of surface; recomputes mean normals and max angles (pieces keep the guarantee).
/// Empty regions are removed and labels renumbered. kInvalidArgument for sizes that do not match.
Result<Segmentation> splitDisconnectedRegions(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<Eigen::Vector3d>& normals,
                                              const Segmentation& in, double linkDistance,
                                              JobContext* job = nullptr);

}  // namespace specscan::core
