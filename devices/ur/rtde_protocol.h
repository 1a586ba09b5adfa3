// UR RTDE protocol (TCP 30004, devices.md 1.1) as pure functions: package framing, the encoders and decoders
// of every package SpecScan uses (protocol versions 1 and 2), typed DATA_PACKAGE fields and a stream parser
// that cuts arbitrary byte chunks into whole packages. No I/O here; RtdeClient does the talking. Qt-free.
//
// Wire format: uint16 size (big-endian, INCLUDES the 3 header bytes), uint8 type, payload. Every value is
// big-endian. Every decoder takes untrusted bytes and never throws, crashes or reads out of bounds.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/common/result.h"

namespace specscan::devices::ur {

/// The RTDE server's TCP port.
constexpr int kRtdePort = 30004;
/// Header bytes (size + type).
constexpr std::size_t kRtdeHeaderSize = 3;
/// The guide's limit on the CSV variable-name list of a setup request (bytes).
constexpr std::size_t kRtdeMaxNameListLength = 2048;
/// Highest protocol version SpecScan speaks.
constexpr int kRtdeMaxProtocolVersion = 2;
/// Output frequency limits (Hz): CB3 controllers 125, e-Series 500 (URCL's CB3_MAX_FREQUENCY /
/// URE_MAX_FREQUENCY).
constexpr double kRtdeCb3MaxFrequency = 125.0;
constexpr double kRtdeESeriesMaxFrequency = 500.0;

/// Package types (the ASCII letter is the type byte).
enum class RtdePackageType : std::uint8_t {
  kRequestProtocolVersion = 86,      ///< 'V'
  kGetUrControlVersion = 118,        ///< 'v'
  kTextMessage = 77,                 ///< 'M'
  kDataPackage = 85,                 ///< 'U'
  kControlPackageSetupOutputs = 79,  ///< 'O'
  kControlPackageSetupInputs = 73,   ///< 'I'
  kControlPackageStart = 83,         ///< 'S'
  kControlPackagePause = 80,         ///< 'P'
};

/// True for the 8 type bytes above.
bool isKnownRtdePackageType(std::uint8_t type);
/// "REQUEST_PROTOCOL_VERSION", ...; "UNKNOWN" for other bytes.
const char* rtdePackageTypeName(std::uint8_t type);

/// Field types of DATA_PACKAGE (the names are the ones the controller writes in setup replies).
enum class RtdeType {
  kBool,           ///< u8, non-zero = true
  kUint8,          ///< u8
  kUint32,         ///< u32
  kUint64,         ///< u64
  kInt32,          ///< i32
  kDouble,         ///< f64
  kVector3d,       ///< 3 x f64
  kVector6d,       ///< 6 x f64
  kVector6Int32,   ///< 6 x i32
  kVector6Uint32,  ///< 6 x u32
};

/// "BOOL", "UINT8", ..., "VECTOR6UINT32".
const char* rtdeTypeName(RtdeType type);
/// The type of a controller type name; nullopt for anything else (including "NOT_FOUND" / "IN_USE").
std::optional<RtdeType> parseRtdeTypeName(const std::string& name);
/// Bytes on the wire.
std::size_t rtdeTypeSize(RtdeType type);

/// The controller-side type of a known RTDE variable name (devices.md 1.1 list: outputs such as actual_q,
/// robot_mode, output_int_register_0..47; inputs such as input_double_register_0..47, speed_slider_mask).
/// nullopt for unknown names. `input` selects the input table. Used by the fake controller and for checks.
std::optional<RtdeType> rtdeVariableType(const std::string& name, bool input);

/// One decoded field value; the alternative matches the RtdeType (kBool -> bool, kUint8 -> uint8_t, ...).
using RtdeValue = std::variant<bool, std::uint8_t, std::uint32_t, std::uint64_t, std::int32_t, double,
                               std::array<double, 3>, std::array<double, 6>, std::array<std::int32_t, 6>,
                               std::array<std::uint32_t, 6>>;

/// The RtdeType a value holds.
RtdeType rtdeValueType(const RtdeValue& value);

/// A recipe as agreed with the controller: id (v2; 0 under v1 outputs), names and types in order.
struct RtdeRecipe {
  std::uint8_t id = 0;
  std::vector<std::string> names;
  std::vector<RtdeType> types;
  /// Index of `name` in the recipe, -1 when absent.
  int indexOf(const std::string& name) const;
  /// Payload bytes of one DATA_PACKAGE with this recipe (without the v2 recipe id byte).
  std::size_t dataSize() const;
};

/// One whole package as cut from the stream.
struct RtdePackage {
  std::uint8_t type = 0;
  std::string payload;  ///< bytes after the header
};

/// Controller software version from GET_URCONTROL_VERSION.
struct UrControlVersion {
  std::uint32_t major = 0;
  std::uint32_t minor = 0;
  std::uint32_t bugfix = 0;
  std::uint32_t build = 0;
  /// e-Series (software 5.x and later) as opposed to CB3 (3.x).
  bool isESeries() const { return major >= 5; }
  /// "5.12.2.0".
  std::string toString() const;
};

/// TEXT_MESSAGE levels (serialize.py::Message).
enum class RtdeMessageLevel : std::uint8_t { kException = 0, kError = 1, kWarning = 2, kInfo = 3 };
const char* rtdeMessageLevelName(RtdeMessageLevel level);

struct RtdeTextMessage {
  std::string message;
  std::string source;  ///< v2 only; empty under v1
  RtdeMessageLevel level = RtdeMessageLevel::kInfo;
};

/// A decoded DATA_PACKAGE.
struct RtdeDataPackage {
  std::uint8_t recipeId = 0;  ///< 0 under v1 (no id on the wire)
  std::vector<RtdeValue> values;
};

/// A decoded SETUP_OUTPUTS request (for the fake controller and fuzzing).
struct RtdeSetupOutputsRequest {
  double frequencyHz = 0;  ///< v2 only; 0 under v1
  std::vector<std::string> names;
};

// ---- framing ---------------------------------------------------------------------------------------------

/// Header + payload. kLimitExceeded when the package would be longer than 65535 bytes.
core::Result<std::string> encodeRtdeFrame(std::uint8_t type, const std::string& payload);

/// Cuts a byte stream into packages. Feed arbitrary chunks; next() yields each whole package once it is in.
/// Errors (the parser then stays failed: the stream is out of step and the connection must be dropped):
///   kCorruptData       a size field below 3 (the header alone is 3 bytes);
///   kUnsupportedFormat an unknown package type byte (names the byte);
///   kCorruptData       finish() with a truncated package still buffered.
/// Thread-safety: none (one reader thread owns it).
class RtdeStreamParser {
 public:
  /// Appends bytes. Nothing is parsed until next().
  void feed(const char* data, std::size_t size);
  void feed(const std::string& data) { feed(data.data(), data.size()); }
  /// The next whole package, nullopt when more bytes are needed, or the stream error.
  core::Result<std::optional<RtdePackage>> next();
  /// Checks the end of the stream: OK when no partial package is buffered, kCorruptData ("truncated ...")
  /// otherwise.
  core::Result<void> finish() const;
  /// Bytes buffered but not yet returned.
  std::size_t buffered() const { return buffer_.size() - offset_; }
  bool failed() const { return failed_.has_value(); }
  /// Drops all state (for a new connection).
  void reset();

 private:
  std::string buffer_;
  std::size_t offset_ = 0;
  std::optional<core::Error> failed_;
};

// ---- requests (client -> controller), each a whole frame -------------------------------------------------

std::string encodeRequestProtocolVersion(std::uint16_t version);  ///< "00 05 56 00 02" for 2
std::string encodeGetUrControlVersion();                          ///< "00 03 76"
std::string encodeControlPackageStart();                          ///< "00 03 53"
std::string encodeControlPackagePause();                          ///< "00 03 50"
/// SETUP_OUTPUTS: v2 = f64 frequency + CSV names, v1 = CSV names. kInvalidArgument for an empty list, an
/// empty name or one with a byte outside [A-Za-z0-9_], a frequency that is not finite and > 0 (v2), or a
/// list longer than kRtdeMaxNameListLength; or a version other than 1 / 2.
core::Result<std::string> encodeSetupOutputs(int protocolVersion, double frequencyHz,
                                             const std::vector<std::string>& names);
/// SETUP_INPUTS: CSV names; same name rules.
core::Result<std::string> encodeSetupInputs(const std::vector<std::string>& names);
/// DATA_PACKAGE with `values` in recipe order (v2: the recipe id first). kInvalidArgument when the count or
/// a value's type does not match the recipe (names the field).
core::Result<std::string> encodeDataPackage(int protocolVersion, const RtdeRecipe& recipe,
                                            const std::vector<RtdeValue>& values);
/// TEXT_MESSAGE. v2: u8 length + message, u8 length + source, u8 level (each text cut to 255 bytes). v1
/// (controller -> client layout): u8 level + message.
std::string encodeTextMessage(int protocolVersion, const RtdeTextMessage& message);

// ---- replies (controller -> client): payload decoders -----------------------------------------------------
// Each takes the payload of a package of the right type; kCorruptData for a wrong length or bad content.

/// REQUEST_PROTOCOL_VERSION reply: one byte, 1 = accepted, 0 = refused.
core::Result<bool> decodeProtocolVersionReply(const std::string& payload);
/// START / PAUSE reply: one byte, 1 = accepted.
core::Result<bool> decodeAcceptedReply(const std::string& payload);
/// GET_URCONTROL_VERSION reply: 4 x u32.
core::Result<UrControlVersion> decodeUrControlVersionReply(const std::string& payload);
/// TEXT_MESSAGE in the layout of `protocolVersion`.
core::Result<RtdeTextMessage> decodeTextMessage(int protocolVersion, const std::string& payload);
/// SETUP_OUTPUTS reply for the requested `names` (v2: u8 recipe id + CSV types; v1: CSV types). Errors:
/// kNotFound "output variable 'x' is not known to this controller" for NOT_FOUND; kDeviceError "output
/// variable 'x' is in use by another RTDE client" for IN_USE; kCorruptData for a type count other than the
/// name count or an unknown type name; kDeviceError for recipe id 0 under v2 (the controller refused).
core::Result<RtdeRecipe> decodeSetupOutputsReply(int protocolVersion, const std::string& payload,
                                                 const std::vector<std::string>& names);
/// SETUP_INPUTS reply (u8 recipe id + CSV types, both versions); errors as above ("input variable ...").
core::Result<RtdeRecipe> decodeSetupInputsReply(const std::string& payload,
                                                const std::vector<std::string>& names);
/// DATA_PACKAGE against `recipe` (v2: the id must be recipe.id; kCorruptData otherwise). kCorruptData when
/// the payload is not exactly the recipe's size.
core::Result<RtdeDataPackage> decodeDataPackage(int protocolVersion, const std::string& payload,
                                                const RtdeRecipe& recipe);

// ---- requests seen by a controller (fake controller, fuzzing) --------------------------------------------

/// REQUEST_PROTOCOL_VERSION request payload: u16.
core::Result<std::uint16_t> decodeProtocolVersionRequest(const std::string& payload);
/// SETUP_OUTPUTS request payload in the layout of `protocolVersion`.
core::Result<RtdeSetupOutputsRequest> decodeSetupOutputsRequest(int protocolVersion,
                                                                const std::string& payload);
/// SETUP_INPUTS request payload: CSV names.
core::Result<std::vector<std::string>> decodeSetupInputsRequest(const std::string& payload);

/// Splits "a,b,c" (no trimming); an empty string gives one empty element.
std::vector<std::string> splitCsv(const std::string& text);
/// `bytes` as "00 1d 4f ..." for messages and tests.
std::string hexBytes(const std::string& bytes, std::size_t maxBytes = 64);

}  // namespace specscan::devices::ur
