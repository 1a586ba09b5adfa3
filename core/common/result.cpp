#include "core/common/result.h"

namespace specscan::core {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid_argument";
    case ErrorCode::kNotFound:
      return "not_found";
    case ErrorCode::kUnreadable:
      return "unreadable";
    case ErrorCode::kUnsupportedFormat:
      return "unsupported_format";
    case ErrorCode::kCorruptData:
      return "corrupt_data";
    case ErrorCode::kEmpty:
      return "empty";
    case ErrorCode::kLimitExceeded:
      return "limit_exceeded";
    case ErrorCode::kCancelled:
      return "cancelled";
    case ErrorCode::kIoError:
      return "io_error";
    case ErrorCode::kDeviceError:
      return "device_error";
    case ErrorCode::kTimeout:
      return "timeout";
    case ErrorCode::kInternal:
      return "internal";
    case ErrorCode::kPermissionDenied:
      return "permission_denied";
  }
  return "internal";
}

std::string Error::toString() const {
  std::string out = message;
  if (!context.empty()) {
    out += " (while ";
    for (size_t i = 0; i < context.size(); ++i) {
      if (i > 0) out += "; while ";
      out += context[i];
    }
    out += ")";
  }
  return out;
}

}  // namespace specscan::core
