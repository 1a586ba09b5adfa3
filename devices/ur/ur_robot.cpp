#include "devices/ur/ur_robot.h"

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <random>

#include "core/common/log.h"
#include "devices/net/tcp_socket.h"
#include "devices/ur/dashboard_client.h"
#include "devices/ur/rtde_client.h"
#include "devices/ur/ur_control_script.h"

namespace specscan::devices::ur {

namespace {

using core::Error;
using core::ErrorCode;
using core::makeError;
using core::Result;

std::string fmt(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  return buf;
}

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0;
}

bool rigid(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0;
}

std::array<double, 6> poseVector(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(T.linear()));
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  const Eigen::Vector3d p = T.translation();
  return {p.x(), p.y(), p.z(), r.x(), r.y(), r.z()};
}

Eigen::Isometry3d poseFromVector(const std::array<double, 6>& v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  const Eigen::Vector3d r(v[3], v[4], v[5]);
  const double angle = r.norm();
  if (angle > 1e-12) T.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  return T;
}

std::vector<std::string> outputNames() {
  std::vector<std::string> names = {
      "timestamp",   "actual_q",      "actual_qd",     "actual_TCP_pose",   "actual_TCP_speed",  "robot_mode",
      "safety_mode", "runtime_state", "speed_scaling", "robot_status_bits", "safety_status_bits"};
  for (const std::string& n : controlOutputNames()) names.push_back(n);
  return names;
}

std::vector<std::string> inputNames() {
  std::vector<std::string> names = controlInputNames();
  names.push_back("speed_slider_mask");
  names.push_back("speed_slider_fraction");
  return names;
}

RobotMode toRobotMode(std::int32_t v) {
  if (v < -1 || v > 8) return RobotMode::kNoController;
  return static_cast<RobotMode>(v);
}

SafetyMode toSafetyMode(std::int32_t v) {
  if (v < 1 || v > 13) return SafetyMode::kUndefinedSafetyMode;
  return static_cast<SafetyMode>(v);
}

constexpr std::uint32_t kRuntimePlaying = 2;

}  // namespace

/// One register command.
struct UrRobot::Command {
  UrCommandType type = UrCommandType::kNone;
  std::int32_t id = 0;
  std::array<double, 6> target{};
  double v = 0;
  double a = 0;
};

UrRobot::UrRobot(UrRobotOptions options)
    : options_(std::move(options)), kinematics_(options_.model, options_.T_flange_tool) {
  RtdeClientOptions ro;
  ro.host = options_.host;
  ro.port = options_.rtdePort;
  ro.frequencyHz = options_.frequencyHz;
  ro.connectTimeoutS = options_.connectTimeoutS;
  ro.replyTimeoutS = options_.replyTimeoutS;
  ro.dataTimeoutS = options_.dataTimeoutS;
  ro.outputs = outputNames();
  ro.inputs = {inputNames()};
  rtde_ = std::make_unique<RtdeClient>(ro);
  rtde_->setCallbacks([this](const RtdeDataPackage& d) { onData(d); },
                      [this](const RtdeTextMessage& m) {
                        if (m.level <= RtdeMessageLevel::kError)
                          core::logWarning(options_.name + ": controller says: " + m.message);
                      },
                      [this](const Error& e) { onFailure(e); });
  if (options_.dashboardPort > 0) {
    DashboardClientOptions d;
    d.host = options_.host;
    d.port = options_.dashboardPort;
    d.connectTimeoutS = options_.connectTimeoutS;
    d.replyTimeoutS = options_.replyTimeoutS;
    d.pollPeriodS = options_.dashboardPollPeriodS;
    dashboard_ = std::make_unique<DashboardClient>(d);
  }
  state_.robotMode = RobotMode::kDisconnected;
  status_.state = ConnectionState::kDisconnected;
  status_.reason = "not connected yet";
  status_.nextStep = "connect the robot";
  std::random_device rd;
  nextCommandId_ = 1 + static_cast<std::int32_t>(rd() % 1000);
}

UrRobot::~UrRobot() {
  disconnect();
}

double UrRobot::statePeriodS() const {
  const double hz = rtde_->isStreaming() ? rtde_->frequencyHz() : 0;
  if (hz > 0) return 1.0 / hz;
  return options_.model == core::UrModel::kUr3e ? 1.0 / kRtdeESeriesMaxFrequency : 1.0 / kRtdeCb3MaxFrequency;
}

UrControlVersion UrRobot::controllerVersion() const {
  return rtde_->controllerVersion();
}

int UrRobot::rtdeProtocolVersion() const {
  return rtde_->protocolVersion();
}

DeviceStatus UrRobot::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

// ---- connection -------------------------------------------------------------------------------------------

Result<void> UrRobot::connect() {
  if (options_.host.empty()) return makeError(ErrorCode::kInvalidArgument, "UR robot: no controller address");
  disconnect();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    wantConnected_ = true;
    streamLost_ = false;
    status_ = {ConnectionState::kConnecting, "connecting to " + options_.host, ""};
  }
  auto ok = connectOnce();
  if (!ok) {
    rtde_->disconnect();
    if (dashboard_) dashboard_->disconnect();
    std::lock_guard<std::mutex> lock(mutex_);
    wantConnected_ = false;
    streamLost_ = false;
    status_ = {ConnectionState::kFault, ok.error().toString(),
               "check the controller's network cable, that it is powered and in remote control"};
    return std::move(ok).withContext("connecting to the UR controller at " + options_.host);
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = false;
  }
  supervisor_ = std::thread([this] { supervise(); });
  return {};
}

Result<void> UrRobot::connectOnce() {
  bool remote = true;
  if (dashboard_) {
    if (auto ok = dashboard_->connect(); !ok) return std::move(ok).withContext("Dashboard server");
    if (options_.powerOnAtConnect) {
      if (auto ok = dashboard_->powerOnAndReleaseBrakes(options_.powerOnTimeoutS); !ok)
        return std::move(ok).withContext("power on and brake release");
    }
    auto version = dashboard_->polyscopeVersion();
    if (version && version->isESeries() && version->atLeast(5, 6)) {
      auto r = dashboard_->isInRemoteControl();
      if (!r) return std::move(r.error()).withContext("asking for remote control");
      remote = *r;
      if (!remote) {
        return makeError(ErrorCode::kDeviceError,
                         "the controller is in local control; switch PolyScope to remote control");
      }
    }
  }
  if (auto ok = rtde_->connect(); !ok) return ok;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_.remoteControl = remote;
  }
  // A known command id before the program starts: the program only acts on changes of it.
  {
    std::lock_guard<std::mutex> lock(commandMutex_);
    inputs_.clear();
  }
  Command reset;
  reset.id = 0;
  if (auto ok = sendCommand(reset); !ok) return std::move(ok).withContext("resetting the command registers");
  if (auto ok = uploadScript(); !ok) return ok;
  // The TCP offset the driver uses for poses (the controller forgets a set_tcp with the program).
  Command tcp;
  tcp.type = UrCommandType::kSetTcp;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tcp.target = poseVector(kinematics_.T_flange_tool());
    tcp.id = nextCommandId_++;
  }
  if (auto ok = sendCommand(tcp); !ok) return std::move(ok).withContext("setting the TCP offset");
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool accepted = changed_.wait_for(lock, std::chrono::duration<double>(options_.replyTimeoutS), [&] {
      return lastAcceptedId_ >= tcp.id || !rtde_->isStreaming();
    });
    if (!accepted || lastAcceptedId_ < tcp.id) {
      return makeError(ErrorCode::kTimeout, "the control program did not accept set_tcp within " +
                                                fmt("%.2f s", options_.replyTimeoutS));
    }
    status_ = {ConnectionState::kConnected, "", ""};
  }
  connections_.fetch_add(1);
  core::logInfo(options_.name + ": connected to " + options_.host + " (controller " +
                rtde_->controllerVersion().toString() + ", RTDE v" +
                std::to_string(rtde_->protocolVersion()) + fmt(", %.0f Hz)", rtde_->frequencyHz()));
  return {};
}

Result<void> UrRobot::uploadScript() {
  std::int32_t token = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::random_device rd;
    do {
      token = static_cast<std::int32_t>(rd() & 0x7fffffff);
    } while (token == 0 || token == sessionToken_);
    sessionToken_ = token;
    scriptRunning_ = false;
  }
  auto socket = std::make_unique<net::TcpSocket>();
  if (auto ok = socket->connect(options_.host, options_.secondaryPort, options_.connectTimeoutS); !ok)
    return std::move(ok).withContext("uploading the control program (secondary interface)");
  if (auto ok = socket->sendAll(controlScript(token), options_.replyTimeoutS); !ok)
    return std::move(ok).withContext("uploading the control program (secondary interface)");
  secondary_ = std::move(socket);  // closing at once could reset the connection before the controller reads
  std::unique_lock<std::mutex> lock(mutex_);
  const bool started = changed_.wait_for(lock, std::chrono::duration<double>(options_.scriptStartTimeoutS),
                                         [&] { return scriptRunning_ || !rtde_->isStreaming(); });
  if (!started || !scriptRunning_) {
    return makeError(ErrorCode::kTimeout,
                     "the control program did not start within " +
                         fmt("%.2f s", options_.scriptStartTimeoutS) +
                         " (is the arm powered on, brakes released, in remote control and not in a safety "
                         "stop?)");
  }
  return {};
}

void UrRobot::disconnect() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    wantConnected_ = false;
    quit_ = true;
    changed_.notify_all();
  }
  if (supervisor_.joinable()) supervisor_.join();
  rtde_->disconnect();
  if (dashboard_) dashboard_->disconnect();
  secondary_.reset();
  std::lock_guard<std::mutex> lock(mutex_);
  if (motionActive_) finishMotionLocked(MotionStopReason::kDisconnected, "disconnect() was called");
  finished_ = commanded_;
  changed_.notify_all();
  haveState_ = false;
  scriptRunning_ = false;
  status_ = {ConnectionState::kDisconnected, "disconnected", "connect the robot"};
}

void UrRobot::onFailure(const Error& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  streamLost_ = true;
  scriptRunning_ = false;
  if (motionActive_) finishMotionLocked(MotionStopReason::kDisconnected, "connection lost: " + error.message);
  finished_ = commanded_;
  if (status_.state == ConnectionState::kConnected) {
    status_ = {ConnectionState::kReconnecting, error.toString(), "reconnecting; check the network cable"};
  }
  changed_.notify_all();
}

void UrRobot::supervise() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!quit_) {
    changed_.wait_for(lock, std::chrono::milliseconds(20),
                      [&] { return quit_ || streamLost_ || stopRequested_.load(); });
    if (quit_) break;
    if (stopRequested_.exchange(false)) {
      if (motionActive_ && stopId_ == 0) {
        Command c;
        c.type = UrCommandType::kStop;
        c.id = nextCommandId_++;
        stopId_ = c.id;
        lock.unlock();
        if (auto ok = sendCommand(c); !ok)
          core::logWarning(options_.name + ": stop: " + ok.error().toString());
        lock.lock();
      }
      continue;
    }
    if (secondary_ && !streamLost_) {
      lock.unlock();
      secondary_->discardInput();
      lock.lock();
    }
    if (!streamLost_ || !wantConnected_) continue;
    // Reconnect with back-off.
    streamLost_ = false;
    std::string lastError = status_.reason;
    status_ = {ConnectionState::kReconnecting, lastError, "reconnecting; check the network cable"};
    double delay = options_.reconnectInitialDelayS;
    int attempts = 0;
    lock.unlock();
    rtde_->disconnect();
    lock.lock();
    while (!quit_ && wantConnected_) {
      changed_.wait_for(lock, std::chrono::duration<double>(delay), [&] { return quit_; });
      if (quit_) break;
      lock.unlock();
      auto ok = connectOnce();
      if (!ok) rtde_->disconnect();
      lock.lock();
      if (ok) {
        core::logInfo(options_.name + ": reconnected after " + std::to_string(attempts + 1) + " attempt(s)");
        streamLost_ = false;
        break;
      }
      ++attempts;
      lastError = ok.error().toString();
      streamLost_ = false;
      core::logWarning(options_.name + ": reconnect attempt " + std::to_string(attempts) +
                       " failed: " + lastError);
      if (options_.maxReconnectAttempts > 0 && attempts >= options_.maxReconnectAttempts) {
        status_ = {ConnectionState::kFault,
                   "gave up reconnecting after " + std::to_string(attempts) + " attempts: " + lastError,
                   "check the controller and call connect()"};
        wantConnected_ = false;
        break;
      }
      status_ = {ConnectionState::kReconnecting, lastError, "reconnecting; check the network cable"};
      delay = std::min(delay * 2, options_.reconnectMaxDelayS);
    }
  }
}

// ---- state stream -----------------------------------------------------------------------------------------

void UrRobot::onData(const RtdeDataPackage& data) {
  const RtdeRecipe& recipe = rtde_->outputRecipe();
  auto field = [&](const char* name) -> const RtdeValue* {
    const int i = recipe.indexOf(name);
    return i >= 0 && static_cast<std::size_t>(i) < data.values.size()
               ? &data.values[static_cast<std::size_t>(i)]
               : nullptr;
  };
  auto vec6 = [&](const char* name) {
    const RtdeValue* v = field(name);
    const auto* a = v ? std::get_if<std::array<double, 6>>(v) : nullptr;
    return a ? *a : std::array<double, 6>{};
  };
  auto i32 = [&](const char* name) {
    const RtdeValue* v = field(name);
    const auto* a = v ? std::get_if<std::int32_t>(v) : nullptr;
    return a ? *a : 0;
  };
  auto u32 = [&](const char* name) {
    const RtdeValue* v = field(name);
    const auto* a = v ? std::get_if<std::uint32_t>(v) : nullptr;
    return a ? *a : 0u;
  };
  auto f64 = [&](const char* name) {
    const RtdeValue* v = field(name);
    const auto* a = v ? std::get_if<double>(v) : nullptr;
    return a ? *a : 0.0;
  };
  const std::string regAccepted = "output_int_register_" + std::to_string(kRegAcceptedId);
  const std::string regState = "output_int_register_" + std::to_string(kRegState);
  const std::string regToken = "output_int_register_" + std::to_string(kRegSessionToken);

  RobotState snapshot;
  std::uint64_t endedTarget = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    readerThreadId_ = std::this_thread::get_id();
    state_.time = f64("timestamp");
    const auto q = vec6("actual_q");
    const auto qd = vec6("actual_qd");
    const auto tcpSpeed = vec6("actual_TCP_speed");
    for (int i = 0; i < 6; ++i) {
      state_.q[i] = q[static_cast<std::size_t>(i)];
      state_.qd[i] = qd[static_cast<std::size_t>(i)];
      state_.tcpSpeed[i] = tcpSpeed[static_cast<std::size_t>(i)];
    }
    state_.T_base_tool = poseFromVector(vec6("actual_TCP_pose"));
    state_.robotMode = toRobotMode(i32("robot_mode"));
    state_.safetyMode = toSafetyMode(i32("safety_mode"));
    state_.speedScaling = f64("speed_scaling");
    const std::uint32_t runtime = u32("runtime_state");
    lastAcceptedId_ = i32(regAccepted.c_str());
    lastScriptState_ = i32(regState.c_str());
    const std::int32_t token = i32(regToken.c_str());
    scriptRunning_ = sessionToken_ != 0 && token == sessionToken_ && runtime == kRuntimePlaying;
    haveState_ = true;

    if (motionActive_) {
      const auto scriptState = static_cast<UrScriptState>(lastScriptState_);
      if (!safetyModeAllowsMotion(state_.safetyMode)) {
        protectiveStopMessage_ = std::string("the controller went into ") +
                                 safetyModeName(state_.safetyMode) + " during the motion";
        finishMotionLocked(MotionStopReason::kProtectiveStop, protectiveStopMessage_);
      } else if (stopId_ != 0 && lastAcceptedId_ == stopId_ && scriptState == UrScriptState::kIdle) {
        finishMotionLocked(MotionStopReason::kStopRequested, "stop() was called");
      } else if (lastAcceptedId_ == motionId_) {
        motionAccepted_ = true;
        if (scriptState == UrScriptState::kMoving) motionSawMoving_ = true;
        if (scriptState == UrScriptState::kDone) {
          finishMotionLocked(MotionStopReason::kCompleted, "");
        } else if (scriptState == UrScriptState::kError) {
          finishMotionLocked(MotionStopReason::kFault,
                             "the control program refused command " + std::to_string(motionId_));
        } else if (!scriptRunning_) {
          finishMotionLocked(MotionStopReason::kFault,
                             "the control program stopped during the motion (runtime state " +
                                 std::to_string(runtime) + ")");
        }
      } else if (motionAccepted_ && !scriptRunning_) {
        finishMotionLocked(MotionStopReason::kFault, "the control program stopped during the motion");
      }
      if (!motionActive_) endedTarget = commanded_;
    }
    state_.moving = motionActive_;
    snapshot = state_;
    changed_.notify_all();
  }
  publish(snapshot);
  if (endedTarget > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = std::max(finished_, endedTarget);
    changed_.notify_all();
  }
}

void UrRobot::finishMotionLocked(MotionStopReason reason, const std::string& message) {
  motionActive_ = false;
  stopId_ = 0;
  stopRequested_.store(false);
  state_.moving = false;
  state_.stopReason = reason;
  state_.stopMessage = message;
  switch (reason) {
    case MotionStopReason::kCompleted:
    case MotionStopReason::kNone:
      lastOutcome_ = {};
      break;
    case MotionStopReason::kStopRequested:
      lastOutcome_ = makeError(ErrorCode::kCancelled, "motion stopped: " + message);
      break;
    default:
      lastOutcome_ = makeError(ErrorCode::kDeviceError, std::string("motion ended (") +
                                                            motionStopReasonName(reason) + "): " + message);
  }
}

void UrRobot::publish(const RobotState& state) {
  std::vector<std::shared_ptr<StateCallback>> callbacks;
  {
    std::lock_guard<std::mutex> lock(subscribersMutex_);
    for (const auto& s : subscribers_) callbacks.push_back(s.second);
  }
  std::lock_guard<std::mutex> lock(publishMutex_);
  for (const auto& cb : callbacks) {
    {
      std::lock_guard<std::mutex> sl(subscribersMutex_);
      bool present = false;
      for (const auto& s : subscribers_) present = present || s.second == cb;
      if (!present) continue;
    }
    (*cb)(state);
  }
}

Result<RobotState> UrRobot::latestState() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.state != ConnectionState::kConnected)
    return makeError(ErrorCode::kDeviceError,
                     std::string("robot state unavailable: ") + connectionStateName(status_.state) +
                         (status_.reason.empty() ? "" : " (" + status_.reason + ")"));
  if (!haveState_)
    return makeError(ErrorCode::kDeviceError, "robot state unavailable: no state received yet");
  return state_;
}

Robot::SubscriptionId UrRobot::subscribe(StateCallback callback) {
  std::lock_guard<std::mutex> lock(subscribersMutex_);
  const SubscriptionId id = nextSubscriptionId_++;
  subscribers_.emplace_back(id, std::make_shared<StateCallback>(std::move(callback)));
  return id;
}

void UrRobot::unsubscribe(SubscriptionId id) {
  {
    std::lock_guard<std::mutex> lock(subscribersMutex_);
    for (auto it = subscribers_.begin(); it != subscribers_.end(); ++it) {
      if (it->first == id) {
        subscribers_.erase(it);
        break;
      }
    }
  }
  bool onReader = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    onReader = std::this_thread::get_id() == readerThreadId_;
  }
  if (!onReader) std::lock_guard<std::mutex> wait(publishMutex_);
}

// ---- commands ---------------------------------------------------------------------------------------------

Result<void> UrRobot::sendCommand(const Command& command) {
  std::lock_guard<std::mutex> lock(commandMutex_);
  double slider = 1;
  {
    std::lock_guard<std::mutex> l(mutex_);
    slider = speedSlider_;
  }
  std::vector<RtdeValue> values;
  values.emplace_back(command.id);
  values.emplace_back(static_cast<std::int32_t>(command.type));
  for (double t : command.target) values.emplace_back(t);
  values.emplace_back(command.v);
  values.emplace_back(command.a);
  values.emplace_back(options_.stopJointDeceleration);
  values.emplace_back(options_.stopToolDeceleration);
  values.emplace_back(std::uint32_t{1});
  values.emplace_back(slider);
  auto ok = rtde_->send(0, values);
  if (ok) inputs_ = std::move(values);
  return ok;
}

Result<void> UrRobot::checkCommandableLocked() const {
  if (status_.state != ConnectionState::kConnected) {
    return makeError(ErrorCode::kDeviceError,
                     std::string("robot not connected (") + connectionStateName(status_.state) +
                         (status_.reason.empty() ? "" : ": " + status_.reason) + ")");
  }
  if (!haveState_) return makeError(ErrorCode::kDeviceError, "no robot state received yet");
  if (!safetyModeAllowsMotion(state_.safetyMode)) {
    std::string message = std::string("robot is in ") + safetyModeName(state_.safetyMode);
    if (state_.safetyMode == SafetyMode::kProtectiveStop) {
      message += " (" + protectiveStopMessage_ + "); remove the cause and call unlockProtectiveStop()";
    }
    return makeError(ErrorCode::kDeviceError, message);
  }
  if (motionActive_) {
    return makeError(ErrorCode::kDeviceError,
                     "a motion is in progress; wait for it or stop() it before the next command");
  }
  return {};
}

Result<void> UrRobot::sendMotion(Command command) {
  bool needScript = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto ok = checkCommandableLocked(); !ok) return ok;
    needScript = !scriptRunning_;
  }
  if (needScript) {
    if (auto ok = uploadScript(); !ok) return ok;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto ok = checkCommandableLocked(); !ok) return ok;
    command.id = nextCommandId_++;
    motionActive_ = true;
    motionId_ = command.id;
    motionType_ = static_cast<std::int32_t>(command.type);
    motionAccepted_ = false;
    motionSawMoving_ = false;
    stopId_ = 0;
    ++commanded_;
    lastOutcome_ = {};
    state_.stopReason = MotionStopReason::kNone;
    state_.stopMessage.clear();
    state_.moving = true;
    stopRequested_.store(false);
  }
  auto sent = sendCommand(command);
  std::unique_lock<std::mutex> lock(mutex_);
  if (!sent) {
    if (motionActive_ && motionId_ == command.id) {
      finishMotionLocked(MotionStopReason::kFault, "the command could not be sent: " + sent.error().message);
      finished_ = commanded_;
      changed_.notify_all();
    }
    return sent;
  }
  const bool accepted = changed_.wait_for(lock, std::chrono::duration<double>(options_.replyTimeoutS), [&] {
    return lastAcceptedId_ >= command.id || motionId_ != command.id || !motionActive_;
  });
  if (!accepted) {
    if (motionActive_ && motionId_ == command.id) {
      finishMotionLocked(MotionStopReason::kFault, "the control program did not accept the command");
      finished_ = commanded_;
      changed_.notify_all();
    }
    return makeError(ErrorCode::kTimeout, "the control program did not accept command " +
                                              std::to_string(command.id) + " within " +
                                              fmt("%.2f s", options_.replyTimeoutS));
  }
  return {};
}

Result<void> UrRobot::moveJ(const JointVector& q, double v, double a) {
  if (!positiveFinite(v) || !positiveFinite(a)) {
    return makeError(
        ErrorCode::kInvalidArgument,
        fmt("moveJ: speed %g rad/s and acceleration %g rad/s^2 must be positive and finite", v, a));
  }
  if (!q.allFinite()) return makeError(ErrorCode::kInvalidArgument, "moveJ: target joints are not finite");
  Command c;
  c.type = UrCommandType::kMoveJ;
  c.v = v;
  c.a = a;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto ok = checkCommandableLocked(); !ok) return std::move(ok).withContext("moveJ");
    const auto& limits = kinematics_.limits();
    for (int i = 0; i < 6; ++i) {
      if (q[i] < limits.minPosition[i] - 1e-12 || q[i] > limits.maxPosition[i] + 1e-12) {
        return makeError(ErrorCode::kInvalidArgument,
                         "moveJ: joint " + std::to_string(i + 1) +
                             fmt(" target %.4f rad outside its limits [%.4f, %.4f] rad", q[i],
                                 limits.minPosition[i], limits.maxPosition[i]));
      }
      c.target[static_cast<std::size_t>(i)] = q[i];
    }
  }
  return sendMotion(c).withContext("moveJ");
}

Result<void> UrRobot::moveL(const Eigen::Isometry3d& T_base_tool, double v, double a) {
  if (!positiveFinite(v) || !positiveFinite(a)) {
    return makeError(ErrorCode::kInvalidArgument,
                     fmt("moveL: speed %g m/s and acceleration %g m/s^2 must be positive and finite", v, a));
  }
  if (!rigid(T_base_tool)) {
    return makeError(ErrorCode::kInvalidArgument, "moveL: target is not a finite rigid transform");
  }
  Command c;
  c.type = UrCommandType::kMoveL;
  c.v = v;
  c.a = a;
  c.target = poseVector(T_base_tool);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto ok = checkCommandableLocked(); !ok) return std::move(ok).withContext("moveL");
    auto target = kinematics_.nearestInverseTool(T_base_tool, state_.q);
    if (!target) return Result<void>(target.error()).withContext("moveL target");
    const Eigen::Isometry3d T_from = kinematics_.forwardTool(state_.q);
    const core::LinearMoveCheck check = kinematics_.checkLinearMove(T_from, T_base_tool, state_.q);
    if (!check.ok()) {
      const core::LinearMoveFailure& f = *check.failure;
      const ErrorCode code =
          f.fault == core::LinearMoveFault::kUnreachable ? ErrorCode::kNotFound : ErrorCode::kInvalidArgument;
      return makeError(code, "moveL: path not executable " + fmt("at %.1f %% of the way", 100 * f.fraction) +
                                 " (" + core::linearMoveFaultName(f.fault) + "): " + f.message);
    }
  }
  return sendMotion(c).withContext("moveL");
}

Result<void> UrRobot::waitForMotion(double timeoutS) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t target = commanded_;
  const auto timeout = std::chrono::duration<double>(std::max(0.0, timeoutS));
  if (!changed_.wait_for(lock, timeout, [&] { return finished_ >= target; })) {
    return makeError(ErrorCode::kTimeout, fmt("motion still running after %.3f s", timeoutS));
  }
  return lastOutcome_;
}

void UrRobot::stop() {
  stopRequested_.store(true);
  changed_.notify_all();
}

Result<void> UrRobot::setSpeedScaling(double fraction) {
  if (!(std::isfinite(fraction) && fraction > 0 && fraction <= 1)) {
    return makeError(ErrorCode::kInvalidArgument, fmt("speed scaling %g outside (0, 1]", fraction));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (status_.state != ConnectionState::kConnected)
      return makeError(ErrorCode::kDeviceError, "setSpeedScaling: robot not connected");
    speedSlider_ = fraction;
  }
  std::lock_guard<std::mutex> lock(commandMutex_);
  if (inputs_.empty()) return makeError(ErrorCode::kDeviceError, "setSpeedScaling: no command registers yet");
  std::vector<RtdeValue> values = inputs_;
  values.back() = fraction;  // the id is unchanged, so the program sees no new command
  auto ok = rtde_->send(0, values);
  if (ok) inputs_ = std::move(values);
  return std::move(ok).withContext("setSpeedScaling");
}

Result<void> UrRobot::setTcp(const Eigen::Isometry3d& T_flange_tool) {
  if (!rigid(T_flange_tool))
    return makeError(ErrorCode::kInvalidArgument, "setTcp: not a finite rigid transform");
  Command c;
  c.type = UrCommandType::kSetTcp;
  c.target = poseVector(T_flange_tool);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (status_.state != ConnectionState::kConnected)
      return makeError(ErrorCode::kDeviceError, "setTcp: robot not connected");
    if (motionActive_) return makeError(ErrorCode::kDeviceError, "setTcp: a motion is in progress");
    c.id = nextCommandId_++;
  }
  if (auto ok = sendCommand(c); !ok) return std::move(ok).withContext("setTcp");
  std::unique_lock<std::mutex> lock(mutex_);
  const bool accepted = changed_.wait_for(lock, std::chrono::duration<double>(options_.replyTimeoutS),
                                          [&] { return lastAcceptedId_ >= c.id; });
  if (!accepted) {
    return makeError(ErrorCode::kTimeout, "setTcp: the control program did not accept set_tcp within " +
                                              fmt("%.2f s", options_.replyTimeoutS));
  }
  kinematics_.setToolTransform(T_flange_tool);
  return {};
}

Eigen::Isometry3d UrRobot::tcp() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return kinematics_.T_flange_tool();
}

Result<void> UrRobot::unlockProtectiveStop() {
  return unlockProtectiveStop("operator");
}

Result<void> UrRobot::unlockProtectiveStop(const std::string& who) {
  if (!dashboard_) {
    return makeError(ErrorCode::kDeviceError,
                     "unlockProtectiveStop: no Dashboard server configured (dashboardPort 0); unlock on the "
                     "teach pendant");
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (status_.state != ConnectionState::kConnected)
      return makeError(ErrorCode::kDeviceError, "unlockProtectiveStop: robot not connected");
    if (state_.safetyMode != SafetyMode::kProtectiveStop) return {};
  }
  core::logWarning(options_.name + ": unlockProtectiveStop requested by " + who);
  if (auto ok = dashboard_->unlockProtectiveStop(who); !ok)
    return std::move(ok).withContext("unlockProtectiveStop");
  std::lock_guard<std::mutex> lock(mutex_);
  scriptRunning_ = false;  // a protective stop ends the program; the next command uploads it again
  protectiveStopMessage_.clear();
  return {};
}

}  // namespace specscan::devices::ur
