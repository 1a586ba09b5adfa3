// Simulated strobe controller: the light the simulated line camera sees, with injectable faults.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "devices/strobe.h"

namespace specscan::devices {

/// A strobe that exists only in software. Thread-safe (one mutex; lightFraction() is cheap).
class SimStrobe : public Strobe {
 public:
  explicit SimStrobe(std::string name = "line light");

  std::string name() const override { return name_; }
  std::string driver() const override { return "sim"; }
  bool isSimulated() const override { return true; }
  /// Fails (kDeviceError) while a connect failure is injected.
  core::Result<void> connect() override;
  void disconnect() override;
  DeviceStatus status() const override;

  core::Result<void> configure(const StrobeConfig& config) override;
  StrobeConfig config() const override;
  core::Result<void> setEnabled(bool on) override;
  core::Result<void> trigger(double timeS) override;
  StrobeHealth health() const override;
  double lightFraction(double startS, double exposureS) const override;

  /// Fault injection: an active fault keeps the light dark and the status kFault until cleared.
  void injectFault(const std::string& message);
  void clearFaults();
  /// A warning shows in health() and does not turn the light off.
  void injectWarning(const std::string& message);
  /// The next connect() calls fail until cleared.
  void setConnectFailure(bool fail);

 private:
  std::string name_;
  mutable std::mutex mutex_;
  bool connected_ = false;
  bool enabled_ = false;
  bool failConnect_ = false;
  StrobeConfig config_;
  std::vector<std::string> faults_;
  std::vector<std::string> warnings_;
  std::vector<double> softwareTriggers_;  ///< sorted pulse start times (bounded)
};

}  // namespace specscan::devices
