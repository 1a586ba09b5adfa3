// Eye-to-hand calibration of the fixed depth camera against the robot base (paper §IV.A: the cell must know
// where the depth camera is to localise the part). The ArUco board rides on the flange; for each robot pose
// the controller gives T_base_flange and the camera sees T_camera_board. The unknowns are T_base_camera
// (written to the cell file as T_base_depth) and T_flange_board; they satisfy, for every pose i,
//   T_base_flange_i * T_flange_board = T_base_camera * T_camera_board_i.
// Solved with cv::calibrateHandEye (robot poses inverted, as for a fixed camera) or
// cv::calibrateRobotWorldHandEye.
//
// Thread-safety: reentrant; no shared state.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/calibration/calibration_dataset.h"
#include "core/cell/cell_description.h"
#include "core/common/job_context.h"
#include "core/common/result.h"

namespace specscan::core {

/// Solvers. The first five are cv::calibrateHandEye's; Shah and Li are cv::calibrateRobotWorldHandEye's
/// (they solve both unknowns jointly). Default: Park (the most accurate under noise in tst_hand_eye's
/// comparison, see docs/calibration.md).
enum class HandEyeMethod { kTsai, kPark, kHoraud, kAndreff, kDaniilidis, kShah, kLi };

/// "tsai", "park", "horaud", "andreff", "daniilidis", "shah", "li".
const char* handEyeMethodName(HandEyeMethod m);
/// kInvalidArgument listing the names for an unknown one.
Result<HandEyeMethod> handEyeMethodFromName(const std::string& name);

/// One pose pair. `label` names it in messages (the image file).
struct HandEyeSample {
  std::string label;
  Eigen::Isometry3d T_base_flange = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_camera_board = Eigen::Isometry3d::Identity();
};

struct HandEyeOptions {
  HandEyeMethod method = HandEyeMethod::kPark;
  /// Where on the board residual positions are measured (board frame, m): its centre, normally.
  Eigen::Vector3d residualPoint_board = Eigen::Vector3d::Zero();
  /// Pose-diversity thresholds: two poses count as a motion when their flange rotations differ by at least
  /// this much; the motion axes must span 2 dimensions (second singular value of the axis matrix over the
  /// first at least minAxisSpread).
  double minRotationRad = 5.0 * M_PI / 180.0;
  double minAxisSpread = 0.15;
};

/// Residual of one pose: observed T_camera_board against the one the result predicts from the robot pose.
struct HandEyeResidual {
  std::string label;
  double positionM = 0;  ///< distance between observed and predicted residual point
  double rotationRad = 0;
};

struct HandEyeResult {
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_flange_board = Eigen::Isometry3d::Identity();
  HandEyeMethod method = HandEyeMethod::kPark;
  std::vector<HandEyeResidual> residuals;  ///< one per used pose, in input order
  double rmsPositionM = 0;
  double rmsRotationRad = 0;
  double maxPositionM = 0;
  double maxRotationRad = 0;
  int posesUsed = 0;
  std::vector<std::string> skipped;   ///< "010.png: board not found: 0 markers detected, ..." (dataset path)
  std::vector<std::string> warnings;  ///< e.g. fewer than 8 poses, a pose with a large residual
};

/// Checks that the samples can determine the result: at least 3 poses, at least two motions of
/// minRotationRad, motion axes not all parallel. kInvalidArgument with the reason and what to do
/// ("rotation axes nearly parallel (spread 0.02, need 0.15): also tilt the board about a second axis").
Result<void> checkHandEyePoses(const std::vector<HandEyeSample>& samples, const HandEyeOptions& options);

/// Solves the eye-to-hand problem. Errors: those of checkHandEyePoses(); kInternal when OpenCV throws;
/// kCorruptData "degenerate result" when the solution is not finite or puts the board behind the camera.
/// Warnings (in the result): fewer than 8 poses; a pose whose residual exceeds 3x the RMS and 2 mm.
Result<HandEyeResult> solveEyeToHand(const std::vector<HandEyeSample>& samples,
                                     const HandEyeOptions& options);

/// Detects the board in every image of a data set (skipping, naming and counting the images where it is not
/// found or that cannot be read) and solves. `board` overrides the data set's board.json; without either,
/// BoardSpec's defaults. Checks `job` for cancellation between images (kCancelled); progress 0..1.
Result<HandEyeResult> calibrateEyeToHand(const CalibrationDataset& dataset, const BoardSpec* board,
                                         HandEyeOptions options, JobContext* job = nullptr);

/// The current time as UTC ISO 8601 ("2026-12-13T03:41:07Z").
std::string utcTimestampNow();

/// Writes the result into a cell: T_base_depth = T_base_camera, calibration.date = `dateUtc`, residuals
/// "hand_eye_rms_m", "hand_eye_rms_rad", "hand_eye_max_m", "hand_eye_max_rad", "poses_used",
/// "poses_skipped" (other residual keys are kept).
void applyHandEyeToCell(const HandEyeResult& result, const std::string& dateUtc, CellDescription& cell);

}  // namespace specscan::core
