#include "devices/ur/rtde_protocol.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace specscan::devices::ur {

namespace {

using core::Error;
using core::ErrorCode;

// ---- big-endian writing / reading
// --------------------------------------------------------------------------

void putU8(std::string& out, std::uint8_t v) {
  out.push_back(static_cast<char>(v));
}
void putU16(std::string& out, std::uint16_t v) {
  putU8(out, static_cast<std::uint8_t>(v >> 8));
  putU8(out, static_cast<std::uint8_t>(v & 0xff));
}
void putU32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) putU8(out, static_cast<std::uint8_t>((v >> s) & 0xff));
}
void putU64(std::string& out, std::uint64_t v) {
  for (int s = 56; s >= 0; s -= 8) putU8(out, static_cast<std::uint8_t>((v >> s) & 0xff));
}
void putF64(std::string& out, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof(bits));
  putU64(out, bits);
}

/// Bounds-checked reader over a payload.
class Reader {
 public:
  explicit Reader(const std::string& data, std::size_t offset = 0) : data_(data), pos_(offset) {}
  std::size_t left() const { return pos_ <= data_.size() ? data_.size() - pos_ : 0; }
  std::size_t pos() const { return pos_; }
  std::uint8_t u8() { return static_cast<std::uint8_t>(data_[pos_++]); }
  std::uint16_t u16() {
    const std::uint16_t hi = u8();
    return static_cast<std::uint16_t>((hi << 8) | u8());
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | u8();
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | u8();
    return v;
  }
  double f64() {
    const std::uint64_t bits = u64();
    double v = 0;
    std::memcpy(&v, &bits, sizeof(v));
    return v;
  }
  std::string bytes(std::size_t n) {
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::string rest() { return bytes(left()); }

 private:
  const std::string& data_;
  std::size_t pos_;
};

std::string frame(RtdePackageType type, const std::string& payload) {
  // Requests built here are always short; encodeRtdeFrame checks the limit for callers.
  std::string out;
  putU16(out, static_cast<std::uint16_t>(kRtdeHeaderSize + payload.size()));
  putU8(out, static_cast<std::uint8_t>(type));
  out += payload;
  return out;
}

std::string joinCsv(const std::vector<std::string>& names) {
  std::string csv;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) csv += ',';
    csv += names[i];
  }
  return csv;
}

bool printable(const std::string& s) {
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e) return false;
  }
  return true;
}

/// A quoted text for messages: printable as is, otherwise hex.
std::string quote(const std::string& s) {
  if (printable(s) && s.size() <= 80) return s;
  return "bytes " + hexBytes(s, 32);
}

core::Result<void> checkNames(const std::vector<std::string>& names) {
  if (names.empty()) return Error(ErrorCode::kInvalidArgument, "RTDE recipe has no variables");
  for (const std::string& n : names) {
    if (n.empty()) return Error(ErrorCode::kInvalidArgument, "RTDE recipe has an empty variable name");
    for (char c : n) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
      if (!ok) {
        return Error(ErrorCode::kInvalidArgument,
                     "RTDE variable name '" + quote(n) + "' has a byte outside [A-Za-z0-9_]");
      }
    }
  }
  const std::string csv = joinCsv(names);
  if (csv.size() > kRtdeMaxNameListLength) {
    return Error(ErrorCode::kInvalidArgument, "RTDE variable list is " + std::to_string(csv.size()) +
                                                  " bytes; the controller accepts at most " +
                                                  std::to_string(kRtdeMaxNameListLength));
  }
  return {};
}

core::Result<RtdeRecipe> parseTypes(const std::string& csv, const std::vector<std::string>& names,
                                    const char* direction) {
  const std::vector<std::string> types = splitCsv(csv);
  // Check the variable-specific refusals first: they name what the user has to change.
  for (std::size_t i = 0; i < types.size() && i < names.size(); ++i) {
    if (types[i] == "NOT_FOUND") {
      return Error(ErrorCode::kNotFound, std::string(direction) + " variable '" + names[i] +
                                             "' is not known to this controller (NOT_FOUND); check the name "
                                             "and the controller software version");
    }
    if (types[i] == "IN_USE") {
      return Error(ErrorCode::kDeviceError, std::string(direction) + " variable '" + names[i] +
                                                "' is in use by another RTDE client or fieldbus (IN_USE); "
                                                "close the other client or choose other registers");
    }
  }
  if (types.size() != names.size()) {
    return Error(ErrorCode::kCorruptData, std::string("RTDE ") + direction + " setup reply lists " +
                                              std::to_string(types.size()) + " types for " +
                                              std::to_string(names.size()) + " variables");
  }
  RtdeRecipe recipe;
  recipe.names = names;
  for (std::size_t i = 0; i < types.size(); ++i) {
    const auto t = parseRtdeTypeName(types[i]);
    if (!t) {
      return Error(ErrorCode::kCorruptData, std::string("RTDE ") + direction +
                                                " setup reply: unknown type '" + quote(types[i]) +
                                                "' for variable '" + names[i] + "'");
    }
    recipe.types.push_back(*t);
  }
  return recipe;
}

RtdeValue readValue(Reader& r, RtdeType type) {
  switch (type) {
    case RtdeType::kBool:
      return r.u8() != 0;
    case RtdeType::kUint8:
      return r.u8();
    case RtdeType::kUint32:
      return r.u32();
    case RtdeType::kUint64:
      return r.u64();
    case RtdeType::kInt32:
      return static_cast<std::int32_t>(r.u32());
    case RtdeType::kDouble:
      return r.f64();
    case RtdeType::kVector3d: {
      std::array<double, 3> v{};
      for (double& x : v) x = r.f64();
      return v;
    }
    case RtdeType::kVector6d: {
      std::array<double, 6> v{};
      for (double& x : v) x = r.f64();
      return v;
    }
    case RtdeType::kVector6Int32: {
      std::array<std::int32_t, 6> v{};
      for (auto& x : v) x = static_cast<std::int32_t>(r.u32());
      return v;
    }
    case RtdeType::kVector6Uint32: {
      std::array<std::uint32_t, 6> v{};
      for (auto& x : v) x = r.u32();
      return v;
    }
  }
  return false;
}

void writeValue(std::string& out, const RtdeValue& value) {
  std::visit(
      [&out](const auto& v) {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, bool>) {
          putU8(out, v ? 1 : 0);
        } else if constexpr (std::is_same_v<V, std::uint8_t>) {
          putU8(out, v);
        } else if constexpr (std::is_same_v<V, std::uint32_t>) {
          putU32(out, v);
        } else if constexpr (std::is_same_v<V, std::uint64_t>) {
          putU64(out, v);
        } else if constexpr (std::is_same_v<V, std::int32_t>) {
          putU32(out, static_cast<std::uint32_t>(v));
        } else if constexpr (std::is_same_v<V, double>) {
          putF64(out, v);
        } else if constexpr (std::is_same_v<V, std::array<std::int32_t, 6>>) {
          for (auto x : v) putU32(out, static_cast<std::uint32_t>(x));
        } else if constexpr (std::is_same_v<V, std::array<std::uint32_t, 6>>) {
          for (auto x : v) putU32(out, x);
        } else {
          for (double x : v) putF64(out, x);
        }
      },
      value);
}

bool startsWith(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

bool rangedRegister(const std::string& name, const char* prefix, int lo, int hi) {
  if (!startsWith(name, prefix)) return false;
  const std::string digits = name.substr(std::strlen(prefix));
  if (digits.empty() || digits.size() > 3) return false;
  for (char c : digits)
    if (c < '0' || c > '9') return false;
  if (digits.size() > 1 && digits[0] == '0') return false;
  const int n = std::stoi(digits);
  return n >= lo && n <= hi;
}

}  // namespace

// ---- names
// ---------------------------------------------------------------------------------------------------

bool isKnownRtdePackageType(std::uint8_t type) {
  switch (type) {
    case 86:
    case 118:
    case 77:
    case 85:
    case 79:
    case 73:
    case 83:
    case 80:
      return true;
    default:
      return false;
  }
}

const char* rtdePackageTypeName(std::uint8_t type) {
  switch (type) {
    case 86:
      return "REQUEST_PROTOCOL_VERSION";
    case 118:
      return "GET_URCONTROL_VERSION";
    case 77:
      return "TEXT_MESSAGE";
    case 85:
      return "DATA_PACKAGE";
    case 79:
      return "CONTROL_PACKAGE_SETUP_OUTPUTS";
    case 73:
      return "CONTROL_PACKAGE_SETUP_INPUTS";
    case 83:
      return "CONTROL_PACKAGE_START";
    case 80:
      return "CONTROL_PACKAGE_PAUSE";
    default:
      return "UNKNOWN";
  }
}

const char* rtdeTypeName(RtdeType type) {
  switch (type) {
    case RtdeType::kBool:
      return "BOOL";
    case RtdeType::kUint8:
      return "UINT8";
    case RtdeType::kUint32:
      return "UINT32";
    case RtdeType::kUint64:
      return "UINT64";
    case RtdeType::kInt32:
      return "INT32";
    case RtdeType::kDouble:
      return "DOUBLE";
    case RtdeType::kVector3d:
      return "VECTOR3D";
    case RtdeType::kVector6d:
      return "VECTOR6D";
    case RtdeType::kVector6Int32:
      return "VECTOR6INT32";
    case RtdeType::kVector6Uint32:
      return "VECTOR6UINT32";
  }
  return "UNKNOWN";
}

std::optional<RtdeType> parseRtdeTypeName(const std::string& name) {
  static const RtdeType all[] = {RtdeType::kBool,         RtdeType::kUint8,    RtdeType::kUint32,
                                 RtdeType::kUint64,       RtdeType::kInt32,    RtdeType::kDouble,
                                 RtdeType::kVector3d,     RtdeType::kVector6d, RtdeType::kVector6Int32,
                                 RtdeType::kVector6Uint32};
  for (RtdeType t : all)
    if (name == rtdeTypeName(t)) return t;
  return std::nullopt;
}

std::size_t rtdeTypeSize(RtdeType type) {
  switch (type) {
    case RtdeType::kBool:
    case RtdeType::kUint8:
      return 1;
    case RtdeType::kUint32:
    case RtdeType::kInt32:
      return 4;
    case RtdeType::kUint64:
    case RtdeType::kDouble:
      return 8;
    case RtdeType::kVector3d:
      return 24;
    case RtdeType::kVector6d:
      return 48;
    case RtdeType::kVector6Int32:
    case RtdeType::kVector6Uint32:
      return 24;
  }
  return 0;
}

std::optional<RtdeType> rtdeVariableType(const std::string& name, bool input) {
  if (input) {
    if (rangedRegister(name, "input_int_register_", 0, 47)) return RtdeType::kInt32;
    if (rangedRegister(name, "input_double_register_", 0, 47)) return RtdeType::kDouble;
    if (rangedRegister(name, "input_bit_register_", 64, 127)) return RtdeType::kBool;
    if (name == "input_bit_registers0_to_31" || name == "speed_slider_mask") return RtdeType::kUint32;
    if (name == "speed_slider_fraction" || name == "standard_analog_output_0" ||
        name == "standard_analog_output_1")
      return RtdeType::kDouble;
    if (name == "standard_digital_output_mask" || name == "standard_digital_output" ||
        name == "configurable_digital_output_mask" || name == "configurable_digital_output" ||
        name == "standard_analog_output_mask" || name == "standard_analog_output_type")
      return RtdeType::kUint8;
    if (name == "external_force_torque") return RtdeType::kVector6d;
    return std::nullopt;
  }
  if (rangedRegister(name, "output_int_register_", 0, 47)) return RtdeType::kInt32;
  if (rangedRegister(name, "output_double_register_", 0, 47)) return RtdeType::kDouble;
  if (rangedRegister(name, "output_bit_register_", 64, 127)) return RtdeType::kBool;
  static const char* vector6[] = {"target_q",         "actual_q",           "target_qd",
                                  "actual_qd",        "actual_TCP_pose",    "target_TCP_pose",
                                  "actual_TCP_speed", "joint_temperatures", "ft_raw_wrench"};
  for (const char* n : vector6)
    if (name == n) return RtdeType::kVector6d;
  static const char* doubles[] = {"timestamp", "speed_scaling", "target_speed_fraction", "payload",
                                  "actual_execution_time"};
  for (const char* n : doubles)
    if (name == n) return RtdeType::kDouble;
  if (name == "robot_mode" || name == "safety_mode" || name == "safety_status") return RtdeType::kInt32;
  if (name == "joint_mode") return RtdeType::kVector6Int32;
  if (name == "runtime_state" || name == "robot_status_bits" || name == "safety_status_bits" ||
      name == "output_bit_registers0_to_31")
    return RtdeType::kUint32;
  if (name == "actual_digital_input_bits" || name == "actual_digital_output_bits") return RtdeType::kUint64;
  if (name == "payload_cog") return RtdeType::kVector3d;
  return std::nullopt;
}

RtdeType rtdeValueType(const RtdeValue& value) {
  static const RtdeType byIndex[] = {RtdeType::kBool,         RtdeType::kUint8,    RtdeType::kUint32,
                                     RtdeType::kUint64,       RtdeType::kInt32,    RtdeType::kDouble,
                                     RtdeType::kVector3d,     RtdeType::kVector6d, RtdeType::kVector6Int32,
                                     RtdeType::kVector6Uint32};
  return byIndex[value.index()];
}

int RtdeRecipe::indexOf(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::size_t RtdeRecipe::dataSize() const {
  std::size_t n = 0;
  for (RtdeType t : types) n += rtdeTypeSize(t);
  return n;
}

std::string UrControlVersion::toString() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix) + "." +
         std::to_string(build);
}

const char* rtdeMessageLevelName(RtdeMessageLevel level) {
  switch (level) {
    case RtdeMessageLevel::kException:
      return "exception";
    case RtdeMessageLevel::kError:
      return "error";
    case RtdeMessageLevel::kWarning:
      return "warning";
    case RtdeMessageLevel::kInfo:
      return "info";
  }
  return "unknown";
}

// ---- framing
// -------------------------------------------------------------------------------------------------

core::Result<std::string> encodeRtdeFrame(std::uint8_t type, const std::string& payload) {
  if (payload.size() + kRtdeHeaderSize > 0xffff) {
    return Error(ErrorCode::kLimitExceeded, "RTDE package of " + std::to_string(payload.size()) +
                                                " payload bytes exceeds the 65535-byte limit");
  }
  std::string out;
  putU16(out, static_cast<std::uint16_t>(kRtdeHeaderSize + payload.size()));
  putU8(out, type);
  out += payload;
  return out;
}

void RtdeStreamParser::feed(const char* data, std::size_t size) {
  if (failed_) return;
  if (offset_ > 0 && offset_ >= buffer_.size() / 2) {
    buffer_.erase(0, offset_);
    offset_ = 0;
  }
  buffer_.append(data, size);
}

core::Result<std::optional<RtdePackage>> RtdeStreamParser::next() {
  if (failed_) return *failed_;
  if (buffered() < kRtdeHeaderSize) return std::optional<RtdePackage>();
  const auto b0 = static_cast<std::uint8_t>(buffer_[offset_]);
  const auto b1 = static_cast<std::uint8_t>(buffer_[offset_ + 1]);
  const auto type = static_cast<std::uint8_t>(buffer_[offset_ + 2]);
  const std::size_t size = (static_cast<std::size_t>(b0) << 8) | b1;
  if (size < kRtdeHeaderSize) {
    failed_ = Error(ErrorCode::kCorruptData, "RTDE package size field " + std::to_string(size) +
                                                 " is smaller than the 3-byte header (stream out of step)");
    return *failed_;
  }
  if (!isKnownRtdePackageType(type)) {
    char hex[8];
    std::snprintf(hex, sizeof(hex), "0x%02x", type);
    failed_ = Error(ErrorCode::kUnsupportedFormat, std::string("RTDE package of unknown type ") + hex +
                                                       " (size " + std::to_string(size) +
                                                       "); the peer is not an RTDE server or the stream is "
                                                       "out of step");
    return *failed_;
  }
  if (buffered() < size) return std::optional<RtdePackage>();
  RtdePackage p;
  p.type = type;
  p.payload = buffer_.substr(offset_ + kRtdeHeaderSize, size - kRtdeHeaderSize);
  offset_ += size;
  if (offset_ == buffer_.size()) {
    buffer_.clear();
    offset_ = 0;
  }
  return std::optional<RtdePackage>(std::move(p));
}

core::Result<void> RtdeStreamParser::finish() const {
  if (failed_) return *failed_;
  if (buffered() == 0) return {};
  std::string detail = std::to_string(buffered()) + " bytes";
  if (buffered() >= 2) {
    const std::size_t size = (static_cast<std::size_t>(static_cast<std::uint8_t>(buffer_[offset_])) << 8) |
                             static_cast<std::uint8_t>(buffer_[offset_ + 1]);
    detail += " of a " + std::to_string(size) + "-byte package";
  }
  return Error(ErrorCode::kCorruptData, "RTDE stream ended inside a package (truncated: " + detail + ")");
}

void RtdeStreamParser::reset() {
  buffer_.clear();
  offset_ = 0;
  failed_.reset();
}

// ---- requests
// ----------------------------------------------------------------------------------------------

std::string encodeRequestProtocolVersion(std::uint16_t version) {
  std::string p;
  putU16(p, version);
  return frame(RtdePackageType::kRequestProtocolVersion, p);
}

std::string encodeGetUrControlVersion() {
  return frame(RtdePackageType::kGetUrControlVersion, {});
}

std::string encodeControlPackageStart() {
  return frame(RtdePackageType::kControlPackageStart, {});
}

std::string encodeControlPackagePause() {
  return frame(RtdePackageType::kControlPackagePause, {});
}

core::Result<std::string> encodeSetupOutputs(int protocolVersion, double frequencyHz,
                                             const std::vector<std::string>& names) {
  if (protocolVersion != 1 && protocolVersion != 2) {
    return Error(ErrorCode::kInvalidArgument,
                 "RTDE protocol version " + std::to_string(protocolVersion) + " is not 1 or 2");
  }
  if (auto ok = checkNames(names); !ok) return std::move(ok.error()).withContext("output recipe");
  std::string p;
  if (protocolVersion == 2) {
    if (!(std::isfinite(frequencyHz) && frequencyHz > 0)) {
      return Error(ErrorCode::kInvalidArgument,
                   "RTDE output frequency " + std::to_string(frequencyHz) + " Hz must be finite and > 0");
    }
    putF64(p, frequencyHz);
  }
  p += joinCsv(names);
  return frame(RtdePackageType::kControlPackageSetupOutputs, p);
}

core::Result<std::string> encodeSetupInputs(const std::vector<std::string>& names) {
  if (auto ok = checkNames(names); !ok) return std::move(ok.error()).withContext("input recipe");
  return frame(RtdePackageType::kControlPackageSetupInputs, joinCsv(names));
}

core::Result<std::string> encodeDataPackage(int protocolVersion, const RtdeRecipe& recipe,
                                            const std::vector<RtdeValue>& values) {
  if (values.size() != recipe.types.size() || recipe.names.size() != recipe.types.size()) {
    return Error(ErrorCode::kInvalidArgument, "RTDE data package has " + std::to_string(values.size()) +
                                                  " values for a recipe of " +
                                                  std::to_string(recipe.types.size()) + " fields");
  }
  std::string p;
  if (protocolVersion == 2) putU8(p, recipe.id);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (rtdeValueType(values[i]) != recipe.types[i]) {
      return Error(ErrorCode::kInvalidArgument, std::string("RTDE field '") + recipe.names[i] + "' is " +
                                                    rtdeTypeName(recipe.types[i]) + " but the value is " +
                                                    rtdeTypeName(rtdeValueType(values[i])));
    }
    writeValue(p, values[i]);
  }
  return encodeRtdeFrame(static_cast<std::uint8_t>(RtdePackageType::kDataPackage), p);
}

std::string encodeTextMessage(int protocolVersion, const RtdeTextMessage& message) {
  std::string p;
  if (protocolVersion == 2) {
    const std::string m = message.message.substr(0, 255);
    const std::string s = message.source.substr(0, 255);
    putU8(p, static_cast<std::uint8_t>(m.size()));
    p += m;
    putU8(p, static_cast<std::uint8_t>(s.size()));
    p += s;
    putU8(p, static_cast<std::uint8_t>(message.level));
  } else {
    putU8(p, static_cast<std::uint8_t>(message.level));
    p += message.message.substr(0, 60000);
  }
  return frame(RtdePackageType::kTextMessage, p);
}

// ---- replies
// -----------------------------------------------------------------------------------------------

core::Result<bool> decodeProtocolVersionReply(const std::string& payload) {
  if (payload.size() != 1) {
    return Error(ErrorCode::kCorruptData, "REQUEST_PROTOCOL_VERSION reply has " +
                                              std::to_string(payload.size()) + " payload bytes, expected 1");
  }
  return payload[0] != 0;
}

core::Result<bool> decodeAcceptedReply(const std::string& payload) {
  if (payload.size() != 1) {
    return Error(ErrorCode::kCorruptData,
                 "START/PAUSE reply has " + std::to_string(payload.size()) + " payload bytes, expected 1");
  }
  return payload[0] != 0;
}

core::Result<UrControlVersion> decodeUrControlVersionReply(const std::string& payload) {
  if (payload.size() != 16) {
    return Error(ErrorCode::kCorruptData, "GET_URCONTROL_VERSION reply has " +
                                              std::to_string(payload.size()) + " payload bytes, expected 16");
  }
  Reader r(payload);
  UrControlVersion v;
  v.major = r.u32();
  v.minor = r.u32();
  v.bugfix = r.u32();
  v.build = r.u32();
  return v;
}

core::Result<RtdeTextMessage> decodeTextMessage(int protocolVersion, const std::string& payload) {
  RtdeTextMessage m;
  Reader r(payload);
  if (protocolVersion == 2) {
    const char* what = "TEXT_MESSAGE (v2) is truncated";
    if (r.left() < 1) return Error(ErrorCode::kCorruptData, what);
    const std::size_t ml = r.u8();
    if (r.left() < ml + 1) return Error(ErrorCode::kCorruptData, what);
    m.message = r.bytes(ml);
    const std::size_t sl = r.u8();
    if (r.left() < sl + 1) return Error(ErrorCode::kCorruptData, what);
    m.source = r.bytes(sl);
    const std::uint8_t level = r.u8();
    if (level > 3) {
      return Error(ErrorCode::kCorruptData, "TEXT_MESSAGE level " + std::to_string(level) + " is not 0..3");
    }
    m.level = static_cast<RtdeMessageLevel>(level);
    if (r.left() != 0) {
      return Error(ErrorCode::kCorruptData,
                   "TEXT_MESSAGE (v2) has " + std::to_string(r.left()) + " bytes after the level");
    }
    return m;
  }
  if (r.left() < 1) return Error(ErrorCode::kCorruptData, "TEXT_MESSAGE (v1) is empty");
  const std::uint8_t level = r.u8();
  if (level > 3) {
    return Error(ErrorCode::kCorruptData, "TEXT_MESSAGE level " + std::to_string(level) + " is not 0..3");
  }
  m.level = static_cast<RtdeMessageLevel>(level);
  m.message = r.rest();
  return m;
}

core::Result<RtdeRecipe> decodeSetupOutputsReply(int protocolVersion, const std::string& payload,
                                                 const std::vector<std::string>& names) {
  std::uint8_t id = 0;
  std::string csv = payload;
  if (protocolVersion == 2) {
    if (payload.empty()) return Error(ErrorCode::kCorruptData, "SETUP_OUTPUTS reply is empty");
    id = static_cast<std::uint8_t>(payload[0]);
    csv = payload.substr(1);
  }
  auto recipe = parseTypes(csv, names, "output");
  if (!recipe) return std::move(recipe).withContext("setting up the RTDE output recipe");
  if (protocolVersion == 2 && id == 0) {
    return Error(ErrorCode::kDeviceError, "the controller refused the RTDE output recipe (recipe id 0)");
  }
  recipe->id = id;
  return recipe;
}

core::Result<RtdeRecipe> decodeSetupInputsReply(const std::string& payload,
                                                const std::vector<std::string>& names) {
  if (payload.empty()) return Error(ErrorCode::kCorruptData, "SETUP_INPUTS reply is empty");
  auto recipe = parseTypes(payload.substr(1), names, "input");
  if (!recipe) return std::move(recipe).withContext("setting up an RTDE input recipe");
  const auto id = static_cast<std::uint8_t>(payload[0]);
  if (id == 0)
    return Error(ErrorCode::kDeviceError, "the controller refused the RTDE input recipe (recipe id 0)");
  recipe->id = id;
  return recipe;
}

core::Result<RtdeDataPackage> decodeDataPackage(int protocolVersion, const std::string& payload,
                                                const RtdeRecipe& recipe) {
  RtdeDataPackage d;
  std::size_t offset = 0;
  if (protocolVersion == 2) {
    if (payload.empty()) return Error(ErrorCode::kCorruptData, "DATA_PACKAGE is empty (no recipe id)");
    d.recipeId = static_cast<std::uint8_t>(payload[0]);
    if (d.recipeId != recipe.id) {
      return Error(ErrorCode::kCorruptData, "DATA_PACKAGE for recipe " + std::to_string(d.recipeId) +
                                                ", expected recipe " + std::to_string(recipe.id));
    }
    offset = 1;
  }
  const std::size_t want = recipe.dataSize();
  if (payload.size() - offset != want) {
    return Error(ErrorCode::kCorruptData, "DATA_PACKAGE has " + std::to_string(payload.size() - offset) +
                                              " data bytes; recipe " + std::to_string(recipe.id) + " needs " +
                                              std::to_string(want));
  }
  Reader r(payload, offset);
  d.values.reserve(recipe.types.size());
  for (RtdeType t : recipe.types) d.values.push_back(readValue(r, t));
  return d;
}

core::Result<std::uint16_t> decodeProtocolVersionRequest(const std::string& payload) {
  if (payload.size() != 2) {
    return Error(ErrorCode::kCorruptData, "REQUEST_PROTOCOL_VERSION has " + std::to_string(payload.size()) +
                                              " payload bytes, expected 2");
  }
  Reader r(payload);
  return r.u16();
}

core::Result<RtdeSetupOutputsRequest> decodeSetupOutputsRequest(int protocolVersion,
                                                                const std::string& payload) {
  RtdeSetupOutputsRequest req;
  Reader r(payload);
  if (protocolVersion == 2) {
    if (r.left() < 8) return Error(ErrorCode::kCorruptData, "SETUP_OUTPUTS request lacks the frequency");
    req.frequencyHz = r.f64();
  }
  req.names = splitCsv(r.rest());
  if (auto ok = checkNames(req.names); !ok) {
    return Error(ErrorCode::kCorruptData, ok.error().message).withContext("SETUP_OUTPUTS request");
  }
  return req;
}

core::Result<std::vector<std::string>> decodeSetupInputsRequest(const std::string& payload) {
  std::vector<std::string> names = splitCsv(payload);
  if (auto ok = checkNames(names); !ok) {
    return Error(ErrorCode::kCorruptData, ok.error().message).withContext("SETUP_INPUTS request");
  }
  return names;
}

std::vector<std::string> splitCsv(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) {
      out.push_back(text.substr(start));
      return out;
    }
    out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string hexBytes(const std::string& bytes, std::size_t maxBytes) {
  std::string out;
  char buf[4];
  for (std::size_t i = 0; i < bytes.size() && i < maxBytes; ++i) {
    std::snprintf(buf, sizeof(buf), "%02x", static_cast<unsigned char>(bytes[i]));
    if (i) out += ' ';
    out += buf;
  }
  if (bytes.size() > maxBytes) out += " ...";
  return out;
}

}  // namespace specscan::devices::ur
