// Pinhole intrinsics of an area camera (the depth camera's IR / colour sensor) with OpenCV's distortion
// model.
//
// Thread-safety: plain data; functions are reentrant.
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"

namespace specscan::core {

/// Pixel coordinates: origin at the centre of the top-left pixel, x right, y down.
struct CameraIntrinsics {
  double fx = 570;  ///< px
  double fy = 570;  ///< px
  double cx = 319.5;
  double cy = 239.5;
  int width = 640;   ///< px
  int height = 480;  ///< px
  /// OpenCV order (k1, k2, p1, p2[, k3[, k4, k5, k6]]): 0, 4, 5 or 8 numbers; empty = no distortion.
  std::vector<double> distortion;
};

/// kInvalidArgument naming the field ("intrinsics: fx must be positive").
Result<void> validateCameraIntrinsics(const CameraIntrinsics& k);

/// JSON {"fx", "fy", "cx", "cy", "width", "height", "distortion": [...]} (the intrinsics.json of a data set).
std::string cameraIntrinsicsToJson(const CameraIntrinsics& k);
/// kCorruptData for bad JSON or a missing / mistyped field, then validateCameraIntrinsics().
Result<CameraIntrinsics> cameraIntrinsicsFromJson(const std::string& text);

}  // namespace specscan::core
