// UrRobot: the real UR3 / UR3e behind the Robot interface. It combines
//   * RTDE (port 30004, RtdeClient): the state stream at 125 Hz (CB3) / 500 Hz (e-Series) and the command
//     registers,
//   * the secondary interface (port 30002): uploads the URScript control program (ur_control_script.h) once
//     per connection; motions are then commands in RTDE registers, not new programs,
//   * the Dashboard server (port 29999, DashboardClient): power on and brake release at connect, remote
//     control check, and the explicit, logged protective-stop unlock.
//
// Connection supervision (DeviceStatus.state): kDisconnected -> kConnecting -> kConnected -> (stream lost)
// kReconnecting, retried with exponential back-off, recipes and control program sent again after every
// reconnect -> kConnected. disconnect() ends it. A motion that is running when the stream is lost ends with
// MotionStopReason::kDisconnected (the controller stops a remotely controlled motion when its client goes).
// The cause of every motion end is in RobotState.stopReason / stopMessage.
//
// Frames and units as devices/robot.h: `base` is the controller's base frame, poses are T_base_tool with the
// TCP offset set by setTcp() (sent to the controller with set_tcp, so actual_TCP_pose is the tool).
#pragma once

#include <Eigen/Geometry>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/kinematics/ur_kinematics.h"
#include "devices/robot.h"
#include "devices/ur/rtde_protocol.h"

namespace specscan::devices::net {
class TcpSocket;
}

namespace specscan::devices::ur {

class RtdeClient;
class DashboardClient;

/// Settings of a UrRobot. Times in seconds.
struct UrRobotOptions {
  std::string name = "UR3 arm";
  std::string host;  ///< controller address; required
  core::UrModel model = core::UrModel::kUr3;
  int rtdePort = kRtdePort;
  int secondaryPort = 30002;
  int dashboardPort = 29999;  ///< 0 = no Dashboard (no power-on sequence; unlockProtectiveStop() fails)
  double frequencyHz = 0;  ///< RTDE output rate; 0 = the controller's maximum (125 Hz CB3, 500 Hz e-Series)
  double connectTimeoutS = 3.0;
  double replyTimeoutS = 2.0;  ///< setup replies, command acceptance by the control program
  double dataTimeoutS = 0.5;   ///< no state for this long = the controller stopped answering
  /// Power on and release the brakes through the Dashboard at connect (URCL's sequence), bounded by this.
  bool powerOnAtConnect = true;
  double powerOnTimeoutS = 30.0;
  double dashboardPollPeriodS = 0.1;  ///< robotmode polling during the power-on sequence
  /// How long connect() waits for the uploaded control program to report its session token.
  double scriptStartTimeoutS = 3.0;
  /// Reconnect back-off: first wait, doubling up to the maximum. 0 attempts = retry until disconnect().
  double reconnectInitialDelayS = 0.2;
  double reconnectMaxDelayS = 5.0;
  int maxReconnectAttempts = 0;
  /// Deceleration of stop(): leading joint (rad/s^2) for moveJ (stopj), tool (m/s^2) for moveL (stopl).
  double stopJointDeceleration = 3.0;
  double stopToolDeceleration = 1.5;
  Eigen::Isometry3d T_flange_tool = Eigen::Isometry3d::Identity();
};

/// The real robot. Thread-safety: every method may be called from any thread (Robot's contract). Callbacks
/// run on the RTDE reader thread. stop() never blocks: it hands the stop command to the supervisor thread,
/// which writes it to the registers at once.
///
/// Errors of connect(): those of RtdeClient::connect() (NOT_FOUND / IN_USE name the variable), of the
/// Dashboard power-on sequence, kDeviceError when the control program cannot be uploaded, kTimeout when it
/// does not start. The connection is then closed and the state kFault.
class UrRobot final : public Robot {
 public:
  explicit UrRobot(UrRobotOptions options);
  ~UrRobot() override;
  UrRobot(const UrRobot&) = delete;
  UrRobot& operator=(const UrRobot&) = delete;

  // Device
  std::string name() const override { return options_.name; }
  std::string driver() const override { return "rtde"; }
  bool isSimulated() const override { return false; }
  core::Result<void> connect() override;
  void disconnect() override;
  DeviceStatus status() const override;

  // Robot
  core::UrModel model() const override { return options_.model; }
  double statePeriodS() const override;
  core::Result<RobotState> latestState() const override;
  SubscriptionId subscribe(StateCallback callback) override;
  void unsubscribe(SubscriptionId id) override;
  core::Result<void> moveJ(const JointVector& q, double v, double a) override;
  core::Result<void> moveL(const Eigen::Isometry3d& T_base_tool, double v, double a) override;
  core::Result<void> waitForMotion(double timeoutS) override;
  void stop() override;
  core::Result<void> setSpeedScaling(double fraction) override;
  core::Result<void> setTcp(const Eigen::Isometry3d& T_flange_tool) override;
  Eigen::Isometry3d tcp() const override;
  /// "unlock protective stop" on the Dashboard, logged with the caller `who` (the engineer); afterwards the
  /// control program is uploaded again (a protective stop ends it). Robot's overload logs "operator".
  core::Result<void> unlockProtectiveStop() override;
  core::Result<void> unlockProtectiveStop(const std::string& who);

  /// Number of successful (re)connections so far (for tests and the status panel).
  int connectionCount() const { return connections_.load(); }
  /// The controller software version read over RTDE (zeros before the first connect).
  UrControlVersion controllerVersion() const;
  /// The RTDE protocol version in use (0 before the first connect).
  int rtdeProtocolVersion() const;

 private:
  struct Command;
  core::Result<void> connectOnce();
  core::Result<void> uploadScript();
  core::Result<void> sendCommand(const Command& command);
  core::Result<void> sendMotion(Command command);
  core::Result<void> checkCommandableLocked() const;
  void onData(const RtdeDataPackage& data);
  void onFailure(const core::Error& error);
  void supervise();
  void finishMotionLocked(MotionStopReason reason, const std::string& message);
  void publish(const RobotState& state);

  const UrRobotOptions options_;
  std::unique_ptr<RtdeClient> rtde_;
  std::unique_ptr<DashboardClient> dashboard_;

  mutable std::mutex mutex_;  // guards everything below except atomics and the subscriber list
  std::condition_variable changed_;
  core::UrKinematics kinematics_;
  DeviceStatus status_;
  bool wantConnected_ = false;
  bool streamLost_ = false;  // set by onFailure; the supervisor reconnects
  bool quit_ = false;
  RobotState state_;
  bool haveState_ = false;
  std::int32_t sessionToken_ = 0;
  bool scriptRunning_ = false;  // the token of this upload has been seen
  std::int32_t nextCommandId_ = 1;
  double speedSlider_ = 1;
  // Motion tracking.
  bool motionActive_ = false;
  std::int32_t motionId_ = 0;
  bool motionAccepted_ = false;
  bool motionSawMoving_ = false;
  std::int32_t motionType_ = 0;  // UrCommandType of the active motion
  std::int32_t stopId_ = 0;      // id of the stop command sent for the active motion; 0 none
  std::int32_t lastAcceptedId_ = 0;
  std::int32_t lastScriptState_ = 0;
  std::uint64_t commanded_ = 0;
  std::uint64_t finished_ = 0;
  core::Result<void> lastOutcome_;
  std::string protectiveStopMessage_;

  std::atomic<bool> stopRequested_{false};
  std::atomic<int> connections_{0};

  std::mutex publishMutex_;
  mutable std::mutex subscribersMutex_;
  std::vector<std::pair<SubscriptionId, std::shared_ptr<StateCallback>>> subscribers_;
  SubscriptionId nextSubscriptionId_ = 1;
  std::thread::id readerThreadId_;

  std::mutex commandMutex_;                    // serialises register writes; guards inputs_
  std::vector<RtdeValue> inputs_;              // the last values written to the input recipe
  std::unique_ptr<net::TcpSocket> secondary_;  // kept open while the program runs; input discarded
  std::thread supervisor_;
};

}  // namespace specscan::devices::ur
