#include "core/calibration/camera_calibration.h"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>

#include "core/calibration/board_internal.h"

namespace specscan::core {

namespace {

// The OpenCV calibration flags of the options (beside CALIB_USE_INTRINSIC_GUESS).
int calibrationFlags(const CameraCalibrationOptions& options) {
  int flags = 0;
  if (options.fixAspectRatio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (options.zeroTangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (options.distortionTerms < 3) flags |= cv::CALIB_FIX_K3;
  if (options.distortionTerms < 2) flags |= cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2;
  return flags;
}

// The solved camera matrix K and distortion D as intrinsics of the images' size.
CameraIntrinsics intrinsicsFrom(const cv::Mat& K, const cv::Mat& D, const CameraIntrinsics& initial) {
  CameraIntrinsics k;
  k.width = initial.width;
  k.height = initial.height;
  k.fx = K.at<double>(0, 0);
  k.fy = K.at<double>(1, 1);
  k.cx = K.at<double>(0, 2);
  k.cy = K.at<double>(1, 2);
  k.distortion.assign(D.begin<double>(), D.end<double>());
  return k;
}

}  // namespace

Result<CameraCalibrationResult> calibrateCamera(const std::vector<ImageView>& images,
                                                const std::vector<std::string>& labels,
                                                const BoardSpec& board, const CameraIntrinsics& initial,
                                                const CameraCalibrationOptions& options) {
  const std::string ctx = "calibrating camera intrinsics";
  auto fail = [&](ErrorCode c, const std::string& m) { return std::move(Error(c, m).withContext(ctx)); };
  if (auto v = validateBoardSpec(board); !v) return std::move(v.error().withContext(ctx));
  if (auto v = validateCameraIntrinsics(initial); !v) return std::move(v.error().withContext(ctx));
  if (options.distortionTerms != 0 && options.distortionTerms != 2 && options.distortionTerms != 3)
    return fail(ErrorCode::kInvalidArgument, "distortion terms must be 0, 2 or 3");
  if (options.minImages < 3) return fail(ErrorCode::kInvalidArgument, "at least 3 images must be required");
  if (!labels.empty() && labels.size() != images.size())
    return fail(ErrorCode::kInvalidArgument, "give one label per image or none");
  auto labelOf = [&](size_t i) { return labels.empty() ? "image " + std::to_string(i) : labels[i]; };
  // Every image has the size of the intrinsics it is calibrated for (empty images are skipped below).
  for (size_t i = 0; i < images.size(); ++i)
    if (!images[i].empty() && (images[i].width != initial.width || images[i].height != initial.height))
      return fail(ErrorCode::kInvalidArgument, labelOf(i) + " is " + std::to_string(images[i].width) + " x " +
                                                   std::to_string(images[i].height) + " px, expected " +
                                                   std::to_string(initial.width) + " x " +
                                                   std::to_string(initial.height));
  CameraCalibrationResult result;
  if (board.charuco()) {
    // ChArUco: the interpolated, sub-pixel chessboard corners of every image (the initial intrinsics
    // without distortion guide the interpolation), then OpenCV's ChArUco calibration.
    const auto cvBoard = calibration_internal::makeCharucoBoard(board);
    CameraIntrinsics guide = initial;
    guide.distortion.clear();
    std::vector<std::vector<cv::Point2f>> allCorners;
    std::vector<std::vector<int>> allIds;
    try {
      for (size_t i = 0; i < images.size(); ++i) {
        const std::string label = labelOf(i);
        if (images[i].empty()) {
          result.skipped.push_back(label + ": empty image");
          continue;
        }
        auto corners = detectCharucoCorners(images[i], guide, board);
        if (!corners) return fail(corners.error().code, label + ": " + corners.error().message);
        if (corners->size() < 6) {
          result.skipped.push_back(label + ": board not found (" + std::to_string(corners->size()) +
                                   " chessboard corners)");
          continue;
        }
        std::vector<cv::Point2f> c;
        std::vector<int> ids;
        for (const auto& o : *corners) {
          c.emplace_back(static_cast<float>(o.px.x()), static_cast<float>(o.px.y()));
          ids.push_back(o.id);
        }
        allCorners.push_back(std::move(c));
        allIds.push_back(std::move(ids));
      }
      result.imagesUsed = static_cast<int>(allCorners.size());
      if (result.imagesUsed < options.minImages)
        return fail(ErrorCode::kEmpty, "board found in only " + std::to_string(result.imagesUsed) +
                                           " images, need " + std::to_string(options.minImages));
      const int flags = cv::CALIB_USE_INTRINSIC_GUESS | calibrationFlags(options);
      cv::Mat K = calibration_internal::cameraMatrix(initial), D = cv::Mat::zeros(1, 5, CV_64F);
      result.rmsPx = cv::aruco::calibrateCameraCharuco(allCorners, allIds, cvBoard,
                                                       cv::Size(initial.width, initial.height), K, D,
                                                       cv::noArray(), cv::noArray(), flags);
      result.intrinsics = intrinsicsFrom(K, D, initial);
      if (auto v = validateCameraIntrinsics(result.intrinsics); !v)
        return fail(ErrorCode::kCorruptData,
                    "the calibration diverged (" + v.error().message +
                        "): use more images with the board tilted and near the corners");
    } catch (const cv::Exception& e) {
      return fail(ErrorCode::kInternal,
                  std::string("OpenCV's ChArUco camera calibration failed: ") + e.what());
    }
    return result;
  }
  const auto cvBoard = calibration_internal::makeBoard(board);
  std::vector<std::vector<cv::Point2f>> allCorners;
  std::vector<int> allIds, counter;
  try {
    for (size_t i = 0; i < images.size(); ++i) {
      const std::string label = labelOf(i);
      if (images[i].empty()) {
        result.skipped.push_back(label + ": empty image");
        continue;
      }
      // The board's own detector (edge-line corner refinement, unbiased on rendered and real edges); no
      // distortion model yet: that is what this calibration estimates.
      auto markers = detectBoardMarkers(images[i], board);
      if (!markers) return fail(markers.error().code, label + ": " + markers.error().message);
      int n = 0;
      for (const MarkerObservation& m : *markers) {
        std::vector<cv::Point2f> c;
        for (const Eigen::Vector2d& q : m.corners_px)
          c.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
        allCorners.push_back(std::move(c));
        allIds.push_back(m.id);
        ++n;
      }
      // Fewer than 3 markers constrain a view too weakly to help the intrinsics.
      if (n < 3) {
        allCorners.resize(allCorners.size() - n);
        allIds.resize(allIds.size() - n);
        result.skipped.push_back(label + ": board not found (" + std::to_string(n) + " markers)");
        continue;
      }
      counter.push_back(n);
    }
    result.imagesUsed = static_cast<int>(counter.size());
    if (result.imagesUsed < options.minImages)
      return fail(ErrorCode::kEmpty, "board found in only " + std::to_string(result.imagesUsed) +
                                         " images, need " + std::to_string(options.minImages));
    const int flags = cv::CALIB_USE_INTRINSIC_GUESS | calibrationFlags(options);
    cv::Mat K = calibration_internal::cameraMatrix(initial), D = cv::Mat::zeros(1, 5, CV_64F);
    result.rmsPx = cv::aruco::calibrateCameraAruco(allCorners, allIds, counter, cvBoard,
                                                   cv::Size(initial.width, initial.height), K, D,
                                                   cv::noArray(), cv::noArray(), flags);
    result.intrinsics = intrinsicsFrom(K, D, initial);
    if (auto v = validateCameraIntrinsics(result.intrinsics); !v)
      return fail(ErrorCode::kCorruptData,
                  "the calibration diverged (" + v.error().message +
                      "): use more images with the board tilted and near the corners");
  } catch (const cv::Exception& e) {
    return fail(ErrorCode::kInternal, std::string("OpenCV's camera calibration failed: ") + e.what());
  }
  return result;
}

}  // namespace specscan::core
