#include "core/planning/optics.h"

#include <cmath>
#include <string>

namespace specscan::core {

double CameraOptics::sensorDiagonalM() const {
  return std::hypot(sensorLengthM(), pixelSizeM);
}

double CameraOptics::angleOfViewRad() const {
  return 2.0 * std::atan(sensorLengthM() / (2.0 * focalLengthM));
}

double CameraOptics::fieldOfViewM() const {
  return 2.0 * workingDistanceM * std::tan(angleOfViewRad() / 2.0);
}

double CameraOptics::circleOfConfusionM() const {
  return sensorDiagonalM() / 1500.0;
}

double CameraOptics::depthOfViewM() const {
  return 2.0 * workingDistanceM * workingDistanceM * fNumber * circleOfConfusionM() /
         (focalLengthM * focalLengthM);
}

double CameraOptics::lineRateHz(double speedMps) const {
  return pixels * speedMps / fieldOfViewM();
}

Result<void> CameraOptics::validate() const {
  auto bad = [](double v) { return !(v > 0.0) || !std::isfinite(v); };
  if (pixels <= 0)
    return Error(ErrorCode::kInvalidArgument, "the camera must have a positive number of pixels");
  if (bad(pixelSizeM)) return Error(ErrorCode::kInvalidArgument, "pixel size must be positive");
  if (bad(focalLengthM)) return Error(ErrorCode::kInvalidArgument, "focal length must be positive");
  if (bad(fNumber)) return Error(ErrorCode::kInvalidArgument, "f-number must be positive");
  if (bad(workingDistanceM)) return Error(ErrorCode::kInvalidArgument, "working distance must be positive");
  if (bad(maxLineRateHz)) return Error(ErrorCode::kInvalidArgument, "maximum line rate must be positive");
  return {};
}

}  // namespace specscan::core
