// The robot arm as the rest of SpecScan sees it: a state stream and a few motion commands. Both the real UR
// driver (RTDE + dashboard) and the SimRobot implement this interface.
//
// Frames and units: `base` is the UR CONTROLLER's base frame (see core/kinematics/ur_kinematics.h), `tool` is
// flange x T_flange_tool (the controller's TCP offset, set with setTcp()). Metres, radians, seconds.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>

#include "core/common/result.h"
#include "core/kinematics/ur_kinematics.h"
#include "devices/device.h"

namespace specscan::devices {

using core::JointVector;

/// UR `robot_mode` (RTDE output, devices.md 1.1); the numeric values are the controller's.
enum class RobotMode : int {
  kNoController = -1,
  kDisconnected = 0,
  kConfirmSafety = 1,
  kBooting = 2,
  kPowerOff = 3,
  kPowerOn = 4,
  kIdle = 5,
  kBackdrive = 6,
  kRunning = 7,
  kUpdatingFirmware = 8,
};

/// UR `safety_mode` (RTDE output, devices.md 1.1); the numeric values are the controller's. Values 14-22 of
/// newer software are not named here; a driver maps them to kUndefinedSafetyMode.
enum class SafetyMode : int {
  kNormal = 1,
  kReduced = 2,
  kProtectiveStop = 3,
  kRecovery = 4,
  kSafeguardStop = 5,
  kSystemEmergencyStop = 6,
  kRobotEmergencyStop = 7,
  kViolation = 8,
  kFault = 9,
  kValidateJointId = 10,
  kUndefinedSafetyMode = 11,
  kAutomaticModeSafeguardStop = 12,
  kSystemThreePositionEnablingStop = 13,
};

/// Why the latest motion ended.
enum class MotionStopReason {
  kNone,            ///< no motion has ended yet, or one is running
  kCompleted,       ///< reached its target
  kStopRequested,   ///< stop() was called
  kProtectiveStop,  ///< the controller went into protective stop (or another safety stop)
  kDisconnected,    ///< the connection was lost; the controller stops a remotely controlled motion
  kFault,           ///< the controller could not follow the path (IK failure, joint jump)
};

/// Stable lower-case names for logs and JSON ("running", "protective_stop", "stop_requested", ...).
const char* robotModeName(RobotMode mode);
const char* safetyModeName(SafetyMode mode);
const char* motionStopReasonName(MotionStopReason reason);

/// True for the safety modes in which the controller accepts motion commands (NORMAL, REDUCED, RECOVERY;
/// the same rule as URCL's primary client).
bool safetyModeAllowsMotion(SafetyMode mode);

/// One sample of the controller's state.
struct RobotState {
  double time = 0;                       ///< s, controller time (the simulator: simulated time since start)
  JointVector q = JointVector::Zero();   ///< rad, actual joint positions
  JointVector qd = JointVector::Zero();  ///< rad/s, actual joint velocities
  Eigen::Isometry3d T_base_tool = Eigen::Isometry3d::Identity();  ///< actual TCP pose (current TCP offset)
  /// Actual TCP twist in the base frame: [vx, vy, vz] m/s, [wx, wy, wz] rad/s (RTDE actual_TCP_speed).
  Eigen::Matrix<double, 6, 1> tcpSpeed = Eigen::Matrix<double, 6, 1>::Zero();
  RobotMode robotMode = RobotMode::kDisconnected;
  SafetyMode safetyMode = SafetyMode::kNormal;
  /// Actual speed scaling in [0, 1]: the speed slider (setSpeedScaling) times any limit the controller
  /// imposes (reduced mode). 1 = motions run at their commanded speed.
  double speedScaling = 1;
  bool moving = false;         ///< a motion command is executing (including its stopping ramp)
  bool remoteControl = false;  ///< the controller accepts commands from this driver (UR "remote control")
  MotionStopReason stopReason = MotionStopReason::kNone;  ///< how the latest motion ended
  std::string stopMessage;  ///< one sentence on that, with numbers; empty for kNone / kCompleted
};

/// A robot arm. Thread-safety: every method may be called from any thread. Motion commands return as soon
/// as the command is accepted (or refused); waitForMotion() blocks for the outcome. Only one motion runs at a
/// time: a command while one is executing is refused (kDeviceError) - call stop() and waitForMotion() first.
///
/// Errors of the motion commands: kDeviceError when not connected, in a safety stop (protective stop etc.:
/// the message says to call unlockProtectiveStop()), or busy; kInvalidArgument for a non-finite / out of
/// range parameter or a joint target outside the limits; kNotFound / kInvalidArgument from inverse
/// kinematics for an unreachable or non-executable Cartesian target (checked BEFORE anything moves).
class Robot : public Device {
 public:
  using StateCallback = std::function<void(const RobotState&)>;
  using SubscriptionId = std::uint64_t;

  /// The arm's model (kinematics, state rate).
  virtual core::UrModel model() const = 0;
  /// Controller state period (s): 1/125 for the UR3 CB3, 1/500 for the UR3e.
  virtual double statePeriodS() const = 0;

  /// The newest state. kDeviceError when not connected or no state has arrived yet.
  virtual core::Result<RobotState> latestState() const = 0;

  /// Registers `callback` for every state sample (statePeriodS() apart while connected; nothing while
  /// disconnected). Callbacks run on the driver's thread, in registration order: keep them short (copy
  /// and return), never call waitForMotion() from one. Returns an id for unsubscribe(); never 0.
  virtual SubscriptionId subscribe(StateCallback callback) = 0;
  /// Removes a subscription (unknown ids are ignored). When called from another thread it waits for a
  /// delivery in progress, so the callback is not running and is never called again once this returns;
  /// from inside a callback it does not wait.
  virtual void unsubscribe(SubscriptionId id) = 0;

  /// Joint move (URScript movej): q target (rad) within the joint limits, v leading-axis speed (rad/s),
  /// a leading-axis acceleration (rad/s^2), both > 0; timed as core::planMoveJ.
  virtual core::Result<void> moveJ(const JointVector& q, double v, double a) = 0;
  /// Linear tool move (URScript movel): T_base_tool target (current TCP), tool speed v (m/s) and
  /// acceleration a (m/s^2), both > 0. Straight line in position, slerp in orientation. The whole path is
  /// checked with inverse kinematics before the command is accepted.
  virtual core::Result<void> moveL(const Eigen::Isometry3d& T_base_tool, double v, double a) = 0;
  /// Blocks until the latest accepted motion has ended or `timeoutS` (wall-clock seconds) has passed.
  /// OK when it reached its target (or no motion was ever commanded); kCancelled when stop() ended it;
  /// kDeviceError with the reason for a protective stop, disconnect or fault; kTimeout when still moving.
  virtual core::Result<void> waitForMotion(double timeoutS) = 0;
  /// Decelerates the current motion to standstill along its path. Any thread; never blocks; no-op when idle.
  virtual void stop() = 0;

  /// Speed slider, fraction in (0, 1]: the whole trajectory runs slower (time stretches by 1/fraction).
  /// kInvalidArgument outside (0, 1]; kDeviceError when not connected.
  virtual core::Result<void> setSpeedScaling(double fraction) = 0;
  /// TCP offset T_flange_tool (the camera mount). kDeviceError while moving or not connected;
  /// kInvalidArgument when not a finite rigid transform.
  virtual core::Result<void> setTcp(const Eigen::Isometry3d& T_flange_tool) = 0;
  /// The current TCP offset.
  virtual Eigen::Isometry3d tcp() const = 0;
  /// Leaves protective stop (dashboard "unlock protective stop"): the operator's explicit decision after
  /// removing the cause. OK (no-op) when not in protective stop; kDeviceError when not connected.
  virtual core::Result<void> unlockProtectiveStop() = 0;
};

}  // namespace specscan::devices
