// The line-light strobe controller interface (continuous or pulsed), shared by real drivers and SimStrobe.
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "devices/device.h"

namespace specscan::devices {

enum class StrobeMode {
  kContinuous,  ///< lit while enabled
  kPulse,       ///< one pulse of `pulseWidthS` per trigger
};

enum class StrobeTriggerSource {
  kCameraLine,  ///< the camera's exposure-active output fires a pulse at every line start
  kSoftware,    ///< pulses fired by trigger() calls
  kExternal,    ///< a hardware input the controller watches (in the simulator: never fires)
};

/// "continuous" / "pulse".
const char* strobeModeName(StrobeMode mode);

/// Settings. Units: %, s.
struct StrobeConfig {
  StrobeMode mode = StrobeMode::kContinuous;
  double brightnessPercent = 100.0;  ///< (0, 100]
  double pulseWidthS = 50.0e-6;      ///< pulse mode: (0, 10 ms]
  StrobeTriggerSource triggerSource = StrobeTriggerSource::kCameraLine;
};

/// Health beyond the connection state: active faults keep the light off, warnings do not.
struct StrobeHealth {
  bool enabled = false;
  bool lit = false;                   ///< continuous: on now; pulse: armed and able to fire
  std::vector<std::string> errors;    ///< e.g. "over temperature"; the light stays off while any is active
  std::vector<std::string> warnings;  ///< e.g. "LED current reduced"
};

/// A strobe controller. Thread-safe: lightFraction() is called from camera (render) threads while another
/// thread configures or enables it.
class Strobe : public Device {
 public:
  /// Checks a config without applying it (the same errors configure() returns).
  static core::Result<void> validateConfig(const StrobeConfig& config);

  /// kInvalidArgument naming the bad field (brightness outside (0, 100], pulse width outside (0, 10 ms]).
  virtual core::Result<void> configure(const StrobeConfig& config) = 0;
  virtual StrobeConfig config() const = 0;
  /// Switches the output on or off. kDeviceError when not connected or a fault is active.
  virtual core::Result<void> setEnabled(bool on) = 0;
  /// Software trigger: one pulse starting at `timeS` (the camera/robot clock, s). Ignored unless the mode is
  /// kPulse and the source kSoftware. kDeviceError when not connected.
  virtual core::Result<void> trigger(double timeS) = 0;
  virtual StrobeHealth health() const = 0;
  /// Light seen by an exposure [startS, startS + exposureS] of a line whose start fires the camera-line
  /// trigger, as a fraction of full brightness in [0, 1]: 0 when off, faulted or (pulse mode) not triggered
  /// inside the window; continuous: brightness; pulse: brightness x overlap of the pulse with the exposure /
  /// exposure.
  virtual double lightFraction(double startS, double exposureS) const = 0;
};

/// The light model every Strobe reports through lightFraction(), for a connected, enabled, healthy
/// controller: the fraction of full light that falls in the exposure [startS, startS + exposureS).
/// Continuous: the brightness; pulse on each camera line: brightness * min(pulse, exposure) / exposure;
/// software-triggered: the overlap of the pulses starting at `softwareTriggers` (sorted ascending) with the
/// exposure; external triggers: 0 (unknown to the host). Pure function.
double strobeLightFraction(const StrobeConfig& config, const std::vector<double>& softwareTriggers,
                           double startS, double exposureS);

}  // namespace specscan::devices
