// Reachability of a scan plan by the cell's UR arm: every pass of the tour, in tour order, is followed in
// joint space (inverse kinematics at the run-up start, pass start, samples along the linear move and the
// run-out end), checked for joint limits, singularities, joint flips and collisions of simple link volumes
// with the table and with each other, and the joint-space transfers between passes are timed.
//
// Frames: `part` (the plan's frame), `base` (the UR controller's base, as ur_kinematics.h), `flange`,
// `camera` (the line camera's optical frame, the plan's camera poses). T_base_flange = T_base_part x
// T_part_camera x inverse(T_flange_camera), with T_base_part and T_flange_camera from the cell description.
//
// Link volumes: one capsule (a segment with a radius) per physical link, placed from the DH frames and the
// arm's lateral link offsets (see ArmVolumes). They are deliberately a little larger than the real links
// (a conservative check), not a substitute for the controller's own safety planes.
//
// Thread-safety: pure functions; safe to call concurrently for different inputs.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/cell/cell_description.h"
#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/kinematics/ur_kinematics.h"
#include "core/planning/scan_plan.h"

namespace specscan::core {

/// Capsule radii and link offsets of the arm model, metres. Defaults are for the UR3 (CB3) and also used for
/// the UR3e (its housings are the same size within a few mm).
///
/// The DH chain puts frames 1..3 in one plane through the base axis; the real upper arm sits
/// `shoulderOffsetM` along the shoulder axis from that plane, the forearm `shoulderOffsetM - elbowOffsetM`,
/// and the wrist 1 axis d4 (= shoulder - elbow offset + wrist 1 offset). The UR3 figures 0.1198 / 0.0925 m
/// are those of the UR3 description in ROS-Industrial's ur_description (their difference plus 0.08505 gives
/// d4 = 0.11235).
///
/// Radii: about the half-diameters of the UR3's housings (base 128 mm across; shoulder and elbow housings
/// about 90 mm, the tubes 65 to 80 mm, the wrists about 75 mm), rounded up by a few mm. They cannot be much
/// larger: with the wrist 2 axis turned back over the forearm, the wrist housings sit only 85 mm from the
/// forearm's centre line on the real arm, so radii summing to more would report a collision the arm does not
/// have. The camera holder is a capsule from the flange face towards the camera's optical origin
/// (T_flange_camera), 35 mm in radius (a line-scan camera body is 60 to 70 mm across); its rounded end just
/// reaches the optical origin, which SpecScan takes as the lens front.
struct ArmVolumes {
  double shoulderOffsetM = 0.1198;  ///< upper arm centre line from the DH plane, along the shoulder axis
  double elbowOffsetM = 0.0925;     ///< forearm centre line back towards the DH plane from the upper arm
  double baseRadiusM = 0.065;       ///< base and joint-1 housing, o0 -> o1
  double shoulderRadiusM = 0.05;    ///< shoulder housing, along the joint-2 axis
  double upperArmRadiusM = 0.045;
  double elbowRadiusM = 0.045;  ///< elbow housing, along the joint-3 axis
  double forearmRadiusM = 0.04;
  double wristRadiusM = 0.04;       ///< wrist 1, 2 and 3 housings
  double cameraRadiusM = 0.035;     ///< the camera and its holder, from the flange to the camera origin
  double cameraExtraLengthM = 0.0;  ///< the camera body reaching beyond its optical centre along flange z
};

struct ReachabilityParams {
  /// The robot's joints before the first pass (rad): elbow up, wrist down, the arm turned towards -y where
  /// the default cell's part lies. IK at the first pass picks the solution nearest this.
  JointVector home = (JointVector() << 1.5707963267948966, -1.5707963267948966, 1.5707963267948966,
                      -1.5707963267948966, -1.5707963267948966, 0.0)
                         .finished();
  double sampleStepM = 0.005;           ///< largest translation between samples along a linear move
  double sampleStepRad = 0.02;          ///< largest rotation between samples
  double maxJointStepRad = 0.1;         ///< a larger change of a joint between two samples is a joint flip
  double jointLimitMarginRad = 0.0175;  ///< a joint nearer its limit than this (about 1 deg) fails
  SingularityThresholds singularity;    ///< margins below these fail (ur_kinematics' defaults)
  double tableClearanceM = 0.005;  ///< every link volume (except the base) stays this far above the table
  double selfClearanceM = 0.0;     ///< extra distance between non-adjacent link volumes
  ArmVolumes volumes;
  bool checkCollisions = true;
  /// When the IK solution nearest the previous configuration fails along a pass, try the pose's other
  /// solutions (nearest first) before calling the pass unreachable; the transfer (moveJ) then changes branch.
  bool tryOtherSolutions = true;
  /// Joint-space transfers between passes: URScript movej(q, a, v) with these leading-axis limits.
  double transferJointSpeedRadS = 1.05;  ///< rad/s (60 deg/s)
  double transferJointAccelRadS2 = 1.4;  ///< rad/s^2 (80 deg/s^2, URScript's movej default)
  bool keepJointPaths = true;            ///< fill PatchReachability::joints

  /// kInvalidArgument naming the first bad field (non-positive step, negative clearance or radius, ...).
  Result<void> validate() const;
};

enum class ReachFault {
  kNone,
  kNoIk,            ///< no IK solution at the pose (out of reach), or none within the joint limits
  kJointLimit,      ///< joint `joint` within jointLimitMarginRad of (or beyond) its limit
  kSingularity,     ///< `singularity` names which
  kTableCollision,  ///< link `linkA` closer to the table than tableClearanceM
  kSelfCollision,   ///< links `linkA` and `linkB` overlap
  kJointFlip,       ///< a joint jumps more than maxJointStepRad between two samples mid-pass
};

/// "reachable", "no_ik", "joint_limit", "singularity", "table_collision", "self_collision", "joint_flip".
const char* reachFaultName(ReachFault fault);

/// Link volume names: "base", "shoulder", "upper_arm", "elbow", "forearm", "wrist1", "wrist2", "wrist3",
/// "camera". Index -1 gives "".
const char* armLinkName(int link);
constexpr int kArmLinkCount = 9;

/// Where along a pass a sample lies.
enum class PassPoint { kRunUpStart, kPassStart, kAlongPass, kPassEnd, kRunOutEnd };

struct PatchReachability {
  int tourIndex = -1;  ///< position in plan.tour.order
  int patch = -1;      ///< index into plan.patches
  bool reachable = false;
  ReachFault fault = ReachFault::kNone;
  int joint = -1;              ///< kJointLimit: 0-based joint index
  std::string singularity;     ///< kSingularity: "shoulder", "elbow" or "wrist"
  int linkA = -1, linkB = -1;  ///< collisions: link indices (armLinkName); linkB -1 for the table
  int sample = -1;             ///< failing sample along the linear move, 0 = run-up start
  double fraction = 0.0;       ///< its position along the run-up start -> run-out end move, [0, 1]
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();  ///< the failing (camera) pose
  std::string message;  ///< one sentence with numbers, empty when reachable
  /// Reachable passes: joints (rad) of every sample, run-up start first, run-out end last.
  std::vector<JointVector> joints;
  SingularityMargins minMargins;    ///< smallest margins along the pass (reachable passes)
  double minTableClearanceM = 0.0;  ///< smallest link-to-table distance along the pass (surface to surface)
  double transferS = 0.0;  ///< moveJ time from the previous reachable pass's run-out end (or home) to here
};

struct ReachabilityReport {
  std::vector<PatchReachability> patches;  ///< one per tour position, in tour order (none dropped)
  size_t reachable = 0;
  size_t unreachable = 0;
  /// Unreachable passes per reachFaultName().
  size_t noIk = 0, jointLimit = 0, singularity = 0, tableCollision = 0, selfCollision = 0, jointFlip = 0;
  size_t samples = 0;  ///< IK samples solved
  /// Time estimates over the reachable passes: joint-space transfers (planMoveJ, from home to the first pass,
  /// between passes, none back home) and the passes with run-up and run-out (trapezoids at the plan's v, a).
  double transferTimeS = 0.0;
  double passTimeS = 0.0;
  double jointSpaceScanTimeS = 0.0;  ///< transferTimeS + passTimeS, beside PlanStats::scanTimeS (Cartesian)
  double cartesianScanTimeS = 0.0;   ///< PlanStats::scanTimeS copied for comparison
  double checkS = 0.0;               ///< wall time of the check

  double reachableFraction() const {
    return patches.empty() ? 0.0 : static_cast<double>(reachable) / static_cast<double>(patches.size());
  }
};

/// Checks every pass of plan.tour (tour order, honouring `reversed`) on the cell's arm. Each pass is the
/// linear move the URScript export runs: run-up start -> run-out end (the pass lengthened by v^2 / (2 a) at
/// both ends, v and a of plan.params.patches), sampled every sampleStepM. Errors: kInvalidArgument for bad
/// params, an invalid cell or a tour naming a missing patch; kCancelled within a few ms of a cancel.
/// Unreachable passes are results, not errors. Deterministic. Thread-safe.
Result<ReachabilityReport> checkReachability(const ScanPlan& plan, const CellDescription& cell,
                                             const ReachabilityParams& params, JobContext& job);

/// The link capsules of configuration q (base frame): segment ends a, b and radius, in armLinkName() order.
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radiusM = 0.0;
};
std::vector<Capsule> armCapsules(const UrKinematics& kinematics, const JointVector& q,
                                 const ArmVolumes& volumes);

}  // namespace specscan::core
