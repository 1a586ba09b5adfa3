// The ArUco calibration board (a grid of markers printed on a flat plate) and its detection in an image.
// Used for the depth camera's hand-eye calibration (board on the flange, camera fixed) and for area-camera
// intrinsics.
//
// Board frame (OpenCV 4.6's GridBoard): origin at the outer corner of the top-left marker, +x along the rows
// (to the right when the board is read upright), +y down the columns, +z = x cross y into the plate (away
// from a viewer of the printed face). Markers are numbered row by row from the top-left, from `firstId`.
//
// Thread-safety: all functions are reentrant.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "core/calibration/camera_intrinsics.h"
#include "core/common/result.h"
#include "core/inspection/image.h"

namespace specscan::core {

/// The board's kind: a grid of ArUco markers, or a ChArUco board (a chessboard whose white squares hold
/// ArUco markers; its chessboard corners are saddle points located to sub-pixel precision, and the markers
/// identify them, so a partly hidden board still gives a pose).
enum class BoardKind { kGrid, kCharuco };

/// The board's layout. Defaults: a 4 x 3 grid of 40 mm DICT_5X5_100 markers, 10 mm apart (190 x 140 mm).
/// A ChArUco board uses markersX / markersY for its squares, squareLengthM for their side and markerLengthM
/// for the markers inside the white squares (separationM is not used); its board frame is OpenCV's
/// CharucoBoard frame: origin at the outer corner of the top-left square, +x along the rows, +y down.
struct BoardSpec {
  BoardKind kind = BoardKind::kGrid;
  int markersX = 4;                         ///< markers (ChArUco: squares) along the board's +x
  int markersY = 3;                         ///< markers (ChArUco: squares) along the board's +y
  double markerLengthM = 0.04;              ///< side of one marker's black square, m (measure the print!)
  double separationM = 0.01;                ///< white gap between neighbouring markers, m (grid only)
  double squareLengthM = 0.03;              ///< side of one chessboard square, m (ChArUco only)
  std::string dictionary = "DICT_5X5_100";  ///< an OpenCV predefined dictionary name
  int firstId = 0;                          ///< id of the top-left marker

  bool charuco() const { return kind == BoardKind::kCharuco; }
  /// Number of ArUco markers on the board (ChArUco: one per white square).
  int markerCount() const { return charuco() ? (markersX * markersY) / 2 : markersX * markersY; }
  double widthM() const {
    return charuco() ? markersX * squareLengthM : markersX * markerLengthM + (markersX - 1) * separationM;
  }
  double heightM() const {
    return charuco() ? markersY * squareLengthM : markersY * markerLengthM + (markersY - 1) * separationM;
  }
  /// The centre of the printed grid in board coordinates (m).
  Eigen::Vector3d centre_board() const { return {widthM() / 2, heightM() / 2, 0}; }

  /// A ChArUco board of 8 x 6 squares of 25 mm with 18 mm DICT_4X4_50 markers (200 x 150 mm, 24 markers,
  /// 35 inner corners); the "charuco:" spec text starts from it.
  static BoardSpec defaultCharuco();
};

/// kInvalidArgument naming the field: counts 1..50 each and at least 2 markers (ChArUco: at least 3 x 3
/// squares, the marker smaller than the square), lengths > 0 and finite, a known dictionary with enough ids
/// for firstId + markerCount().
Result<void> validateBoardSpec(const BoardSpec& spec);

/// Parses "COLSxROWS:MARKER_M:SEPARATION_M[:DICTIONARY[:FIRST_ID]]", e.g. "4x3:0.04:0.01:DICT_5X5_100", or
/// a ChArUco board "charuco:COLSxROWS:SQUARE_M:MARKER_M[:DICTIONARY[:FIRST_ID]]" (squares), e.g.
/// "charuco:8x6:0.025:0.018:DICT_4X4_50". kInvalidArgument naming the bad part.
Result<BoardSpec> parseBoardSpec(const std::string& text);
/// The same text form (full precision).
std::string boardSpecToString(const BoardSpec& spec);

/// JSON form {"markers_x", "markers_y", "marker_length_m", "separation_m", "dictionary", "first_id"}; a
/// ChArUco board has "type": "charuco" and "square_length_m" in place of "separation_m" (squares in
/// markers_x / markers_y). A missing "type" is a grid.
std::string boardSpecToJson(const BoardSpec& spec);
/// kCorruptData for bad JSON or a missing / mistyped field, then validateBoardSpec().
Result<BoardSpec> boardSpecFromJson(const std::string& text);

/// The board as an image to print (cv::aruco::drawPlanarBoard, ChArUco: CharucoBoard::draw): white
/// background, `pixelsPerMetre` resolution (e.g. 11811 = 300 dpi) and a white margin of `marginM` around the
/// grid.
Result<Image> drawBoardForPrinting(const BoardSpec& spec, double pixelsPerMetre, double marginM = 0.01);

/// One detection of the board in an image.
struct BoardObservation {
  Eigen::Isometry3d T_camera_board = Eigen::Isometry3d::Identity();  ///< board frame in the camera frame
  int markersFound = 0;  ///< markers detected and used for the pose (ChArUco: markers detected)
  int cornersFound = 0;  ///< ChArUco: chessboard corners used for the pose (0 for a grid)
  /// RMS distance of the detected to the re-projected points (marker corners; ChArUco: chessboard corners).
  double reprojectionRmsPx = 0;
};

/// One detected chessboard corner of a ChArUco board.
struct CharucoCornerObservation {
  int id = 0;  ///< OpenCV's corner id: row-major over the (squaresX - 1) x (squaresY - 1) inner corners
  Eigen::Vector2d px = Eigen::Vector2d::Zero();           ///< image px, pixel centres at integers
  Eigen::Vector3d point_board = Eigen::Vector3d::Zero();  ///< the corner on the board, m
};

/// The chessboard corners of a ChArUco board in an image (markers, then interpolateCornersCharuco with the
/// intrinsics, sub-pixel). kInvalidArgument for a grid spec, bad intrinsics or an empty image; an empty list
/// when fewer than 2 markers are found.
Result<std::vector<CharucoCornerObservation>> detectCharucoCorners(const ImageView& image,
                                                                   const CameraIntrinsics& intrinsics,
                                                                   const BoardSpec& spec);

/// One detected marker of the board.
struct MarkerObservation {
  int id = 0;  ///< dictionary id (firstId .. firstId + markersX * markersY - 1)
  /// The outer corners of its black square, image px (pixel centres at integers), in the order of the
  /// board's object points: the marker's top-left, top-right, bottom-right, bottom-left.
  std::array<Eigen::Vector2d, 4> corners_px;
};

/// Detects the board's markers (cv::aruco::detectMarkers) and refines their corners to the intersections
/// of lines fitted to the four edges (after cv::cornerSubPix with a window that fits inside one bit);
/// noise-free renders are located to about 0.01 px, where cv::cornerSubPix alone is biased by about 0.1 px
/// towards the marker. With `intrinsics`, the edges are straightened with its distortion before the fit;
/// without, they are taken as straight. Markers with ids outside the board are dropped. Errors:
/// kInvalidArgument (bad spec / intrinsics, empty image); an empty list when nothing is found.
Result<std::vector<MarkerObservation>> detectBoardMarkers(const ImageView& image, const BoardSpec& spec,
                                                          const CameraIntrinsics* intrinsics = nullptr);

/// Detects the board and estimates its pose. Grid: the markers as detectBoardMarkers() (with the intrinsics'
/// distortion), then cv::aruco::estimatePoseBoard (a Levenberg-Marquardt fit to all corners). ChArUco: the
/// markers (cv::aruco::detectMarkers), the chessboard corners between them interpolated from the markers'
/// pose and refined as saddle points (cv::aruco::interpolateCornersCharuco, sub-pixel cornerSubPix), then
/// cv::aruco::estimatePoseCharucoBoard on the corners.
/// Errors: kInvalidArgument (bad spec / intrinsics, empty image), kNotFound "board not found: N markers
/// detected, at least M needed" when fewer than `minMarkers` board markers are seen (default 2: a single
/// marker's pose is ambiguous under tilt), ChArUco also when fewer than 6 chessboard corners are found.
Result<BoardObservation> detectBoard(const ImageView& image, const CameraIntrinsics& intrinsics,
                                     const BoardSpec& spec, int minMarkers = 2);

}  // namespace specscan::core
