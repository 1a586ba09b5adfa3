#include "core/planning/coverage.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/geometry/voxel_key.h"
#include "core/planning/scan_plan.h"

namespace specscan::core {

Result<Coverage> measureCoverage(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<Eigen::Vector3d>& normals,
                                 const std::vector<Patch>& patches, const PatchPlanParams& params,
                                 JobContext* job) {
  if (points.size() != normals.size())
    return Error(ErrorCode::kInvalidArgument, "points and normals differ in size");
  Coverage out;
  out.samples = points.size();
  if (points.empty()) return out;
  const double halfDepth = 0.5 * params.optics.depthOfViewM();
  const double kappa = params.optics.pixelFootprintM();
  const double cosBeta = std::cos(params.betaRad);

  // Bucket each pass's scan volume (its bounding box in the part frame) into a uniform grid, so a point only
  // tests the passes near it.
  double cell = params.optics.fieldOfViewM();
  for (const auto& p : patches) cell = std::max(cell, std::min(p.lengthM, params.maxScanLengthM) * 0.25);
  std::unordered_map<VoxelKey, std::vector<int>, VoxelKeyHash> grid;
  auto key = [&](const Eigen::Vector3d& q) { return voxelOf(q, cell); };
  for (size_t k = 0; k < patches.size(); ++k) {
    const Patch& p = patches[k];
    const double halfWidth = 0.5 * p.roiWidthPx * kappa;
    Eigen::AlignedBox3d box;
    for (double a : {0.0, p.lengthM})
      for (double b : {-halfWidth, halfWidth})
        for (double c : {-halfDepth, halfDepth}) box.extend(p.T_part_patch * Eigen::Vector3d(a, b, c));
    const VoxelKey lo = key(box.min()), hi = key(box.max());
    for (int64_t x = lo.x; x <= hi.x; ++x)
      for (int64_t y = lo.y; y <= hi.y; ++y)
        for (int64_t z = lo.z; z <= hi.z; ++z) grid[{x, y, z}].push_back(static_cast<int>(k));
  }

  std::vector<Eigen::Isometry3d> toPatch(patches.size());
  for (size_t k = 0; k < patches.size(); ++k) toPatch[k] = patches[k].T_part_patch.inverse();
  size_t covered = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (job && (i & 0x3FFF) == 0) {
      if (job->cancelled()) return JobContext::cancelledError("measuring coverage");
      job->progress(static_cast<double>(i) / points.size(), "coverage");
    }
    bool seen = false, underPass = false, inFocus = false;
    const auto it = grid.find(key(points[i]));
    if (it != grid.end()) {
      for (int k : it->second) {
        const Patch& p = patches[k];
        const Eigen::Vector3d q = toPatch[k] * points[i];
        const double halfWidth = 0.5 * p.roiWidthPx * kappa;
        if (q.x() < -1e-9 || q.x() > p.lengthM + 1e-9 || std::abs(q.y()) > halfWidth) continue;
        underPass = true;
        if (std::abs(q.z()) > halfDepth) continue;
        inFocus = true;
        if (normals[i].dot(p.normal) <= cosBeta) continue;
        seen = true;
        break;
      }
    }
    if (seen) {
      ++covered;
      continue;
    }
    if (!underPass)
      ++out.outsideEveryPass;
    else if (!inFocus)
      ++out.outOfFocus;
    else
      ++out.tooOblique;
    out.uncoveredIndices.push_back(static_cast<int>(i));
    if (out.uncovered.size() < 10000) out.uncovered.push_back(points[i]);
  }
  out.fraction = static_cast<double>(covered) / static_cast<double>(points.size());
  if (job) job->progress(1.0, "coverage");
  return out;
}

}  // namespace specscan::core
