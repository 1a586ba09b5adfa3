#include "devices/sim/sim_strobe.h"

#include <algorithm>

namespace specscan::devices {

namespace {
// Enough software pulses for a long pass at full line rate; the oldest are forgotten first.
constexpr size_t kMaxSoftwareTriggers = 1u << 20;

}  // namespace

SimStrobe::SimStrobe(std::string name) : name_(std::move(name)) {}

core::Result<void> SimStrobe::connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (failConnect_) {
    connected_ = false;
    return core::Error(core::ErrorCode::kDeviceError, "the strobe controller does not answer (injected)")
        .withContext("connecting " + name_);
  }
  connected_ = true;
  return {};
}

void SimStrobe::disconnect() {
  std::lock_guard<std::mutex> lock(mutex_);
  connected_ = false;
  enabled_ = false;
}

DeviceStatus SimStrobe::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  DeviceStatus s;
  if (!connected_) {
    s.state = ConnectionState::kDisconnected;
    s.reason = failConnect_ ? "the strobe controller does not answer" : "not connected";
    s.nextStep = "check the strobe controller's power and cable";
  } else if (!faults_.empty()) {
    s.state = ConnectionState::kFault;
    s.reason = faults_.front();
    s.nextStep = "let the light cool down / check the LED head, then clear the fault";
  } else {
    s.state = ConnectionState::kConnected;
  }
  return s;
}

core::Result<void> SimStrobe::configure(const StrobeConfig& config) {
  if (auto v = validateConfig(config); !v) return std::move(v).withContext("configuring " + name_);
  std::lock_guard<std::mutex> lock(mutex_);
  config_ = config;
  return {};
}

StrobeConfig SimStrobe::config() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return config_;
}

core::Result<void> SimStrobe::setEnabled(bool on) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!on) {
    enabled_ = false;
    return {};
  }
  if (!connected_)
    return core::Error(core::ErrorCode::kDeviceError, "not connected").withContext("enabling " + name_);
  if (!faults_.empty())
    return core::Error(core::ErrorCode::kDeviceError, "fault active: " + faults_.front())
        .withContext("enabling " + name_);
  enabled_ = true;
  return {};
}

core::Result<void> SimStrobe::trigger(double timeS) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!connected_)
    return core::Error(core::ErrorCode::kDeviceError, "not connected").withContext("triggering " + name_);
  if (config_.mode != StrobeMode::kPulse || config_.triggerSource != StrobeTriggerSource::kSoftware)
    return {};
  auto it = std::upper_bound(softwareTriggers_.begin(), softwareTriggers_.end(), timeS);
  softwareTriggers_.insert(it, timeS);
  if (softwareTriggers_.size() > kMaxSoftwareTriggers)
    softwareTriggers_.erase(softwareTriggers_.begin(),
                            softwareTriggers_.begin() + (softwareTriggers_.size() - kMaxSoftwareTriggers));
  return {};
}

StrobeHealth SimStrobe::health() const {
  std::lock_guard<std::mutex> lock(mutex_);
  StrobeHealth h;
  h.enabled = enabled_;
  h.lit = connected_ && enabled_ && faults_.empty();
  h.errors = faults_;
  h.warnings = warnings_;
  return h;
}

double SimStrobe::lightFraction(double startS, double exposureS) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!connected_ || !enabled_ || !faults_.empty() || !(exposureS > 0.0)) return 0.0;
  return strobeLightFraction(config_, softwareTriggers_, startS, exposureS);
}

void SimStrobe::injectFault(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  faults_.push_back(message);
}

void SimStrobe::clearFaults() {
  std::lock_guard<std::mutex> lock(mutex_);
  faults_.clear();
  warnings_.clear();
}

void SimStrobe::injectWarning(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  warnings_.push_back(message);
}

void SimStrobe::setConnectFailure(bool fail) {
  std::lock_guard<std::mutex> lock(mutex_);
  failConnect_ = fail;
}

}  // namespace specscan::devices
