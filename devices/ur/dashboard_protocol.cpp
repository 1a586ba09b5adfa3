#include "devices/ur/dashboard_protocol.h"

#include <cctype>
#include <cstdio>
#include <utility>

namespace specscan::devices::ur {

using core::ErrorCode;
using core::makeError;
using core::Result;

namespace {

constexpr const char* kFailedToExecute = "Failed to execute: ";
constexpr const char* kCouldNotUnderstand = "could not understand: ";
constexpr std::size_t kMaxProgramLength = 512;

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

bool equalsIgnoreCase(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

bool startsWithIgnoreCase(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && equalsIgnoreCase(s.substr(0, prefix.size()), prefix);
}

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

std::string trim(const std::string& s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && isBlank(s[b])) ++b;
  while (e > b && isBlank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

// A token as the controller prints enum names; anything else after a known prefix is not a mode name.
bool isUpperIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s) {
    if (!(std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) ||
          c == '_'))
      return false;
  }
  return true;
}

// Parses "<prefix><value>" where the prefix is matched case-insensitively (CB3 and e-Series differ in the
// capitalisation of a few replies; being lenient there costs nothing).
Result<std::string> valueAfterPrefix(const std::string& line, const std::string& command,
                                     const std::string& prefix) {
  auto checked = checkReply(line);
  if (!checked) return std::move(checked).withContext("parsing the reply to '" + command + "'");
  const std::string& t = checked.value();
  if (!startsWithIgnoreCase(t, prefix)) {
    return makeError(ErrorCode::kDeviceError, "unexpected reply to '" + command + "': '" +
                                                  quoteForMessage(t) + "' (expected '" + prefix + "...')");
  }
  return trim(t.substr(prefix.size()));
}

struct ModeName {
  const char* name;
  int value;
};

constexpr ModeName kRobotModes[] = {
    {"NO_CONTROLLER", -1}, {"DISCONNECTED", 0},      {"CONFIRM_SAFETY", 1}, {"BOOTING", 2},
    {"POWER_OFF", 3},      {"POWER_ON", 4},          {"IDLE", 5},           {"BACKDRIVE", 6},
    {"RUNNING", 7},        {"UPDATING_FIRMWARE", 8},
};

constexpr ModeName kSafetyModes[] = {
    {"NORMAL", 1},
    {"REDUCED", 2},
    {"PROTECTIVE_STOP", 3},
    {"RECOVERY", 4},
    {"SAFEGUARD_STOP", 5},
    {"SYSTEM_EMERGENCY_STOP", 6},
    {"ROBOT_EMERGENCY_STOP", 7},
    {"VIOLATION", 8},
    {"FAULT", 9},
    {"VALIDATE_JOINT_ID", 10},
    {"UNDEFINED_SAFETY_MODE", 11},
    {"AUTOMATIC_MODE_SAFEGUARD_STOP", 12},
    {"SYSTEM_THREE_POSITION_ENABLING_STOP", 13},
};

Result<SafetyMode> parseSafetyValue(const std::string& line, const std::string& command,
                                    const std::string& prefix) {
  auto value = valueAfterPrefix(line, command, prefix);
  if (!value) return value.error();
  const std::string& v = value.value();
  for (const auto& m : kSafetyModes) {
    if (v == m.name) return static_cast<SafetyMode>(m.value);
  }
  if (isUpperIdentifier(v)) return SafetyMode::kUndefinedSafetyMode;  // a newer controller's mode
  return makeError(ErrorCode::kUnsupportedFormat,
                   "malformed safety mode in the reply to '" + command + "': '" + quoteForMessage(v) + "'");
}

// Parses a non-negative decimal integer of at most 9 digits starting at `pos`; advances `pos`.
bool parseNumber(const std::string& s, std::size_t& pos, int& out) {
  std::size_t start = pos;
  long value = 0;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos])) && pos - start < 9) {
    value = value * 10 + (s[pos] - '0');
    ++pos;
  }
  if (pos == start) return false;
  if (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) return false;  // too many digits
  out = static_cast<int>(value);
  return true;
}

}  // namespace

std::string powerOnRequest() {
  return "power on";
}
std::string powerOffRequest() {
  return "power off";
}
std::string brakeReleaseRequest() {
  return "brake release";
}
std::string playRequest() {
  return "play";
}
std::string stopRequest() {
  return "stop";
}
std::string pauseRequest() {
  return "pause";
}
std::string robotModeRequest() {
  return "robotmode";
}
std::string safetyModeRequest() {
  return "safetymode";
}
std::string safetyStatusRequest() {
  return "safetystatus";
}
std::string programStateRequest() {
  return "programState";
}
std::string runningRequest() {
  return "running";
}
std::string isInRemoteControlRequest() {
  return "is in remote control";
}
std::string unlockProtectiveStopRequest() {
  return "unlock protective stop";
}
std::string polyscopeVersionRequest() {
  return "PolyscopeVersion";
}
std::string quitRequest() {
  return "quit";
}

Result<std::string> loadRequest(const std::string& program) {
  if (program.empty()) return makeError(ErrorCode::kInvalidArgument, "load: the program name is empty");
  if (program.size() > kMaxProgramLength) {
    return makeError(ErrorCode::kInvalidArgument,
                     "load: the program name is longer than " + std::to_string(kMaxProgramLength) + " bytes");
  }
  for (char c : program) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      return makeError(ErrorCode::kInvalidArgument,
                       "load: the program name holds a control byte: '" + quoteForMessage(program) + "'");
    }
  }
  if (program.front() == ' ' || program.back() == ' ') {
    return makeError(ErrorCode::kInvalidArgument,
                     "load: the program name has leading or trailing spaces: '" + program + "'");
  }
  return "load " + program;
}

std::string terminate(const std::string& request) {
  return request + "\n";
}

const char* programStateName(ProgramState state) {
  switch (state) {
    case ProgramState::kStopped:
      return "stopped";
    case ProgramState::kPlaying:
      return "playing";
    case ProgramState::kPaused:
      return "paused";
  }
  return "unknown";
}

Result<std::string> checkReply(const std::string& line) {
  if (line.size() > kMaxReplyLength) {
    return makeError(ErrorCode::kLimitExceeded, "Dashboard reply of " + std::to_string(line.size()) +
                                                    " bytes is longer than the limit of " +
                                                    std::to_string(kMaxReplyLength));
  }
  for (char c : line) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t' && c != '\r') || u >= 0x7f) {
      return makeError(ErrorCode::kCorruptData,
                       "Dashboard reply holds non-text bytes: '" + quoteForMessage(line) + "'");
    }
  }
  std::string t = trim(line);
  if (t.empty()) return makeError(ErrorCode::kCorruptData, "empty Dashboard reply");
  if (startsWith(t, kFailedToExecute)) {
    return makeError(ErrorCode::kDeviceError,
                     "the controller refused the command: '" + quoteForMessage(t) + "'");
  }
  if (startsWithIgnoreCase(t, kCouldNotUnderstand)) {
    return makeError(
        ErrorCode::kDeviceError,
        "the Dashboard server does not know the command (older software?): '" + quoteForMessage(t) + "'");
  }
  return t;
}

Result<void> expectExactReply(const std::string& line, const std::string& command,
                              const std::string& expected) {
  auto checked = checkReply(line);
  if (!checked) return std::move(checked).withContext("parsing the reply to '" + command + "'").error();
  if (checked.value() != expected) {
    return makeError(ErrorCode::kDeviceError, "unexpected reply to '" + command + "': '" +
                                                  quoteForMessage(checked.value()) + "' (expected '" +
                                                  expected + "')");
  }
  return {};
}

Result<void> parsePowerOnReply(const std::string& line) {
  return expectExactReply(line, powerOnRequest(), "Powering on");
}
Result<void> parsePowerOffReply(const std::string& line) {
  return expectExactReply(line, powerOffRequest(), "Powering off");
}
Result<void> parseBrakeReleaseReply(const std::string& line) {
  return expectExactReply(line, brakeReleaseRequest(), "Brake releasing");
}
Result<void> parsePlayReply(const std::string& line) {
  return expectExactReply(line, playRequest(), "Starting program");
}
Result<void> parseStopReply(const std::string& line) {
  return expectExactReply(line, stopRequest(), "Stopped");
}
Result<void> parsePauseReply(const std::string& line) {
  return expectExactReply(line, pauseRequest(), "Pausing program");
}
Result<void> parseUnlockProtectiveStopReply(const std::string& line) {
  return expectExactReply(line, unlockProtectiveStopRequest(), "Protective stop releasing");
}

Result<std::string> parseLoadReply(const std::string& line) {
  auto checked = checkReply(line);
  if (!checked) return std::move(checked).withContext("parsing the reply to 'load'");
  const std::string& t = checked.value();
  static const std::string kLoading = "Loading program:";  // the space may be trimmed away
  static const std::string kNotFound = "File not found: ";
  static const std::string kLoadError = "Error while loading program: ";
  if (startsWith(t, kLoading)) {
    std::string program = trim(t.substr(kLoading.size()));
    if (program.empty())
      return makeError(ErrorCode::kUnsupportedFormat, "'Loading program:' reply names no program");
    return program;
  }
  if (startsWith(t, kNotFound)) {
    return makeError(ErrorCode::kNotFound,
                     "the controller has no such program: '" + quoteForMessage(t) + "'");
  }
  if (startsWith(t, kLoadError)) {
    return makeError(ErrorCode::kDeviceError,
                     "the controller could not load the program: '" + quoteForMessage(t) + "'");
  }
  return makeError(ErrorCode::kDeviceError, "unexpected reply to 'load': '" + quoteForMessage(t) + "'");
}

Result<RobotMode> parseRobotModeReply(const std::string& line) {
  auto value = valueAfterPrefix(line, robotModeRequest(), "Robotmode:");
  if (!value) return value.error();
  for (const auto& m : kRobotModes) {
    if (value.value() == m.name) return static_cast<RobotMode>(m.value);
  }
  return makeError(ErrorCode::kUnsupportedFormat, "unknown robot mode in the reply to 'robotmode': '" +
                                                      quoteForMessage(value.value()) + "'");
}

Result<SafetyMode> parseSafetyModeReply(const std::string& line) {
  return parseSafetyValue(line, safetyModeRequest(), "Safetymode:");
}

Result<SafetyMode> parseSafetyStatusReply(const std::string& line) {
  return parseSafetyValue(line, safetyStatusRequest(), "Safetystatus:");
}

Result<bool> parseRemoteControlReply(const std::string& line) {
  auto checked = checkReply(line);
  if (!checked) return std::move(checked).withContext("parsing the reply to 'is in remote control'").error();
  if (equalsIgnoreCase(checked.value(), "true")) return true;
  if (equalsIgnoreCase(checked.value(), "false")) return false;
  return makeError(ErrorCode::kDeviceError, "unexpected reply to 'is in remote control': '" +
                                                quoteForMessage(checked.value()) +
                                                "' (expected true or false)");
}

Result<bool> parseRunningReply(const std::string& line) {
  auto value = valueAfterPrefix(line, runningRequest(), "Program running:");
  if (!value) return value.error();
  if (equalsIgnoreCase(value.value(), "true")) return true;
  if (equalsIgnoreCase(value.value(), "false")) return false;
  return makeError(
      ErrorCode::kUnsupportedFormat,
      "malformed reply to 'running': '" + quoteForMessage(value.value()) + "' (expected true or false)");
}

Result<ProgramStateReply> parseProgramStateReply(const std::string& line) {
  auto checked = checkReply(line);
  if (!checked) return std::move(checked).withContext("parsing the reply to 'programState'").error();
  const std::string& t = checked.value();
  const std::size_t space = t.find_first_of(" \t");
  const std::string word = t.substr(0, space);
  ProgramStateReply reply;
  if (word == "STOPPED") {
    reply.state = ProgramState::kStopped;
  } else if (word == "PLAYING") {
    reply.state = ProgramState::kPlaying;
  } else if (word == "PAUSED") {
    reply.state = ProgramState::kPaused;
  } else {
    return makeError(ErrorCode::kDeviceError, "unexpected reply to 'programState': '" + quoteForMessage(t) +
                                                  "' (expected STOPPED, PLAYING or PAUSED)");
  }
  if (space != std::string::npos) reply.program = trim(t.substr(space));
  return reply;
}

Result<PolyscopeVersion> parsePolyscopeVersionReply(const std::string& line) {
  auto value = valueAfterPrefix(line, polyscopeVersionRequest(), "URSoftware");
  if (!value) return value.error();
  const std::string& v = value.value();
  PolyscopeVersion version;
  std::size_t pos = 0;
  int* fields[] = {&version.major, &version.minor, &version.bugfix, &version.build};
  int parsed = 0;
  for (int* field : fields) {
    if (parsed > 0) {
      if (pos >= v.size() || v[pos] != '.') break;
      ++pos;
    }
    if (!parseNumber(v, pos, *field)) {
      return makeError(ErrorCode::kUnsupportedFormat,
                       "malformed version in the reply to 'PolyscopeVersion': '" + quoteForMessage(v) + "'");
    }
    ++parsed;
  }
  if (parsed < 2) {
    return makeError(
        ErrorCode::kUnsupportedFormat,
        "the reply to 'PolyscopeVersion' has no major.minor version: '" + quoteForMessage(v) + "'");
  }
  if (pos < v.size() && !isBlank(v[pos])) {
    return makeError(ErrorCode::kUnsupportedFormat,
                     "malformed version in the reply to 'PolyscopeVersion': '" + quoteForMessage(v) + "'");
  }
  version.text = checkReply(line).value();
  return version;
}

Result<void> checkCommandSupported(const std::string& request, const PolyscopeVersion& version) {
  struct Since {
    const char* command;
    int cb3Major, cb3Minor;  // -1: not on CB3
    int eMajor, eMinor;      // -1: not on e-Series
  };
  // devices.md 1.4, column "since (CB3 / e-Series)"; a single number is a CB3 minimum that every e-Series
  // has.
  static constexpr Since kSince[] = {
      {"power on", 3, 0, 5, 0},
      {"power off", 3, 0, 5, 0},
      {"brake release", 3, 0, 5, 0},
      {"play", 1, 4, 5, 0},
      {"robotmode", 1, 6, 5, 0},
      {"safetymode", 3, 0, 5, 0},
      {"safetystatus", -1, 0, 5, 4},
      {"programState", 1, 8, 5, 0},
      {"unlock protective stop", 3, 1, 5, 0},
      {"close safety popup", 3, 1, 5, 0},
      {"restart safety", 3, 7, 5, 1},
      {"is in remote control", -1, 0, 5, 6},
      {"get robot model", 3, 12, 5, 6},
      {"get serial number", 3, 12, 5, 6},
  };
  const std::string command = startsWith(request, "load ") ? std::string("load") : request;
  for (const auto& s : kSince) {
    if (command != s.command) continue;
    const bool e = version.isESeries();
    const int needMajor = e ? s.eMajor : s.cb3Major;
    const int needMinor = e ? s.eMinor : s.cb3Minor;
    const std::string have = std::to_string(version.major) + "." + std::to_string(version.minor);
    if (needMajor < 0) {
      return makeError(ErrorCode::kDeviceError, "'" + command + "' is not available on " +
                                                    (e ? "e-Series" : "CB3") + " controllers (PolyScope " +
                                                    have + ")");
    }
    if (!version.atLeast(needMajor, needMinor)) {
      return makeError(ErrorCode::kDeviceError,
                       "'" + command + "' needs PolyScope " + std::to_string(needMajor) + "." +
                           std::to_string(needMinor) + " or later; the controller has " + have);
    }
    return {};
  }
  return {};
}

const char* dashboardRobotModeName(RobotMode mode) {
  for (const auto& m : kRobotModes) {
    if (static_cast<int>(mode) == m.value) return m.name;
  }
  return "UNKNOWN";
}

const char* dashboardSafetyModeName(SafetyMode mode) {
  for (const auto& m : kSafetyModes) {
    if (static_cast<int>(mode) == m.value) return m.name;
  }
  return "UNKNOWN";
}

std::string quoteForMessage(const std::string& text, std::size_t maxLength) {
  std::string out;
  for (char c : text) {
    if (out.size() >= maxLength) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(u));
      out += buf;
    }
  }
  return out;
}

}  // namespace specscan::devices::ur
