#include "devices/strobe.h"

#include <cmath>

namespace specscan::devices {

const char* strobeModeName(StrobeMode mode) {
  return mode == StrobeMode::kPulse ? "pulse" : "continuous";
}

core::Result<void> Strobe::validateConfig(const StrobeConfig& c) {
  if (!std::isfinite(c.brightnessPercent) || c.brightnessPercent <= 0.0 || c.brightnessPercent > 100.0)
    return core::Error(core::ErrorCode::kInvalidArgument, "brightness must be in (0, 100] %");
  if (!std::isfinite(c.pulseWidthS) || c.pulseWidthS <= 0.0 || c.pulseWidthS > 10.0e-3)
    return core::Error(core::ErrorCode::kInvalidArgument, "pulse width must be in (0, 10 ms]");
  return {};
}

}  // namespace specscan::devices
