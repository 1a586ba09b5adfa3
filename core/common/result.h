// Errors as values at module edges: Result<T> holds either a T or an Error.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace specscan::core {

/// Error categories a caller can branch on. The UI maps them to translated text.
enum class ErrorCode {
  kInvalidArgument,    ///< a parameter is out of its documented range
  kNotFound,           ///< a file, device or record does not exist
  kUnreadable,         ///< it exists but cannot be read (permissions, not a regular file)
  kUnsupportedFormat,  ///< the file type is not one SpecScan can read
  kCorruptData,        ///< the content is malformed, truncated or not what its name claims
  kEmpty,              ///< the input holds no usable data (no triangles, no points)
  kLimitExceeded,      ///< the input is larger than a configured limit
  kCancelled,          ///< the user cancelled the job; an ordinary outcome, not a failure
  kIoError,            ///< writing or reading failed at the OS level (disk full, read-only)
  kDeviceError,        ///< a device reported a fault or stopped answering
  kTimeout,            ///< an operation did not finish in its time budget
  kInternal,           ///< a third-party library failed in a way we could not classify
  kPermissionDenied,   ///< the logged-in user's role does not allow the action
};

/// Stable, lower-case name of a code ("invalid_argument", ...), used in JSON output and logs.
const char* errorCodeName(ErrorCode code);

/// A failure with enough context for a user to act on it.
/// `message` says what went wrong in one sentence; `context` lists, outermost last, where it happened
/// (for example {"reading binary STL", "loading /parts/a.stl"}).
struct Error {
  ErrorCode code = ErrorCode::kInternal;
  std::string message;
  std::vector<std::string> context;

  Error() = default;
  Error(ErrorCode c, std::string msg) : code(c), message(std::move(msg)) {}

  /// Adds one level of context (the caller's stage) and returns *this for chaining.
  Error& withContext(std::string stage) {
    context.push_back(std::move(stage));
    return *this;
  }

  /// One line: "message (while stage1; while stage2)".
  std::string toString() const;
};

/// Either a value or an Error. Cheap to move; never throws on access misuse (asserts instead).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<T>(data_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<T>(data_);
  }
  T&& value() && {
    assert(ok());
    return std::get<T>(std::move(data_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<Error>(data_);
  }
  Error& error() {
    assert(!ok());
    return std::get<Error>(data_);
  }

  /// Adds context to the error (no-op on success) and returns the result by move.
  Result&& withContext(std::string stage) && {
    if (!ok()) std::get<Error>(data_).withContext(std::move(stage));
    return std::move(*this);
  }

 private:
  std::variant<T, Error> data_;
};

/// Result for operations that return nothing on success.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const {
    assert(!ok());
    return *error_;
  }
  Error& error() {
    assert(!ok());
    return *error_;
  }
  Result&& withContext(std::string stage) && {
    if (error_) error_->withContext(std::move(stage));
    return std::move(*this);
  }

 private:
  std::optional<Error> error_;
};

/// Shorthand to build an Error.
inline Error makeError(ErrorCode code, std::string message) {
  return Error(code, std::move(message));
}

}  // namespace specscan::core
