// A recorded calibration data set on disk: robot flange poses with one camera image each.
//
// Folder layout:
//   DIR/poses.json        [{"image": "000.png", "T_base_flange": POSE}, ...]   (or {"poses": [...]})
//   DIR/intrinsics.json   the imaging sensor's CameraIntrinsics (camera_intrinsics.h)
//   DIR/board.json        optional: the BoardSpec (calibration_board.h); a command-line spec overrides it
//   DIR/000.png ...       the images (any format loadImage() reads), paths relative to DIR
//   POSE = {"position": [x, y, z], "rotation_vector": [rx, ry, rz]}   metres / axis*angle radians, as the
//          UR controller reports actual_TCP_pose with a zero TCP (the flange), the cell file's POSE.
//
// Thread-safety: reentrant; two writers on the same folder race.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration_board.h"
#include "core/calibration/camera_intrinsics.h"
#include "core/common/result.h"

namespace specscan::core {

struct CalibrationPose {
  std::string image;  ///< file name relative to the data set folder
  Eigen::Isometry3d T_base_flange = Eigen::Isometry3d::Identity();
};

struct CalibrationDataset {
  std::string folder;  ///< where it was read from (images are resolved against it)
  CameraIntrinsics intrinsics;
  std::optional<BoardSpec> board;  ///< from board.json when present
  std::vector<CalibrationPose> poses;

  /// folder + "/" + image of pose i.
  std::string imagePath(size_t i) const;
};

/// Reads and checks a data set. Errors, each naming the file and entry: kNotFound (no folder, no poses.json,
/// no intrinsics.json, or an image that a pose names does not exist: "pose 3: image 003.png not found"),
/// kCorruptData (not JSON, a missing / mistyped field, a rotation vector or position that is not 3 finite
/// numbers), kEmpty (no poses), kInvalidArgument (bad intrinsics or board). Images are not decoded here.
Result<CalibrationDataset> readCalibrationDataset(const std::string& folder);

/// Writes poses.json, intrinsics.json and board.json (when set) into `folder` (created if needed) atomically,
/// file by file. Images are written by the caller (saveImage). kIoError with the OS reason.
Result<void> writeCalibrationDataset(const CalibrationDataset& dataset, const std::string& folder);

/// The POSE JSON object of a transform and back (kCorruptData naming `what` on a bad object).
std::string poseToJson(const Eigen::Isometry3d& T);
Result<Eigen::Isometry3d> poseFromJson(const std::string& text, const std::string& what);

}  // namespace specscan::core
