#include "core/planning/pass_grid.h"

#include <algorithm>
#include <cmath>

namespace specscan::core {
namespace {

// Bound on the grid's size, per pass and per item looked up (see PassGrid).
constexpr double kCellsPerItem = 8.0;

}  // namespace

PassGrid::PassGrid(const std::vector<Patch>& patches, const PatchPlanParams& params,
                   const Eigen::AlignedBox3d& extent, size_t items) {
  halfDepth_ = 0.5 * params.optics.depthOfViewM();
  underReach_ = halfDepth_ + 0.5 * params.optics.fieldOfViewM();
  cosBeta_ = std::cos(params.betaRad);
  const double kappa = params.optics.pixelFootprintM();

  passes_.resize(patches.size());
  std::vector<Eigen::AlignedBox3d> boxes(patches.size());
  for (size_t k = 0; k < patches.size(); ++k) {
    const Patch& p = patches[k];
    PassVolume& v = passes_[k];
    v.toPatch = p.T_part_patch.inverse();
    v.normal = p.normal;
    v.length = p.lengthM;
    v.halfWidth = 0.5 * p.roiWidthPx * kappa;
    for (double a : {0.0, p.lengthM})
      for (double b : {-v.halfWidth, v.halfWidth})
        for (double c : {-underReach_, underReach_})
          boxes[k].extend(p.T_part_patch * Eigen::Vector3d(a, b, c));
  }
  cellStart_.assign(2, 0);
  if (extent.isEmpty()) return;

  cell_ = 0.25 * params.optics.fieldOfViewM();
  const double budget = kCellsPerItem * static_cast<double>(patches.size() + items);
  const auto cellsSpanned = [](const Eigen::AlignedBox3d& b, double c) {
    const Eigen::Array3d span = ((b.max() - b.min()).array() / c).floor() + 2.0;
    return span.prod();
  };
  for (int grow = 0; grow < 60; ++grow, cell_ *= 2.0) {
    double spanned = 0.0;
    for (const auto& b : boxes) {
      const Eigen::AlignedBox3d clipped = b.intersection(extent);
      if (!clipped.isEmpty()) spanned += cellsSpanned(clipped, cell_);
    }
    if (spanned <= budget && cellsSpanned(extent, cell_) <= budget) break;
  }
  origin_ = extent.min();
  for (int a = 0; a < 3; ++a)
    dims_[a] = static_cast<int>(std::floor((extent.max()[a] - origin_[a]) / cell_)) + 1;
  const auto index = [&](const Eigen::Vector3d& q, int a) {
    return std::clamp(static_cast<int>(std::floor((q[a] - origin_[a]) / cell_)), 0, dims_[a] - 1);
  };
  const auto flat = [&](int x, int y, int z) {
    return (static_cast<size_t>(z) * static_cast<size_t>(dims_[1]) + static_cast<size_t>(y)) *
               static_cast<size_t>(dims_[0]) +
           static_cast<size_t>(x);
  };
  // A pass goes into the cells of its bounding box whose centre lies within half a cell diagonal of its
  // widened volume.
  const double reach = 0.5 * std::sqrt(3.0) * cell_ * (1.0 + 1e-9) + 2.0 * kEdge;
  std::vector<std::pair<std::uint32_t, int>> entries;  // (cell, pass), in pass order
  for (size_t k = 0; k < patches.size(); ++k) {
    const Eigen::AlignedBox3d b = boxes[k].intersection(extent);
    if (b.isEmpty()) continue;
    const PassVolume& v = passes_[k];
    const int x0 = index(b.min(), 0), x1 = index(b.max(), 0);
    const int y0 = index(b.min(), 1), y1 = index(b.max(), 1);
    const int z0 = index(b.min(), 2), z1 = index(b.max(), 2);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const Eigen::Vector3d centre = origin_ + cell_ * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
          const Eigen::Vector3d q = v.toPatch * centre;
          const Eigen::Vector3d d(std::max({0.0, -q.x(), q.x() - v.length}),
                                  std::max(0.0, std::abs(q.y()) - v.halfWidth),
                                  std::max(0.0, std::abs(q.z()) - underReach_));
          if (d.squaredNorm() <= reach * reach)
            entries.emplace_back(static_cast<std::uint32_t>(flat(x, y, z)), static_cast<int>(k));
        }
  }
  // Compressed rows (a stable counting sort keeps the pass order within a cell).
  const size_t cellCount = static_cast<size_t>(dims_.cast<double>().prod());
  cellStart_.assign(cellCount + 1, 0);
  for (const auto& e : entries) ++cellStart_[e.first + 1];
  for (size_t c = 0; c < cellCount; ++c) cellStart_[c + 1] += cellStart_[c];
  cellPasses_.resize(entries.size());
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (const auto& e : entries) cellPasses_[fill[e.first]++] = e.second;
}

PointVerdict PassGrid::judge(const Eigen::Vector3d& point, const Eigen::Vector3d& n) const {
  PointVerdict verdict = PointVerdict::kOutside;
  for (const int k : near(point)) {
    const PassVolume& v = pass(k);
    const Eigen::Vector3d q = v.toPatch * point;
    if (q.x() < -kEdge || q.x() > v.length + kEdge || std::abs(q.y()) > v.halfWidth ||
        std::abs(q.z()) > underReach_)
      continue;
    if (std::abs(q.z()) > halfDepth_) {
      if (verdict == PointVerdict::kOutside) verdict = PointVerdict::kOutOfFocus;
      continue;
    }
    if (n.dot(v.normal) <= cosBeta_) {
      verdict = PointVerdict::kTooOblique;
      continue;
    }
    return PointVerdict::kCovered;
  }
  return verdict;
}

size_t PassGrid::cellOf(const Eigen::Vector3d& q) const {
  size_t at = 0;
  for (int a = 2; a >= 0; --a) {
    const int i = std::clamp(static_cast<int>(std::floor((q[a] - origin_[a]) / cell_)), 0, dims_[a] - 1);
    at = at * static_cast<size_t>(dims_[a]) + static_cast<size_t>(i);
  }
  return at;
}

}  // namespace specscan::core
