#include "core/common/log.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

namespace specscan::core {
namespace {

// SPECSCAN_LOG_LEVEL=debug|info|warning|error sets the starting level (the command-line tool then prints
// every record from it on).
int levelFromEnvironment() {
  const char* v = std::getenv("SPECSCAN_LOG_LEVEL");
  if (v)
    for (LogLevel l : {LogLevel::kDebug, LogLevel::kInfo, LogLevel::kWarning, LogLevel::kError})
      if (std::strcmp(v, logLevelName(l)) == 0) return static_cast<int>(l);
  return static_cast<int>(LogLevel::kInfo);
}

struct SinkRegistry {
  SinkRegistry() { minLevel.store(levelFromEnvironment()); }
  std::mutex mutex;
  std::map<int, LogSink> sinks;
  int nextId = 1;
  std::atomic<int> minLevel{static_cast<int>(LogLevel::kInfo)};
};

SinkRegistry& registry() {
  static SinkRegistry r;
  return r;
}

}  // namespace

const char* logLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "debug";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarning:
      return "warning";
    case LogLevel::kError:
      return "error";
  }
  return "info";
}

int addLogSink(LogSink sink) {
  auto& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const int id = r.nextId++;
  r.sinks.emplace(id, std::move(sink));
  return id;
}

void removeLogSink(int id) {
  auto& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.sinks.erase(id);
}

void setLogLevel(LogLevel level) {
  registry().minLevel.store(static_cast<int>(level));
}

void log(LogLevel level, const std::string& message) {
  auto& r = registry();
  if (static_cast<int>(level) < r.minLevel.load()) return;
  LogRecord record{level, message, std::chrono::system_clock::now()};
  std::lock_guard<std::mutex> lock(r.mutex);
  if (r.sinks.empty()) {
    if (level >= LogLevel::kWarning) std::fprintf(stderr, "%s: %s\n", logLevelName(level), message.c_str());
    return;
  }
  for (const auto& [id, sink] : r.sinks) sink(record);
}

}  // namespace specscan::core
