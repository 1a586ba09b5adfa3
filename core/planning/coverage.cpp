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

// What measureCoverage() decides for one point.
enum PointClass : std::uint8_t { kCovered, kOutside, kOutOfFocus, kTooOblique };

constexpr double kEdge = PassGrid::kEdge;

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
  const double halfDepth = grid.halfDepth();
  const double underReach = grid.underReach();
  const double cosBeta = grid.cosBeta();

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
      std::uint8_t c = kOutside;
      for (const int k : grid.near(points[i])) {
        const PassVolume& v = grid.pass(k);
        const Eigen::Vector3d q = v.toPatch * points[i];
        if (q.x() < -kEdge || q.x() > v.length + kEdge || std::abs(q.y()) > v.halfWidth ||
            std::abs(q.z()) > underReach)
          continue;
        if (std::abs(q.z()) > halfDepth) {
          c = std::max<std::uint8_t>(c, kOutOfFocus);
          continue;
        }
        if (normals[i].dot(v.normal) <= cosBeta) {
          c = kTooOblique;
          continue;
        }
        c = kCovered;
        break;
      }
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
