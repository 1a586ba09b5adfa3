#include "core/planning/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>

#include "core/planning/parallel_chunks.h"
#include "core/planning/scan_plan.h"

namespace specscan::core {
namespace {

// What measureCoverage() decides for one point.
enum PointClass : std::uint8_t { kCovered, kOutside, kOutOfFocus, kTooOblique };

// A pass's scan volume in its own frame: x in [0, length], |y| <= halfWidth, |z| <= halfDepth.
struct PassVolume {
  Eigen::Isometry3d toPatch;  // T_patch_part
  Eigen::Vector3d normal;     // camera axis reversed (part frame)
  double length = 0.0;
  double halfWidth = 0.0;
};

// Edge tolerance of the x / y tests (m): a point on a pass's border counts as inside.
constexpr double kEdge = 1e-9;
// Bound on the grid's size: the cell (from V_F / 4) doubles until both the grid and the cells the passes'
// bounding boxes span number at most this many per pass and per point, so memory and set-up stay linear.
constexpr double kCellsPerItem = 8.0;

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
  const double halfDepth = 0.5 * params.optics.depthOfViewM();
  const double kappa = params.optics.pixelFootprintM();
  const double cosBeta = std::cos(params.betaRad);
  // "Under a pass" (outOfFocus rather than outsideEveryPass) reaches V_F / 2 beyond the depth of view on
  // either side of the focal plane: the grid below finds every pass within that reach of a point.
  const double underReach = halfDepth + 0.5 * params.optics.fieldOfViewM();

  std::vector<PassVolume> passes(patches.size());
  std::vector<Eigen::AlignedBox3d> boxes(patches.size());
  for (size_t k = 0; k < patches.size(); ++k) {
    const Patch& p = patches[k];
    PassVolume& v = passes[k];
    v.toPatch = p.T_part_patch.inverse();
    v.normal = p.normal;
    v.length = p.lengthM;
    v.halfWidth = 0.5 * p.roiWidthPx * kappa;
    for (double a : {0.0, p.lengthM})
      for (double b : {-v.halfWidth, v.halfWidth})
        for (double c : {-underReach, underReach}) boxes[k].extend(p.T_part_patch * Eigen::Vector3d(a, b, c));
  }

  // Bucket the passes into a dense uniform grid over the points' bounding box (cells elsewhere are never
  // looked up): a pass goes into the cells its volume (widened to underReach in depth) can meet, those of its
  // bounding box whose centre lies within half a cell diagonal of the volume; each cell lists its passes in
  // pass order. The cell starts at V_F / 4 and doubles while the grid or the cells the bounding boxes span
  // would be too many for the points and passes.
  Eigen::AlignedBox3d extent;
  for (const auto& q : points) extent.extend(q);
  double cell = 0.25 * params.optics.fieldOfViewM();
  const double budget = kCellsPerItem * static_cast<double>(patches.size() + points.size());
  const auto cellsSpanned = [&](const Eigen::AlignedBox3d& b, double c) {
    const Eigen::Array3d span = ((b.max() - b.min()).array() / c).floor() + 2.0;
    return span.prod();
  };
  for (int grow = 0; grow < 60; ++grow, cell *= 2.0) {
    double spanned = 0.0;
    for (const auto& b : boxes) {
      const Eigen::AlignedBox3d clipped = b.intersection(extent);
      if (!clipped.isEmpty()) spanned += cellsSpanned(clipped, cell);
    }
    if (spanned <= budget && cellsSpanned(extent, cell) <= budget) break;
  }
  const Eigen::Vector3d origin = extent.min();
  Eigen::Array3i dims;
  for (int a = 0; a < 3; ++a)
    dims[a] = static_cast<int>(std::floor((extent.max()[a] - origin[a]) / cell)) + 1;
  const auto cellIndex = [&](const Eigen::Vector3d& q, int a) {
    return std::clamp(static_cast<int>(std::floor((q[a] - origin[a]) / cell)), 0, dims[a] - 1);
  };
  const auto flat = [&](int x, int y, int z) {
    return (static_cast<size_t>(z) * static_cast<size_t>(dims[1]) + static_cast<size_t>(y)) *
               static_cast<size_t>(dims[0]) +
           static_cast<size_t>(x);
  };
  const double reach = 0.5 * std::sqrt(3.0) * cell * (1.0 + 1e-9) + 2.0 * kEdge;
  std::vector<std::pair<std::uint32_t, int>> entries;  // (cell, pass), in pass order
  for (size_t k = 0; k < patches.size(); ++k) {
    const Eigen::AlignedBox3d b = boxes[k].intersection(extent);
    if (b.isEmpty()) continue;
    const PassVolume& v = passes[k];
    const int x0 = cellIndex(b.min(), 0), x1 = cellIndex(b.max(), 0);
    const int y0 = cellIndex(b.min(), 1), y1 = cellIndex(b.max(), 1);
    const int z0 = cellIndex(b.min(), 2), z1 = cellIndex(b.max(), 2);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const Eigen::Vector3d centre = origin + cell * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
          const Eigen::Vector3d q = v.toPatch * centre;
          const Eigen::Vector3d d(std::max({0.0, -q.x(), q.x() - v.length}),
                                  std::max(0.0, std::abs(q.y()) - v.halfWidth),
                                  std::max(0.0, std::abs(q.z()) - underReach));
          if (d.squaredNorm() <= reach * reach)
            entries.emplace_back(static_cast<std::uint32_t>(flat(x, y, z)), static_cast<int>(k));
        }
  }
  // Compressed rows: cellStart[c] .. cellStart[c + 1] index cellPasses (a stable counting sort).
  const size_t cellCount = static_cast<size_t>(dims.cast<double>().prod());
  std::vector<std::uint32_t> cellStart(cellCount + 1, 0);
  for (const auto& e : entries) ++cellStart[e.first + 1];
  for (size_t c = 0; c < cellCount; ++c) cellStart[c + 1] += cellStart[c];
  std::vector<int> cellPasses(entries.size());
  {
    std::vector<std::uint32_t> fill(cellStart.begin(), cellStart.end() - 1);
    for (const auto& e : entries) cellPasses[fill[e.first]++] = e.second;
  }
  entries = {};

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
      const size_t at = flat(cellIndex(points[i], 0), cellIndex(points[i], 1), cellIndex(points[i], 2));
      std::uint8_t c = kOutside;
      for (std::uint32_t e = cellStart[at]; e < cellStart[at + 1]; ++e) {
        const PassVolume& v = passes[static_cast<size_t>(cellPasses[e])];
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
