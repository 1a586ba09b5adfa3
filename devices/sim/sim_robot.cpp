#include "devices/sim/sim_robot.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace specscan::devices {

using core::ErrorCode;
using core::makeError;
using core::Result;

namespace {

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), format, a, b, c);
  return buf;
}

bool finitePose(const Eigen::Isometry3d& T) {
  return T.matrix().allFinite();
}

bool rigid(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return finitePose(T) && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
         R.determinant() > 0;
}

bool positiveFinite(double x) {
  return std::isfinite(x) && x > 0;
}

}  // namespace

struct SimRobot::Motion {
  enum class Kind { kJoint, kLinear };
  Kind kind = Kind::kJoint;
  // Joint moves: the joint profile. Linear moves: a two-"joint" profile over (path length m, rotation rad)
  // so that planMoveJ's synchronised trapezoid times translation and rotation together.
  core::MoveJProfile profile;
  int lead = 0;              // profile index with the largest change
  double leadDelta = 0;      // signed change of that index (rad or m)
  double peakLeadSpeed = 0;  // rad/s or m/s at full scaling
  double reducedLimit = 0;   // rad/s or m/s in reduced mode
  double stopDecel = 0;      // 1/s^2, normalised deceleration of a stop
  Eigen::Vector3d pFrom = Eigen::Vector3d::Zero(), pTo = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rFrom = Eigen::Quaterniond::Identity(), rTo = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rotationAxis = Eigen::Vector3d::UnitZ();  // base frame
  double rotationAngle = 0;
  // Progress.
  double tau = 0;   // profile time
  double s = 0;     // normalised progress
  double rate = 0;  // ds/dt in simulated time
  bool stopping = false;
  MotionStopReason stopReason = MotionStopReason::kNone;
  std::string stopMessage;

  double profileRate(double t) const {
    if (leadDelta == 0) return 0;
    return profile.velocityAt(t)[lead] / leadDelta;
  }
};

SimRobot::SimRobot(SimRobotOptions options)
    : options_(std::move(options)),
      periodS_(options_.model == core::UrModel::kUr3e ? 1.0 / 500.0 : 1.0 / 125.0),
      kinematics_(options_.model, options_.T_flange_tool) {
  assert(positiveFinite(options_.timeScale));
  status_ = {ConnectionState::kDisconnected, "not connected", "connect the robot"};
  state_.q = options_.qInitial;
  state_.T_base_tool = kinematics_.forwardTool(state_.q);
  state_.robotMode = RobotMode::kRunning;
  state_.safetyMode = SafetyMode::kNormal;
  state_.remoteControl = true;
  historyCapacity_ = static_cast<std::size_t>(std::max(1.0, options_.historyDurationS / periodS_)) + 2;
}

SimRobot::~SimRobot() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::string SimRobot::name() const {
  return options_.name;
}

Result<void> SimRobot::connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!started_) {
    started_ = true;
    state_.time = 0;
    haveState_ = true;
    recordLocked();
    thread_ = std::thread(&SimRobot::run, this);
    threadId_ = thread_.get_id();
  }
  connected_ = true;
  status_ = {ConnectionState::kConnected, "", ""};
  return {};
}

void SimRobot::disconnect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (connected_) applyDisconnectLocked("disconnected by the application", false);
}

DeviceStatus SimRobot::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

Result<RobotState> SimRobot::latestState() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!connected_) return makeError(ErrorCode::kDeviceError, "robot state unavailable: not connected");
  if (!haveState_)
    return makeError(ErrorCode::kDeviceError, "robot state unavailable: no state received yet");
  return state_;
}

Robot::SubscriptionId SimRobot::subscribe(StateCallback callback) {
  std::lock_guard<std::mutex> lock(subscribersMutex_);
  const SubscriptionId id = nextId_++;
  subscribers_.emplace_back(id, std::make_shared<StateCallback>(std::move(callback)));
  return id;
}

void SimRobot::unsubscribe(SubscriptionId id) {
  std::thread::id worker;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    worker = threadId_;
  }
  auto erase = [&] {
    std::lock_guard<std::mutex> lock(subscribersMutex_);
    subscribers_.erase(std::remove_if(subscribers_.begin(), subscribers_.end(),
                                      [id](const auto& entry) { return entry.first == id; }),
                       subscribers_.end());
  };
  if (std::this_thread::get_id() == worker) {
    erase();  // inside a callback: the delivery in progress holds publishMutex_
  } else {
    std::lock_guard<std::mutex> publishing(publishMutex_);
    erase();
  }
}

bool SimRobot::busyLocked() const {
  return pending_ != nullptr || motion_ != nullptr;
}

bool SimRobot::racingLocked() const {
  // Also after the motion ended until its final state was delivered (finished_ < ended_): waiters wake then.
  return options_.fastForwardWaits && waiters_ > 0 && (busyLocked() || finished_ != ended_);
}

Result<void> SimRobot::checkCommandableLocked() const {
  if (!connected_) {
    return makeError(
        ErrorCode::kDeviceError,
        "robot not connected" + (status_.reason.empty() ? std::string() : ": " + status_.reason));
  }
  if (!safetyModeAllowsMotion(state_.safetyMode)) {
    std::string message = std::string("robot is in ") + safetyModeName(state_.safetyMode);
    if (state_.safetyMode == SafetyMode::kProtectiveStop) {
      message += " (" + protectiveStopReason_ + "); remove the cause and call unlockProtectiveStop()";
    }
    return makeError(ErrorCode::kDeviceError, message);
  }
  if (busyLocked()) {
    return makeError(ErrorCode::kDeviceError,
                     "a motion is in progress; wait for it or stop() it before the next command");
  }
  return {};
}

Result<void> SimRobot::moveJ(const JointVector& q, double v, double a) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto ok = checkCommandableLocked(); !ok) return std::move(ok).withContext("moveJ");
  if (!positiveFinite(v) || !positiveFinite(a)) {
    return makeError(ErrorCode::kInvalidArgument,
                     fmt("moveJ: speed %g rad/s and acceleration %g rad/s^2 must "
                         "be positive and finite",
                         v, a));
  }
  if (!q.allFinite()) return makeError(ErrorCode::kInvalidArgument, "moveJ: target joints are not finite");
  const auto& limits = kinematics_.limits();
  for (int i = 0; i < 6; ++i) {
    if (q[i] < limits.minPosition[i] - 1e-12 || q[i] > limits.maxPosition[i] + 1e-12) {
      return makeError(ErrorCode::kInvalidArgument,
                       "moveJ: joint " + std::to_string(i + 1) +
                           fmt(" target %.4f rad outside its limits [%.4f, %.4f] rad", q[i],
                               limits.minPosition[i], limits.maxPosition[i]));
    }
  }
  auto m = std::make_unique<Motion>();
  m->kind = Motion::Kind::kJoint;
  core::JointMotionLimits jl = core::JointMotionLimits::uniform(v, a);
  jl.maxVelocity = jl.maxVelocity.cwiseMin(limits.maxVelocity);  // the controller caps at the joint maximum
  m->profile = core::planMoveJ(state_.q, q, jl);
  const JointVector delta = q - state_.q;
  delta.cwiseAbs().maxCoeff(&m->lead);
  m->leadDelta = delta[m->lead];
  m->peakLeadSpeed = m->profile.peakRate * std::abs(m->leadDelta);
  m->reducedLimit = options_.reducedJointSpeed;
  m->stopDecel = std::abs(m->leadDelta) > 0
                     ? std::max(m->profile.accelRate, options_.stopJointDeceleration / std::abs(m->leadDelta))
                     : 1;
  pending_ = std::move(m);
  ++commanded_;
  stopRequested_.store(false);
  return {};
}

Result<void> SimRobot::moveL(const Eigen::Isometry3d& T_base_tool, double v, double a) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto ok = checkCommandableLocked(); !ok) return std::move(ok).withContext("moveL");
  if (!positiveFinite(v) || !positiveFinite(a)) {
    return makeError(ErrorCode::kInvalidArgument,
                     fmt("moveL: speed %g m/s and acceleration %g m/s^2 must be positive and finite", v, a));
  }
  if (!rigid(T_base_tool)) {
    return makeError(ErrorCode::kInvalidArgument, "moveL: target is not a finite rigid transform");
  }
  const Eigen::Isometry3d T_from = state_.T_base_tool;
  auto target = kinematics_.nearestInverseTool(T_base_tool, state_.q);
  if (!target) return Result<void>(target.error()).withContext("moveL target");
  const core::LinearMoveCheck check = kinematics_.checkLinearMove(T_from, T_base_tool, state_.q);
  if (!check.ok()) {
    const core::LinearMoveFailure& f = *check.failure;
    const ErrorCode code =
        f.fault == core::LinearMoveFault::kUnreachable ? ErrorCode::kNotFound : ErrorCode::kInvalidArgument;
    return makeError(code, "moveL: path not executable " + fmt("at %.1f %% of the way", 100 * f.fraction) +
                               " (" + core::linearMoveFaultName(f.fault) + "): " + f.message);
  }
  auto m = std::make_unique<Motion>();
  m->kind = Motion::Kind::kLinear;
  m->pFrom = T_from.translation();
  m->pTo = T_base_tool.translation();
  m->rFrom = Eigen::Quaterniond(T_from.linear()).normalized();
  m->rTo = Eigen::Quaterniond(T_base_tool.linear()).normalized();
  const Eigen::AngleAxisd delta(Eigen::Matrix3d(T_base_tool.linear() * T_from.linear().transpose()));
  m->rotationAngle = core::rotationDistanceRad(T_from.linear(), T_base_tool.linear());
  m->rotationAxis = delta.axis();
  const double length = (m->pTo - m->pFrom).norm();
  JointVector to = JointVector::Zero();
  to[0] = length;
  to[1] = m->rotationAngle;
  core::JointMotionLimits limits = core::JointMotionLimits::uniform(1, 1);
  limits.maxVelocity[0] = v;
  limits.maxAcceleration[0] = a;
  limits.maxVelocity[1] = options_.toolRotationSpeed;
  limits.maxAcceleration[1] = options_.toolRotationAcceleration;
  m->profile = core::planMoveJ(JointVector::Zero(), to, limits);
  m->lead = length > 0 ? 0 : 1;
  m->leadDelta = to[m->lead];
  m->peakLeadSpeed = length > 0 ? m->profile.peakRate * length : 0;  // reduced mode limits the tool speed
  m->reducedLimit = options_.reducedToolSpeed;
  double stopDecel = m->profile.accelRate;
  if (length > 0)
    stopDecel = std::max(stopDecel, options_.stopToolDeceleration / length);
  else if (m->rotationAngle > 0)
    stopDecel = std::max(stopDecel, 2 * options_.toolRotationAcceleration / m->rotationAngle);
  m->stopDecel = stopDecel > 0 ? stopDecel : 1;
  pending_ = std::move(m);
  ++commanded_;
  stopRequested_.store(false);
  return {};
}

Result<void> SimRobot::waitForMotion(double timeoutS) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t target = commanded_;
  const auto timeout = std::chrono::duration<double>(std::max(0.0, timeoutS));
  ++waiters_;
  if (options_.fastForwardWaits) wake_.notify_all();  // stop pacing: the motion runs to its end at once
  const bool done = motionDone_.wait_for(lock, timeout, [&] { return finished_ >= target; });
  --waiters_;
  if (!done) return makeError(ErrorCode::kTimeout, fmt("motion still running after %.3f s", timeoutS));
  return lastOutcome_;
}

void SimRobot::stop() {
  stopRequested_.store(true);
}

Result<void> SimRobot::setSpeedScaling(double fraction) {
  if (!(std::isfinite(fraction) && fraction > 0 && fraction <= 1)) {
    return makeError(ErrorCode::kInvalidArgument, fmt("speed scaling %g outside (0, 1]", fraction));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!connected_) return makeError(ErrorCode::kDeviceError, "setSpeedScaling: robot not connected");
  speedSlider_ = fraction;
  return {};
}

Result<void> SimRobot::setTcp(const Eigen::Isometry3d& T_flange_tool) {
  if (!rigid(T_flange_tool))
    return makeError(ErrorCode::kInvalidArgument, "setTcp: not a finite rigid transform");
  std::lock_guard<std::mutex> lock(mutex_);
  if (!connected_) return makeError(ErrorCode::kDeviceError, "setTcp: robot not connected");
  if (busyLocked()) return makeError(ErrorCode::kDeviceError, "setTcp: a motion is in progress");
  kinematics_.setToolTransform(T_flange_tool);
  state_.T_base_tool = kinematics_.forwardTool(state_.q);
  return {};
}

Eigen::Isometry3d SimRobot::tcp() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return kinematics_.T_flange_tool();
}

Result<void> SimRobot::unlockProtectiveStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!connected_) return makeError(ErrorCode::kDeviceError, "unlockProtectiveStop: robot not connected");
  if (state_.safetyMode == SafetyMode::kProtectiveStop) {
    state_.safetyMode = reduced_ ? SafetyMode::kReduced : SafetyMode::kNormal;
    protectiveStopReason_.clear();
  }
  return {};
}

double SimRobot::simulatedTimeS() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<double>(tick_) * periodS_;
}

Result<Eigen::Isometry3d> SimRobot::T_base_tool(double atTimeS) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (history_.empty() || !(atTimeS >= history_.front().time - 1e-12) ||
      atTimeS > history_.back().time + 1e-12) {
    return makeError(
        ErrorCode::kNotFound,
        fmt("no recorded robot pose at simulated time %.6f s (history covers [%.6f, %.6f] s)", atTimeS,
            history_.empty() ? 0.0 : history_.front().time, history_.empty() ? 0.0 : history_.back().time));
  }
  auto it = std::upper_bound(history_.begin(), history_.end(), atTimeS,
                             [](double t, const Sample& s) { return t < s.time; });
  if (it == history_.end()) --it;
  if (it == history_.begin()) ++it;
  if (it == history_.end()) {  // a single sample
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = history_.front().rotation.toRotationMatrix();
    T.translation() = history_.front().position;
    return T;
  }
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  const double f = std::clamp((atTimeS - a.time) / (b.time - a.time), 0.0, 1.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = a.rotation.slerp(f, b.rotation).toRotationMatrix();
  T.translation() = a.position + f * (b.position - a.position);
  return T;
}

Result<JointVector> SimRobot::jointsAt(double atTimeS) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (history_.empty() || !(atTimeS >= history_.front().time - 1e-12) ||
      atTimeS > history_.back().time + 1e-12) {
    return makeError(ErrorCode::kNotFound, fmt("no recorded robot joints at simulated time %.6f s", atTimeS));
  }
  auto it = std::upper_bound(history_.begin(), history_.end(), atTimeS,
                             [](double t, const Sample& s) { return t < s.time; });
  if (it == history_.end()) --it;
  if (it == history_.begin()) return history_.front().q;
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  const double f = std::clamp((atTimeS - a.time) / (b.time - a.time), 0.0, 1.0);
  return JointVector(a.q + f * (b.q - a.q));
}

core::UrKinematics SimRobot::kinematics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return kinematics_;
}

void SimRobot::injectProtectiveStop(double atTimeS, const std::string& reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  protectiveStopReason_ = reason;
  if (atTimeS <= static_cast<double>(tick_) * periodS_) {
    applyProtectiveStopLocked(reason);
  } else {
    protectiveStopAt_ = atTimeS;
  }
}

void SimRobot::injectDisconnect(double atTimeS) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (atTimeS <= static_cast<double>(tick_) * periodS_) {
    if (connected_) applyDisconnectLocked("connection to the controller lost (injected)", true);
  } else {
    disconnectAt_ = atTimeS;
  }
}

void SimRobot::setReducedMode(bool reduced) {
  std::lock_guard<std::mutex> lock(mutex_);
  reduced_ = reduced;
  if (state_.safetyMode == SafetyMode::kNormal || state_.safetyMode == SafetyMode::kReduced) {
    state_.safetyMode = reduced ? SafetyMode::kReduced : SafetyMode::kNormal;
  }
}

void SimRobot::applyProtectiveStopLocked(const std::string& reason) {
  protectiveStopAt_ = -1;
  protectiveStopReason_ = reason;
  state_.safetyMode = SafetyMode::kProtectiveStop;
  const double now = static_cast<double>(tick_) * periodS_;
  const std::string message = fmt("protective stop at t = %.3f s: ", now) + reason;
  if (motion_)
    beginStopLocked(MotionStopReason::kProtectiveStop, message);
  else if (pending_)
    finishMotionLocked(MotionStopReason::kProtectiveStop, message);
}

void SimRobot::applyDisconnectLocked(const std::string& reason, bool fault) {
  disconnectAt_ = -1;
  connected_ = false;
  status_ = {fault ? ConnectionState::kFault : ConnectionState::kDisconnected, reason,
             fault ? "check the robot's network cable and controller, then reconnect" : "connect the robot"};
  const double now = static_cast<double>(tick_) * periodS_;
  const std::string message = fmt("connection lost at t = %.3f s: ", now) + reason;
  if (motion_)
    beginStopLocked(MotionStopReason::kDisconnected, message);
  else if (pending_)
    finishMotionLocked(MotionStopReason::kDisconnected, message);
}

double SimRobot::effectiveScalingLocked() const {
  double scale = speedSlider_;
  if (reduced_ && motion_ && motion_->peakLeadSpeed * scale > motion_->reducedLimit) {
    scale = motion_->reducedLimit / motion_->peakLeadSpeed;
  }
  return scale;
}

void SimRobot::beginStopLocked(MotionStopReason reason, const std::string& message) {
  if (!motion_ || motion_->stopping) return;  // the first reason wins
  Motion& m = *motion_;
  m.stopping = true;
  m.stopReason = reason;
  m.stopMessage = message;
  if (m.rate <= 0) finishMotionLocked(reason, message);
}

void SimRobot::finishMotionLocked(MotionStopReason reason, std::string message) {
  motion_.reset();
  pending_.reset();
  ++ended_;  // finished_ follows once the final state has been published (run())
  switch (reason) {
    case MotionStopReason::kCompleted:
    case MotionStopReason::kNone:
      lastOutcome_ = {};
      break;
    case MotionStopReason::kStopRequested:
      lastOutcome_ = makeError(ErrorCode::kCancelled, message);
      break;
    default:
      lastOutcome_ = makeError(ErrorCode::kDeviceError, message);
      break;
  }
  state_.stopReason = reason;
  state_.stopMessage = reason == MotionStopReason::kCompleted ? std::string() : message;
  state_.moving = false;
  state_.qd.setZero();
  state_.tcpSpeed.setZero();
}

void SimRobot::recordLocked() {
  history_.push_back({state_.time, state_.q, state_.T_base_tool.translation(),
                      Eigen::Quaterniond(state_.T_base_tool.linear())});
  while (history_.size() > historyCapacity_) history_.pop_front();
}

void SimRobot::tickLocked(double now) {
  const double dt = periodS_;
  state_.time = now;
  if (disconnectAt_ >= 0 && now >= disconnectAt_ - 1e-12 && connected_) {
    applyDisconnectLocked("connection to the controller lost (injected)", true);
  }
  if (protectiveStopAt_ >= 0 && now >= protectiveStopAt_ - 1e-12)
    applyProtectiveStopLocked(protectiveStopReason_);
  if (stopRequested_.exchange(false)) {
    if (motion_)
      beginStopLocked(MotionStopReason::kStopRequested, fmt("stopped by stop() at t = %.3f s", now));
    else if (pending_)
      finishMotionLocked(MotionStopReason::kStopRequested, fmt("stopped by stop() at t = %.3f s", now));
  }

  const JointVector qBefore = state_.q;
  const Eigen::Isometry3d T_before = state_.T_base_tool;
  bool moved = false;
  if (motion_) {
    Motion& m = *motion_;
    const double scale = effectiveScalingLocked();
    bool completed = false;
    bool halted = false;
    if (!m.stopping) {
      m.tau += dt * scale;
      if (m.tau >= m.profile.durationS) {
        m.s = 1;
        m.rate = 0;
        completed = true;
      } else {
        m.s = m.profile.progressAt(m.tau);
        m.rate = m.profileRate(m.tau) * scale;
      }
      state_.speedScaling = scale;
    } else {
      // Stopping ramp in simulated time, independent of the slider: the brakes do not slow down.
      const double next = m.rate - m.stopDecel * dt;
      if (next <= 0) {
        m.s += m.rate * m.rate / (2 * m.stopDecel);
        m.rate = 0;
        halted = true;
      } else {
        m.s += 0.5 * (m.rate + next) * dt;
        m.rate = next;
      }
      m.s = std::min(m.s, 1.0);
    }
    bool fault = false;
    std::string faultMessage;
    if (m.kind == Motion::Kind::kJoint) {
      state_.q =
          completed ? m.profile.to : JointVector(m.profile.from + m.s * (m.profile.to - m.profile.from));
      state_.qd = m.rate * (m.profile.to - m.profile.from);
      state_.T_base_tool = kinematics_.forwardTool(state_.q);
      state_.tcpSpeed.head<3>() = (state_.T_base_tool.translation() - T_before.translation()) / dt;
      const Eigen::AngleAxisd w(Eigen::Matrix3d(state_.T_base_tool.linear() * T_before.linear().transpose()));
      state_.tcpSpeed.tail<3>() = w.axis() * (w.angle() / dt);
    } else {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = m.pFrom + m.s * (m.pTo - m.pFrom);
      T.linear() = m.rFrom.slerp(m.s, m.rTo).toRotationMatrix();
      auto ik = kinematics_.nearestInverseTool(T, state_.q);
      if (!ik) {
        fault = true;
        faultMessage = fmt("moveL: no inverse kinematics at t = %.3f s: ", now) + ik.error().message;
      } else if ((ik->q - state_.q).cwiseAbs().maxCoeff() > 0.2) {
        fault = true;
        faultMessage =
            fmt("moveL: joint jump of %.3f rad at t = %.3f s", (ik->q - state_.q).cwiseAbs().maxCoeff(), now);
      } else {
        state_.q = ik->q;
        state_.qd = (state_.q - qBefore) / dt;
        state_.T_base_tool = kinematics_.forwardTool(state_.q);
        state_.tcpSpeed.head<3>() = m.rate * (m.pTo - m.pFrom);
        state_.tcpSpeed.tail<3>() = m.rate * m.rotationAngle * m.rotationAxis;
      }
    }
    moved = true;
    state_.moving = true;
    if (fault) {
      finishMotionLocked(MotionStopReason::kFault, faultMessage);
    } else if (completed) {
      finishMotionLocked(MotionStopReason::kCompleted, "");
    } else if (halted) {
      finishMotionLocked(m.stopReason, m.stopMessage);
    }
  }
  if (!motion_ && pending_) {
    // A new motion shows its start state (moving, not yet advanced) on the tick it starts.
    motion_ = std::move(pending_);
    state_.moving = true;
    state_.stopReason = MotionStopReason::kNone;
    state_.stopMessage.clear();
    state_.qd.setZero();
    state_.tcpSpeed.setZero();
    moved = true;
  }
  if (!moved) {
    state_.qd.setZero();
    state_.tcpSpeed.setZero();
    state_.speedScaling = speedSlider_;
  }
  recordLocked();
}

void SimRobot::run() {
  using Clock = std::chrono::steady_clock;
  auto wallStart = Clock::now();
  std::int64_t paced = 0;
  const double wallPeriod = periodS_ / options_.timeScale;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!quit_) {
    const auto due = wallStart + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                     static_cast<double>(paced + 1) * wallPeriod));
    if (wake_.wait_until(lock, due, [&] { return quit_ || racingLocked(); }) && quit_) break;
    const auto nowWall = Clock::now();
    if (racingLocked() || nowWall - due > std::chrono::milliseconds(100)) {
      // Fast-forwarding a waited-for motion, or far behind (loaded machine): pacing restarts from now.
      wallStart = nowWall;
      paced = 0;
    } else {
      ++paced;
    }
    ++tick_;
    tickLocked(static_cast<double>(tick_) * periodS_);
    const bool publish = connected_;
    const std::uint64_t ended = ended_;
    RobotState state = state_;
    lock.unlock();
    if (publish) {
      std::lock_guard<std::mutex> publishing(publishMutex_);
      std::vector<std::shared_ptr<StateCallback>> callbacks;
      {
        std::lock_guard<std::mutex> subs(subscribersMutex_);
        callbacks.reserve(subscribers_.size());
        for (const auto& entry : subscribers_) callbacks.push_back(entry.second);
      }
      for (const auto& cb : callbacks) (*cb)(state);
    }
    lock.lock();
    if (finished_ != ended) {  // waiters wake after subscribers have seen the final state
      finished_ = ended;
      motionDone_.notify_all();
    }
  }
}

}  // namespace specscan::devices
