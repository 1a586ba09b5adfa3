// UR3 (CB3) / UR3e kinematics: forward kinematics of the raw DH chain, closed-form inverse kinematics (up to
// 8 solutions), joint limits, singularity margins, moveJ timing and a sampled feasibility check of linear
// moves.
//
// Frame convention (everything in this file unless a name says otherwise):
//   * `base`   = the UR CONTROLLER's base frame = DH frame 0: the frame URScript poses p[x, y, z, rx, ry,
//   rz],
//                get_actual_tcp_pose() and RTDE's actual_TCP_pose are expressed in. z up along joint 1.
//   * `flange` = DH frame 6 with theta offsets 0: the tool flange as the controller reports it with a zero
//   TCP
//                offset; z out of the flange face.
//   * `tool`   = flange x T_flange_tool (the camera mount; the controller's "TCP offset").
//   ROS differs: `base_link` is `base` turned 180 deg about z (T_rosBaseLink_base = diag(-1, -1, 1)), and the
//   ROS-Industrial `ee_link` has its x axis along the flange z axis (T_flange_rosEeLink below). ur_kinematics
//   (Hawkins) works base_link -> ee_link; this class does not.
//
// Known poses (UR3; derived by hand from the DH table in tests/core/tst_ur_kinematics.cpp):
//   q = 0                          -> flange at (a2 + a3, -(d4 + d6), d1 - d5) = (-0.45690, -0.19425,
//   0.06655) m,
//                                     R_base_flange = Rx(+90 deg) (flange z along base -y).
//   q = (0, -pi/2, 0, -pi/2, 0, 0) -> "home", arm upright: (0, -(d4 + d6), d1 - a2 - a3 + d5)
//                                     = (0, -0.19425, 0.69415) m, flange z along base -y.
//
// Thread-safety: UrKinematics is immutable after construction except for the setters; const methods may be
// called concurrently from any number of threads. Free functions are pure.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace specscan::core {

/// Six joint values in rad (positions), rad/s or rad/s^2, base (joint 1) first.
using JointVector = Eigen::Matrix<double, 6, 1>;

enum class UrModel { kUr3, kUr3e };

/// "UR3" / "UR3e".
const char* urModelName(UrModel model);

/// Standard (distal) DH parameters: T_{i-1,i} = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i); theta offsets 0. m and
/// rad. The closed-form IK needs UR's structure: a1 = a4 = a5 = a6 = 0, d2 = d3 = 0, alpha = (pi/2, 0, 0,
/// pi/2, -pi/2, 0).
struct UrDh {
  std::array<double, 6> d{};
  std::array<double, 6> a{};
  std::array<double, 6> alpha{};

  /// The published nominal values (devices.md 1.5, from ur_kinematics/ur_kin.cpp and the UR DH article).
  static UrDh forModel(UrModel model);
  /// True when the parameters have the structure the closed-form IK assumes.
  bool hasUrStructure() const;
};

/// Joint limits. Position bounds may be +/- infinity for a joint without a position limit (UR3 CB3 wrist 3).
struct UrJointLimits {
  JointVector minPosition = JointVector::Constant(-2 * 3.14159265358979323846);  ///< rad
  JointVector maxPosition = JointVector::Constant(2 * 3.14159265358979323846);   ///< rad
  /// rad/s, the manuals' maximum joint speeds (same for both models): 180 deg/s on base, shoulder and
  /// elbow, 360 deg/s on the wrists.
  JointVector maxVelocity = (JointVector() << 1, 1, 1, 2, 2, 2).finished() * 3.14159265358979323846;

  /// Controller limits: +/- 2 pi on every joint (the UR3 CB3 wrist 3 unlimited), 180 deg/s on base, shoulder,
  /// elbow and 360 deg/s on the wrists. ROS additionally restricts the elbow to +/- pi (self-collision); set
  /// minPosition[2] / maxPosition[2] for that.
  static UrJointLimits forModel(UrModel model);
  bool isUnlimited(int joint) const;
  /// Every joint within [min, max] (inclusive, with a 1e-12 rad tolerance).
  bool contains(const JointVector& q) const;
};

/// Distances from the three singularities of the UR arm; all >= 0, 0 exactly at the singularity.
struct SingularityMargins {
  double wrist = 0;      ///< |sin q5|: wrist 1 and wrist 3 axes parallel when 0
  double elbow = 0;      ///< |sin q3|: arm stretched out or folded back when 0
  double shoulderM = 0;  ///< m: sqrt(r^2 - d4^2), r = distance of the frame-5 origin (wrist 2/3 centre) from
                         ///< the joint-1 axis; 0 when that point lies on the plane through joint 1 that the
                         ///< two shoulder solutions share (the UR manual's "shoulder singularity")
};

/// Below these margins a configuration counts as near-singular. SpecScan's choice, not UR's: the controller's
/// own thresholds are not published. 0.05 in |sin| is about 2.9 deg.
struct SingularityThresholds {
  double wrist = 0.05;
  double elbow = 0.05;
  double shoulderM = 0.01;
};

/// Which margins are below their thresholds.
struct SingularityFlags {
  bool wrist = false;
  bool elbow = false;
  bool shoulder = false;
  bool any() const { return wrist || elbow || shoulder; }
};

/// One IK solution with its singularity diagnostics.
struct IkSolution {
  JointVector q = JointVector::Zero();  ///< rad; in (-pi, pi] from inverse(), moved by 2 pi into the limits
                                        ///< by nearestInverse()
  SingularityMargins margins;
  SingularityFlags nearSingular;  ///< against the UrKinematics' thresholds
};

/// All solutions of one pose. `solutions` has 1..8 entries, never 0 (an unreachable pose is an Error).
struct IkResult {
  std::vector<IkSolution> solutions;
};

/// Per-joint speed and acceleration limits for joint-space timing (rad/s, rad/s^2), all > 0.
struct JointMotionLimits {
  JointVector maxVelocity = JointVector::Zero();      ///< must be set; zero is invalid (asserted)
  JointVector maxAcceleration = JointVector::Zero();  ///< must be set; UR publishes no per-joint figure

  /// URScript movej(q, a, v) semantics: v and a bound the leading axis; the others follow synchronised. As
  /// per-joint limits that is the same v and a on every joint.
  static JointMotionLimits uniform(double v, double a);
};

/// A synchronised trapezoidal moveJ: every joint follows q(t) = from + s(t) (to - from) with one normalised
/// trapezoidal profile s: [0, duration] -> [0, 1], so all joints start, cruise and stop together (UR's moveJ
/// behaviour). The profile is the fastest one for which no joint exceeds its speed or acceleration limit; the
/// slowest joint therefore sets the duration.
struct MoveJProfile {
  JointVector from = JointVector::Zero();
  JointVector to = JointVector::Zero();
  double durationS = 0;   ///< total time
  double accelTimeS = 0;  ///< time of the acceleration (and of the deceleration) phase
  double peakRate = 0;    ///< 1/s: peak ds/dt (cruise rate, or the triangle's top)
  double accelRate = 0;   ///< 1/s^2: d2s/dt2 during the ramps

  /// Normalised progress s in [0, 1] at time t (clamped to [0, duration]).
  double progressAt(double tS) const;
  /// Joint positions at time t (rad).
  JointVector positionAt(double tS) const;
  /// Joint velocities at time t (rad/s).
  JointVector velocityAt(double tS) const;
};

/// Plans a synchronised trapezoidal moveJ from `from` to `to` (rad) under `limits`. Joints that do not move
/// impose nothing; from == to gives a zero-length profile. Preconditions (asserted): all limits > 0 and
/// finite.
MoveJProfile planMoveJ(const JointVector& from, const JointVector& to, const JointMotionLimits& limits);

/// planMoveJ(...).durationS.
double moveJDurationS(const JointVector& from, const JointVector& to, const JointMotionLimits& limits);

/// Estimate of a URScript movel(p, a, v) with tool speed v (m/s) and acceleration a (m/s^2): a trapezoid over
/// the straight-line distance between the two tool positions. Rotation is not timed (UR does not publish how
/// it limits orientation speed in movel). Preconditions (asserted): v, a > 0.
double moveLDurationS(const Eigen::Isometry3d& T_base_from, const Eigen::Isometry3d& T_base_to, double v,
                      double a);

/// Settings for UrKinematics::checkLinearMove.
struct LinearMoveOptions {
  double maxStepM = 0.002;       ///< largest translation between samples
  double maxStepRad = 0.01;      ///< largest rotation between samples
  double maxJointStepRad = 0.1;  ///< a larger change of any joint between two samples is a "jump" (a branch
                                 ///< flip or a blow-up near a singularity; the real controller stops there)
  JointVector weights = JointVector::Ones();  ///< for choosing the IK solution nearest the previous sample
};

/// Why a linear move is not executable.
enum class LinearMoveFault {
  kUnreachable,  ///< no IK solution at the sample
  kJointLimit,   ///< following the solution continuously from the start takes a joint past its limit
  kSingularity,  ///< the sample's solution is within the singularity thresholds
  kJointJump,    ///< a joint changes by more than maxJointStepRad between two samples
};

/// "unreachable", "joint_limit", "singularity", "joint_jump".
const char* linearMoveFaultName(LinearMoveFault fault);

/// The first failing sample of a linear move.
struct LinearMoveFailure {
  int sample = 0;       ///< index into the samples, 0 = the start pose
  double fraction = 0;  ///< position along the move in [0, 1]
  LinearMoveFault fault = LinearMoveFault::kUnreachable;
  Eigen::Isometry3d T_base_tool = Eigen::Isometry3d::Identity();  ///< the sample's pose
  std::string message;  ///< one sentence with numbers, e.g. "joint 6 at 6.33 rad beyond its limit 6.28 rad"
};

/// Outcome of checkLinearMove. Checking stops at the first failure.
struct LinearMoveCheck {
  int sampleCount = 0;              ///< samples the move was divided into (including both ends)
  std::vector<JointVector> joints;  ///< the IK solution of each sample checked successfully, in order
  SingularityMargins minMargins;    ///< smallest margins over the successful samples
  double maxJointStepRad = 0;       ///< largest joint change between successive successful samples
  std::optional<LinearMoveFailure> failure;
  bool ok() const { return !failure.has_value(); }
};

/// Kinematic model of one UR arm with a fixed tool transform.
class UrKinematics {
 public:
  /// Nominal DH and controller limits of `model`; T_flange_tool is the tool (camera mount) on the flange.
  explicit UrKinematics(UrModel model,
                        const Eigen::Isometry3d& T_flange_tool = Eigen::Isometry3d::Identity());
  /// Custom parameters (e.g. ROS-restricted elbow limits). Precondition (asserted): dh.hasUrStructure().
  UrKinematics(const UrDh& dh, const UrJointLimits& limits,
               const Eigen::Isometry3d& T_flange_tool = Eigen::Isometry3d::Identity());

  /// The model's parameters, limits, tool (T_flange_tool: the tool frame in the flange frame) and thresholds.
  const UrDh& dh() const { return dh_; }
  const UrJointLimits& limits() const { return limits_; }
  const Eigen::Isometry3d& T_flange_tool() const { return T_flange_tool_; }
  const SingularityThresholds& singularityThresholds() const { return thresholds_; }
  /// Not thread-safe against concurrent const calls.
  void setLimits(const UrJointLimits& limits) { limits_ = limits; }
  void setToolTransform(const Eigen::Isometry3d& T_flange_tool);
  void setSingularityThresholds(const SingularityThresholds& thresholds) { thresholds_ = thresholds; }

  /// |a2| + |a3|: the largest distance between the shoulder and wrist 1 axes (m).
  double elbowReachM() const;

  /// T_base_flange of joints q (rad). Any q, no limit check.
  Eigen::Isometry3d forward(const JointVector& q) const;
  /// T_base_tool = forward(q) x T_flange_tool.
  Eigen::Isometry3d forwardTool(const JointVector& q) const;
  /// T_base_link_i for i = 0..6 (DH frames; [0] is identity, [6] the flange).
  std::array<Eigen::Isometry3d, 7> forwardFrames(const JointVector& q) const;

  /// All closed-form solutions for T_base_flange, each joint in (-pi, pi] (not yet mapped into the limits;
  /// see nearestInverse / equivalentsWithinLimits). At a wrist singularity (sin q5 = 0) q6 is not determined
  /// and is set to q6Hint. Duplicates at singular configurations are removed, so fewer than 8 may come back.
  /// Errors: kNotFound "pose out of reach: ..." with the distances that make it unreachable (wrist centre
  /// inside the d4 cylinder around the base axis, or the wrist 1 axis farther from the shoulder axis than
  /// |a2| + |a3| or nearer than ||a2| - |a3||, for every branch); kInvalidArgument when the rotation is not
  /// orthonormal or the pose is not finite.
  Result<IkResult> inverse(const Eigen::Isometry3d& T_base_flange, double q6Hint = 0) const;
  /// inverse(T_base_tool x T_flange_tool^-1).
  Result<IkResult> inverseTool(const Eigen::Isometry3d& T_base_tool, double q6Hint = 0) const;

  /// The solution nearest `qCurrent` in weighted joint distance sqrt(sum w_i (q_i - c_i)^2), after moving
  /// each joint by multiples of 2 pi to the value nearest qCurrent within the limits. At a wrist singularity
  /// q6 stays at qCurrent[5]. Errors: those of inverse(); kNotFound when no solution fits the joint limits.
  Result<IkSolution> nearestInverse(const Eigen::Isometry3d& T_base_flange, const JointVector& qCurrent,
                                    const JointVector& weights = JointVector::Ones()) const;
  Result<IkSolution> nearestInverseTool(const Eigen::Isometry3d& T_base_tool, const JointVector& qCurrent,
                                        const JointVector& weights = JointVector::Ones()) const;

  /// Each joint of q moved by a multiple of 2 pi to the value nearest reference[i] that is within its limits;
  /// nullopt when some joint has no such value (limits narrower than 2 pi).
  std::optional<JointVector> wrapNearest(const JointVector& q, const JointVector& reference) const;
  /// All joint vectors congruent to q (mod 2 pi per joint) within the limits; for an unlimited joint, those
  /// in
  /// [-2 pi, 2 pi]. Up to 3^6 entries; 2^6 = 64 for a generic q with +/- 2 pi limits.
  std::vector<JointVector> equivalentsWithinLimits(const JointVector& q) const;
  bool withinLimits(const JointVector& q) const { return limits_.contains(q); }

  /// Margins of configuration q.
  SingularityMargins singularityMargins(const JointVector& q) const;
  /// Margins against this model's thresholds.
  SingularityFlags flagSingularities(const SingularityMargins& margins) const;

  /// Samples the straight tool path from T_base_from to T_base_to (positions linear, orientation by slerp)
  /// every options.maxStepM / maxStepRad, solves IK at each sample nearest the previous sample's joints
  /// (starting from qStart, the robot's joints at the start), and stops at the first sample that is
  /// unreachable, is near a singularity, makes a joint jump (sample 0 is compared with qStart, so qStart must
  /// match the start pose) or passes a joint limit, checked in that order. Joints are followed continuously,
  /// never re-wrapped by 2 pi. Poses are T_base_tool (this model's tool). Self/table collisions are not
  /// checked.
  LinearMoveCheck checkLinearMove(const Eigen::Isometry3d& T_base_from, const Eigen::Isometry3d& T_base_to,
                                  const JointVector& qStart, const LinearMoveOptions& options = {}) const;

 private:
  UrDh dh_;
  UrJointLimits limits_;
  Eigen::Isometry3d T_flange_tool_;
  Eigen::Isometry3d T_tool_flange_;
  SingularityThresholds thresholds_;
  std::array<double, 6> sinAlpha_{};
  std::array<double, 6> cosAlpha_{};
};

/// ROS `base_link` from the controller's `base`: 180 deg about z, i.e. diag(-1, -1, 1). Apply on the left:
/// T_rosBaseLink_x = T_rosBaseLink_base() x T_base_x.
Eigen::Isometry3d T_rosBaseLink_base();
/// ROS-Industrial `ee_link` on the flange: rotation [[0, -1, 0], [0, 0, -1], [1, 0, 0]] (ur_kin.h's link6 ->
/// ee), which puts ee_link's x axis along the flange z axis. Apply on the right.
Eigen::Isometry3d T_flange_rosEeLink();

/// Rotation angle between two orientations (rad, in [0, pi]); accurate for tiny angles.
double rotationDistanceRad(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace specscan::core
