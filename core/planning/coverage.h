// Stage 8 of planning: how much of the exterior surface the planned passes really see.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/planning/patch_planner.h"

namespace specscan::core {

struct Coverage;  // scan_plan.h

/// A point counts as covered when it lies inside at least one pass's scan volume (x within the pass, |y|
/// within half the ROI width, |z| within V_D / 2 of the focal plane, in the patch frame) and its normal is
/// within beta of that pass's camera axis. Points are equal-area samples of the exterior surface, independent
/// of the planning samples, so the figure is not true by construction. An uncovered point is "under a pass"
/// (Coverage::outOfFocus or tooOblique rather than outsideEveryPass) when it is within the x / y footprint of
/// a pass and at most V_D / 2 + V_F / 2 from its focal plane. The passes are bucketed in a grid, so a point
/// tests only those near it; the answer is that of testing every pass, in pass order, and does not depend on
/// the threads. Thread-safe; uses all cores; O(points x passes near each point + cells the passes span).
Result<Coverage> measureCoverage(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<Eigen::Vector3d>& normals,
                                 const std::vector<Patch>& patches, const PatchPlanParams& params,
                                 JobContext* job = nullptr);

}  // namespace specscan::core
