// Progress reporting and cooperative cancellation for long jobs.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "core/common/result.h"

namespace specscan::core {

/// A cancel flag shared between the job and whoever may cancel it. Thread-safe; cancel() never blocks.
class CancelToken {
 public:
  void cancel() { flag_.store(true, std::memory_order_relaxed); }
  bool isCancelled() const { return flag_.load(std::memory_order_relaxed); }
  void reset() { flag_.store(false, std::memory_order_relaxed); }

 private:
  std::atomic<bool> flag_{false};
};

/// Handed to every long function. The job calls `progress()` as it goes and `cancelled()` at least every
/// ~100 ms; when cancelled it returns an Error with ErrorCode::kCancelled (see `cancelledError()`).
///
/// Thread-safety: the job calls progress()/cancelled() from its own thread; the progress callback runs on
/// that thread too (a GUI must marshal it, e.g. with a queued signal). cancel() may be called from any
/// thread.
class JobContext {
 public:
  /// fraction in [0, 1]; stage is a short, untranslated stage name ("reading", "tessellating").
  using ProgressFn = std::function<void(double fraction, const std::string& stage)>;

  JobContext() : token_(std::make_shared<CancelToken>()) {}
  explicit JobContext(ProgressFn fn, std::shared_ptr<CancelToken> token = nullptr)
      : progress_(std::move(fn)), token_(token ? std::move(token) : std::make_shared<CancelToken>()) {}

  /// Reports progress. Calls are rate-limited to one every 20 ms except for fraction >= 1 and stage changes.
  void progress(double fraction, const std::string& stage);

  bool cancelled() const { return token_->isCancelled(); }
  void cancel() { token_->cancel(); }
  std::shared_ptr<CancelToken> token() const { return token_; }

  /// The standard error a cancelled job returns.
  static Error cancelledError(const std::string& stage) {
    return Error(ErrorCode::kCancelled, "cancelled by user").withContext(stage);
  }

 private:
  ProgressFn progress_;
  std::shared_ptr<CancelToken> token_;
  std::mutex mutex_;
  std::string lastStage_;
  std::chrono::steady_clock::time_point lastReport_{};
};

}  // namespace specscan::core
