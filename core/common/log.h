// A process-wide logging sink: core code logs, the app decides where records go (stderr, log dock, file).
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace specscan::core {

enum class LogLevel { kDebug, kInfo, kWarning, kError };

const char* logLevelName(LogLevel level);

struct LogRecord {
  LogLevel level = LogLevel::kInfo;
  std::string message;
  std::chrono::system_clock::time_point time;
};

using LogSink = std::function<void(const LogRecord&)>;

/// Registers a sink; returns an id for removeLogSink(). Sinks are called on the logging thread, under a lock:
/// keep them short and never log from inside a sink. Thread-safe.
int addLogSink(LogSink sink);
void removeLogSink(int id);

/// Records below this level are dropped (default kInfo). Thread-safe.
void setLogLevel(LogLevel level);

/// Sends a record to every sink; with no sink registered, writes warnings and errors to stderr. Thread-safe.
void log(LogLevel level, const std::string& message);
inline void logInfo(const std::string& m) {
  log(LogLevel::kInfo, m);
}
inline void logWarning(const std::string& m) {
  log(LogLevel::kWarning, m);
}
inline void logError(const std::string& m) {
  log(LogLevel::kError, m);
}
inline void logDebug(const std::string& m) {
  log(LogLevel::kDebug, m);
}

}  // namespace specscan::core
