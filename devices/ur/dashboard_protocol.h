// UR Dashboard server protocol (TCP 29999, ASCII, one `\n`-terminated line per request and per reply;
// devices.md 1.4) as pure functions: the request strings and the parsing of replies into typed values.
// No I/O here; DashboardClient does the talking. Qt-free.
#pragma once

#include <cstddef>
#include <string>

#include "core/common/result.h"
#include "devices/robot.h"

namespace specscan::devices::ur {

/// The Dashboard server's TCP port.
constexpr int kDashboardPort = 29999;
/// The greeting the server sends on connect (without the line terminator).
constexpr const char* kDashboardBanner = "Connected: Universal Robots Dashboard Server";
/// Longest reply line accepted (bytes, without the terminator). Real replies are well under 200 bytes; a
/// longer line means the peer is not a Dashboard server.
constexpr std::size_t kMaxReplyLength = 1024;

// ---- requests --------------------------------------------------------------------------------------------
// Each returns the command WITHOUT the line terminator; terminate() appends it. The strings are exactly the
// ones of devices.md 1.4.

std::string powerOnRequest();               ///< "power on"
std::string powerOffRequest();              ///< "power off"
std::string brakeReleaseRequest();          ///< "brake release"
std::string playRequest();                  ///< "play"
std::string stopRequest();                  ///< "stop"
std::string pauseRequest();                 ///< "pause"
std::string robotModeRequest();             ///< "robotmode"
std::string safetyModeRequest();            ///< "safetymode"
std::string safetyStatusRequest();          ///< "safetystatus" (e-Series 5.4+)
std::string programStateRequest();          ///< "programState"
std::string runningRequest();               ///< "running"
std::string isInRemoteControlRequest();     ///< "is in remote control" (e-Series 5.6+)
std::string unlockProtectiveStopRequest();  ///< "unlock protective stop"
std::string polyscopeVersionRequest();      ///< "PolyscopeVersion"
std::string quitRequest();                  ///< "quit"

/// "load <program>" for a program path on the controller (e.g. "scan.urp" or "/programs/scan.urp").
/// kInvalidArgument when `program` is empty, longer than 512 bytes, has leading/trailing spaces, or holds a
/// control byte (a '\n' would inject a second command).
core::Result<std::string> loadRequest(const std::string& program);

/// `request` + "\n": what goes on the wire.
std::string terminate(const std::string& request);

// ---- replies ---------------------------------------------------------------------------------------------
// Every parser takes one reply line WITHOUT its '\n' (a trailing '\r' and surrounding blanks are ignored) and
// never throws or crashes on any input. Errors, common to all parsers:
//   kLimitExceeded  the line is longer than kMaxReplyLength;
//   kCorruptData    the line is empty or holds control / non-ASCII bytes (not a Dashboard reply);
//   kDeviceError    the server refused: "Failed to execute: ...", "could not understand: ..." (the latter
//                   text is unverified, devices.md 1.4 [U]), or any other printable reply that is not the
//                   documented success reply (the message quotes it: e-Series refusals such as remote-control
//                   or safety messages are not documented, so they land here verbatim);
//   kUnsupportedFormat  the reply has the right prefix but an unknown or malformed value (e.g. a robot mode
//                   name that is not documented).

/// The Dashboard program state ("programState" reply).
enum class ProgramState { kStopped, kPlaying, kPaused };

/// Stable lower-case names ("stopped", "playing", "paused").
const char* programStateName(ProgramState state);

/// A parsed "programState" reply: `(STOPPED|PLAYING|PAUSED) <program>`.
struct ProgramStateReply {
  ProgramState state = ProgramState::kStopped;
  std::string program;  ///< the loaded program's name as the server gives it; may be empty
};

/// A parsed "PolyscopeVersion" reply ("URSoftware 5.11.1.108318 (Dec 06 2021)").
struct PolyscopeVersion {
  int major = 0;
  int minor = 0;
  int bugfix = 0;
  int build = 0;     ///< 0 when the reply has no build number
  std::string text;  ///< the whole reply line, trimmed
  /// e-Series (PolyScope 5.x and later) as opposed to CB3 (PolyScope 3.x).
  bool isESeries() const { return major >= 5; }
  /// True when this version is at least major.minor.
  bool atLeast(int wantMajor, int wantMinor) const {
    return major > wantMajor || (major == wantMajor && minor >= wantMinor);
  }
};

/// The trimmed line (no trailing '\r', no surrounding blanks) after the checks common to all parsers
/// (length, control bytes, "Failed to execute", "could not understand"). Exposed for DashboardClient's raw
/// request and for tests.
core::Result<std::string> checkReply(const std::string& line);

/// A reply to `command` that must be exactly `expected` (after trimming); kDeviceError quoting the reply
/// otherwise. Used for the fixed-text replies below.
core::Result<void> expectExactReply(const std::string& line, const std::string& command,
                                    const std::string& expected);

core::Result<void> parsePowerOnReply(const std::string& line);               ///< "Powering on"
core::Result<void> parsePowerOffReply(const std::string& line);              ///< "Powering off"
core::Result<void> parseBrakeReleaseReply(const std::string& line);          ///< "Brake releasing"
core::Result<void> parsePlayReply(const std::string& line);                  ///< "Starting program"
core::Result<void> parseStopReply(const std::string& line);                  ///< "Stopped"
core::Result<void> parsePauseReply(const std::string& line);                 ///< "Pausing program"
core::Result<void> parseUnlockProtectiveStopReply(const std::string& line);  ///< "Protective stop releasing"

/// "Loading program: <path>" -> the path. "File not found: ..." -> kNotFound; "Error while loading
/// program: ..." -> kDeviceError.
core::Result<std::string> parseLoadReply(const std::string& line);

/// "Robotmode: <MODE>" (NO_CONTROLLER, DISCONNECTED, CONFIRM_SAFETY, BOOTING, POWER_OFF, POWER_ON, IDLE,
/// BACKDRIVE, RUNNING, UPDATING_FIRMWARE). An unknown name -> kUnsupportedFormat.
core::Result<RobotMode> parseRobotModeReply(const std::string& line);

/// "Safetymode: <MODE>" (NORMAL, REDUCED, PROTECTIVE_STOP, RECOVERY, SAFEGUARD_STOP, SYSTEM_EMERGENCY_STOP,
/// ROBOT_EMERGENCY_STOP, VIOLATION, FAULT, VALIDATE_JOINT_ID, UNDEFINED_SAFETY_MODE,
/// AUTOMATIC_MODE_SAFEGUARD_STOP, SYSTEM_THREE_POSITION_ENABLING_STOP). A well-formed but unknown name
/// (upper-case letters, digits, '_': a newer controller's mode) maps to kUndefinedSafetyMode, as robot.h
/// asks.
core::Result<SafetyMode> parseSafetyModeReply(const std::string& line);

/// "Safetystatus: <STATUS>" (e-Series 5.4+). The status names are the safety-mode names above, so the
/// result is a SafetyMode with the same rules.
core::Result<SafetyMode> parseSafetyStatusReply(const std::string& line);

/// "true" / "false" (case-insensitive) for "is in remote control".
core::Result<bool> parseRemoteControlReply(const std::string& line);

/// "Program running: true|false" for "running".
core::Result<bool> parseRunningReply(const std::string& line);

/// "(STOPPED|PLAYING|PAUSED) <program>"; the program part may be missing (-> empty).
core::Result<ProgramStateReply> parseProgramStateReply(const std::string& line);

/// "URSoftware <major>.<minor>[.<bugfix>[.<build>]] ..." -> version numbers.
core::Result<PolyscopeVersion> parsePolyscopeVersionReply(const std::string& line);

/// Whether the controller with `version` knows `request` (one of the request strings above; "load ..."
/// counts as "load"), from the "since" column of devices.md 1.4: e.g. "safetystatus" needs e-Series 5.4,
/// "is in remote control" e-Series 5.6 (CB3 has neither), "power on" CB3 3.0 / e-Series 5.0. OK for commands
/// with no documented minimum; kDeviceError naming the needed version otherwise.
core::Result<void> checkCommandSupported(const std::string& request, const PolyscopeVersion& version);

/// The controller name for a mode ("POWER_OFF"); "UNKNOWN" for a value outside the enum.
const char* dashboardRobotModeName(RobotMode mode);
/// The controller name for a safety mode ("PROTECTIVE_STOP"); "UNKNOWN" for a value outside the enum.
const char* dashboardSafetyModeName(SafetyMode mode);

/// `text` made safe for a log line or an error message: printable ASCII kept, other bytes as \xNN, cut to
/// `maxLength` characters with "..." appended.
std::string quoteForMessage(const std::string& text, std::size_t maxLength = 80);

}  // namespace specscan::devices::ur
