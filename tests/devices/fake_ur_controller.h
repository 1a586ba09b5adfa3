// FakeUrController: a protocol-level fake of a UR controller's RTDE server (port 30004 role) and secondary
// interface (30002 role) on 127.0.0.1 ephemeral ports, for tests. It speaks RTDE framing with version
// negotiation (optionally v1 only), answers setup requests with the controller's types (NOT_FOUND for
// unknown variables, IN_USE for ones marked busy), streams DATA_PACKAGEs at the requested rate, accepts the
// SpecScan control program on the secondary port and executes its register protocol (ur_control_script.h):
// moves are simulated by interpolating the joints over time (UR3 kinematics for the TCP pose). It can be
// told to misbehave: protective stop, silence, connection reset mid-package, malformed packages.
//
// One client per port at a time; everything runs on one std::thread. Thread-safe setters.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/kinematics/ur_kinematics.h"
#include "devices/ur/rtde_protocol.h"

namespace specscan::tests {

class FakeUrController {
 public:
  FakeUrController();
  ~FakeUrController();
  FakeUrController(const FakeUrController&) = delete;
  FakeUrController& operator=(const FakeUrController&) = delete;

  /// Listens on two ephemeral 127.0.0.1 ports and starts the thread. False (reason in lastError()) on
  /// failure.
  bool start();
  /// Stops the thread and closes every socket. Idempotent.
  void stop();
  int rtdePort() const { return rtdePort_; }
  int secondaryPort() const { return secondaryPort_; }
  std::string lastError() const;

  // ---- configuration (before the client connects) ----
  /// Controller version for GET_URCONTROL_VERSION (default 3.15.7.0, a CB3: 125 Hz maximum).
  void setControllerVersion(std::uint32_t major, std::uint32_t minor, std::uint32_t bugfix,
                            std::uint32_t build);
  /// Refuse protocol version 2 (an old controller).
  void setV1Only(bool v1Only);
  /// Variables another client holds: their setup reply type is IN_USE.
  void setInUse(const std::string& name);
  /// Joints at start (rad).
  void setJoints(const core::JointVector& q);

  // ---- faults ----
  /// Protective stop now: the motion halts, safety_mode 3, the program ends (runtime_state STOPPED).
  void injectProtectiveStop();
  /// Leaves protective stop (what "unlock protective stop" does on the controller).
  void clearProtectiveStop();
  /// true: stops sending and reading (the socket stays open); false: resumes.
  void setSilent(bool silent);
  /// Sends the first half of a data package, then resets the RTDE (and secondary) connection (RST).
  void resetConnection();
  /// Queues raw bytes for the RTDE client (malformed traffic).
  void sendRaw(const std::string& bytes);
  /// Queues a TEXT_MESSAGE in the negotiated layout.
  void sendTextMessage(const std::string& message, devices::ur::RtdeMessageLevel level);

  // ---- observation ----
  int rtdeConnections() const { return rtdeConnections_.load(); }
  int setupOutputRequests() const { return setupOutputs_.load(); }
  int setupInputRequests() const { return setupInputs_.load(); }
  int scriptsReceived() const { return scripts_.load(); }
  int commandsExecuted() const { return commands_.load(); }
  std::string lastScript() const;
  int negotiatedVersion() const;
  double requestedFrequencyHz() const;
  std::vector<std::string> outputNames() const;
  core::JointVector joints() const;
  /// DATA_PACKAGEs sent so far.
  long packagesSent() const { return packages_.load(); }
  bool programRunning() const;
  /// Speed slider fraction received over RTDE.
  double speedSlider() const;

 private:
  struct InputRecipe {
    devices::ur::RtdeRecipe recipe;
  };
  void run();
  void acceptRtde();
  void acceptSecondary();
  void readRtde();
  void readSecondary();
  void handlePackage(const devices::ur::RtdePackage& p);  // under mutex_
  void reply(std::uint8_t type, const std::string& payload);
  void applyInputs(const devices::ur::RtdeDataPackage& d, const devices::ur::RtdeRecipe& recipe);
  void startProgram(const std::string& script);
  void tick(double dt);  // under mutex_
  std::string dataPackage();
  void flush();
  void closeRtdeClient(bool reset);
  void closeSecondaryClient(bool reset);

  int rtdeListen_ = -1;
  int secondaryListen_ = -1;
  int rtdeClient_ = -1;
  int secondaryClient_ = -1;
  int rtdePort_ = 0;
  int secondaryPort_ = 0;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> rtdeConnections_{0};
  std::atomic<int> setupOutputs_{0};
  std::atomic<int> setupInputs_{0};
  std::atomic<int> scripts_{0};
  std::atomic<int> commands_{0};
  std::atomic<long> packages_{0};

  mutable std::mutex mutex_;
  std::string lastError_;
  devices::ur::UrControlVersion version_{3, 15, 7, 0};
  bool v1Only_ = false;
  std::set<std::string> inUse_;
  bool silent_ = false;
  bool resetPending_ = false;
  std::string outbox_;
  devices::ur::RtdeStreamParser parser_;
  std::string secondaryBuffer_;
  std::string lastScript_;
  int protocol_ = 0;
  double frequency_ = 125;
  bool streaming_ = false;
  devices::ur::RtdeRecipe outputs_;
  std::vector<devices::ur::RtdeRecipe> inputs_;
  std::map<int, std::int32_t> inInt_;
  std::map<int, double> inDouble_;
  std::map<int, std::int32_t> outInt_;
  double slider_ = 1;
  // Robot.
  core::UrKinematics kinematics_{core::UrModel::kUr3};
  core::JointVector q_;
  core::JointVector qd_ = core::JointVector::Zero();
  int safety_ = 1;
  bool program_ = false;
  std::int32_t lastId_ = 0;
  bool moving_ = false;
  core::JointVector from_ = core::JointVector::Zero();
  core::JointVector to_ = core::JointVector::Zero();
  double moveElapsed_ = 0;
  double moveDuration_ = 0;
  double time_ = 0;
};

}  // namespace specscan::tests
