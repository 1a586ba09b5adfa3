// UR Dashboard: exact request strings, parsing of every documented reply and of malformed ones, a seeded
// parser fuzz loop, and DashboardClient against FakeDashboard on 127.0.0.1 (power-on sequence, typed
// queries, the logged protective-stop unlock, silence / disconnect / garbage / wrong banner).
#include <QtTest>

#include <atomic>
#include <chrono>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/common/log.h"
#include "devices/ur/dashboard_client.h"
#include "devices/ur/dashboard_protocol.h"
#include "tests/devices/fake_dashboard.h"

using namespace specscan;
using core::ErrorCode;
using devices::RobotMode;
using devices::SafetyMode;
using tests::FakeDashboard;
namespace ur = devices::ur;

namespace {

double elapsedS(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

template <typename T>
ErrorCode codeOf(const core::Result<T>& r) {
  return r.ok() ? ErrorCode::kInternal : r.error().code;
}

/// Captures log records while alive.
class LogCapture {
 public:
  LogCapture() {
    id_ = core::addLogSink([this](const core::LogRecord& r) {
      std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back(r.message);
    });
  }
  ~LogCapture() { core::removeLogSink(id_); }
  std::vector<std::string> messages() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }

 private:
  int id_ = 0;
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

constexpr double kReplyTimeoutS = 0.5;

}  // namespace

class TestDashboardClient : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<FakeDashboard> fake_;
  std::unique_ptr<ur::DashboardClient> client_;

  ur::DashboardClientOptions options() const {
    ur::DashboardClientOptions o;
    o.host = "127.0.0.1";
    o.port = fake_->port();
    o.connectTimeoutS = kReplyTimeoutS;
    o.replyTimeoutS = kReplyTimeoutS;
    o.pollPeriodS = 0.005;
    return o;
  }

 private slots:
  void init() {
    fake_ = std::make_unique<FakeDashboard>();
    QVERIFY2(fake_->start(), fake_->lastError().c_str());
    client_ = std::make_unique<ur::DashboardClient>(options());
  }
  void cleanup() {
    client_.reset();
    fake_.reset();
  }

  // ---- protocol: requests --------------------------------------------------------------------------------
  void requestStringsAreExact() {
    QCOMPARE(ur::powerOnRequest(), std::string("power on"));
    QCOMPARE(ur::powerOffRequest(), std::string("power off"));
    QCOMPARE(ur::brakeReleaseRequest(), std::string("brake release"));
    QCOMPARE(ur::playRequest(), std::string("play"));
    QCOMPARE(ur::stopRequest(), std::string("stop"));
    QCOMPARE(ur::pauseRequest(), std::string("pause"));
    QCOMPARE(ur::robotModeRequest(), std::string("robotmode"));
    QCOMPARE(ur::safetyModeRequest(), std::string("safetymode"));
    QCOMPARE(ur::safetyStatusRequest(), std::string("safetystatus"));
    QCOMPARE(ur::programStateRequest(), std::string("programState"));
    QCOMPARE(ur::runningRequest(), std::string("running"));
    QCOMPARE(ur::isInRemoteControlRequest(), std::string("is in remote control"));
    QCOMPARE(ur::unlockProtectiveStopRequest(), std::string("unlock protective stop"));
    QCOMPARE(ur::polyscopeVersionRequest(), std::string("PolyscopeVersion"));
    QCOMPARE(ur::quitRequest(), std::string("quit"));
    QCOMPARE(ur::terminate("power on"), std::string("power on\n"));
    QCOMPARE(ur::kDashboardPort, 29999);
    QCOMPARE(std::string(ur::kDashboardBanner), std::string("Connected: Universal Robots Dashboard Server"));
    auto load = ur::loadRequest("/programs/scan.urp");
    QVERIFY(load.ok());
    QCOMPARE(load.value(), std::string("load /programs/scan.urp"));
  }

  void loadRequestRejectsBadNames() {
    for (const std::string& bad :
         {std::string(), std::string("a.urp\nplay"), std::string(" a.urp"), std::string("a.urp "),
          std::string("a\r"), std::string(600, 'x'), std::string("a\0b", 3)}) {
      auto r = ur::loadRequest(bad);
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    }
  }

  // ---- protocol: documented replies
  // ------------------------------------------------------------------------
  void fixedRepliesParse() {
    struct Case {
      core::Result<void> (*parse)(const std::string&);
      const char* good;
    };
    const Case cases[] = {{ur::parsePowerOnReply, "Powering on"},
                          {ur::parsePowerOffReply, "Powering off"},
                          {ur::parseBrakeReleaseReply, "Brake releasing"},
                          {ur::parsePlayReply, "Starting program"},
                          {ur::parseStopReply, "Stopped"},
                          {ur::parsePauseReply, "Pausing program"},
                          {ur::parseUnlockProtectiveStopReply, "Protective stop releasing"}};
    for (const auto& c : cases) {
      QVERIFY2(c.parse(c.good).ok(), c.good);
      QVERIFY2(c.parse(std::string(c.good) + "\r").ok(), c.good);  // CRLF servers
      QVERIFY2(c.parse(std::string(" ") + c.good + "  ").ok(), c.good);
      auto wrong = c.parse("Something else");
      QVERIFY(!wrong.ok());
      QCOMPARE(wrong.error().code, ErrorCode::kDeviceError);
      QVERIFY(contains(wrong.error().message, "Something else"));
      QVERIFY(contains(wrong.error().message, c.good));
    }
    auto failedPlay = ur::parsePlayReply("Failed to execute: play");
    QCOMPARE(codeOf(failedPlay), ErrorCode::kDeviceError);
    QVERIFY(contains(failedPlay.error().toString(), "Failed to execute: play"));
    QCOMPARE(codeOf(ur::parseStopReply("Failed to execute: stop")), ErrorCode::kDeviceError);
    auto unknown = ur::parsePowerOnReply("could not understand: 'power on'");
    QCOMPARE(codeOf(unknown), ErrorCode::kDeviceError);
    QVERIFY(contains(unknown.error().message, "does not know the command"));
  }

  void robotModeReplies() {
    const std::pair<const char*, RobotMode> modes[] = {{"NO_CONTROLLER", RobotMode::kNoController},
                                                       {"DISCONNECTED", RobotMode::kDisconnected},
                                                       {"CONFIRM_SAFETY", RobotMode::kConfirmSafety},
                                                       {"BOOTING", RobotMode::kBooting},
                                                       {"POWER_OFF", RobotMode::kPowerOff},
                                                       {"POWER_ON", RobotMode::kPowerOn},
                                                       {"IDLE", RobotMode::kIdle},
                                                       {"BACKDRIVE", RobotMode::kBackdrive},
                                                       {"RUNNING", RobotMode::kRunning},
                                                       {"UPDATING_FIRMWARE", RobotMode::kUpdatingFirmware}};
    for (const auto& [name, mode] : modes) {
      auto r = ur::parseRobotModeReply(std::string("Robotmode: ") + name);
      QVERIFY2(r.ok(), name);
      QCOMPARE(r.value(), mode);
      QCOMPARE(std::string(ur::dashboardRobotModeName(mode)), std::string(name));
    }
    QCOMPARE(ur::parseRobotModeReply("Robotmode: RUNNING\r").value(), RobotMode::kRunning);
    QCOMPARE(codeOf(ur::parseRobotModeReply("Robotmode: FLYING")), ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parseRobotModeReply("Robotmode:")), ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parseRobotModeReply("Safetymode: NORMAL")), ErrorCode::kDeviceError);
    QCOMPARE(codeOf(ur::parseRobotModeReply("Robotmode")), ErrorCode::kDeviceError);
  }

  void safetyModeAndStatusReplies() {
    const std::pair<const char*, SafetyMode> modes[] = {
        {"NORMAL", SafetyMode::kNormal},
        {"REDUCED", SafetyMode::kReduced},
        {"PROTECTIVE_STOP", SafetyMode::kProtectiveStop},
        {"RECOVERY", SafetyMode::kRecovery},
        {"SAFEGUARD_STOP", SafetyMode::kSafeguardStop},
        {"SYSTEM_EMERGENCY_STOP", SafetyMode::kSystemEmergencyStop},
        {"ROBOT_EMERGENCY_STOP", SafetyMode::kRobotEmergencyStop},
        {"VIOLATION", SafetyMode::kViolation},
        {"FAULT", SafetyMode::kFault},
        {"VALIDATE_JOINT_ID", SafetyMode::kValidateJointId},
        {"UNDEFINED_SAFETY_MODE", SafetyMode::kUndefinedSafetyMode},
        {"AUTOMATIC_MODE_SAFEGUARD_STOP", SafetyMode::kAutomaticModeSafeguardStop},
        {"SYSTEM_THREE_POSITION_ENABLING_STOP", SafetyMode::kSystemThreePositionEnablingStop}};
    for (const auto& [name, mode] : modes) {
      auto m = ur::parseSafetyModeReply(std::string("Safetymode: ") + name);
      QVERIFY2(m.ok(), name);
      QCOMPARE(m.value(), mode);
      auto s = ur::parseSafetyStatusReply(std::string("Safetystatus: ") + name);
      QVERIFY2(s.ok(), name);
      QCOMPARE(s.value(), mode);
    }
    // A newer controller's mode name: robot.h asks for kUndefinedSafetyMode.
    QCOMPARE(ur::parseSafetyModeReply("Safetymode: SOME_NEW_MODE_2").value(),
             SafetyMode::kUndefinedSafetyMode);
    QCOMPARE(codeOf(ur::parseSafetyModeReply("Safetymode: not a mode!")), ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parseSafetyModeReply("Safetymode:")), ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parseSafetyStatusReply("Safetymode: NORMAL")), ErrorCode::kDeviceError);
    QCOMPARE(codeOf(ur::parseSafetyStatusReply("could not understand: 'safetystatus'")),
             ErrorCode::kDeviceError);
  }

  void remoteRunningProgramStateReplies() {
    QCOMPARE(ur::parseRemoteControlReply("true").value(), true);
    QCOMPARE(ur::parseRemoteControlReply("false\r").value(), false);
    QCOMPARE(ur::parseRemoteControlReply("TRUE").value(), true);
    QCOMPARE(codeOf(ur::parseRemoteControlReply("maybe")), ErrorCode::kDeviceError);
    QCOMPARE(ur::parseRunningReply("Program running: true").value(), true);
    QCOMPARE(ur::parseRunningReply("Program running: false").value(), false);
    QCOMPARE(codeOf(ur::parseRunningReply("Program running: 1")), ErrorCode::kUnsupportedFormat);

    auto playing = ur::parseProgramStateReply("PLAYING scan.urp");
    QVERIFY(playing.ok());
    QCOMPARE(playing->state, ur::ProgramState::kPlaying);
    QCOMPARE(playing->program, std::string("scan.urp"));
    auto paused = ur::parseProgramStateReply("PAUSED /programs/my scan.urp");
    QCOMPARE(paused->state, ur::ProgramState::kPaused);
    QCOMPARE(paused->program, std::string("/programs/my scan.urp"));
    auto stopped = ur::parseProgramStateReply("STOPPED");
    QCOMPARE(stopped->state, ur::ProgramState::kStopped);
    QVERIFY(stopped->program.empty());
    QCOMPARE(codeOf(ur::parseProgramStateReply("RUNNING scan.urp")), ErrorCode::kDeviceError);
    QCOMPARE(std::string(ur::programStateName(ur::ProgramState::kPaused)), std::string("paused"));
  }

  void loadReplies() {
    auto ok = ur::parseLoadReply("Loading program: /programs/scan.urp");
    QVERIFY(ok.ok());
    QCOMPARE(ok.value(), std::string("/programs/scan.urp"));
    auto missing = ur::parseLoadReply("File not found: /programs/none.urp");
    QCOMPARE(codeOf(missing), ErrorCode::kNotFound);
    QVERIFY(contains(missing.error().message, "none.urp"));
    QCOMPARE(codeOf(ur::parseLoadReply("Error while loading program: /programs/bad.urp")),
             ErrorCode::kDeviceError);
    QCOMPARE(codeOf(ur::parseLoadReply("Loading program:")), ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parseLoadReply("Stopped")), ErrorCode::kDeviceError);
  }

  void versionRepliesAndSupport() {
    auto e = ur::parsePolyscopeVersionReply("URSoftware 5.11.1.108318 (Dec 06 2021)");
    QVERIFY(e.ok());
    QCOMPARE(e->major, 5);
    QCOMPARE(e->minor, 11);
    QCOMPARE(e->bugfix, 1);
    QCOMPARE(e->build, 108318);
    QVERIFY(e->isESeries());
    auto cb3 = ur::parsePolyscopeVersionReply("URSoftware 3.15.7.106331 (Oct 12 2021)");
    QVERIFY(cb3.ok());
    QCOMPARE(cb3->major, 3);
    QVERIFY(!cb3->isESeries());
    QCOMPARE(ur::parsePolyscopeVersionReply("URSoftware 3.4").value().minor, 4);
    QCOMPARE(codeOf(ur::parsePolyscopeVersionReply("URSoftware x.y")), ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parsePolyscopeVersionReply("URSoftware 5")), ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parsePolyscopeVersionReply("URSoftware 5.1234567890")),
             ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parsePolyscopeVersionReply("URSoftware 5.11x")), ErrorCode::kUnsupportedFormat);
    QCOMPARE(codeOf(ur::parsePolyscopeVersionReply("UR5e")), ErrorCode::kDeviceError);

    auto v = [](int major, int minor) {
      ur::PolyscopeVersion p;
      p.major = major;
      p.minor = minor;
      return p;
    };
    QVERIFY(!ur::checkCommandSupported("safetystatus", v(3, 15)).ok());
    QVERIFY(!ur::checkCommandSupported("safetystatus", v(5, 3)).ok());
    QVERIFY(ur::checkCommandSupported("safetystatus", v(5, 4)).ok());
    QVERIFY(!ur::checkCommandSupported("is in remote control", v(3, 15)).ok());
    QVERIFY(!ur::checkCommandSupported("is in remote control", v(5, 5)).ok());
    QVERIFY(ur::checkCommandSupported("is in remote control", v(5, 6)).ok());
    QVERIFY(ur::checkCommandSupported("power on", v(3, 0)).ok());
    QVERIFY(!ur::checkCommandSupported("power on", v(2, 9)).ok());
    QVERIFY(!ur::checkCommandSupported("unlock protective stop", v(3, 0)).ok());
    QVERIFY(ur::checkCommandSupported("unlock protective stop", v(3, 1)).ok());
    QVERIFY(ur::checkCommandSupported("load a.urp", v(3, 0)).ok());
    auto err = ur::checkCommandSupported("is in remote control", v(5, 5));
    QCOMPARE(err.error().code, ErrorCode::kDeviceError);
    QVERIFY(contains(err.error().message, "5.6"));
  }

  // ---- protocol: malformed input --------------------------------------------------------------------------
  void malformedRepliesGiveClearErrors() {
    QCOMPARE(codeOf(ur::parseRobotModeReply("")), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::parseRobotModeReply("\r")), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::parseRobotModeReply("   ")), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::parseRobotModeReply(std::string("Robotmode: RUN\0NING", 18))),
             ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::parsePowerOnReply("\xff\xfe")), ErrorCode::kCorruptData);
    QCOMPARE(codeOf(ur::parsePowerOnReply("Powering\x1b[0m on")), ErrorCode::kCorruptData);
    auto overlong = ur::parseSafetyModeReply("Safetymode: " + std::string(5000, 'A'));
    QCOMPARE(codeOf(overlong), ErrorCode::kLimitExceeded);
    // Partial replies (a line cut short) are not the documented text.
    QCOMPARE(codeOf(ur::parsePowerOnReply("Powering")), ErrorCode::kDeviceError);
    QCOMPARE(codeOf(ur::parseRobotModeReply("Robotmode: RUNN")), ErrorCode::kUnsupportedFormat);
    // Messages quote the bytes safely.
    auto binary = ur::parseStopReply(std::string("\x01\x02zz", 4));
    QVERIFY(contains(binary.error().message, "\\x01\\x02zz"));
    QCOMPARE(ur::quoteForMessage(std::string(200, 'b'), 10), std::string(10, 'b') + "...");
  }

  void seededFuzzNeverCrashes() {
    std::mt19937 rng(20261213u);
    const std::vector<std::string> seeds = {"Robotmode: ",
                                            "Safetymode: ",
                                            "Safetystatus: ",
                                            "Program running: ",
                                            "Loading program: ",
                                            "File not found: ",
                                            "URSoftware ",
                                            "PLAYING ",
                                            "Failed to execute: ",
                                            "could not understand: ",
                                            "Powering on",
                                            "true",
                                            "5.11.",
                                            "RUNNING",
                                            "PROTECTIVE_STOP"};
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZ_abcdefghijklmnopqrstuvwxyz0123456789 .:'/\r\t";
    int ok = 0;
    for (int i = 0; i < 2000; ++i) {
      std::string line;
      const int kind = static_cast<int>(rng() % 4);
      const std::size_t n = rng() % (kind == 3 ? 1500 : 40);
      if (kind != 0) line = seeds[rng() % seeds.size()];
      for (std::size_t k = 0; k < n; ++k) {
        line += kind == 1 ? static_cast<char>(rng() & 0xff) : alphabet[rng() % alphabet.size()];
      }
      auto check = [&](const auto& r) {
        if (r.ok()) {
          ++ok;
        } else {
          QVERIFY(!r.error().message.empty());
          QVERIFY(r.error().message.size() < 600);  // quoted, not echoed in full
        }
      };
      auto mode = ur::parseRobotModeReply(line);
      check(mode);
      if (mode.ok()) QVERIFY(std::string(ur::dashboardRobotModeName(mode.value())) != "UNKNOWN");
      auto safety = ur::parseSafetyModeReply(line);
      check(safety);
      if (safety.ok()) QVERIFY(std::string(ur::dashboardSafetyModeName(safety.value())) != "UNKNOWN");
      check(ur::parseSafetyStatusReply(line));
      check(ur::parseRemoteControlReply(line));
      check(ur::parseRunningReply(line));
      check(ur::parseProgramStateReply(line));
      check(ur::parseLoadReply(line));
      check(ur::parsePolyscopeVersionReply(line));
      check(ur::parsePowerOnReply(line));
      check(ur::parseUnlockProtectiveStopReply(line));
      check(ur::checkReply(line));
      check(ur::loadRequest(line));
    }
    QVERIFY(ok > 0);  // the generator does reach the success paths
  }

  // ---- client against the fake ----------------------------------------------------------------------------
  void connectReadsBanner() {
    QVERIFY(!client_->isConnected());
    auto r = client_->connect();
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QVERIFY(client_->isConnected());
    QCOMPARE(fake_->connections(), 1);
    client_->disconnect();
    QVERIFY(!client_->isConnected());
  }

  void wireRequestsAreExact() {
    QVERIFY(client_->connect().ok());
    fake_->addProgram("scan.urp");
    fake_->setRobotMode(RobotMode::kRunning);
    QVERIFY(client_->robotMode().ok());
    QVERIFY(client_->safetyMode().ok());
    QVERIFY(client_->safetyStatus().ok());
    QVERIFY(client_->isInRemoteControl().ok());
    QVERIFY(client_->load("scan.urp").ok());
    QVERIFY(client_->play().ok());
    QVERIFY(client_->pause().ok());
    QVERIFY(client_->stop().ok());
    QVERIFY(client_->programState().ok());
    QVERIFY(client_->polyscopeVersion().ok());
    QVERIFY(client_->brakeRelease().ok());
    QVERIFY(client_->powerOff().ok());
    QVERIFY(client_->powerOn().ok());
    const std::vector<std::string> expected = {
        "robotmode",     "safetymode", "safetystatus", "is in remote control", "load scan.urp",
        "play",          "pause",      "stop",         "programState",         "PolyscopeVersion",
        "brake release", "power off",  "power on"};
    QCOMPARE(fake_->requests(), expected);
  }

  void powerOnSequenceReachesRunning() {
    QVERIFY(client_->connect().ok());
    fake_->setTransitionPolls(3, 2);
    auto r = client_->powerOnAndReleaseBrakes(5.0);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QCOMPARE(fake_->robotMode(), RobotMode::kRunning);
    const auto req = fake_->requests();
    const std::vector<std::string> expected = {"robotmode", "power on",  "robotmode",     "robotmode",
                                               "robotmode", "robotmode", "brake release", "robotmode",
                                               "robotmode", "robotmode"};
    QCOMPARE(req, expected);
    QCOMPARE(client_->robotMode().value(), RobotMode::kRunning);
  }

  void powerOnWhenRunningIsNoOp() {
    QVERIFY(client_->connect().ok());
    fake_->setRobotMode(RobotMode::kRunning);
    QVERIFY(client_->powerOnAndReleaseBrakes(1.0).ok());
    QCOMPARE(fake_->requests(), std::vector<std::string>{"robotmode"});
  }

  void powerOnStuckTimesOutNamingTheStep() {
    QVERIFY(client_->connect().ok());
    fake_->setStuckInPowerOn(true);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = client_->powerOnAndReleaseBrakes(0.3);
    const double dt = elapsedS(t0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kTimeout);
    QVERIFY2(contains(r.error().toString(), "POWER_ON"), r.error().toString().c_str());
    QVERIFY2(contains(r.error().toString(), "waiting for IDLE after power on"), r.error().toString().c_str());
    QVERIFY2(dt >= 0.29 && dt < 0.3 + 0.5, std::to_string(dt).c_str());
    for (const auto& q : fake_->requests()) QVERIFY(q != "brake release");
  }

  void powerOnSequenceCanBeCancelled() {
    QVERIFY(client_->connect().ok());
    fake_->setStuckInPowerOn(true);
    std::vector<std::string> stages;
    core::JobContext job([&](double, const std::string& stage) { stages.push_back(stage); });
    std::thread canceller([&job] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      job.cancel();
    });
    const auto t0 = std::chrono::steady_clock::now();
    auto r = client_->powerOnAndReleaseBrakes(5.0, &job);
    const double dt = elapsedS(t0);
    canceller.join();
    QCOMPARE(codeOf(r), ErrorCode::kCancelled);
    QVERIFY2(dt < 1.0, std::to_string(dt).c_str());
    QVERIFY(!stages.empty());
    QCOMPARE(stages.front(), std::string("powering on"));
    QVERIFY(client_->isConnected());
  }

  void brakeReleaseRefusedInProtectiveStopAndNeverUnlocksOnItsOwn() {
    QVERIFY(client_->connect().ok());
    fake_->setSafetyMode(SafetyMode::kProtectiveStop);
    auto r = client_->powerOnAndReleaseBrakes(2.0);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kDeviceError);
    QVERIFY2(contains(r.error().toString(), "releasing the brakes"), r.error().toString().c_str());
    QVERIFY(contains(r.error().toString(), "Failed to execute: brake release"));
    for (const auto& q : fake_->requests()) QVERIFY(q != "unlock protective stop");
    QCOMPARE(fake_->safetyMode(), SafetyMode::kProtectiveStop);
    QVERIFY(client_->isConnected());  // a refusal is a normal reply: the connection stays usable
  }

  void typedQueries() {
    QVERIFY(client_->connect().ok());
    fake_->setRobotMode(RobotMode::kIdle);
    QCOMPARE(client_->robotMode().value(), RobotMode::kIdle);
    fake_->setSafetyMode(SafetyMode::kReduced);
    QCOMPARE(client_->safetyMode().value(), SafetyMode::kReduced);
    QCOMPARE(client_->safetyStatus().value(), SafetyMode::kReduced);
    QCOMPARE(client_->isInRemoteControl().value(), true);
    fake_->setRemoteControl(false);
    QCOMPARE(client_->isInRemoteControl().value(), false);
    fake_->setRemoteControl(true);
    fake_->setSafetyMode(SafetyMode::kNormal);

    auto missing = client_->load("none.urp");
    QCOMPARE(codeOf(missing), ErrorCode::kNotFound);
    QVERIFY(client_->isConnected());
    fake_->addProgram("/programs/scan.urp");
    QCOMPARE(client_->load("/programs/scan.urp").value(), std::string("/programs/scan.urp"));
    QCOMPARE(codeOf(client_->play()), ErrorCode::kDeviceError);  // not RUNNING yet
    fake_->setRobotMode(RobotMode::kRunning);
    QVERIFY(client_->play().ok());
    auto state = client_->programState();
    QVERIFY(state.ok());
    QCOMPARE(state->state, ur::ProgramState::kPlaying);
    QCOMPARE(state->program, std::string("/programs/scan.urp"));
    QCOMPARE(client_->request("running").value(), std::string("Program running: true"));
    QVERIFY(client_->stop().ok());
    QCOMPARE(client_->programState()->state, ur::ProgramState::kStopped);
    QCOMPARE(codeOf(client_->stop()), ErrorCode::kDeviceError);  // "Failed to execute: stop"

    auto version = client_->polyscopeVersion();
    QVERIFY(version.ok());
    QCOMPARE(version->major, 5);
    QCOMPARE(codeOf(client_->load("bad\nplay")), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(client_->request("two\nlines")), ErrorCode::kInvalidArgument);
    auto unknown = client_->request("dance");
    QCOMPARE(codeOf(unknown), ErrorCode::kDeviceError);
    QVERIFY(contains(unknown.error().message, "could not understand"));
    QVERIFY(client_->isConnected());
  }

  void cb3VersionGatesESeriesCommands() {
    fake_->setVersion("URSoftware 3.15.7.106331 (Oct 12 2021)", false);
    QVERIFY(client_->connect().ok());
    // Before the version is known the command goes out and the server's refusal comes back.
    QCOMPARE(codeOf(client_->isInRemoteControl()), ErrorCode::kDeviceError);
    QVERIFY(client_->polyscopeVersion().ok());
    fake_->clearRequests();
    auto remote = client_->isInRemoteControl();
    QCOMPARE(codeOf(remote), ErrorCode::kDeviceError);
    QVERIFY2(contains(remote.error().message, "CB3"), remote.error().message.c_str());
    QCOMPARE(codeOf(client_->safetyStatus()), ErrorCode::kDeviceError);
    QVERIFY(fake_->requests().empty());  // refused locally, nothing sent
    QVERIFY(client_->safetyMode().ok());
  }

  void notInRemoteControlRefusalIsQuoted() {
    QVERIFY(client_->connect().ok());
    fake_->setRemoteControl(false);
    auto r = client_->powerOn();
    QCOMPARE(codeOf(r), ErrorCode::kDeviceError);
    QVERIFY2(contains(r.error().message, "remote control"), r.error().message.c_str());
  }

  void unlockProtectiveStopIsLoggedWithWho() {
    QVERIFY(client_->connect().ok());
    fake_->setSafetyMode(SafetyMode::kProtectiveStop);
    LogCapture logs;
    auto r = client_->unlockProtectiveStop("j.doe (shift B)");
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QCOMPARE(fake_->safetyMode(), SafetyMode::kNormal);
    QCOMPARE(fake_->requests().back(), std::string("unlock protective stop"));
    const auto messages = logs.messages();
    QVERIFY(messages.size() >= 2);
    QVERIFY(contains(messages[0], "requested by 'j.doe (shift B)'"));
    const QRegularExpression utc("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ");
    QVERIFY2(utc.match(QString::fromStdString(messages[0])).hasMatch(), messages[0].c_str());
    QVERIFY(contains(messages.back(), "released"));

    fake_->clearRequests();
    auto anonymous = client_->unlockProtectiveStop("");
    QCOMPARE(codeOf(anonymous), ErrorCode::kInvalidArgument);
    QCOMPARE(codeOf(client_->unlockProtectiveStop("a\nb")), ErrorCode::kInvalidArgument);
    QVERIFY(fake_->requests().empty());
  }

  // ---- client: faults -------------------------------------------------------------------------------------
  void silenceTimesOutWithinTheTimeout() {
    QVERIFY(client_->connect().ok());
    fake_->setFault(FakeDashboard::Fault::kSilence);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = client_->robotMode();
    const double dt = elapsedS(t0);
    QCOMPARE(codeOf(r), ErrorCode::kTimeout);
    QVERIFY2(dt >= kReplyTimeoutS * 0.9 && dt < kReplyTimeoutS + 0.3, std::to_string(dt).c_str());
    QVERIFY(!client_->isConnected());
    QCOMPARE(codeOf(client_->robotMode()), ErrorCode::kDeviceError);  // "not connected"
  }

  void noBannerTimesOut() {
    fake_->setFault(FakeDashboard::Fault::kSilence);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = client_->connect();
    const double dt = elapsedS(t0);
    QCOMPARE(codeOf(r), ErrorCode::kTimeout);
    QVERIFY(contains(r.error().message, "banner"));
    QVERIFY2(dt < kReplyTimeoutS + 0.3, std::to_string(dt).c_str());
    QVERIFY(!client_->isConnected());
  }

  void disconnectMidReplyThenReconnect() {
    QVERIFY(client_->connect().ok());
    fake_->setFault(FakeDashboard::Fault::kDisconnectMidReply);
    auto r = client_->safetyMode();
    QCOMPARE(codeOf(r), ErrorCode::kDeviceError);
    QVERIFY2(contains(r.error().toString(), "safetymode"), r.error().toString().c_str());
    QVERIFY(!client_->isConnected());
    fake_->setFault(FakeDashboard::Fault::kNone);
    QVERIFY(client_->connect().ok());
    QCOMPARE(client_->safetyMode().value(), SafetyMode::kNormal);
    QCOMPARE(fake_->connections(), 2);
  }

  void garbageReplyIsCorruptDataAndDisconnects() {
    QVERIFY(client_->connect().ok());
    fake_->setFault(FakeDashboard::Fault::kGarbage);
    auto r = client_->robotMode();
    QCOMPARE(codeOf(r), ErrorCode::kCorruptData);
    QVERIFY(!client_->isConnected());
    fake_->setFault(FakeDashboard::Fault::kNone);
    QVERIFY(client_->connect().ok());
    QCOMPARE(client_->robotMode().value(), RobotMode::kPowerOff);
  }

  void overlongReplyIsLimitExceeded() {
    QVERIFY(client_->connect().ok());
    fake_->setFault(FakeDashboard::Fault::kOverlongReply);
    auto r = client_->robotMode();
    QCOMPARE(codeOf(r), ErrorCode::kLimitExceeded);
    QVERIFY(!client_->isConnected());
  }

  void wrongBannerIsRejected() {
    fake_->setFault(FakeDashboard::Fault::kWrongBanner);
    auto r = client_->connect();
    QCOMPARE(codeOf(r), ErrorCode::kDeviceError);
    QVERIFY2(contains(r.error().message, "wrong welcome banner"), r.error().message.c_str());
    QVERIFY(contains(r.error().message, "Gardasoft"));
    QVERIFY(!client_->isConnected());
  }

  void notConnectedAndRefused() {
    QCOMPARE(codeOf(client_->robotMode()), ErrorCode::kDeviceError);
    const int port = fake_->port();
    fake_->stop();
    ur::DashboardClientOptions o = options();
    o.port = port;
    ur::DashboardClient refused(o);
    QCOMPARE(codeOf(refused.connect()), ErrorCode::kDeviceError);
    o.host.clear();
    ur::DashboardClient noHost(o);
    QCOMPARE(codeOf(noHost.connect()), ErrorCode::kInvalidArgument);
  }

  void requestsFromManyThreadsDoNotCross() {
    QVERIFY(client_->connect().ok());
    fake_->setRobotMode(RobotMode::kIdle);
    fake_->setSafetyMode(SafetyMode::kReduced);
    std::atomic<int> failures{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&, t] {
        for (int i = 0; i < 50; ++i) {
          if (t % 2 == 0) {
            auto m = client_->robotMode();
            if (!m.ok() || m.value() != RobotMode::kIdle) ++failures;
          } else {
            auto s = client_->safetyMode();
            if (!s.ok() || s.value() != SafetyMode::kReduced) ++failures;
          }
        }
      });
    }
    for (auto& th : threads) th.join();
    QCOMPARE(failures.load(), 0);
    QCOMPARE(fake_->requests().size(), std::size_t(200));
  }
};

QTEST_GUILESS_MAIN(TestDashboardClient)
#include "tst_dashboard_client.moc"
