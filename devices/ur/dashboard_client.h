// DashboardClient: a blocking client for the UR Dashboard server (TCP 29999, devices.md 1.4): power on,
// brake release, robot / safety mode queries, program control, and the engineer-only protective-stop unlock.
// Qt-free; POSIX sockets through devices/net/tcp_socket.h.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "devices/robot.h"
#include "devices/ur/dashboard_protocol.h"

namespace specscan::devices::net {
class TcpSocket;
}

namespace specscan::devices::ur {

/// Where the Dashboard server is and how long to wait for it. Times in seconds.
struct DashboardClientOptions {
  std::string host;              ///< controller address (IPv4/IPv6 literal or name); required
  int port = kDashboardPort;     ///< 1-65535
  double connectTimeoutS = 3.0;  ///< TCP connect plus the welcome banner, > 0
  double replyTimeoutS = 3.0;    ///< one request / reply round trip, > 0
  double pollPeriodS = 0.1;      ///< robotmode polling in powerOnAndReleaseBrakes(), > 0
};

/// A connection to one Dashboard server. One request line, one reply line: every call below sends its
/// command and waits for the reply within replyTimeoutS.
///
/// Thread-safety: every method may be called from any thread; a mutex serialises the request/reply pairs,
/// so replies never cross. powerOnAndReleaseBrakes() takes the mutex per request, not for the whole
/// sequence, so other queries can interleave while it polls.
///
/// Errors: kInvalidArgument for bad options or arguments; kDeviceError when not connected, when the
/// connection fails or closes, when the banner is wrong, or when the controller refuses a command (the
/// message quotes its reply); kTimeout when no (complete) reply came in time; kCorruptData /
/// kLimitExceeded for replies that are not Dashboard text; kNotFound for "load" of a missing program. Every
/// transport failure (timeout, closed connection, garbage) closes the connection, because a late reply would
/// otherwise be taken as the answer to the next request: call connect() again to go on.
class DashboardClient {
 public:
  explicit DashboardClient(DashboardClientOptions options);
  ~DashboardClient();
  DashboardClient(const DashboardClient&) = delete;
  DashboardClient& operator=(const DashboardClient&) = delete;

  /// Connects (closing any previous connection) and reads the welcome banner, which must start with
  /// kDashboardBanner; kDeviceError (wrong banner, refused) or kTimeout (no banner) otherwise.
  core::Result<void> connect();
  /// Sends "quit" when connected (best effort, short timeout) and closes. Never fails; idempotent.
  void disconnect();
  /// True between a successful connect() and a disconnect() or a transport failure.
  bool isConnected() const;

  /// Sends one raw command line (no '\n' in it; kInvalidArgument otherwise) and returns the trimmed reply
  /// after protocol::checkReply() (so "Failed to execute: ..." is already an error). For commands without a
  /// typed call below.
  core::Result<std::string> request(const std::string& command);

  core::Result<void> powerOn();       ///< "power on" -> "Powering on" (the arm goes POWER_ON, then IDLE)
  core::Result<void> powerOff();      ///< "power off" -> "Powering off"
  core::Result<void> brakeRelease();  ///< "brake release" -> "Brake releasing" (IDLE -> RUNNING)

  /// The power-on sequence of URCL: (skipped when already RUNNING) "power on", poll robotmode every
  /// pollPeriodS until IDLE or RUNNING, "brake release", poll until RUNNING. `timeoutS` (> 0) bounds the
  /// whole sequence (a request already sent may add up to replyTimeoutS). Errors carry the step as context
  /// ("powering on", "waiting for IDLE after power on", "releasing the brakes", "waiting for RUNNING after
  /// brake release"); a step that does not finish in time gives kTimeout naming the last robot mode seen.
  /// `job` (optional) gets progress per step and is checked at every poll: kCancelled when cancelled. It
  /// never sends "unlock protective stop": a protective stop fails the brake release with kDeviceError.
  core::Result<void> powerOnAndReleaseBrakes(double timeoutS, core::JobContext* job = nullptr);

  core::Result<RobotMode> robotMode();    ///< "robotmode"
  core::Result<SafetyMode> safetyMode();  ///< "safetymode"
  /// "safetystatus" (e-Series 5.4+). When polyscopeVersion() has been read and is older, kDeviceError
  /// without sending anything.
  core::Result<SafetyMode> safetyStatus();
  core::Result<void> play();   ///< "play" -> "Starting program"
  core::Result<void> stop();   ///< "stop" -> "Stopped"
  core::Result<void> pause();  ///< "pause" -> "Pausing program"
  /// "load <program>"; returns the program the controller reports loading.
  core::Result<std::string> load(const std::string& program);
  core::Result<ProgramStateReply> programState();  ///< "programState"
  /// "is in remote control" (e-Series 5.6+; same version rule as safetyStatus()).
  core::Result<bool> isInRemoteControl();
  /// "PolyscopeVersion"; the result is remembered for the version checks above until the next connect().
  core::Result<PolyscopeVersion> polyscopeVersion();

  /// "unlock protective stop". ONLY as an explicit action of a named engineer after removing the cause of
  /// the stop; SpecScan never calls it on its own. `who` (non-empty, the engineer's name or id;
  /// kInvalidArgument otherwise) and the UTC time are logged (core/common/log.h) before the command is sent,
  /// and the outcome after.
  core::Result<void> unlockProtectiveStop(const std::string& who);

  /// "host:port" for messages.
  std::string peer() const;

 private:
  template <typename Parser>
  auto call(const std::string& command, Parser parser) -> decltype(parser(std::string()));
  core::Result<std::string> requestLocked(const std::string& command);
  core::Result<std::string> transactLocked(const std::string& command);
  core::Result<void> checkVersionLocked(const std::string& command) const;
  core::Result<RobotMode> waitForMode(double deadline, bool acceptIdle, const char* stage,
                                      core::JobContext* job);

  DashboardClientOptions options_;
  mutable std::mutex mutex_;
  std::unique_ptr<net::TcpSocket> socket_;
  std::optional<PolyscopeVersion> version_;
};

}  // namespace specscan::devices::ur
