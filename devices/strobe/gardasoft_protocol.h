// Gardasoft RT-series strobe controller protocol (devices.md section 4): pure command formatting and reply
// parsing, no I/O. Used by GardasoftStrobe over any transport (TCP now, RS-232 later).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace specscan::devices::gardasoft {

/// Every command line ends with CR; replies end with this prompt character.
inline constexpr char kLineEnd = '\r';
inline constexpr char kPrompt = '>';
/// TCP port that takes commands on Ethernet models.
inline constexpr int kTcpPort = 30313;
/// Longest reply block we accept (echo + reply lines + prompt); real replies are < 200 bytes.
inline constexpr std::size_t kMaxReplyBytes = 1024;

/// Command set of a controller family, picked from the `VR` reply.
enum class Dialect {
  kRt,     ///< RT200/220/260/420/460/820F/860F: `RTc,p,d,s`, `RSc,s`, `TRc`, `STc`, `GR`, `Err n`
  kPp600,  ///< older PP600F: `RT2M1P0.1D15` / `RC2C0V5350E7000` (detected, not driven by this driver)
  kUnknown,
};
const char* dialectName(Dialect dialect);

/// Parsed `VR` reply, e.g. "RT420-20 (HW02) V031".
struct VersionInfo {
  std::string raw;       ///< the reply line as received (trimmed)
  std::string model;     ///< "RT420-20"
  std::string hardware;  ///< "HW02" (empty when absent)
  std::string firmware;  ///< "V031" (empty when absent)
  Dialect dialect = Dialect::kUnknown;
};

/// How the driver must treat an `Err n` code.
enum class ErrorSeverity {
  kWarning,   ///< the command took effect (Err 5: value clamped) or a non-operational problem (EEPROM save)
  kRejected,  ///< the command was not executed (Err 1-4); the controller is fine
  kError,     ///< the light cannot work until fixed (no rating, sensing error); not a hardware fault
  kFatal,     ///< the controller shut the output down (over-current, over-temperature, dissipation, heat)
};

/// Meaning, severity and what an operator should do for one controller error code. Unknown codes: severity
/// kError, meaning "unknown error n".
struct ErrorInfo {
  int code = 0;
  ErrorSeverity severity = ErrorSeverity::kError;
  std::string meaning;  ///< e.g. "over-temperature (about 65-70 degC)"
  std::string
      nextStep;  ///< e.g. "let the controller cool down and check its ventilation"; empty for warnings
};
ErrorInfo errorInfo(int code);

/// Asynchronous event `Evtc,e` (enabled by `GT1`).
struct Event {
  int channel = 0;
  int code = 0;  ///< 1-127: error number; 128: light OK; 129: no rating; 130: over-temperature; ...
};
/// Meaning of an event code ("light connected OK", "error 44: over-temperature ...").
std::string eventMeaning(int code);

/// One reply block, split up: data lines (echo removed), `Err n` codes and events, in order of arrival.
struct Reply {
  std::vector<std::string> lines;
  std::vector<int> errors;
  std::vector<Event> events;
};

/// Parses the bytes received for `command` (without CR) up to and including the prompt `>`.
/// Accepts LF/CR in any combination, with or without the command echo, events anywhere, `Err n` with or
/// without a space and glued to the echo ("GRErr 21"). Errors: kCorruptData for a missing prompt (partial
/// reply), bytes that are not printable ASCII/CR/LF/TAB, a malformed `Err`/`Evt` line; kLimitExceeded for a
/// block longer than kMaxReplyBytes. Never throws.
core::Result<Reply> parseReply(std::string_view raw, std::string_view command);

/// Parses a `VR` reply line. kCorruptData when empty or not printable.
core::Result<VersionInfo> parseVersion(std::string_view line);

/// Parsed `STc` status of one channel, e.g.
/// "CH1,MD0,S 50.0, 0.0,DL1.000ms,PU1.000ms,RT 0.0us,IP1,FL0,CS0.000A,RA0.000A". SI units.
struct ChannelStatus {
  int channel = 0;
  int mode = 0;                     ///< 0 continuous, 1 pulse, 2 switched, 3 selected
  double brightnessPercent = 0.0;   ///< S, first value
  double brightness2Percent = 0.0;  ///< S, second value (selected mode)
  double delayS = 0.0;              ///< DL
  double pulseWidthS = 0.0;         ///< PU
  double retriggerS = 0.0;          ///< RT
  int triggerInput = 0;             ///< IP
  int flags = 0;                    ///< FL (raw; meaning not verified against hardware)
  double currentA = 0.0;            ///< CS
  double ratingA = 0.0;             ///< RA
};
/// Parses one status line. CH and MD are required; other fields are optional, unknown fields are ignored.
/// kCorruptData naming the bad field otherwise.
core::Result<ChannelStatus> parseChannelStatus(std::string_view line);
/// Finds and parses the status line of `channel` among reply lines; kNotFound when absent.
core::Result<ChannelStatus> findChannelStatus(const std::vector<std::string>& lines, int channel);

// Command formatting (RT dialect). Channel 1-8; no CR appended. Numbers use a dot whatever the C locale and
// at most 3 decimals (ms to 1 us, % to 0.001); times are sent in ms (the controller's default unit).
/// `VR`
std::string formatVersionQuery();
/// `RSc,s`: continuous at `brightnessPercent`.
std::string formatContinuous(int channel, double brightnessPercent);
/// `RTc,p,d,s`: pulse mode, width and delay in s, brightness in %.
std::string formatPulse(int channel, double pulseWidthS, double delayS, double brightnessPercent);
/// `TRc`: one software trigger.
std::string formatTrigger(int channel);
/// `STc`: status of one channel.
std::string formatStatus(int channel);
/// `GR`: read and clear the last error.
std::string formatGetError();
/// `GTm`: events on (true) / off.
std::string formatEvents(bool enable);
/// `RPc,i`: trigger input `input` fires output `channel`.
std::string formatTriggerInput(int channel, int input);

/// Locale-independent number text with at most `decimals` decimals, trailing zeros removed ("0.05", "80").
std::string formatNumber(double value, int decimals = 3);

}  // namespace specscan::devices::gardasoft
