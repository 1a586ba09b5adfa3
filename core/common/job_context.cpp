#include "core/common/job_context.h"

#include <algorithm>

namespace specscan::core {

void JobContext::progress(double fraction, const std::string& stage) {
  if (!progress_) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool stageChanged = stage != lastStage_;
    // Rate-limit: a job may call this in a tight loop; the observer only needs ~50 Hz.
    if (!stageChanged && fraction < 1.0 && now - lastReport_ < std::chrono::milliseconds(20)) return;
    lastStage_ = stage;
    lastReport_ = now;
  }
  progress_(fraction, stage);
}

}  // namespace specscan::core
