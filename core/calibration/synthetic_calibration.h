// Synthetic hand-eye data sets: the board on the flange, seen by a pinhole camera at a known T_base_camera,
// for tests, benchmarks and the CLI demo. A ChArUco board's squares are drawn one by one, each through the
// homography of its four (noisy) corners, with its marker warped inside the white ones. Each marker is drawn
// with cv::aruco::drawMarker (with a white border for the bilinear sampling) and warped exactly onto its
// projected corners, on a white board plate over a grey background, at 4x the resolution and box-filtered
// down (anti-aliased edges). Pixel centres are at integer coordinates (OpenCV's convention) throughout, so
// noise-free edges lie within 0.005 px and detected corners within 0.04 px of the projections. Deterministic
// for a seed (std::mt19937_64 with portable sampling).
//
// Thread-safety: reentrant.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/calibration/calibration_board.h"
#include "core/calibration/calibration_dataset.h"
#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "core/inspection/image.h"

namespace specscan::core {

struct SyntheticCalibrationParams {
  int poses = 12;
  std::uint64_t seed = 1;
  /// Standard deviation of the image position of every marker corner, px (each corner is shifted by Gaussian
  /// noise before the marker is warped, so detected corners carry that noise).
  double pixelNoise = 0;
  double robotNoisePositionM = 0;  ///< standard deviation of the reported flange position, per axis
  double robotNoiseRotationRad = 0;
  double imageNoiseGrey = 0;  ///< standard deviation of additive grey-level noise (0..255 scale)
  /// Camera: the cell's nominal depth camera (0.9 m above the part, looking down).
  Eigen::Isometry3d T_base_camera = CellDescription::defaultBaseDepth();
  CameraIntrinsics intrinsics;
  BoardSpec board;
  /// Board on the flange: 60 mm out along flange z on a bracket, printed face towards flange +z, grid
  /// centred.
  Eigen::Isometry3d T_flange_board = defaultFlangeBoard(BoardSpec{});
  /// Flange poses: positions uniform in this box (base frame, m) under the camera, flange +z tilted towards
  /// the camera by up to maxTiltRad about a random horizontal axis, spun by up to +-maxSpinRad about it.
  Eigen::Vector3d boxMin_base{-0.12, -0.40, 0.20};
  Eigen::Vector3d boxMax_base{0.12, -0.20, 0.35};
  double maxTiltRad = 35.0 * M_PI / 180.0;
  double maxSpinRad = 60.0 * M_PI / 180.0;
  /// When not empty: the flange poses to render (poses is ignored), e.g. to compare two boards on the same
  /// poses; the noise draws are as for generated poses.
  std::vector<Eigen::Isometry3d> T_base_flange_fixed;
  /// Pose indices whose image shows no board (it is left out, as when the board left the view).
  std::vector<int> posesWithoutBoard;

  static Eigen::Isometry3d defaultFlangeBoard(const BoardSpec& board);
};

struct SyntheticCalibrationSet {
  CalibrationDataset dataset;  ///< the reported (noisy) robot poses, image names "000.png", ...
  std::vector<Image> images;   ///< one per pose, Mono8
  std::vector<Eigen::Isometry3d> T_base_flange_true;  ///< the poses the images were rendered from
};

/// Generates poses (flange poses are drawn until the whole board projects inside the image, 5 px margin, with
/// the camera seeing its front face) and renders them. kInvalidArgument for bad parameters (naming them).
Result<SyntheticCalibrationSet> generateSyntheticCalibration(const SyntheticCalibrationParams& params);

/// Renders one image of the board at T_camera_board (no noise). kInvalidArgument for a bad board/intrinsics.
Result<Image> renderBoardImage(const BoardSpec& board, const CameraIntrinsics& intrinsics,
                               const Eigen::Isometry3d& T_camera_board);

/// Writes a generated set as a data set folder (poses.json, intrinsics.json, board.json, the images).
Result<void> writeSyntheticCalibration(const SyntheticCalibrationSet& set, const std::string& folder);

}  // namespace specscan::core
