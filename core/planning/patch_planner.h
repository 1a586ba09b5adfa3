// Stage 5 of planning: adaptive-ROI patches that the line-scan camera can cover in one linear pass (§III.C).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/planning/optics.h"
#include "core/planning/region_segmenter.h"

namespace specscan::core {

/// How the travel direction (+x of a region, R_p in the paper) is chosen.
enum class ScanDirection {
  kPaperShortestEdge,  ///< the paper: the shortest edge of the projected region's convex hull -> +x
  kLongAxis,           ///< travel along the long side of the region's minimum-area bounding rectangle
};

struct PatchPlanParams {
  double betaRad = 10.0 * 3.14159265358979323846 /
                   180.0;          ///< normal similarity (eq. 7): max angle to the patch normal; (0, pi/2)
  double maxScanLengthM = 0.25;    ///< V_L: the longest linear pass
  CameraOptics optics;             ///< gives V_F, V_D and the working distance w
  double speedMps = 0.05;          ///< v: scanning speed, for the line rate (eq. 17)
  double accelerationMps2 = 0.05;  ///< a: for the run-up before and after each pass
  ScanDirection direction = ScanDirection::kLongAxis;
  /// Paper mode: split each region uniformly into k_j slices along x (k_j increased until every patch fits);
  /// adaptive mode (default): split only the patches that do not fit, along the axis that helps most.
  bool paperUniformSplit = false;
  /// Mean distance between neighbouring planning points (the planner sets it from area / N when 0). The depth
  /// of a cell is judged from its points and their slopes over this distance, so the surface between samples
  /// stays in focus too, and neighbouring passes overlap by at least this much.
  double sampleSpacingM = 0.0;
  /// Border overlap: every pass reaches this far beyond its cell on each side, across the line and along the
  /// travel, as far as V_F and V_L allow (the cell itself, not the overlap, is what must fit eqs. 6 and 7).
  /// Neighbouring cells tile the region in the region's frame, but each pass is square to its own normal, so
  /// on a curved surface their borders part by up to (depth difference) x tan(normal difference): slivers of
  /// a few to a few hundred micrometres that no pass sees. Surface in the overlap counts as seen only where
  /// it is within V_D / 2 and beta of the pass (coverage checks each point). < 0 (default): half the sample
  /// spacing; 0: none.
  double borderOverlapM = -1.0;
};

/// One linear pass of the camera. Frames are right-handed; transforms map the child frame into the part
/// frame.
struct Patch {
  int region = -1;
  std::vector<int> points;   ///< indices into the planning cloud
  Eigen::Vector3d normal;    ///< r_jk: mean of its points' normals (eq. 4), unit, part frame
  double maxAngleRad = 0.0;  ///< max angle of a point normal to `normal` (< beta)
  /// Patch frame: origin on the scan centre line at the start of the pass, in the focal plane; +x travel,
  /// +z = normal, +y across the line.
  Eigen::Isometry3d T_part_patch = Eigen::Isometry3d::Identity();
  double lengthM = 0.0;  ///< extent along x (<= V_L)
  double widthM = 0.0;   ///< extent along y (<= V_F)
  double depthM = 0.0;   ///< extent along z (<= V_D)
  /// Camera (optical) frame at the first and the last line: +z along the view (eta = -r), +x the travel
  /// (tau), at working distance w from the focal plane (eq. 10).
  Eigen::Isometry3d T_part_cameraStart = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_part_cameraEnd = Eigen::Isometry3d::Identity();
  double lineRateHz = 0.0;  ///< eq. 17 at the plan's speed
  int roiOffsetPx = 0;      ///< camera ROI across the line covering the patch's width (adaptive ROI)
  int roiWidthPx = 0;
  int lines = 0;  ///< lines of the pass: length / pixel footprint
};

struct PatchPlanStats {
  int uniformSplitRegions = 0;  ///< paper mode: regions where uniform k_j converged
  int fallbackRegions = 0;      ///< paper mode: regions where it did not and the adaptive split took over
};

/// Plans the patches of every region. Every patch satisfies completeness (eq. 6: all its points inside the
/// V_L x V_F x V_D box around its centre line) and normal similarity (eq. 7), by construction.
/// kInvalidArgument for bad parameters or inconsistent sizes; kCancelled. Thread-safe.
Result<std::vector<Patch>> planPatches(const std::vector<Eigen::Vector3d>& points,
                                       const std::vector<Eigen::Vector3d>& normals,
                                       const Segmentation& regions, const PatchPlanParams& params,
                                       JobContext* job = nullptr, PatchPlanStats* stats = nullptr);

/// Checks the two conditions for a given patch against its points (used by tests and after transforms).
/// Returns the largest violation as a fraction (<= 1 means it fits) for: x within [0, length], |y| <= V_F/2,
/// |z| <= V_D/2 and angle < beta.
double patchFitRatio(const Patch& patch, const std::vector<Eigen::Vector3d>& points,
                     const std::vector<Eigen::Vector3d>& normals, const PatchPlanParams& params);

}  // namespace specscan::core
