#include "ui/scan/tapped_line_camera.h"

#include <utility>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

TappedLineCamera::TappedLineCamera(std::shared_ptr<devices::LineScanCamera> inner)
    : inner_(std::move(inner)) {}

std::string TappedLineCamera::name() const {
  return inner_->name();
}
std::string TappedLineCamera::driver() const {
  return inner_->driver();
}
bool TappedLineCamera::isSimulated() const {
  return inner_->isSimulated();
}
core::Result<void> TappedLineCamera::connect() {
  return inner_->connect();
}
void TappedLineCamera::disconnect() {
  inner_->disconnect();
}
devices::DeviceStatus TappedLineCamera::status() const {
  return inner_->status();
}
devices::LineCameraLimits TappedLineCamera::limits() const {
  return inner_->limits();
}
core::Result<void> TappedLineCamera::configure(const devices::LineCameraConfig& config) {
  return inner_->configure(config);
}
devices::LineCameraConfig TappedLineCamera::config() const {
  return inner_->config();
}
core::Result<void> TappedLineCamera::start() {
  return inner_->start();
}
void TappedLineCamera::stop() {
  inner_->stop();
}
bool TappedLineCamera::isAcquiring() const {
  return inner_->isAcquiring();
}
devices::LineCameraStats TappedLineCamera::stats() const {
  return inner_->stats();
}

core::Result<devices::LineFrame> TappedLineCamera::popFrame(double timeoutS) {
  core::Result<devices::LineFrame> frame = inner_->popFrame(timeoutS);
  if (frame) {
    auto copy = std::make_shared<devices::LineFrame>();
    const devices::LineFrame& f = frame.value();
    copy->id = f.id;
    copy->startTime = f.startTime;
    copy->lineRateHz = f.lineRateHz;
    copy->width = f.width;
    copy->offsetX = f.offsetX;
    copy->lines = f.lines;
    copy->pixelFormat = f.pixelFormat;
    copy->data = f.data;  // ground truth is not needed for display
    copy->missingLines = f.missingLines;
    copy->incomplete = f.incomplete;
    copy->simulated = f.simulated;
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = std::move(copy);
    ++sequence_;
  }
  return frame;
}

std::shared_ptr<const devices::LineFrame> TappedLineCamera::latestFrame(uint64_t* sequence) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (sequence) *sequence = sequence_;
  return latest_;
}

}  // namespace ui
}  // namespace specscan
