// SimRobot: timing model, straight-line moves, state rate, speed scaling, faults, stop, determinism.
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "core/kinematics/ur_kinematics.h"
#include "devices/robot.h"
#include "devices/sim/sim_robot.h"

using namespace specscan;
using devices::MotionStopReason;
using devices::RobotState;
using devices::SafetyMode;
using devices::SimRobot;
using devices::SimRobotOptions;

namespace {

constexpr double kTimeScale = 20;

/// Collects every published state.
class Recorder {
 public:
  explicit Recorder(devices::Robot& robot) : robot_(robot) {
    id_ = robot_.subscribe([this](const RobotState& s) {
      std::lock_guard<std::mutex> lock(mutex_);
      states_.push_back(s);
    });
  }
  ~Recorder() { robot_.unsubscribe(id_); }
  std::vector<RobotState> states() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return states_;
  }
  std::size_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return states_.size();
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    states_.clear();
  }

 private:
  devices::Robot& robot_;
  devices::Robot::SubscriptionId id_ = 0;
  mutable std::mutex mutex_;
  std::vector<RobotState> states_;
};

SimRobotOptions fastOptions(core::UrModel model = core::UrModel::kUr3) {
  SimRobotOptions o;
  o.model = model;
  o.timeScale = kTimeScale;
  return o;
}

/// The states of the (last) motion: from the first moving state to the first non-moving one after it.
std::vector<RobotState> motionStates(const std::vector<RobotState>& all) {
  std::vector<RobotState> out;
  std::size_t first = all.size();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].moving && (i == 0 || !all[i - 1].moving)) first = i;
  }
  for (std::size_t i = first; i < all.size(); ++i) {
    out.push_back(all[i]);
    if (!all[i].moving) break;
  }
  return out;
}

/// Duration from the motion's first state to its first standing state.
double observedDuration(const std::vector<RobotState>& motion) {
  if (motion.size() < 2 || motion.back().moving) return -1;
  return motion.back().time - motion.front().time;
}

core::JointVector moveTarget(const core::JointVector& q0) {
  return q0 + (core::JointVector() << 0.8, -0.3, 0.4, 0.2, 0.5, -0.6).finished();
}

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

void waitSimTime(const SimRobot& robot, double untilS) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (robot.simulatedTimeS() < untilS && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace

class TestSimRobot : public QObject {
  Q_OBJECT

 private slots:
  void moveJTakesPlannedTime_data() {
    QTest::addColumn<int>("model");
    QTest::newRow("UR3") << static_cast<int>(core::UrModel::kUr3);
    QTest::newRow("UR3e") << static_cast<int>(core::UrModel::kUr3e);
  }
  void moveJTakesPlannedTime() {
    QFETCH(int, model);
    SimRobot robot(fastOptions(static_cast<core::UrModel>(model)));
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    const core::JointVector q0 = robot.latestState()->q;
    const core::JointVector q1 = moveTarget(q0);
    const double v = 1.0, a = 1.4;
    const double expected = core::planMoveJ(q0, q1, core::JointMotionLimits::uniform(v, a)).durationS;
    QVERIFY(robot.moveJ(q1, v, a).ok());
    const auto done = robot.waitForMotion(10);
    QVERIFY2(done.ok(), done.ok() ? "" : done.error().toString().c_str());
    const auto motion = motionStates(rec.states());
    const double observed = observedDuration(motion);
    qInfo("%s moveJ: planned %.4f s, observed %.4f s (period %.4f s)", model == 0 ? "UR3" : "UR3e", expected,
          observed, robot.statePeriodS());
    QVERIFY(std::abs(observed - expected) <= robot.statePeriodS() + 1e-9);
    QVERIFY((motion.front().q - q0).norm() < 1e-12);  // the first moving state is the start
    QVERIFY((motion.back().q - q1).norm() < 1e-12);
    QCOMPARE(motion.back().stopReason, MotionStopReason::kCompleted);
    QVERIFY((robot.latestState()->q - q1).norm() < 1e-12);
    // Velocities in the state follow the profile: the leading joint never exceeds v.
    double peak = 0;
    for (const auto& s : motion) peak = std::max(peak, s.qd.cwiseAbs().maxCoeff());
    QVERIFY(peak <= v + 1e-9);
    QVERIFY(peak > 0.5 * v);
  }

  void stateRate_data() {
    QTest::addColumn<int>("model");
    QTest::addColumn<double>("hz");
    QTest::newRow("UR3 CB3") << static_cast<int>(core::UrModel::kUr3) << 125.0;
    QTest::newRow("UR3e") << static_cast<int>(core::UrModel::kUr3e) << 500.0;
  }
  void stateRate() {
    QFETCH(int, model);
    QFETCH(double, hz);
    SimRobot robot(fastOptions(static_cast<core::UrModel>(model)));
    QCOMPARE(robot.statePeriodS(), 1.0 / hz);
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    const auto wall0 = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // 2 s of simulated time
    const double wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const auto states = rec.states();
    QVERIFY(states.size() > 10);
    for (std::size_t i = 1; i < states.size(); ++i) {
      QVERIFY(std::abs(states[i].time - states[i - 1].time - 1.0 / hz) < 1e-9);
    }
    const double simS = states.back().time - states.front().time;
    const double rate = static_cast<double>(states.size() - 1) / simS;
    qInfo("%.0f Hz model: %zu states over %.3f s simulated (%.1f Hz simulated), %.3f s wall (x%.1f)", hz,
          states.size(), simS, rate, wallS, simS / wallS);
    QVERIFY(std::abs(rate - hz) < 1e-6 * hz);
    QVERIFY(simS / wallS < 1.1 * kTimeScale);  // paced to the wall clock, not free-running
    QVERIFY(simS / wallS > 0.2 * kTimeScale);
    QCOMPARE(states.back().robotMode, devices::RobotMode::kRunning);
    QVERIFY(states.back().remoteControl);
  }

  void moveLFollowsStraightLine() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    const Eigen::Isometry3d T0 = robot.latestState()->T_base_tool;
    Eigen::Isometry3d T1 = T0;
    T1.translation() += Eigen::Vector3d(0.08, -0.05, 0.04);
    T1.linear() =
        Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix() * T0.linear();
    const double v = 0.1, a = 0.5;
    QVERIFY(robot.moveL(T1, v, a).ok());
    QVERIFY(robot.waitForMotion(10).ok());
    const auto motion = motionStates(rec.states());
    QVERIFY(motion.size() > 50);
    const Eigen::Vector3d p0 = T0.translation(), p1 = T1.translation();
    const Eigen::Quaterniond r0(T0.linear()), r1(T1.linear());
    double maxOff = 0, maxRot = 0, peakSpeed = 0;
    for (const auto& s : motion) {
      const Eigen::Vector3d p = s.T_base_tool.translation();
      maxOff = std::max(maxOff, distanceToSegment(p, p0, p1));
      const double f = (p - p0).norm() / (p1 - p0).norm();
      maxRot = std::max(
          maxRot, core::rotationDistanceRad(s.T_base_tool.linear(), r0.slerp(f, r1).toRotationMatrix()));
      peakSpeed = std::max(peakSpeed, s.tcpSpeed.head<3>().norm());
    }
    const double endErr = (motion.back().T_base_tool.translation() - p1).norm();
    const double endRot = core::rotationDistanceRad(motion.back().T_base_tool.linear(), T1.linear());
    const double expected = core::moveLDurationS(T0, T1, v, a);
    const double observed = observedDuration(motion);
    qInfo(
        "moveL: %zu states, max distance from the line %.3g m, max orientation error %.3g rad, end error "
        "%.3g m "
        "/ %.3g rad, duration %.4f s (moveLDurationS %.4f s), peak tool speed %.4f m/s",
        motion.size(), maxOff, maxRot, endErr, endRot, observed, expected, peakSpeed);
    QVERIFY(maxOff < 1e-5);
    QVERIFY(maxRot < 1e-5);
    QVERIFY(endErr < 1e-6);
    QVERIFY(endRot < 1e-6);
    QVERIFY(std::abs(observed - expected) <= robot.statePeriodS() + 1e-9);
    QVERIFY(peakSpeed <= v + 1e-9);
  }

  void speedScalingStretchesTime() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    const core::JointVector q0 = robot.latestState()->q;
    const core::JointVector q1 = moveTarget(q0);
    QVERIFY(robot.moveJ(q1, 1.0, 1.4).ok());
    QVERIFY(robot.waitForMotion(10).ok());
    const double full = observedDuration(motionStates(rec.states()));
    QVERIFY(robot.setSpeedScaling(0.5).ok());
    QCOMPARE(robot.setSpeedScaling(0).error().code, core::ErrorCode::kInvalidArgument);
    QCOMPARE(robot.setSpeedScaling(1.5).error().code, core::ErrorCode::kInvalidArgument);
    rec.clear();
    QVERIFY(robot.moveJ(q0, 1.0, 1.4).ok());
    QVERIFY(robot.waitForMotion(10).ok());
    const auto motion = motionStates(rec.states());
    const double half = observedDuration(motion);
    qInfo("speed scaling: 100%% %.4f s, 50%% %.4f s (ratio %.4f)", full, half, half / full);
    QVERIFY(std::abs(half - 2 * full) <= 2 * robot.statePeriodS() + 1e-9);
    QCOMPARE(motion[motion.size() / 2].speedScaling, 0.5);
    QVERIFY((motion.back().q - q0).norm() < 1e-12);
  }

  void protectiveStopReachesStateStream() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    const core::JointVector q0 = robot.latestState()->q;
    const core::JointVector q1 = moveTarget(q0);
    QVERIFY(robot.moveJ(q1, 1.0, 1.4).ok());
    const double tStop = robot.simulatedTimeS() + 0.5;
    robot.injectProtectiveStop(tStop, "collision detected on joint 3");
    const auto done = robot.waitForMotion(10);
    QVERIFY(!done.ok());
    QCOMPARE(done.error().code, core::ErrorCode::kDeviceError);
    QVERIFY(QString::fromStdString(done.error().message).contains("collision detected on joint 3"));
    const auto states = rec.states();
    const RobotState* first = nullptr;
    for (const auto& s : states) {
      if (s.safetyMode == SafetyMode::kProtectiveStop) {
        first = &s;
        break;
      }
    }
    QVERIFY(first != nullptr);
    QVERIFY(first->time >= tStop - 1e-9 && first->time < tStop + robot.statePeriodS() + 1e-9);
    const auto motion = motionStates(states);
    const RobotState& last = motion.back();
    QVERIFY(!last.moving);
    QCOMPARE(last.stopReason, MotionStopReason::kProtectiveStop);
    QVERIFY(QString::fromStdString(last.stopMessage).contains("collision detected on joint 3"));
    const double stopTime = last.time - first->time;
    qInfo("protective stop at %.3f s: first state %.3f s, standing after %.4f s", tStop, first->time,
          stopTime);
    QVERIFY(stopTime <= 1.0 / 6.0 + 2 * robot.statePeriodS());
    QVERIFY((last.q - q1).norm() > 0.1);  // stopped short of the target
    // Commands refused until unlocked.
    const auto refused = robot.moveJ(q0, 1.0, 1.4);
    QVERIFY(!refused.ok());
    QCOMPARE(refused.error().code, core::ErrorCode::kDeviceError);
    QVERIFY(QString::fromStdString(refused.error().message).contains("unlockProtectiveStop"));
    QVERIFY(!robot.moveL(last.T_base_tool, 0.1, 0.5).ok());
    const core::JointVector qStopped = robot.latestState()->q;
    waitSimTime(robot, robot.simulatedTimeS() + 0.2);
    QCOMPARE(robot.latestState()->safetyMode, SafetyMode::kProtectiveStop);
    QVERIFY((robot.latestState()->q - qStopped).norm() == 0);
    QVERIFY(robot.unlockProtectiveStop().ok());
    QCOMPARE(robot.latestState()->safetyMode, SafetyMode::kNormal);
    QVERIFY(robot.moveJ(q1, 1.0, 1.4).ok());
    QVERIFY(robot.waitForMotion(10).ok());
    QVERIFY((robot.latestState()->q - q1).norm() < 1e-12);
  }

  void disconnectInjected() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    const core::JointVector q0 = robot.latestState()->q;
    const core::JointVector q1 = moveTarget(q0);
    QVERIFY(robot.moveJ(q1, 1.0, 1.4).ok());
    robot.injectDisconnect(robot.simulatedTimeS() + 0.3);
    const auto done = robot.waitForMotion(10);
    QVERIFY(!done.ok());
    QCOMPARE(done.error().code, core::ErrorCode::kDeviceError);
    QCOMPARE(robot.status().state, devices::ConnectionState::kFault);
    QVERIFY(!robot.status().reason.empty());
    QCOMPARE(robot.latestState().error().code, core::ErrorCode::kDeviceError);
    QCOMPARE(robot.moveJ(q0, 1.0, 1.4).error().code, core::ErrorCode::kDeviceError);
    QCOMPARE(robot.moveL(Eigen::Isometry3d::Identity(), 0.1, 0.5).error().code,
             core::ErrorCode::kDeviceError);
    QCOMPARE(robot.setSpeedScaling(0.5).error().code, core::ErrorCode::kDeviceError);
    // The stream has stopped.
    const std::size_t n = rec.count();
    waitSimTime(robot, robot.simulatedTimeS() + 0.5);
    QCOMPARE(rec.count(), n);
    // Reconnect: stream and commands are back.
    QVERIFY(robot.connect().ok());
    QCOMPARE(robot.status().state, devices::ConnectionState::kConnected);
    waitSimTime(robot, robot.simulatedTimeS() + 0.1);
    QVERIFY(rec.count() > n);
    QVERIFY(robot.moveJ(q1, 1.0, 1.4).ok());
    QVERIFY(robot.waitForMotion(10).ok());
    QVERIFY((robot.latestState()->q - q1).norm() < 1e-12);
    // An immediate disconnect refuses the next command at once.
    robot.injectDisconnect();
    QCOMPARE(robot.moveJ(q0, 1.0, 1.4).error().code, core::ErrorCode::kDeviceError);
  }

  void stopFromAnotherThread() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    const core::JointVector q0 = robot.latestState()->q;
    core::JointVector q1 = q0;
    q1[0] -= 3.0;  // base turns 3 rad: about 3.7 s
    const double v = 1.0;
    QVERIFY(robot.moveJ(q1, v, 1.4).ok());
    waitSimTime(robot, robot.simulatedTimeS() + 1.5);  // cruising
    std::atomic<double> tCall{0};
    std::atomic<double> callWallS{1};
    std::thread other([&] {
      tCall = robot.simulatedTimeS();
      const auto t0 = std::chrono::steady_clock::now();
      robot.stop();
      callWallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    });
    other.join();
    const auto done = robot.waitForMotion(10);
    QVERIFY(!done.ok());
    QCOMPARE(done.error().code, core::ErrorCode::kCancelled);
    const auto motion = motionStates(rec.states());
    const RobotState& last = motion.back();
    QCOMPARE(last.stopReason, MotionStopReason::kStopRequested);
    // Onset of the deceleration: the first state below the cruise speed after cruising.
    double onset = -1;
    for (std::size_t i = 1; i < motion.size(); ++i) {
      if (std::abs(motion[i - 1].qd[0]) >= v - 1e-9 && std::abs(motion[i].qd[0]) < v - 1e-9) {
        onset = motion[i].time;
        break;
      }
    }
    QVERIFY(onset > 0);
    const double decelTime = v / SimRobotOptions().stopJointDeceleration;
    qInfo(
        "stop(): call took %.1f us wall; deceleration began %.4f s (simulated) after the call and lasted "
        "%.4f s "
        "(v / stopJointDeceleration = %.4f s)",
        callWallS.load() * 1e6, onset - tCall.load(), last.time - onset, decelTime);
    QVERIFY(callWallS.load() < 0.005);
    QVERIFY(onset - tCall.load() <= 0.1);  // the next tick (plus wall-clock jitter of the test thread x20)
    QVERIFY(last.time - onset <= decelTime + robot.statePeriodS() + 1e-9);
    QVERIFY(std::abs(last.q[0] - q1[0]) > 0.5);
    // The deceleration is bounded: joint speed changes by at most stopJointDeceleration * dt per tick.
    for (std::size_t i = 1; i < motion.size(); ++i) {
      QVERIFY(std::abs(motion[i].qd[0] - motion[i - 1].qd[0]) <=
              SimRobotOptions().stopJointDeceleration * robot.statePeriodS() + 1e-9);
    }
    robot.stop();  // idle: no-op
    QVERIFY(robot.moveJ(q0, 1.0, 1.4).ok());
    QVERIFY(robot.waitForMotion(10).ok());
  }

  void unreachableTargetRefusedBeforeMoving() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    const RobotState s0 = *robot.latestState();
    Eigen::Isometry3d far = s0.T_base_tool;
    far.translation() = Eigen::Vector3d(0.9, 0, 0.3);  // UR3 reach is about 0.5 m
    const auto r = robot.moveL(far, 0.1, 0.5);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, core::ErrorCode::kNotFound);
    qInfo("unreachable: %s", r.error().toString().c_str());
    core::JointVector beyond = s0.q;
    beyond[1] = 7.0;
    QCOMPARE(robot.moveJ(beyond, 1, 1).error().code, core::ErrorCode::kInvalidArgument);
    QCOMPARE(robot.moveJ(s0.q, -1, 1).error().code, core::ErrorCode::kInvalidArgument);
    QCOMPARE(robot.moveL(s0.T_base_tool, 0.1, 0).error().code, core::ErrorCode::kInvalidArgument);
    waitSimTime(robot, robot.simulatedTimeS() + 0.2);
    for (const auto& s : rec.states()) {
      QVERIFY(!s.moving);
      QCOMPARE(s.q, s0.q);
    }
    QVERIFY(robot.waitForMotion(0).ok());  // nothing was accepted
  }

  void busyRefusesSecondCommand() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    const core::JointVector q0 = robot.latestState()->q;
    QVERIFY(robot.moveJ(moveTarget(q0), 1.0, 1.4).ok());
    QCOMPARE(robot.moveJ(q0, 1.0, 1.4).error().code, core::ErrorCode::kDeviceError);
    QCOMPARE(robot.setTcp(Eigen::Isometry3d::Identity()).error().code, core::ErrorCode::kDeviceError);
    QCOMPARE(robot.waitForMotion(0.001).error().code, core::ErrorCode::kTimeout);
    QVERIFY(robot.waitForMotion(10).ok());
  }

  void deterministic() {
    auto run = [] {
      SimRobot robot(fastOptions());
      (void)robot.connect();
      Recorder rec(robot);
      const RobotState s0 = *robot.latestState();
      (void)robot.moveJ(moveTarget(s0.q), 1.0, 1.4);
      (void)robot.waitForMotion(10);
      auto a = motionStates(rec.states());
      rec.clear();
      Eigen::Isometry3d T1 = robot.latestState()->T_base_tool;
      T1.translation() += Eigen::Vector3d(-0.05, 0.03, -0.04);
      (void)robot.moveL(T1, 0.1, 0.5);
      (void)robot.waitForMotion(10);
      auto b = motionStates(rec.states());
      for (auto* m : {&a, &b}) {
        const double t0 = m->front().time;
        for (auto& st : *m) st.time -= t0;
      }
      a.insert(a.end(), b.begin(), b.end());
      return a;
    };
    const auto first = run();
    const auto second = run();
    QCOMPARE(first.size(), second.size());
    QVERIFY(first.size() > 100);
    for (std::size_t i = 0; i < first.size(); ++i) {
      QCOMPARE(first[i].q, second[i].q);
      QCOMPARE(first[i].moving, second[i].moving);
      QVERIFY(std::abs(first[i].time - second[i].time) < 1e-9);  // relative to each motion's start
      QCOMPARE(first[i].T_base_tool.matrix(), second[i].T_base_tool.matrix());
    }
  }

  void poseAtSimulatedTime() {
    SimRobot robot(fastOptions());
    QCOMPARE(robot.T_base_tool(0.0).error().code, core::ErrorCode::kNotFound);
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    Eigen::Isometry3d T1 = robot.latestState()->T_base_tool;
    T1.translation() += Eigen::Vector3d(0.05, 0, 0);
    QVERIFY(robot.moveL(T1, 0.1, 0.5).ok());
    QVERIFY(robot.waitForMotion(10).ok());
    const auto motion = motionStates(rec.states());
    for (std::size_t i = 0; i < motion.size(); ++i) {
      const auto T = robot.T_base_tool(motion[i].time);
      QVERIFY(T.ok());
      QVERIFY((T->matrix() - motion[i].T_base_tool.matrix()).norm() < 1e-9);
      QVERIFY((*robot.jointsAt(motion[i].time) - motion[i].q).norm() < 1e-12);
      if (i + 1 < motion.size()) {
        const double tm = 0.5 * (motion[i].time + motion[i + 1].time);
        const Eigen::Vector3d mid =
            0.5 * (motion[i].T_base_tool.translation() + motion[i + 1].T_base_tool.translation());
        QVERIFY((robot.T_base_tool(tm)->translation() - mid).norm() < 1e-9);
      }
    }
    QCOMPARE(robot.T_base_tool(robot.simulatedTimeS() + 10).error().code, core::ErrorCode::kNotFound);
    QCOMPARE(robot.T_base_tool(-1).error().code, core::ErrorCode::kNotFound);
  }

  void reducedModeLimitsSpeed() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    Recorder rec(robot);
    robot.setReducedMode(true);
    Eigen::Isometry3d T1 = robot.latestState()->T_base_tool;
    T1.translation() += Eigen::Vector3d(0, -0.1, 0);
    QVERIFY(robot.moveL(T1, 0.25, 1.0).ok());
    QVERIFY(robot.waitForMotion(10).ok());
    const auto motion = motionStates(rec.states());
    double peak = 0;
    for (const auto& s : motion) {
      QCOMPARE(s.safetyMode, SafetyMode::kReduced);
      peak = std::max(peak, s.tcpSpeed.head<3>().norm());
    }
    const double limit = SimRobotOptions().reducedToolSpeed;
    qInfo("reduced mode: commanded 0.25 m/s, peak %.4f m/s (limit %.3f), duration %.3f s", peak, limit,
          observedDuration(motion));
    QVERIFY(peak <= limit + 1e-9);
    QVERIFY(peak > 0.9 * limit);
    QVERIFY((motion.back().T_base_tool.translation() - T1.translation()).norm() < 1e-6);
    robot.setReducedMode(false);
    QCOMPARE(robot.latestState()->safetyMode, SafetyMode::kNormal);
  }

  void fastForwardWhileWaited() {
    // Paced at 1x a 2-3 s move would take 2-3 s of wall time; waited for with fastForwardWaits it takes
    // only its ticks' computation, and the states are the ones the paced robot publishes.
    SimRobotOptions o;
    o.timeScale = 1;
    o.fastForwardWaits = true;
    SimRobot fast(o);
    QVERIFY(fast.connect().ok());
    Recorder rec(fast);
    const core::JointVector q0 = fast.latestState()->q;
    const core::JointVector q1 = moveTarget(q0);
    const double expected = core::planMoveJ(q0, q1, core::JointMotionLimits::uniform(1.0, 1.4)).durationS;
    QVERIFY(expected > 1.5);
    const auto t0 = std::chrono::steady_clock::now();
    QVERIFY(fast.moveJ(q1, 1.0, 1.4).ok());
    QVERIFY(fast.waitForMotion(30).ok());
    const double wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto motion = motionStates(rec.states());
    const double observed = observedDuration(motion);
    qInfo("fast-forward moveJ: %.3f s simulated in %.3f s wall (%.0fx)", observed, wallS, observed / wallS);
    QVERIFY2(wallS < 0.5 * expected, std::to_string(wallS).c_str());
    QVERIFY(std::abs(observed - expected) <= fast.statePeriodS() + 1e-9);
    QVERIFY((motion.back().q - q1).norm() < 1e-12);
    for (size_t i = 1; i < motion.size(); ++i)  // every tick, none skipped
      QVERIFY(std::abs(motion[i].time - motion[i - 1].time - fast.statePeriodS()) < 1e-9);
    // Not waited for: paced again (simulated time advances at about the wall clock).
    const double s0 = fast.simulatedTimeS();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double advanced = fast.simulatedTimeS() - s0;
    QVERIFY2(advanced < 1.0, std::to_string(advanced).c_str());
    // Faults still land on their simulated time: a protective stop 0.3 s into a waited-for move ends it.
    QVERIFY(fast.moveJ(q0, 1.0, 1.4).ok());
    fast.injectProtectiveStop(fast.simulatedTimeS() + 0.3, "test stop");
    const auto stopped = fast.waitForMotion(30);
    QVERIFY(!stopped.ok());
    QCOMPARE(stopped.error().code, core::ErrorCode::kDeviceError);
    QCOMPARE(fast.latestState()->safetyMode, SafetyMode::kProtectiveStop);
  }

  void tcpOffsetAndUnsubscribe() {
    SimRobot robot(fastOptions());
    QVERIFY(robot.connect().ok());
    Eigen::Isometry3d T_flange_camera = Eigen::Isometry3d::Identity();
    T_flange_camera.translation().z() = 0.10;
    const Eigen::Isometry3d flange = robot.latestState()->T_base_tool;
    QVERIFY(robot.setTcp(T_flange_camera).ok());
    QVERIFY(robot.tcp().isApprox(T_flange_camera));
    QVERIFY((robot.latestState()->T_base_tool.matrix() - (flange * T_flange_camera).matrix()).norm() < 1e-12);
    Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
    bad.linear() *= 2;
    QCOMPARE(robot.setTcp(bad).error().code, core::ErrorCode::kInvalidArgument);
    std::atomic<int> calls{0};
    const auto id = robot.subscribe([&](const RobotState&) { ++calls; });
    waitSimTime(robot, robot.simulatedTimeS() + 0.1);
    robot.unsubscribe(id);
    const int after = calls.load();
    QVERIFY(after > 0);
    waitSimTime(robot, robot.simulatedTimeS() + 0.1);
    QCOMPARE(calls.load(), after);
    QCOMPARE(robot.driver(), std::string("sim"));
    QVERIFY(robot.isSimulated());
    robot.disconnect();
    QCOMPARE(robot.status().state, devices::ConnectionState::kDisconnected);
  }
};

QTEST_GUILESS_MAIN(TestSimRobot)
#include "tst_sim_robot.moc"
