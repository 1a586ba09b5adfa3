#include "devices/line_scan_camera.h"

#include <cmath>
#include <sstream>

namespace specscan::devices {

const char* linePixelFormatName(LinePixelFormat format) {
  return format == LinePixelFormat::kMono12 ? "mono12" : "mono8";
}

int linePixelFormatMax(LinePixelFormat format) {
  return format == LinePixelFormat::kMono12 ? 4095 : 255;
}

core::Result<void> validateLineCameraConfig(const LineCameraConfig& c, const LineCameraLimits& l) {
  auto bad = [](const std::string& msg) { return core::Error(core::ErrorCode::kInvalidArgument, msg); };
  const int inc = l.widthIncrementPx > 0 ? l.widthIncrementPx : 1;
  if (c.widthPx < l.minWidthPx || c.widthPx > l.sensorWidthPx)
    return bad("width " + std::to_string(c.widthPx) + " px is outside [" + std::to_string(l.minWidthPx) +
               ", " + std::to_string(l.sensorWidthPx) + "]");
  if (c.widthPx % inc != 0)
    return bad("width " + std::to_string(c.widthPx) + " px is not a multiple of " + std::to_string(inc));
  if (c.offsetXPx < 0 || c.offsetXPx % inc != 0)
    return bad("offsetX " + std::to_string(c.offsetXPx) + " px must be >= 0 and a multiple of " +
               std::to_string(inc));
  if (c.offsetXPx + c.widthPx > l.sensorWidthPx)
    return bad("offsetX + width = " + std::to_string(c.offsetXPx + c.widthPx) + " px exceeds the sensor (" +
               std::to_string(l.sensorWidthPx) + " px)");
  if (c.linesPerFrame < 1 || c.linesPerFrame > l.maxLinesPerFrame)
    return bad("lines per frame " + std::to_string(c.linesPerFrame) + " is outside [1, " +
               std::to_string(l.maxLinesPerFrame) + "]");
  if (!std::isfinite(c.lineRateHz) || c.lineRateHz <= 0.0) return bad("line rate must be positive");
  if (c.lineRateHz > l.maxLineRateHz) {
    std::ostringstream os;
    os << "line rate " << c.lineRateHz << " Hz is above the camera's maximum of " << l.maxLineRateHz << " Hz";
    return bad(os.str());
  }
  if (!std::isfinite(c.exposureS) || c.exposureS < l.minExposureS || c.exposureS > l.maxExposureS) {
    std::ostringstream os;
    os << "exposure " << c.exposureS * 1e6 << " us is outside [" << l.minExposureS * 1e6 << ", "
       << l.maxExposureS * 1e6 << "] us";
    return bad(os.str());
  }
  if (c.triggerMode == LineTriggerMode::kFreeRun && c.exposureS > 1.0 / c.lineRateHz) {
    std::ostringstream os;
    os << "exposure " << c.exposureS * 1e6 << " us is longer than the line period " << 1e6 / c.lineRateHz
       << " us";
    return bad(os.str());
  }
  const double bytesPerPx = c.pixelFormat == LinePixelFormat::kMono12 ? 2.0 : 1.0;
  const double bandwidth = c.widthPx * bytesPerPx * c.lineRateHz;
  if (bandwidth > l.linkBytesPerS) {
    std::ostringstream os;
    os << "bandwidth " << bandwidth / 1e6 << " MB/s (width x " << linePixelFormatName(c.pixelFormat)
       << " x line rate) exceeds the link's " << l.linkBytesPerS / 1e6 << " MB/s";
    return bad(os.str());
  }
  return {};
}

}  // namespace specscan::devices
