// Line-scan camera optics and timing of the paper's §IV.B (eqs. 16-17).
#pragma once

#include "core/common/motion_profile.h"  // trapezoidTime
#include "core/common/result.h"

namespace specscan::core {

/// Sensor, lens and working distance. Defaults: the paper's cell (Basler raL2048-48gm, 2048 px of 7 um;
/// Schneider Cinegon 1.8/16; working distance 15.7 mm as the paper states), with the lens stopped down to
/// f/16: at its full aperture f/1.8 eq. 16 gives a depth of view of 0.033 mm, which splits a curved part into
/// tens of thousands of passes (see docs/planning.md).
struct CameraOptics {
  int pixels = 2048;                 ///< n: pixels on the line
  double pixelSizeM = 7.0e-6;        ///< pixel pitch
  double focalLengthM = 0.016;       ///< f
  double fNumber = 16.0;             ///< f' (the lens spans f/1.8 to f/16)
  double workingDistanceM = 0.0157;  ///< w: camera to surface along the optical axis
  double maxLineRateHz = 48000.0;    ///< the camera's maximum line rate (GigE-limited figure)

  double sensorLengthM() const { return pixels * pixelSizeM; }
  /// delta: the sensor diagonal; for a line sensor its length and one pixel.
  double sensorDiagonalM() const;
  /// Theta: full angle of view along the line, 2 atan(L / 2f).
  double angleOfViewRad() const;
  /// V_F = 2 w tan(Theta / 2) (eq. 16): width of the scanned line on the surface.
  double fieldOfViewM() const;
  /// c = delta / 1500 (eq. 16).
  double circleOfConfusionM() const;
  /// V_D = 2 w^2 f' c / f^2 (eq. 16): depth within which the line is sharp.
  double depthOfViewM() const;
  /// kappa: the footprint of one pixel on the surface, V_F / n.
  double pixelFootprintM() const { return fieldOfViewM() / pixels; }
  /// phi = n v / V_F (eq. 17): line rate for unit magnification (square pixels) at travel speed v (m/s).
  double lineRateHz(double speedMps) const;

  /// kInvalidArgument naming the first non-positive or non-finite value.
  Result<void> validate() const;
};

}  // namespace specscan::core
