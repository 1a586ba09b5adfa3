#include "devices/strobe.h"

#include <algorithm>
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

double strobeLightFraction(const StrobeConfig& config, const std::vector<double>& softwareTriggers,
                           double startS, double exposureS) {
  if (!(exposureS > 0.0)) return 0.0;
  const double b = config.brightnessPercent / 100.0;
  if (config.mode == StrobeMode::kContinuous) return b;
  const double pw = config.pulseWidthS;
  switch (config.triggerSource) {
    case StrobeTriggerSource::kCameraLine:
      return b * std::min(pw, exposureS) / exposureS;
    case StrobeTriggerSource::kSoftware: {
      double lit = 0.0;
      // Pulses that start up to one pulse width before the exposure can still overlap it.
      auto it = std::lower_bound(softwareTriggers.begin(), softwareTriggers.end(), startS - pw);
      for (; it != softwareTriggers.end() && *it < startS + exposureS; ++it)
        lit += std::max(0.0, std::min(*it + pw, startS + exposureS) - std::max(*it, startS));
      return b * std::min(1.0, lit / exposureS);
    }
    case StrobeTriggerSource::kExternal:
      return 0.0;
  }
  return 0.0;
}

}  // namespace specscan::devices
