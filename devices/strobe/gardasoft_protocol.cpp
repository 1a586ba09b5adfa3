#include "devices/strobe/gardasoft_protocol.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace specscan::devices::gardasoft {

namespace {

using core::Error;
using core::ErrorCode;

bool isSpace(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

// Shows a fragment of bad input safely in an error message.
std::string printable(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", u);
      out += buf;
    }
  }
  if (s.size() > 40) out += "...";
  return out;
}

// Whole string is a non-negative decimal integer (after trimming).
std::optional<int> parseInt(std::string_view s) {
  s = trim(s);
  if (s.empty() || s.size() > 9) return std::nullopt;
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < 0) return std::nullopt;
  return v;
}

// A number with an optional unit suffix; returns the value converted by the suffix's factor.
struct Unit {
  std::string_view suffix;
  double factor;
};
std::optional<double> parseQuantity(std::string_view s, std::initializer_list<Unit> units,
                                    double defaultFactor) {
  s = trim(s);
  if (s.empty() || s.size() > 32) return std::nullopt;
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || !std::isfinite(v)) return std::nullopt;
  const std::string_view rest = trim(std::string_view(p, static_cast<std::size_t>(s.data() + s.size() - p)));
  if (rest.empty()) return v * defaultFactor;
  for (const Unit& u : units) {
    if (rest.size() != u.suffix.size()) continue;
    bool same = true;
    for (std::size_t i = 0; i < rest.size(); ++i)
      same = same && (std::tolower(static_cast<unsigned char>(rest[i])) ==
                      std::tolower(static_cast<unsigned char>(u.suffix[i])));
    if (same) return v * u.factor;
  }
  return std::nullopt;
}

const std::initializer_list<Unit> kTimeUnits = {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}};
const std::initializer_list<Unit> kCurrentUnits = {{"A", 1.0}, {"mA", 1e-3}};

// "Err 5", "Err5" -> 5; not an Err line -> nullopt; malformed Err -> -1.
int parseErrLine(std::string_view line, bool& isErr) {
  isErr = startsWith(line, "Err");
  if (!isErr) return 0;
  const auto v = parseInt(line.substr(3));
  return v ? *v : -1;
}

}  // namespace

const char* dialectName(Dialect dialect) {
  switch (dialect) {
    case Dialect::kRt:
      return "rt";
    case Dialect::kPp600:
      return "pp600";
    case Dialect::kUnknown:
      return "unknown";
  }
  return "unknown";
}

ErrorInfo errorInfo(int code) {
  ErrorInfo e;
  e.code = code;
  const char* fixWiring =
      "check the LED light's wiring and its rating (VL) on the controller, then reconnect";
  switch (code) {
    case 1:
      e = {code, ErrorSeverity::kRejected, "invalid parameter value", ""};
      break;
    case 2:
      e = {code, ErrorSeverity::kRejected, "command not recognised", ""};
      break;
    case 3:
      e = {code, ErrorSeverity::kRejected, "numeric value in the wrong format", ""};
      break;
    case 4:
      e = {code, ErrorSeverity::kRejected, "wrong number of parameters", ""};
      break;
    case 5:
      e = {code, ErrorSeverity::kWarning, "value clamped", ""};
      break;
    case 8:
    case 12:
      e = {code, ErrorSeverity::kWarning, "EEPROM corrupt, configuration cleared", ""};
      break;
    case 9:
    case 20:
      e = {code, ErrorSeverity::kWarning, "could not save to EEPROM", ""};
      break;
    case 19:
      e = {code, ErrorSeverity::kError, "light connected but no rating set",
           "set the light's voltage and current rating (VL) on the controller"};
      break;
    case 21:
    case 22:
    case 23:
      e = {code, ErrorSeverity::kError, "light sensing error",
           "check the light's cable and connector at the controller"};
      break;
    case 27:
      e = {code, ErrorSeverity::kWarning, "cannot read Ethernet settings", ""};
      break;
    case 40:
    case 41:
    case 45:
      e = {code, ErrorSeverity::kFatal, "a channel is outputting more current than expected", fixWiring};
      break;
    case 44:
      e = {code, ErrorSeverity::kFatal, "over-temperature (about 65-70 degC)",
           "let the controller cool down and check its ventilation, then reconnect"};
      break;
    case 46:
      e = {code, ErrorSeverity::kFatal, "a channel is dissipating more than 30 W",
           "lower the brightness or the duty cycle, then reconnect"};
      break;
    case 47:
      e = {code, ErrorSeverity::kFatal, "driver heat protection",
           "let the controller cool down, lower the brightness or the duty cycle, then reconnect"};
      break;
    default:
      e = {code, ErrorSeverity::kError, "unknown error " + std::to_string(code),
           "read the controller's manual for error " + std::to_string(code) + " and power-cycle it"};
  }
  return e;
}

std::string eventMeaning(int code) {
  if (code >= 1 && code <= 127) return "error " + std::to_string(code) + ": " + errorInfo(code).meaning;
  switch (code) {
    case 128:
      return "light connected OK";
    case 129:
      return "light connected but has no rating";
    case 130:
      return "over-temperature";
    case 131:
      return "over-current";
    case 132:
      return "autosense error";
    case 138:
      return "SafePower train-up completed";
    case 139:
      return "SafePower train-up failed";
    case 140:
      return "switched mode turned off because the duty cycle was too high";
    default:
      return "unknown event " + std::to_string(code);
  }
}

core::Result<Reply> parseReply(std::string_view raw, std::string_view command) {
  if (raw.size() > kMaxReplyBytes)
    return Error(ErrorCode::kLimitExceeded, "reply longer than " + std::to_string(kMaxReplyBytes) + " bytes");
  if (raw.empty() || raw.back() != kPrompt)
    return Error(ErrorCode::kCorruptData, "incomplete reply (no '>' prompt): '" + printable(raw) + "'");
  raw.remove_suffix(1);
  for (char c : raw) {
    const auto u = static_cast<unsigned char>(c);
    if (!(u == '\r' || u == '\n' || u == '\t' || (u >= 0x20 && u < 0x7f)))
      return Error(ErrorCode::kCorruptData, "reply holds non-text bytes: '" + printable(raw) + "'");
  }

  Reply reply;
  bool echoSeen = false;
  std::size_t pos = 0;
  while (pos <= raw.size()) {
    std::size_t end = raw.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = raw.size();
    std::string_view line = trim(raw.substr(pos, end - pos));
    pos = end + 1;
    if (line.empty()) continue;

    if (startsWith(line, "Evt")) {
      const std::size_t comma = line.find(',');
      const auto ch = comma == std::string_view::npos ? std::nullopt : parseInt(line.substr(3, comma - 3));
      const auto code = comma == std::string_view::npos ? std::nullopt : parseInt(line.substr(comma + 1));
      if (!ch || !code) return Error(ErrorCode::kCorruptData, "malformed event '" + printable(line) + "'");
      reply.events.push_back({*ch, *code});
      continue;
    }
    // The controller echoes the command; strip it from the first text line ("GRErr 21" keeps "Err 21").
    if (!echoSeen) {
      echoSeen = true;
      if (!command.empty() && startsWith(line, command)) {
        line = trim(line.substr(command.size()));
        if (line.empty()) continue;
      }
    }
    bool isErr = false;
    const int code = parseErrLine(line, isErr);
    if (isErr) {
      if (code < 0) return Error(ErrorCode::kCorruptData, "malformed error reply '" + printable(line) + "'");
      reply.errors.push_back(code);
      continue;
    }
    reply.lines.emplace_back(line);
  }
  return reply;
}

core::Result<VersionInfo> parseVersion(std::string_view line) {
  line = trim(line);
  if (line.empty()) return Error(ErrorCode::kCorruptData, "empty version reply");
  for (char c : line) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f)
      return Error(ErrorCode::kCorruptData, "version reply holds non-text bytes: '" + printable(line) + "'");
  }
  VersionInfo v;
  v.raw = std::string(line);
  std::size_t pos = 0;
  while (pos < line.size()) {
    std::size_t end = line.find(' ', pos);
    if (end == std::string_view::npos) end = line.size();
    const std::string_view word = line.substr(pos, end - pos);
    pos = end + 1;
    if (word.empty()) continue;
    if (v.model.empty()) {
      v.model = std::string(word);
    } else if (word.size() > 2 && word.front() == '(' && word.back() == ')') {
      v.hardware = std::string(word.substr(1, word.size() - 2));
    } else if (word.size() > 1 && (word[0] == 'V' || word[0] == 'v') && parseInt(word.substr(1))) {
      v.firmware = std::string(word);
    }
  }
  auto digitAt = [&](std::size_t i) {
    return v.model.size() > i && std::isdigit(static_cast<unsigned char>(v.model[i]));
  };
  if (startsWith(v.model, "RT") && digitAt(2))
    v.dialect = Dialect::kRt;
  else if (startsWith(v.model, "PP") && digitAt(2))
    v.dialect = Dialect::kPp600;
  return v;
}

core::Result<ChannelStatus> parseChannelStatus(std::string_view line) {
  line = trim(line);
  ChannelStatus st;
  bool haveCh = false, haveMd = false, afterS = false;
  std::size_t pos = 0;
  while (pos <= line.size()) {
    std::size_t end = line.find(',', pos);
    if (end == std::string_view::npos) end = line.size();
    const std::string_view field = trim(line.substr(pos, end - pos));
    pos = end + 1;
    const bool wasAfterS = afterS;
    afterS = false;
    if (field.empty()) continue;
    auto bad = [&](const char* what) {
      return Error(ErrorCode::kCorruptData, std::string("bad ") + what + " field '" + printable(field) +
                                                "' in status '" + printable(line) + "'");
    };
    if (std::isdigit(static_cast<unsigned char>(field[0])) || field[0] == '-' || field[0] == '.') {
      // The second brightness of "S 50.0, 0.0" has no tag of its own.
      if (!wasAfterS) return bad("untagged");
      const auto v = parseQuantity(field, {}, 1.0);
      if (!v) return bad("brightness");
      st.brightness2Percent = *v;
      continue;
    }
    std::size_t tagLen = 0;
    while (tagLen < field.size() && std::isalpha(static_cast<unsigned char>(field[tagLen]))) ++tagLen;
    const std::string_view tag = field.substr(0, tagLen);
    const std::string_view val = field.substr(tagLen);
    if (tag == "CH") {
      const auto v = parseInt(val);
      if (!v) return bad("CH");
      st.channel = *v;
      haveCh = true;
    } else if (tag == "MD") {
      const auto v = parseInt(val);
      if (!v || *v > 3) return bad("MD");
      st.mode = *v;
      haveMd = true;
    } else if (tag == "S") {
      const auto v = parseQuantity(val, {}, 1.0);
      if (!v) return bad("S");
      st.brightnessPercent = *v;
      afterS = true;
    } else if (tag == "DL" || tag == "PU" || tag == "RT") {
      const auto v = parseQuantity(val, kTimeUnits, 1e-3);  // times default to ms
      if (!v) return bad(tag == "DL" ? "DL" : tag == "PU" ? "PU" : "RT");
      (tag == "DL" ? st.delayS : tag == "PU" ? st.pulseWidthS : st.retriggerS) = *v;
    } else if (tag == "IP" || tag == "FL") {
      const auto v = parseInt(val);
      if (!v) return bad(tag == "IP" ? "IP" : "FL");
      (tag == "IP" ? st.triggerInput : st.flags) = *v;
    } else if (tag == "CS" || tag == "RA") {
      const auto v = parseQuantity(val, kCurrentUnits, 1.0);
      if (!v) return bad(tag == "CS" ? "CS" : "RA");
      (tag == "CS" ? st.currentA : st.ratingA) = *v;
    }
    // Other tags: newer firmware fields, ignored on purpose.
  }
  if (!haveCh || !haveMd)
    return Error(ErrorCode::kCorruptData, "status line without CH/MD: '" + printable(line) + "'");
  return st;
}

core::Result<ChannelStatus> findChannelStatus(const std::vector<std::string>& lines, int channel) {
  for (const std::string& line : lines) {
    if (!startsWith(trim(line), "CH")) continue;
    auto st = parseChannelStatus(line);
    if (!st) return st.error();
    if (st->channel == channel) return st;
  }
  return Error(ErrorCode::kNotFound, "no status for channel " + std::to_string(channel));
}

std::string formatNumber(double value, int decimals) {
  if (!std::isfinite(value)) value = 0.0;
  char buf[64];
  // to_chars ignores the C locale, unlike printf (Qt apps call setlocale(LC_ALL, "")).
  const auto [p, ec] = std::to_chars(buf, buf + sizeof(buf), value, std::chars_format::fixed, decimals);
  if (ec != std::errc()) return "0";
  std::string s(buf, p);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string formatVersionQuery() {
  return "VR";
}

std::string formatContinuous(int channel, double brightnessPercent) {
  return "RS" + std::to_string(channel) + "," + formatNumber(brightnessPercent);
}

std::string formatPulse(int channel, double pulseWidthS, double delayS, double brightnessPercent) {
  return "RT" + std::to_string(channel) + "," + formatNumber(pulseWidthS * 1e3) + "," +
         formatNumber(delayS * 1e3) + "," + formatNumber(brightnessPercent);
}

std::string formatTrigger(int channel) {
  return "TR" + std::to_string(channel);
}
std::string formatStatus(int channel) {
  return "ST" + std::to_string(channel);
}
std::string formatGetError() {
  return "GR";
}
std::string formatEvents(bool enable) {
  return enable ? "GT1" : "GT0";
}
std::string formatTriggerInput(int channel, int input) {
  return "RP" + std::to_string(channel) + "," + std::to_string(input);
}

}  // namespace specscan::devices::gardasoft
