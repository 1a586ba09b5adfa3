// FakeDashboard: a protocol-level fake of the UR Dashboard server (devices.md 1.4) on 127.0.0.1, for tests.
// It listens on an ephemeral port, serves one client at a time on its own std::thread, keeps a small robot
// state machine (POWER_OFF -> POWER_ON -> IDLE -> RUNNING, safety mode, remote control, loaded program)
// and can be scripted to misbehave.
#pragma once

#include <atomic>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "devices/robot.h"
#include "devices/ur/dashboard_protocol.h"

namespace specscan::tests {

class FakeDashboard {
 public:
  /// How the fake misbehaves. A fault stays in force until setFault(kNone).
  enum class Fault {
    kNone,
    kSilence,             ///< reads requests and never answers (also: no banner for a new connection)
    kDisconnectMidReply,  ///< sends the first half of a reply, no '\n', then closes the connection
    kGarbage,             ///< answers with a line of binary bytes
    kWrongBanner,         ///< a new connection is greeted with another server's banner
    kOverlongReply,       ///< answers with 64 KiB without a '\n'
  };

  FakeDashboard();
  ~FakeDashboard();
  FakeDashboard(const FakeDashboard&) = delete;
  FakeDashboard& operator=(const FakeDashboard&) = delete;

  /// Listens on 127.0.0.1 (ephemeral port) and starts the server thread. False (the reason in lastError())
  /// when the socket cannot be set up.
  bool start();
  /// Stops the thread and closes every socket. Idempotent.
  void stop();
  int port() const { return port_; }
  std::string lastError() const;

  void setFault(Fault fault);
  /// Closes the current client connection (the next connect gets a fresh one).
  void dropClient();

  // Robot state. Thread-safe.
  void setRobotMode(devices::RobotMode mode);
  devices::RobotMode robotMode() const;
  void setSafetyMode(devices::SafetyMode mode);
  devices::SafetyMode safetyMode() const;
  void setRemoteControl(bool on);
  /// How many "robotmode" queries the arm spends in POWER_ON after "power on", and in IDLE (brakes
  /// releasing) after "brake release", before it moves on. Default 2 and 2.
  void setTransitionPolls(int powerOnPolls, int brakeReleasePolls);
  /// When true, "power on" is accepted but the arm never leaves POWER_ON (a stuck controller).
  void setStuckInPowerOn(bool stuck);
  /// Programs that "load" finds.
  void addProgram(const std::string& name);
  /// The "PolyscopeVersion" reply text and whether e-Series-only commands are known.
  void setVersion(const std::string& versionReply, bool eSeries);

  /// Every request line received so far (without '\n'), in order.
  std::vector<std::string> requests() const;
  void clearRequests();
  /// Number of accepted connections so far.
  int connections() const { return connections_.load(); }

 private:
  void run();
  void serveClient(int fd);
  std::string replyTo(const std::string& request);  // under mutex_
  bool sendRaw(int fd, const std::string& data);

  int listenFd_ = -1;
  int port_ = 0;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> dropClient_{false};
  std::atomic<int> connections_{0};

  mutable std::mutex mutex_;
  std::string lastError_;
  Fault fault_ = Fault::kNone;
  devices::RobotMode mode_ = devices::RobotMode::kPowerOff;
  devices::SafetyMode safety_ = devices::SafetyMode::kNormal;
  bool remote_ = true;
  int powerOnPolls_ = 2;
  int brakePolls_ = 2;
  int pollsLeft_ = 0;
  bool brakesReleasing_ = false;
  bool stuck_ = false;
  bool playing_ = false;
  bool paused_ = false;
  std::set<std::string> programs_;
  std::string loaded_;
  std::string version_ = "URSoftware 5.11.1.108318 (Dec 06 2021)";
  bool eSeries_ = true;
  std::vector<std::string> requests_;
  unsigned garbageSeed_ = 12345;
};

}  // namespace specscan::tests
