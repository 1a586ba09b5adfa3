#include "devices/ur/dashboard_client.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <thread>
#include <utility>

#include "core/common/log.h"
#include "devices/net/tcp_socket.h"

namespace specscan::devices::ur {

using core::ErrorCode;
using core::makeError;
using core::Result;

namespace {

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string utcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0;
}

// Codes after which the byte stream can no longer be trusted to pair requests with replies.
bool breaksStream(ErrorCode code) {
  return code == ErrorCode::kTimeout || code == ErrorCode::kCorruptData ||
         code == ErrorCode::kLimitExceeded || code == ErrorCode::kIoError;
}

}  // namespace

DashboardClient::DashboardClient(DashboardClientOptions options)
    : options_(std::move(options)), socket_(std::make_unique<net::TcpSocket>()) {}

DashboardClient::~DashboardClient() {
  std::lock_guard<std::mutex> lock(mutex_);
  socket_->close();
}

std::string DashboardClient::peer() const {
  return options_.host + ":" + std::to_string(options_.port);
}

Result<void> DashboardClient::connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string stage = "connecting to the UR Dashboard server at " + peer();
  if (options_.host.empty() || options_.port < 1 || options_.port > 65535 ||
      !positiveFinite(options_.connectTimeoutS) || !positiveFinite(options_.replyTimeoutS) ||
      !positiveFinite(options_.pollPeriodS)) {
    return makeError(ErrorCode::kInvalidArgument,
                     "Dashboard options need a host, a port in 1-65535 and positive timeouts")
        .withContext(stage);
  }
  version_.reset();
  socket_->close();
  const double deadline = nowS() + options_.connectTimeoutS;
  auto connected = socket_->connect(options_.host, options_.port, options_.connectTimeoutS);
  if (!connected) return std::move(connected).withContext(stage);
  // The banner shares the connect budget: a server that accepts and stays silent is not a Dashboard server.
  auto banner = socket_->readLine(std::max(0.001, deadline - nowS()), kMaxReplyLength);
  if (!banner) {
    socket_->close();
    core::Error e = banner.error();
    if (e.code == ErrorCode::kTimeout)
      e.message = "no welcome banner within the connect timeout: " + e.message;
    return e.withContext("reading the welcome banner").withContext(stage);
  }
  std::string text = banner.value();
  while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
  if (text.compare(0, std::string(kDashboardBanner).size(), kDashboardBanner) != 0) {
    socket_->close();
    return makeError(ErrorCode::kDeviceError, "wrong welcome banner '" + quoteForMessage(text) +
                                                  "' (expected '" + kDashboardBanner +
                                                  "'): not a UR Dashboard server")
        .withContext(stage);
  }
  core::logInfo("UR Dashboard: connected to " + peer());
  return {};
}

void DashboardClient::disconnect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (socket_->isOpen()) {
    // Polite "quit" so the controller logs a clean close; the reply does not matter.
    if (socket_->sendAll(terminate(quitRequest()), 0.2)) (void)socket_->readLine(0.2, kMaxReplyLength);
  }
  socket_->close();
}

bool DashboardClient::isConnected() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return socket_->isOpen();
}

Result<std::string> DashboardClient::transactLocked(const std::string& command) {
  if (!socket_->isOpen()) {
    return makeError(ErrorCode::kDeviceError,
                     "not connected to the UR Dashboard server at " + peer() + " (call connect())");
  }
  const double deadline = nowS() + options_.replyTimeoutS;
  auto sent = socket_->sendAll(terminate(command), options_.replyTimeoutS);
  if (!sent) {
    socket_->close();
    return sent.error();
  }
  auto line = socket_->readLine(std::max(0.001, deadline - nowS()), kMaxReplyLength);
  if (!line) {
    socket_->close();
    core::Error e = line.error();
    if (e.code == ErrorCode::kTimeout)
      e.message = "no reply within " + std::to_string(options_.replyTimeoutS) + " s: " + e.message +
                  "; connection closed, reconnect";
    else
      e.message += "; connection closed, reconnect";
    return e;
  }
  return line;
}

Result<std::string> DashboardClient::requestLocked(const std::string& command) {
  auto line = transactLocked(command);
  if (!line) return std::move(line).withContext("sending '" + command + "' to " + peer());
  return line;
}

Result<void> DashboardClient::checkVersionLocked(const std::string& command) const {
  if (!version_) return {};
  return checkCommandSupported(command, *version_);
}

// One typed call: version gate, send, parse, and close the connection when the reply was not Dashboard text.
template <typename Parser>
auto DashboardClient::call(const std::string& command, Parser parser) -> decltype(parser(std::string())) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto v = checkVersionLocked(command); !v) return std::move(v).withContext(peer()).error();
  auto line = requestLocked(command);
  if (!line) return line.error();
  auto parsed = parser(line.value());
  if (!parsed) {
    if (breaksStream(parsed.error().code)) socket_->close();
    return std::move(parsed).withContext("'" + command + "' on " + peer()).error();
  }
  return parsed;
}

Result<std::string> DashboardClient::request(const std::string& command) {
  if (command.empty() || command.find_first_of("\r\n") != std::string::npos) {
    return makeError(ErrorCode::kInvalidArgument, "a Dashboard command must be one non-empty line");
  }
  return call(command, checkReply);
}

Result<void> DashboardClient::powerOn() {
  return call(powerOnRequest(), parsePowerOnReply);
}

Result<void> DashboardClient::powerOff() {
  return call(powerOffRequest(), parsePowerOffReply);
}

Result<void> DashboardClient::brakeRelease() {
  return call(brakeReleaseRequest(), parseBrakeReleaseReply);
}

Result<RobotMode> DashboardClient::robotMode() {
  return call(robotModeRequest(), parseRobotModeReply);
}

Result<SafetyMode> DashboardClient::safetyMode() {
  return call(safetyModeRequest(), parseSafetyModeReply);
}

Result<SafetyMode> DashboardClient::safetyStatus() {
  return call(safetyStatusRequest(), parseSafetyStatusReply);
}

Result<void> DashboardClient::play() {
  return call(playRequest(), parsePlayReply);
}

Result<void> DashboardClient::stop() {
  return call(stopRequest(), parseStopReply);
}

Result<void> DashboardClient::pause() {
  return call(pauseRequest(), parsePauseReply);
}

Result<std::string> DashboardClient::load(const std::string& program) {
  auto req = loadRequest(program);
  if (!req) return req.error();
  return call(req.value(), parseLoadReply);
}

Result<ProgramStateReply> DashboardClient::programState() {
  return call(programStateRequest(), parseProgramStateReply);
}

Result<bool> DashboardClient::isInRemoteControl() {
  return call(isInRemoteControlRequest(), parseRemoteControlReply);
}

Result<PolyscopeVersion> DashboardClient::polyscopeVersion() {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string cmd = polyscopeVersionRequest();
  auto line = requestLocked(cmd);
  if (!line) return line.error();
  auto parsed = parsePolyscopeVersionReply(line.value());
  if (!parsed) {
    if (breaksStream(parsed.error().code)) socket_->close();
    return std::move(parsed).withContext("'" + cmd + "' on " + peer());
  }
  version_ = parsed.value();
  return parsed;
}

Result<RobotMode> DashboardClient::waitForMode(double deadline, bool acceptIdle, const char* stage,
                                               core::JobContext* job) {
  RobotMode last = RobotMode::kDisconnected;
  bool seen = false;
  for (;;) {
    if (job && job->cancelled()) return core::JobContext::cancelledError(stage);
    auto mode = robotMode();
    if (!mode) return std::move(mode).withContext(stage);
    last = mode.value();
    seen = true;
    if (last == RobotMode::kRunning || (acceptIdle && last == RobotMode::kIdle)) return last;
    if (nowS() >= deadline) break;
    std::this_thread::sleep_for(
        std::chrono::duration<double>(std::min(options_.pollPeriodS, std::max(0.0, deadline - nowS()))));
  }
  return makeError(ErrorCode::kTimeout,
                   std::string("the robot did not reach ") + (acceptIdle ? "IDLE" : "RUNNING") +
                       " in time (last robotmode: " + (seen ? dashboardRobotModeName(last) : "none") + ")")
      .withContext(stage);
}

Result<void> DashboardClient::powerOnAndReleaseBrakes(double timeoutS, core::JobContext* job) {
  const std::string outer = "powering on and releasing the brakes via " + peer();
  if (!positiveFinite(timeoutS)) {
    return makeError(ErrorCode::kInvalidArgument, "the power-on timeout must be > 0 s").withContext(outer);
  }
  const double deadline = nowS() + timeoutS;
  auto initial = robotMode();
  if (!initial) return std::move(initial).withContext("reading the robot mode").withContext(outer).error();
  if (initial.value() == RobotMode::kRunning) {
    core::logInfo("UR Dashboard " + peer() + ": already RUNNING, nothing to power on");
    return {};
  }
  core::logInfo("UR Dashboard " + peer() + ": power on from " + dashboardRobotModeName(initial.value()));
  if (job && job->cancelled()) return core::JobContext::cancelledError("powering on").withContext(outer);
  if (job) job->progress(0.1, "powering on");
  if (auto r = powerOn(); !r) return std::move(r).withContext("powering on").withContext(outer);
  auto idle = waitForMode(deadline, true, "waiting for IDLE after power on", job);
  if (!idle) return std::move(idle).withContext(outer).error();
  if (idle.value() == RobotMode::kRunning) {
    if (job) job->progress(1.0, "running");
    return {};
  }
  if (job && job->cancelled())
    return core::JobContext::cancelledError("releasing the brakes").withContext(outer);
  if (job) job->progress(0.6, "releasing the brakes");
  if (auto r = brakeRelease(); !r) return std::move(r).withContext("releasing the brakes").withContext(outer);
  auto running = waitForMode(deadline, false, "waiting for RUNNING after brake release", job);
  if (!running) return std::move(running).withContext(outer).error();
  if (job) job->progress(1.0, "running");
  core::logInfo("UR Dashboard " + peer() + ": RUNNING, brakes released");
  return {};
}

Result<void> DashboardClient::unlockProtectiveStop(const std::string& who) {
  const std::string when = utcNow();
  bool printable = !who.empty();
  for (char c : who) printable = printable && static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
  if (!printable) {
    core::logWarning("UR Dashboard " + peer() + ": unlock protective stop refused at " + when +
                     ": no engineer named");
    return makeError(ErrorCode::kInvalidArgument,
                     "unlock protective stop needs the name of the engineer who decided it");
  }
  core::logWarning("UR Dashboard " + peer() + ": unlock protective stop requested by '" + who + "' at " +
                   when);
  Result<void> result = call(unlockProtectiveStopRequest(), parseUnlockProtectiveStopReply);
  if (result) {
    core::logWarning("UR Dashboard " + peer() + ": protective stop released (requested by '" + who + "' at " +
                     when + ")");
  } else {
    core::logError("UR Dashboard " + peer() + ": unlock protective stop requested by '" + who + "' at " +
                   when + " failed: " + result.error().toString());
  }
  return std::move(result).withContext("unlocking the protective stop on " + peer());
}

}  // namespace specscan::devices::ur
