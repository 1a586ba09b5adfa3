// Pass variants for reachability: a pass the cell's arm cannot follow as planned is often reachable in a
// variant that inspects exactly the same patch. For each unreachable pass (tour order) the variants are tried
// in order of least change and the first that checkReachability() accepts is kept:
//
//   1. reversed: travel from the pass's end to its start with the camera turned 180 deg about its optical
//      axis (the tour's `reversed` flag; the line sensor covers the same V_F strip). The plan's model keeps
//      the camera's +x along the travel (the run-up, the URScript export and the scan run rely on it), so
//      "travel reversed" and "camera rotated 180 deg" are one variant here: the other two of the four
//      combinations (+x against the travel) cannot be expressed by a Patch and are not tried.
//   2. tilted (and tilted + reversed): the camera axis turned about the travel direction, through the pass's
//      centre line, by theta. The camera stays at the working distance w from the centre line along its new
//      axis, so the new focal plane contains the centre line. Allowed only while
//        - normal similarity (eq. 7) holds for every point of the patch: angle(point normal, new axis) < beta
//          (at most beta - maxAngleRad, checked point by point);
//        - the whole pass volume stays in focus: cos(theta) depthM / 2 + sin|theta| widthM / 2 <= V_D / 2
//          (the patch's box, which already includes the planner's slope and sag margins, so every point and
//          the surface between samples stays within V_D / 2 of the tilted focal plane);
//        - the patch stays under the camera's ROI: cos(theta) widthM / 2 + sin|theta| depthM / 2 within the
//          ROI's half-width (and V_F / 2), and every point within it.
//      Tilts are tried at 1/4, 1/2, 3/4 and all of the largest allowed angle, the sign that moves the camera
//      towards the robot's base first, then the other sign. Tilting needs the patch's points (plan.points,
//      plan.normals); a plan without them (e.g. loaded from a file without the cloud) gets no tilts.
//
// A tilted pass changes its T_part_cameraStart / T_part_cameraEnd, T_part_patch (rotated with the camera, so
// its +z is the new camera axis and its origin stays on the centre line in the focal plane), `normal` (the
// new camera axis, so coverage and patchFitRatio() judge the pass as it is scanned) and maxAngleRad (to the
// new axis). A reversed pass toggles plan.tour.reversed at its position. Nothing else in the plan changes:
// the tour order is kept (Tour::transferM and PlanStats::pathLengthM are updated for the new pass ends).
//
// IK continuity is that of checkReachability(): passes are decided in tour order, each from the joints the
// arm has after the previous reachable pass, so the final check of the changed plan agrees pass by pass.
//
// Thread-safety: pure function of its inputs; safe to call concurrently for different plans.
#pragma once

#include <vector>

#include "core/cell/cell_description.h"
#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/kinematics/reachability.h"
#include "core/planning/scan_plan.h"

namespace specscan::core {

enum class PassVariant {
  kAsPlanned,       ///< the pass as planned (reachable, or no variant helped)
  kReversed,        ///< the tour's `reversed` flag toggled (travel reversed, camera turned 180 deg)
  kTilted,          ///< camera axis tilted about the travel direction
  kTiltedReversed,  ///< both
};

/// "as_planned", "reversed", "tilted", "tilted_reversed".
const char* passVariantName(PassVariant variant);

struct PassVariantParams {
  ReachabilityParams reachability;  ///< the checks every variant must pass (same as the plain check)
  bool tryReversed = true;
  bool tryTilt = true;
  int tiltSteps = 4;  ///< tilts at k / tiltSteps of the largest allowed angle, k = 1..tiltSteps (1..16)
  /// Also tilt away from the robot's base (after every tilt towards it has failed).
  bool tiltBothWays = true;

  /// kInvalidArgument naming the first bad field.
  Result<void> validate() const;
};

struct PassVariantChoice {
  int tourIndex = -1;  ///< position in plan.tour.order
  int patch = -1;      ///< index into plan.patches
  PassVariant variant = PassVariant::kAsPlanned;
  double tiltRad = 0.0;     ///< signed tilt about the pass's travel direction (+x), 0 unless tilted
  bool towardsBase = true;  ///< tilted: the sign that moves the camera towards the robot's base
  bool reachableBefore = false;
  bool reachableAfter = false;
  int variantsTried = 0;  ///< variant checks run for this pass (0 when it was reachable as planned)
};

struct PassVariantReport {
  ReachabilityReport before;              ///< the plan as given
  ReachabilityReport after;               ///< the plan as changed (a fresh checkReachability() of the result)
  std::vector<PassVariantChoice> passes;  ///< one per tour position
  size_t reversed = 0, tilted = 0, tiltedReversed = 0;  ///< passes changed, per variant
  size_t fixed = 0;                                     ///< unreachable before, reachable after
  size_t lost = 0;  ///< reachable before, unreachable after (the arm arrives from another configuration)
  size_t tiltUnavailable = 0;  ///< unreachable passes with no allowed tilt (no points, no beta or V_D left)
  /// Passes where the final check disagrees with the pass-by-pass decision (0 unless the checks are not
  /// deterministic).
  size_t disagreements = 0;
  size_t checks = 0;     ///< single-pass reachability checks run
  double seconds = 0.0;  ///< wall time of the whole stage, both full checks included
};

/// Tries the variants above on every pass that is unreachable as planned and changes `plan` in place to the
/// variants chosen. On an error or a cancel the plan is left unchanged. Errors: kEmpty for a plan without
/// passes or without a tour; kInvalidArgument for a patch without camera poses (identity or non-finite), a
/// tour naming a missing patch or a `reversed` list of the wrong length, bad params or cell (as
/// checkReachability()); kCancelled within a few ms of a cancel. Deterministic.
Result<PassVariantReport> improveReachability(ScanPlan& plan, const CellDescription& cell,
                                              const PassVariantParams& params, JobContext& job);

}  // namespace specscan::core
