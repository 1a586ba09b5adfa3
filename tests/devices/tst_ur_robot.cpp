// UrRobot against FakeUrController (RTDE + secondary interface) and FakeDashboard on 127.0.0.1: connect and
// the state stream at the controller's rate, protocol v2 -> v1 fallback, NOT_FOUND / IN_USE, moves through
// the command registers to completion, stop mid-move, protective stop, a silent peer, a connection reset with
// recipes and program re-sent, malformed traffic, invalid commands.
#include <QtTest>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/log.h"
#include "devices/ur/rtde_client.h"
#include "devices/ur/ur_control_script.h"
#include "devices/ur/ur_robot.h"
#include "tests/devices/fake_dashboard.h"
#include "tests/devices/fake_ur_controller.h"

using namespace specscan;
using core::ErrorCode;
using devices::ConnectionState;
using devices::MotionStopReason;
using devices::SafetyMode;
using tests::FakeDashboard;
using tests::FakeUrController;
namespace ur = devices::ur;

namespace {

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

template <typename T>
ErrorCode codeOf(const core::Result<T>& r) {
  return r.ok() ? ErrorCode::kInternal : r.error().code;
}

template <typename T>
std::string text(const core::Result<T>& r) {
  return r.ok() ? std::string("ok") : r.error().toString();
}

/// Polls `predicate` every 5 ms for up to `timeoutS`.
bool waitUntil(const std::function<bool()>& predicate, double timeoutS) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
  while (std::chrono::steady_clock::now() < end) {
    if (predicate()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return predicate();
}

class LogCapture {
 public:
  LogCapture() {
    id_ = core::addLogSink([this](const core::LogRecord& r) {
      std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back(r.message);
    });
  }
  ~LogCapture() { core::removeLogSink(id_); }
  bool any(const std::string& needle) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& m : messages_)
      if (contains(m, needle)) return true;
    return false;
  }

 private:
  int id_ = 0;
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

}  // namespace

class TestUrRobot : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<FakeUrController> fake_;
  std::unique_ptr<FakeDashboard> dashboard_;

  ur::UrRobotOptions options() const {
    ur::UrRobotOptions o;
    o.host = "127.0.0.1";
    o.rtdePort = fake_->rtdePort();
    o.secondaryPort = fake_->secondaryPort();
    o.dashboardPort = dashboard_->port();
    o.connectTimeoutS = 1.0;
    o.replyTimeoutS = 1.0;
    o.dataTimeoutS = 0.3;
    o.dashboardPollPeriodS = 0.005;
    o.scriptStartTimeoutS = 1.0;
    o.reconnectInitialDelayS = 0.05;
    o.reconnectMaxDelayS = 0.2;
    return o;
  }

  bool connected(const ur::UrRobot& robot) const {
    return robot.status().state == ConnectionState::kConnected;
  }

 private slots:
  void init() {
    fake_ = std::make_unique<FakeUrController>();
    QVERIFY2(fake_->start(), fake_->lastError().c_str());
    dashboard_ = std::make_unique<FakeDashboard>();
    QVERIFY2(dashboard_->start(), dashboard_->lastError().c_str());
  }
  void cleanup() {
    dashboard_.reset();
    fake_.reset();
  }

  void connectsAndStreamsAt125Hz() {
    ur::UrRobot robot(options());
    QCOMPARE(codeOf(robot.latestState()), ErrorCode::kDeviceError);
    auto ok = robot.connect();
    QVERIFY2(ok.ok(), text(ok).c_str());
    QVERIFY(connected(robot));
    QCOMPARE(robot.rtdeProtocolVersion(), 2);
    QCOMPARE(robot.controllerVersion().toString(), std::string("3.15.7.0"));
    QCOMPARE(fake_->requestedFrequencyHz(), 125.0);
    QCOMPARE(robot.statePeriodS(), 1.0 / 125);
    // Power-on sequence through the Dashboard.
    const auto requests = dashboard_->requests();
    QVERIFY(std::find(requests.begin(), requests.end(), "power on") != requests.end());
    QVERIFY(std::find(requests.begin(), requests.end(), "brake release") != requests.end());
    QVERIFY(std::find(requests.begin(), requests.end(), "unlock protective stop") == requests.end());
    // The control program went to the secondary port.
    QCOMPARE(fake_->scriptsReceived(), 1);
    QVERIFY(fake_->lastScript().rfind("def specscan_control():\n", 0) == 0);
    // State stream: count samples over 0.5 s.
    std::atomic<int> samples{0};
    const auto id = robot.subscribe([&](const devices::RobotState&) { samples.fetch_add(1); });
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    robot.unsubscribe(id);
    const int n = samples.load();
    QVERIFY2(n >= 45 && n <= 75, std::to_string(n).c_str());
    auto state = robot.latestState();
    QVERIFY(state.ok());
    QVERIFY((state->q - fake_->joints()).norm() < 1e-9);
    QCOMPARE(state->robotMode, devices::RobotMode::kRunning);
    QCOMPARE(state->safetyMode, SafetyMode::kNormal);
    QVERIFY(!state->moving);
    QVERIFY(state->time > 0);
    // The TCP pose is the controller's FK of the joints.
    core::UrKinematics kin(core::UrModel::kUr3);
    QVERIFY((state->T_base_tool.translation() - kin.forwardTool(state->q).translation()).norm() < 1e-9);
    robot.disconnect();
    QCOMPARE(robot.status().state, ConnectionState::kDisconnected);
    QCOMPARE(codeOf(robot.latestState()), ErrorCode::kDeviceError);
  }

  void eSeriesStreamsAt500Hz() {
    fake_->setControllerVersion(5, 12, 2, 0);
    ur::UrRobotOptions o = options();
    o.model = core::UrModel::kUr3e;
    ur::UrRobot robot(o);
    QVERIFY2(robot.connect().ok(), "connect");
    QCOMPARE(fake_->requestedFrequencyHz(), 500.0);
    std::atomic<int> samples{0};
    const auto id = robot.subscribe([&](const devices::RobotState&) { samples.fetch_add(1); });
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    robot.unsubscribe(id);
    const int n = samples.load();
    QVERIFY2(n >= 120 && n <= 260, std::to_string(n).c_str());
  }

  void fallsBackToProtocolV1() {
    fake_->setV1Only(true);
    ur::UrRobot robot(options());
    auto ok = robot.connect();
    QVERIFY2(ok.ok(), text(ok).c_str());
    QCOMPARE(robot.rtdeProtocolVersion(), 1);
    QCOMPARE(fake_->negotiatedVersion(), 1);
    const Eigen::Isometry3d start = robot.latestState()->T_base_tool;
    Eigen::Isometry3d target = start;
    target.translation().z() += 0.01;
    QVERIFY2(robot.moveL(target, 0.2, 2.0).ok(), "moveL under v1");
    auto done = robot.waitForMotion(5);
    QVERIFY2(done.ok(), text(done).c_str());
  }

  void notFoundNamesTheVariable() {
    ur::RtdeClientOptions o;
    o.host = "127.0.0.1";
    o.port = fake_->rtdePort();
    o.replyTimeoutS = 1;
    o.outputs = {"actual_q", "actual_flux_capacitor"};
    ur::RtdeClient client(o);
    auto r = client.connect();
    QCOMPARE(codeOf(r), ErrorCode::kNotFound);
    QVERIFY2(contains(r.error().message, "'actual_flux_capacitor'"), r.error().message.c_str());
    QVERIFY(!client.isStreaming());
    // Input side.
    o.outputs = {"actual_q"};
    o.inputs = {{"input_int_register_24", "input_int_register_99"}};
    ur::RtdeClient client2(o);
    auto r2 = client2.connect();
    QCOMPARE(codeOf(r2), ErrorCode::kNotFound);
    QVERIFY(contains(r2.error().message, "'input_int_register_99'"));
  }

  void inUseNamesTheVariable() {
    fake_->setInUse("input_double_register_30");
    ur::UrRobot robot(options());
    auto r = robot.connect();
    QCOMPARE(codeOf(r), ErrorCode::kDeviceError);
    QVERIFY2(contains(r.error().message, "'input_double_register_30'"), r.error().message.c_str());
    QVERIFY(contains(r.error().message, "IN_USE"));
    QCOMPARE(robot.status().state, ConnectionState::kFault);
    QCOMPARE(codeOf(robot.moveJ(fake_->joints(), 0.5, 1)), ErrorCode::kDeviceError);
  }

  void movesThroughRegisters() {
    ur::UrRobot robot(options());
    QVERIFY(robot.connect().ok());
    std::vector<devices::RobotState> seen;
    std::mutex seenMutex;
    robot.subscribe([&](const devices::RobotState& s) {
      std::lock_guard<std::mutex> lock(seenMutex);
      seen.push_back(s);
    });
    // Three linear moves streamed without a new program.
    Eigen::Isometry3d target = robot.latestState()->T_base_tool;
    for (int k = 0; k < 3; ++k) {
      target.translation().x() += 0.01;
      auto ok = robot.moveL(target, 0.25, 2.5);
      QVERIFY2(ok.ok(), text(ok).c_str());
      QCOMPARE(codeOf(robot.moveL(target, 0.25, 2.5)), ErrorCode::kDeviceError);  // busy
      auto done = robot.waitForMotion(5);
      QVERIFY2(done.ok(), text(done).c_str());
      auto state = robot.latestState();
      QVERIFY((state->T_base_tool.translation() - target.translation()).norm() < 1e-6);
      QCOMPARE(state->stopReason, MotionStopReason::kCompleted);
      QVERIFY(!state->moving);
    }
    QCOMPARE(fake_->scriptsReceived(), 1);
    QVERIFY(fake_->commandsExecuted() >= 3);
    {
      std::lock_guard<std::mutex> lock(seenMutex);
      bool sawMoving = false;
      for (const auto& s : seen) sawMoving = sawMoving || s.moving;
      QVERIFY(sawMoving);
    }
    // A joint move.
    devices::JointVector q = fake_->joints();
    q[0] += 0.05;
    QVERIFY(robot.moveJ(q, 1.0, 4.0).ok());
    QVERIFY(robot.waitForMotion(5).ok());
    QVERIFY((fake_->joints() - q).norm() < 1e-9);
    // Speed slider and TCP offset travel through the same registers.
    QVERIFY(robot.setSpeedScaling(0.5).ok());
    QVERIFY(waitUntil([&] { return std::abs(fake_->speedSlider() - 0.5) < 1e-12; }, 1));
    QVERIFY(waitUntil([&] { return std::abs(robot.latestState()->speedScaling - 0.5) < 1e-12; }, 1));
    QCOMPARE(codeOf(robot.setSpeedScaling(0)), ErrorCode::kInvalidArgument);
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.translation().z() = 0.1;
    QVERIFY(robot.setTcp(tool).ok());
    QVERIFY(robot.tcp().isApprox(tool));
    core::UrKinematics kin(core::UrModel::kUr3, tool);
    QVERIFY(waitUntil(
        [&] {
          auto s = robot.latestState();
          return (s->T_base_tool.translation() - kin.forwardTool(s->q).translation()).norm() < 1e-9;
        },
        1));
  }

  void stopMidMove() {
    ur::UrRobot robot(options());
    QVERIFY(robot.connect().ok());
    devices::JointVector q = fake_->joints();
    q[0] += 1.0;
    QVERIFY(robot.moveJ(q, 0.5, 1.0).ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    QVERIFY(robot.latestState()->moving);
    const auto t0 = std::chrono::steady_clock::now();
    robot.stop();
    const double stopCallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    QVERIFY(stopCallS < 0.01);
    auto r = robot.waitForMotion(2);
    QCOMPARE(codeOf(r), ErrorCode::kCancelled);
    auto state = robot.latestState();
    QCOMPARE(state->stopReason, MotionStopReason::kStopRequested);
    QVERIFY(!state->moving);
    QVERIFY(std::abs(fake_->joints()[0] - q[0]) > 0.1);
    robot.stop();  // idle: no-op
    // The next command runs.
    QVERIFY(robot.moveJ(q, 2.0, 8.0).ok());
    QVERIFY(robot.waitForMotion(5).ok());
  }

  void protectiveStop() {
    ur::UrRobot robot(options());
    QVERIFY(robot.connect().ok());
    devices::JointVector q = fake_->joints();
    q[0] += 1.0;
    QVERIFY(robot.moveJ(q, 0.5, 1.0).ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    fake_->injectProtectiveStop();
    auto r = robot.waitForMotion(2);
    QCOMPARE(codeOf(r), ErrorCode::kDeviceError);
    QVERIFY2(contains(r.error().message, "protective_stop"), r.error().message.c_str());
    auto state = robot.latestState();
    QCOMPARE(state->safetyMode, SafetyMode::kProtectiveStop);
    QCOMPARE(state->stopReason, MotionStopReason::kProtectiveStop);
    auto refused = robot.moveJ(q, 0.5, 1.0);
    QCOMPARE(codeOf(refused), ErrorCode::kDeviceError);
    QVERIFY(contains(refused.error().message, "unlockProtectiveStop"));
    // Never unlocked on its own.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto requests = dashboard_->requests();
    QVERIFY(std::find(requests.begin(), requests.end(), "unlock protective stop") == requests.end());
    // The engineer unlocks; the controller leaves protective stop; the program is sent again.
    LogCapture log;
    QVERIFY(robot.unlockProtectiveStop("test engineer").ok());
    QVERIFY(log.any("test engineer"));
    fake_->clearProtectiveStop();
    QVERIFY(waitUntil([&] { return robot.latestState()->safetyMode == SafetyMode::kNormal; }, 1));
    auto again = robot.moveJ(q, 2.0, 8.0);
    QVERIFY2(again.ok(), text(again).c_str());
    QVERIFY(robot.waitForMotion(5).ok());
    QCOMPARE(fake_->scriptsReceived(), 2);
  }

  void silentPeerTimesOut() {
    ur::UrRobot robot(options());
    QVERIFY(robot.connect().ok());
    devices::JointVector q = fake_->joints();
    q[0] += 1.0;
    QVERIFY(robot.moveJ(q, 0.5, 1.0).ok());
    fake_->setSilent(true);
    auto r = robot.waitForMotion(3);
    QCOMPARE(codeOf(r), ErrorCode::kDeviceError);
    QVERIFY2(contains(r.error().message, "stopped answering"), r.error().message.c_str());
    QCOMPARE(robot.latestState().ok(), false);
    QVERIFY(robot.status().state != ConnectionState::kConnected);
    QVERIFY(waitUntil(
        [&] {
          return contains(robot.status().reason, "stopped answering") ||
                 robot.status().state == ConnectionState::kReconnecting;
        },
        1));
    fake_->setSilent(false);
    QVERIFY(waitUntil([&] { return connected(robot); }, 5));
    QVERIFY(robot.connectionCount() >= 2);
  }

  void connectionResetReconnects() {
    ur::UrRobot robot(options());
    QVERIFY(robot.connect().ok());
    QCOMPARE(fake_->setupOutputRequests(), 1);
    std::vector<ConnectionState> states;
    std::atomic<bool> watching{true};
    std::mutex statesMutex;
    std::thread watcher([&] {
      while (watching.load()) {
        const auto s = robot.status().state;
        {
          std::lock_guard<std::mutex> lock(statesMutex);
          if (states.empty() || states.back() != s) states.push_back(s);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
    fake_->resetConnection();
    QVERIFY(waitUntil([&] { return robot.connectionCount() == 2 && connected(robot); }, 5));
    watching.store(false);
    watcher.join();
    {
      std::lock_guard<std::mutex> lock(statesMutex);
      QVERIFY(std::find(states.begin(), states.end(), ConnectionState::kReconnecting) != states.end());
      QVERIFY(std::find(states.begin(), states.end(), ConnectionState::kConnected) != states.end());
    }
    QCOMPARE(robot.status().state, ConnectionState::kConnected);
    QCOMPARE(fake_->rtdeConnections(), 2);
    QCOMPARE(fake_->setupOutputRequests(), 2);
    QCOMPARE(fake_->setupInputRequests(), 2);
    QCOMPARE(fake_->scriptsReceived(), 2);
    Eigen::Isometry3d target = robot.latestState()->T_base_tool;
    target.translation().y() += 0.01;
    QVERIFY(robot.moveL(target, 0.25, 2.5).ok());
    QVERIFY(robot.waitForMotion(5).ok());
  }

  void malformedTrafficIsAClearError() {
    ur::UrRobot robot(options());
    QVERIFY(robot.connect().ok());
    LogCapture log;
    fake_->sendRaw(std::string("\x00\x01\x55", 3));  // size field 1
    QVERIFY(waitUntil([&] { return log.any("size field 1"); }, 2));
    QVERIFY(waitUntil([&] { return robot.connectionCount() == 2 && connected(robot); }, 5));
    fake_->sendRaw(std::string("\x00\x04\x42\x00", 4));  // unknown type
    QVERIFY(waitUntil([&] { return log.any("unknown type 0x42"); }, 2));
    QVERIFY(waitUntil([&] { return robot.connectionCount() == 3 && connected(robot); }, 5));
    fake_->sendRaw(std::string("\x00\x08\x55\x01\x00\x00\x00\x00", 8));  // data package of the wrong size
    QVERIFY(waitUntil([&] { return log.any("DATA_PACKAGE has 4 data bytes"); }, 2));
    QVERIFY(waitUntil([&] { return robot.connectionCount() == 4 && connected(robot); }, 5));
    // Text messages are logged, not fatal.
    fake_->sendTextMessage("joint 3 temperature high", ur::RtdeMessageLevel::kError);
    QVERIFY(waitUntil([&] { return log.any("joint 3 temperature high"); }, 2));
    QCOMPARE(robot.connectionCount(), 4);
    QVERIFY(robot.latestState().ok());
  }

  void invalidCommandsSendNothing() {
    ur::UrRobot robot(options());
    devices::JointVector q = fake_->joints();
    QCOMPARE(codeOf(robot.moveJ(q, 0.5, 1.0)), ErrorCode::kDeviceError);  // not connected
    QVERIFY(robot.connect().ok());
    const int before = fake_->commandsExecuted();
    QCOMPARE(codeOf(robot.moveJ(q, 0, 1.0)), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(robot.moveJ(q, 0.5, std::nan(""))), ErrorCode::kInvalidArgument);
    devices::JointVector bad = q;
    bad[1] = std::nan("");
    QCOMPARE(codeOf(robot.moveJ(bad, 0.5, 1.0)), ErrorCode::kInvalidArgument);
    bad = q;
    bad[2] = 7.0;
    auto limit = robot.moveJ(bad, 0.5, 1.0);
    QCOMPARE(codeOf(limit), ErrorCode::kInvalidArgument);
    QVERIFY(contains(limit.error().message, "joint 3"));
    Eigen::Isometry3d far = robot.latestState()->T_base_tool;
    far.translation().x() += 5.0;
    QCOMPARE(codeOf(robot.moveL(far, 0.25, 1.2)), ErrorCode::kNotFound);
    Eigen::Isometry3d sheared = robot.latestState()->T_base_tool;
    sheared.linear()(0, 1) += 0.5;
    QCOMPARE(codeOf(robot.moveL(sheared, 0.25, 1.2)), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(robot.moveL(robot.latestState()->T_base_tool, -1, 1.2)), ErrorCode::kInvalidArgument);
    Eigen::Isometry3d notRigid = Eigen::Isometry3d::Identity();
    notRigid.linear() *= 2;
    QCOMPARE(codeOf(robot.setTcp(notRigid)), ErrorCode::kInvalidArgument);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    QCOMPARE(fake_->commandsExecuted(), before);
    QVERIFY(robot.waitForMotion(0.1).ok());  // nothing commanded
  }

  void controlScriptStructure() {
    const std::string s = ur::controlScript(4242);
    QVERIFY(s.rfind("def specscan_control():\n", 0) == 0);
    QVERIFY(s.size() > 6 && s.substr(s.size() - 5) == "\nend\n");
    QVERIFY(contains(s, "write_output_integer_register(26, 4242)"));
    QVERIFY(contains(s, "movel(p["));
    QVERIFY(contains(s, "movej(cmd_target"));
    QVERIFY(contains(s, "stopl(") && contains(s, "stopj("));
    QVERIFY(contains(s, "kill mover"));
    QVERIFY(!contains(s, "{"));  // every template key substituted
    // Every register the program touches is in 24-47.
    for (const char* call :
         {"read_input_integer_register(", "read_input_float_register(", "write_output_integer_register("}) {
      for (std::size_t pos = s.find(call); pos != std::string::npos; pos = s.find(call, pos + 1)) {
        const int reg = std::atoi(s.c_str() + pos + std::strlen(call));
        QVERIFY2(reg >= 24 && reg <= 47, (std::string(call) + std::to_string(reg)).c_str());
      }
    }
    // Blocks balance: every def/thread/if/while opens one block closed by one "end".
    int open = 0;
    int ends = 0;
    std::size_t start = 0;
    while (start < s.size()) {
      const std::size_t nl = s.find('\n', start);
      std::string line = s.substr(start, nl - start);
      start = nl == std::string::npos ? s.size() : nl + 1;
      const std::size_t first = line.find_first_not_of(' ');
      if (first == std::string::npos) continue;
      line = line.substr(first);
      for (const char* kw : {"def ", "thread ", "if ", "while "})
        if (line.rfind(kw, 0) == 0) ++open;
      if (line == "end") ++ends;
    }
    QCOMPARE(ends, open);
    for (const auto& n : ur::controlInputNames()) {
      QVERIFY(ur::rtdeVariableType(n, true).has_value());
      const int reg = std::atoi(n.c_str() + n.rfind('_') + 1);
      QVERIFY(reg >= 24 && reg <= 47);
    }
    for (const auto& n : ur::controlOutputNames()) QVERIFY(ur::rtdeVariableType(n, false).has_value());
  }
};

QTEST_GUILESS_MAIN(TestUrRobot)
#include "tst_ur_robot.moc"
