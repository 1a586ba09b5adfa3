// Conversions shared by the calibration sources; included only from core/calibration/*.cpp (it pulls in
// OpenCV, which stays out of public headers).
#pragma once

#include <Eigen/Geometry>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/core.hpp>

#include "core/calibration/calibration_board.h"
#include "core/calibration/camera_intrinsics.h"
#include "core/inspection/image.h"

namespace specscan::core::calibration_internal {

/// The OpenCV board of a validated grid spec.
cv::Ptr<cv::aruco::GridBoard> makeBoard(const BoardSpec& spec);
/// The OpenCV board of a validated ChArUco spec.
cv::Ptr<cv::aruco::CharucoBoard> makeCharucoBoard(const BoardSpec& spec);
/// A Mono8 Mat over the view (Mono16 is scaled to 8 bits into a copy).
cv::Mat toMat(const ImageView& view);
cv::Mat cameraMatrix(const CameraIntrinsics& k);
cv::Mat distortion(const CameraIntrinsics& k);
Eigen::Isometry3d fromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec);

}  // namespace specscan::core::calibration_internal
