// The passes' scan volumes bucketed in a uniform grid, so a point or a piece of surface tests only the passes
// near it (coverage measured on points and on mesh pieces). Internal to core/planning.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/planning/patch_planner.h"

namespace specscan::core {

/// A pass's scan volume in its own frame: x in [0, length], |y| <= halfWidth, |z| <= V_D / 2.
struct PassVolume {
  Eigen::Isometry3d toPatch;  ///< T_patch_part
  Eigen::Vector3d normal;     ///< camera axis reversed (part frame)
  double length = 0.0;
  double halfWidth = 0.0;
};

/// What the passes do for one point with its normal (the first reason that applies, in this order of
/// precedence from the last: too oblique over out of focus over outside).
enum class PointVerdict : std::uint8_t {
  kCovered,     ///< inside a pass's scan volume with the normal within beta of its axis
  kOutside,     ///< under no pass (within V_D / 2 + V_F / 2 of its focal plane, inside its footprint)
  kOutOfFocus,  ///< under a pass, but farther than V_D / 2 from every such pass's focal plane
  kTooOblique,  ///< in focus under a pass, but the normal is beta or more off that pass's axis
};

/// Every pass of a plan, in a dense grid over `extent`: each cell lists, in pass order, the passes whose
/// volume widened to `underReach` in depth (V_D / 2 + V_F / 2) can meet the cell, so a point's cell lists
/// every pass that can contain it or have it "under" it. The cell starts at V_F / 4 and doubles until both
/// the grid and the cells the passes' bounding boxes span number at most 8 per pass and per item (`items`:
/// the points or pieces to be looked up), so memory and set-up stay linear. Read-only after construction:
/// thread-safe.
class PassGrid {
 public:
  /// Edge tolerance of the x / y tests (m): a point on a pass's border counts as inside.
  static constexpr double kEdge = 1e-9;

  PassGrid(const std::vector<Patch>& patches, const PatchPlanParams& params,
           const Eigen::AlignedBox3d& extent, size_t items);

  /// The passes listed in a cell, in pass order: [first, second).
  struct Range {
    const int* first;
    const int* second;
    const int* begin() const { return first; }
    const int* end() const { return second; }
  };
  /// The passes listed in q's cell (q outside the extent: the nearest cell).
  Range near(const Eigen::Vector3d& q) const { return inCell(cellOf(q)); }
  Range inCell(size_t cell) const {
    return {cellPasses_.data() + cellStart_[cell], cellPasses_.data() + cellStart_[cell + 1]};
  }
  const PassVolume& pass(int k) const { return passes_[static_cast<size_t>(k)]; }

  double halfDepth() const { return halfDepth_; }
  double underReach() const { return underReach_; }
  double cosBeta() const { return cosBeta_; }
  /// The verdict on point q with unit normal n, testing the passes of q's cell in pass order (the first that
  /// sees it decides).
  PointVerdict judge(const Eigen::Vector3d& q, const Eigen::Vector3d& n) const;
  /// The cell q lies in (q outside the extent: the nearest); two points in one cell share its list.
  size_t cellOf(const Eigen::Vector3d& q) const;

 private:
  std::vector<PassVolume> passes_;
  double halfDepth_ = 0.0, underReach_ = 0.0, cosBeta_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 1.0;
  Eigen::Array3i dims_ = Eigen::Array3i::Ones();
  std::vector<std::uint32_t> cellStart_;  ///< cellStart_[c] .. cellStart_[c + 1] index cellPasses_
  std::vector<int> cellPasses_;
};

}  // namespace specscan::core
