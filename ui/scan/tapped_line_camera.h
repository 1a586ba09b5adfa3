// A line-scan camera that passes everything through to another one and keeps a copy of the newest frame
// popped, so the Scan stage can show the live image without taking frames away from the run.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>

#include "devices/line_scan_camera.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Decorator of a LineScanCamera. Thread-safe like the camera it wraps; latestFrame() may be called from any
/// thread. Holding the newest frame costs one copy per frame (the run's thread makes it in popFrame()).
class TappedLineCamera : public devices::LineScanCamera {
 public:
  explicit TappedLineCamera(std::shared_ptr<devices::LineScanCamera> inner);

  std::string name() const override;
  std::string driver() const override;
  bool isSimulated() const override;
  core::Result<void> connect() override;
  void disconnect() override;
  devices::DeviceStatus status() const override;
  devices::LineCameraLimits limits() const override;
  core::Result<void> configure(const devices::LineCameraConfig& config) override;
  devices::LineCameraConfig config() const override;
  core::Result<void> start() override;
  void stop() override;
  bool isAcquiring() const override;
  core::Result<devices::LineFrame> popFrame(double timeoutS) override;
  devices::LineCameraStats stats() const override;

  /// The newest frame popped (null before the first) and its sequence number (frames popped in total).
  std::shared_ptr<const devices::LineFrame> latestFrame(uint64_t* sequence = nullptr) const;

 private:
  std::shared_ptr<devices::LineScanCamera> inner_;
  mutable std::mutex mutex_;
  std::shared_ptr<const devices::LineFrame> latest_;
  uint64_t sequence_ = 0;
};

}  // namespace ui
}  // namespace specscan
