// A simulated UR3 / UR3e: executes moveJ / moveL with SpecScan's kinematic timing model on its own thread,
// publishes state at the controller's rate in simulated time and lets tests inject faults.
#pragma once

#include <Eigen/Geometry>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/kinematics/ur_kinematics.h"
#include "devices/robot.h"

namespace specscan::devices {

/// Settings of a SimRobot. Fixed at construction.
struct SimRobotOptions {
  core::UrModel model = core::UrModel::kUr3;
  std::string name = "UR3 arm";
  /// Joints at start (rad). The default is a non-singular "ready" pose, flange z pointing down, on the part's
  /// side of the base (UR3: flange at about (0.226, -0.273, 0.268) m; |sin q5| = 1, |sin q3| = 0.9996,
  /// shoulder margin 0.34 m).
  JointVector qInitial = (JointVector() << 1.94, -1.4, 1.6, -1.77, -1.57, 0).finished();
  Eigen::Isometry3d T_flange_tool = Eigen::Isometry3d::Identity();
  /// Simulated seconds per wall-clock second (> 0): 20 runs a 2 s move in 0.1 s. state.time and all
  /// timing figures are in simulated time.
  double timeScale = 1;
  /// "As fast as possible" while someone waits: when a thread is blocked in waitForMotion() on a motion,
  /// the ticks run back to back without pacing (simulated time races ahead of timeScale until the motion
  /// has ended), then pacing resumes from that moment. The tick sequence and every state are the same as
  /// paced (only the wall time between ticks changes), so a simulated scan does not wait for the robot's
  /// moves; faults scheduled in simulated time still land on their tick. The CLI's simulated cell and the
  /// benches use it; the GUI keeps the paced (watchable) motion.
  bool fastForwardWaits = false;
  /// Deceleration of stop() and of safety stops: leading joint (rad/s^2) for moveJ, tool (m/s^2) for moveL.
  /// The profile's own deceleration is used when it is larger.
  double stopJointDeceleration = 6;
  double stopToolDeceleration = 3;
  /// moveL orientation limits (rad/s, rad/s^2). SpecScan's choice: UR does not publish how movel limits
  /// orientation speed; rotation only sets the duration when it is slower than the translation.
  double toolRotationSpeed = 1.5;
  double toolRotationAcceleration = 3;
  /// Reduced mode: speed limits that replace the commanded ones (leading joint rad/s, tool m/s).
  double reducedJointSpeed = 0.5;
  double reducedToolSpeed = 0.1;
  /// How much simulated time T_base_tool(atTimeS) can look back (s).
  double historyDurationS = 60;
};

/// Simulated robot. Timing model (all in simulated time, tick period dt = statePeriodS()):
///   * The thread advances simulated time in ticks of exactly dt (state.time = k dt) and paces them to the
///     wall clock divided by timeScale (best effort: when it falls far behind, it does not race to catch up).
///     With fastForwardWaits, ticks are not paced while a thread waits in waitForMotion() for a motion.
///   * A command accepted between ticks starts at the next tick: that state still shows the start joints
///     with moving = true; the first state with moving = false is at or just after start + duration
///     (duration of core::planMoveJ for moveJ; for moveL the same trapezoid over the straight-line distance
///     as core::moveLDurationS, unless the rotation limits make it longer).
///   * Speed scaling s slows the trajectory's clock: profile time advances s dt per tick.
///   * Reduced mode additionally limits the leading-axis speed (joint or tool) of the running and later moves
///     to reducedJointSpeed / reducedToolSpeed by slowing the trajectory clock; safetyMode = kReduced.
///   * stop() and safety stops decelerate along the path (a moveL stays on its line).
///   * waitForMotion() returns after the motion's final state (moving = false, stopReason) has been delivered
///   to
///     the subscribers.
/// Everything is deterministic: the same commands give the same state sequence relative to their start tick.
/// Thread-safety: all methods may be called from any thread.
class SimRobot final : public Robot {
 public:
  explicit SimRobot(SimRobotOptions options = {});
  ~SimRobot() override;
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  // Device
  std::string name() const override;
  std::string driver() const override { return "sim"; }
  bool isSimulated() const override { return true; }
  /// Starts the simulation thread on first use (simulated time starts at 0 then) and resumes the state
  /// stream. Always succeeds.
  core::Result<void> connect() override;
  /// Stops the state stream and refuses commands; a running motion decelerates (kDisconnected). Simulated
  /// time keeps running.
  void disconnect() override;
  DeviceStatus status() const override;

  // Robot
  core::UrModel model() const override { return options_.model; }
  double statePeriodS() const override { return periodS_; }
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
  core::Result<void> unlockProtectiveStop() override;

  // Simulation
  /// Current simulated time (s); 0 before the first connect().
  double simulatedTimeS() const;
  /// Tool pose (current TCP at that tick) at simulated time t, interpolated between the two ticks around it
  /// (position linear, rotation slerp). kNotFound when t is older than the history or newer than the latest
  /// tick. For the camera simulator.
  core::Result<Eigen::Isometry3d> T_base_tool(double atTimeS) const;
  /// Joint positions at simulated time t (linear between ticks); errors as T_base_tool(atTimeS).
  core::Result<JointVector> jointsAt(double atTimeS) const;
  /// The kinematic model (current TCP). Copy; thread-safe.
  core::UrKinematics kinematics() const;

  /// Protective stop at the first tick at or after simulated time t (at once when t is not in the future):
  /// the motion decelerates, safetyMode = kProtectiveStop, stopReason = kProtectiveStop with `reason`,
  /// commands are refused until unlockProtectiveStop().
  void injectProtectiveStop(double atTimeS, const std::string& reason = "injected protective stop");
  /// Connection loss at the first tick at or after t (at once when t is not in the future): status() kFault,
  /// the state stream stops, commands fail with kDeviceError until connect().
  void injectDisconnect(double atTimeS = 0);
  /// Enters (true) or leaves (false) reduced mode at once.
  void setReducedMode(bool reduced);

 private:
  struct Motion;
  struct Sample {
    double time;
    JointVector q;
    Eigen::Vector3d position;
    Eigen::Quaterniond rotation;
  };

  void run();
  void tickLocked(double now);
  core::Result<void> checkCommandableLocked() const;
  void beginStopLocked(MotionStopReason reason, const std::string& message);
  void finishMotionLocked(MotionStopReason reason, std::string message);  // by value: may be the motion's own
  void applyDisconnectLocked(const std::string& reason, bool fault);
  void applyProtectiveStopLocked(const std::string& reason);
  double effectiveScalingLocked() const;
  bool busyLocked() const;
  bool racingLocked() const;  // fastForwardWaits and a waiter on a motion: tick without pacing
  void recordLocked();

  const SimRobotOptions options_;
  const double periodS_;

  mutable std::mutex mutex_;  // guards everything below except the atomics and the subscriber list
  std::condition_variable motionDone_;
  core::UrKinematics kinematics_;
  bool started_ = false;
  bool connected_ = false;
  bool quit_ = false;
  std::condition_variable wake_;  // wakes the thread from its pacing sleep on quit
  DeviceStatus status_;
  std::int64_t tick_ = 0;
  RobotState state_;
  bool haveState_ = false;
  std::unique_ptr<Motion> pending_;
  std::unique_ptr<Motion> motion_;
  std::uint64_t commanded_ = 0;  // motions accepted
  std::uint64_t ended_ = 0;      // motions ended in the simulation
  std::uint64_t finished_ = 0;   // ... and their final state delivered to subscribers (waitForMotion)
  int waiters_ = 0;              // threads in waitForMotion()
  core::Result<void> lastOutcome_;
  double speedSlider_ = 1;
  bool reduced_ = false;
  double protectiveStopAt_ = -1;  // < 0: none scheduled
  std::string protectiveStopReason_;
  double disconnectAt_ = -1;
  std::deque<Sample> history_;
  std::size_t historyCapacity_ = 0;

  std::atomic<bool> stopRequested_{false};

  std::mutex publishMutex_;  // held while callbacks run
  mutable std::mutex subscribersMutex_;
  std::vector<std::pair<SubscriptionId, std::shared_ptr<StateCallback>>> subscribers_;
  SubscriptionId nextId_ = 1;

  std::thread thread_;
  std::thread::id threadId_;
};

}  // namespace specscan::devices
