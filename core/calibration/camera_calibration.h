// Area-camera intrinsics from images of the ArUco board (cv::aruco::calibrateCameraAruco), for a depth camera
// whose intrinsics the device does not report or reports badly.
//
// Thread-safety: reentrant.
#pragma once

#include <string>
#include <vector>

#include "core/calibration/calibration_board.h"
#include "core/calibration/camera_intrinsics.h"
#include "core/common/result.h"
#include "core/inspection/image.h"

namespace specscan::core {

struct CameraCalibrationOptions {
  bool fixAspectRatio = false;  ///< fx = fy
  bool zeroTangential = true;   ///< p1 = p2 = 0 (consumer depth cameras: tangential terms are noise)
  int distortionTerms = 3;      ///< radial terms estimated: 0 (pinhole), 2 (k1, k2) or 3 (k1, k2, k3)
  int minImages = 5;            ///< images with the board found
};

struct CameraCalibrationResult {
  CameraIntrinsics intrinsics;
  double rmsPx = 0;  ///< OpenCV's reprojection RMS over all marker corners
  int imagesUsed = 0;
  std::vector<std::string> skipped;  ///< "label: reason" for images without the board
};

/// Calibrates from images (all of size width x height; `labels` name them in messages, may be empty).
/// `initial` gives the image size and a starting guess. Errors: kInvalidArgument (bad options, images of
/// different sizes), kEmpty "board found in only N images, need M", kInternal when OpenCV fails.
Result<CameraCalibrationResult> calibrateCamera(const std::vector<ImageView>& images,
                                                const std::vector<std::string>& labels,
                                                const BoardSpec& board, const CameraIntrinsics& initial,
                                                const CameraCalibrationOptions& options = {});

}  // namespace specscan::core
