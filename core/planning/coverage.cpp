#include "core/planning/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>

#include "core/planning/parallel_chunks.h"
#include "core/planning/pass_grid.h"
#include "core/planning/scan_plan.h"

namespace specscan::core {
namespace {

// What measureCoverage() decides for one point (PointVerdict, stored as bytes).
enum PointClass : std::uint8_t {
  kCovered = static_cast<std::uint8_t>(PointVerdict::kCovered),
  kOutside = static_cast<std::uint8_t>(PointVerdict::kOutside),
  kOutOfFocus = static_cast<std::uint8_t>(PointVerdict::kOutOfFocus),
  kTooOblique = static_cast<std::uint8_t>(PointVerdict::kTooOblique),
};

}  // namespace

Result<Coverage> measureCoverage(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<Eigen::Vector3d>& normals,
                                 const std::vector<Patch>& patches, const PatchPlanParams& params,
                                 JobContext* job) {
  if (points.size() != normals.size())
    return Error(ErrorCode::kInvalidArgument, "points and normals differ in size");
  Coverage out;
  out.samples = points.size();
  if (points.empty()) return out;
  Eigen::AlignedBox3d extent;
  for (const auto& q : points) extent.extend(q);
  const PassGrid grid(patches, params, extent, points.size());

  // Each point against the passes of its cell, in pass order (the first that sees it decides), in chunks
  // over the cores; every point writes only its own class, so the result does not depend on the threads.
  std::vector<std::uint8_t> cls(points.size(), kOutside);
  const std::shared_ptr<CancelToken> token = job ? job->token() : nullptr;
  const std::thread::id caller = std::this_thread::get_id();
  const bool finished = parallelChunks(points.size(), 4096, [&](size_t begin, size_t end) {
    if (token && token->isCancelled()) return false;
    if (job && std::this_thread::get_id() == caller)
      job->progress(static_cast<double>(begin) / static_cast<double>(points.size()), "coverage");
    for (size_t i = begin; i < end; ++i) {
      const std::uint8_t c = static_cast<std::uint8_t>(grid.judge(points[i], normals[i]));
      cls[i] = c;
    }
    return true;
  });
  if (!finished || (token && token->isCancelled())) return JobContext::cancelledError("measuring coverage");

  size_t covered = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    switch (cls[i]) {
      case kCovered:
        ++covered;
        continue;
      case kOutside:
        ++out.outsideEveryPass;
        break;
      case kOutOfFocus:
        ++out.outOfFocus;
        break;
      default:
        ++out.tooOblique;
        break;
    }
    out.uncoveredIndices.push_back(static_cast<int>(i));
    if (out.uncovered.size() < 10000) out.uncovered.push_back(points[i]);
  }
  out.fraction = static_cast<double>(covered) / static_cast<double>(points.size());
  if (job) job->progress(1.0, "coverage");
  return out;
}

}  // namespace specscan::core
