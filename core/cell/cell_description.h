// The cell description file: where the robot, table, cameras, light and part are. One JSON file per cell,
// shared by the real cell and the simulator.
//
// File format ("format": "specscan-cell", "version": 1), metres and radians:
//   {
//     "format": "specscan-cell", "version": 1, "simulated": true,
//     "robot": {"model": "UR3", "T_world_base": POSE},
//     "table": {"point": [x, y, z], "normal": [nx, ny, nz]},                  // base frame
//     "line_camera": {"T_flange_camera": POSE, "light_angle_rad": a},
//     "depth_camera": {"T_base_depth": POSE,
//                      "intrinsics": {"fx": .., "fy": .., "cx": .., "cy": .., "width": 640, "height": 480}},
//     "part": {"T_base_part": POSE},
//     "calibration": {"date": "2026-12-01", "residuals": {"hand_eye_rms_m": 0.0004, ...}}   // optional
//   }
//   POSE = {"position": [x, y, z], "rotation_vector": [rx, ry, rz]}   (axis * angle, as UR pose vectors)
// Every field except "calibration" is required. Unknown keys are reported as warnings; a newer version is an
// error.
//
// Thread-safety: all functions are pure / reentrant.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/kinematics/ur_kinematics.h"

namespace specscan::core {

/// The file version this build writes and the newest it reads.
constexpr int kCellFormatVersion = 1;

/// Pinhole intrinsics of the depth camera (pixels), image width x height.
struct DepthIntrinsics {
  double fx = 570;
  double fy = 570;
  double cx = 319.5;
  double cy = 239.5;
  int width = 640;
  int height = 480;
};

/// Where the cell's numbers came from.
struct CalibrationRecord {
  std::string
      date;  ///< ISO 8601 date ("2026-12-01", optionally with a time); empty = nominal, never calibrated
  /// Named residuals, >= 0, unit in the name ("hand_eye_rms_m", "depth_extrinsics_rms_m",
  /// "table_plane_rms_m").
  std::map<std::string, double> residuals;
};

/// The cell. Frames: `world` (the cell's reference, by default = base), `base` (UR controller base),
/// `flange`, `camera` (line camera optical frame: +z viewing direction, +x along the sensor line), `depth`
/// (depth camera optical frame: +z viewing, +x right, +y down in the image), `part` (the part's model frame).
///
/// Defaults describe the paper's cell as SpecScan models it (nominal, uncalibrated values):
///   * UR3 standing on the table: T_world_base = identity, table plane through the base origin, normal +z.
///   * line camera 0.10 m along the flange z axis, looking along it (T_flange_camera = Tz(0.10)); line light
///     at 30 deg (0.5236 rad) to the camera axis (dark field: its specular reflection misses the lens).
///   * part 0.30 m in front of the base on the table: T_base_part = translation (0, -0.30, 0) (the side
///     of the base the UR3's home pose faces, -y), part z up, its flat bottom on the table.
///   * depth camera 0.90 m above the part, looking straight down: T_base_depth = translation
///     (0, -0.30, 0.90) x Rx(180 deg) (image x along base x, image y along base -y); Astra-S-like intrinsics
///     fx = fy = 570 px, cx = 319.5, cy = 239.5, 640 x 480 (about 58 x 46 deg field of view, 1.0 x 0.76 m of
///     table at 0.9 m).
///   * simulated = true, calibration empty.
/// The camera 0.15 m above the part's centre looking down is reachable by the UR3 (tests check it).
struct CellDescription {
  UrModel robotModel = UrModel::kUr3;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  Eigen::Vector3d tablePoint_base = Eigen::Vector3d::Zero();    ///< m, a point on the table surface
  Eigen::Vector3d tableNormal_base = Eigen::Vector3d::UnitZ();  ///< unit, pointing up (away from the table)
  Eigen::Isometry3d T_flange_camera = defaultFlangeCamera();
  double lightAngleRad =
      0.5235987755982988;  ///< angle of the line light's axis to the camera's +z, [0, pi/2)
  Eigen::Isometry3d T_base_depth = defaultBaseDepth();
  DepthIntrinsics depthIntrinsics;
  Eigen::Isometry3d T_base_part = defaultBasePart();
  CalibrationRecord calibration;
  bool simulated = true;

  static Eigen::Isometry3d defaultFlangeCamera();
  static Eigen::Isometry3d defaultBaseDepth();
  static Eigen::Isometry3d defaultBasePart();
};

/// Checks every field; the error (kInvalidArgument) names the first bad one, e.g.
/// "cell file: depth_camera.intrinsics.fx must be positive".
Result<void> validateCellDescription(const CellDescription& cell);

/// The cell as JSON text (pretty-printed, format version kCellFormatVersion). Doubles are written with full
/// precision, so cellFromJson(toJson(c)) reproduces c (rotations up to ~1e-15).
std::string toJson(const CellDescription& cell);

/// Parses and validates a cell. Errors: kCorruptData for text that is not JSON, not a JSON object or
/// not a "specscan-cell" file, or a field that is missing or of the wrong type; kInvalidArgument for a value
/// out of range; kUnsupportedFormat for a newer version. Messages name the field ("cell file:
/// table.normal must have 3 numbers"). Unknown keys are appended to `warnings` (when given) as
/// "cell file: unknown key robot.colour ignored".
Result<CellDescription> cellFromJson(const std::string& text, std::vector<std::string>* warnings = nullptr);

/// Reads a cell file: kNotFound when it does not exist, kUnreadable when it cannot be read, kEmpty for an
/// empty file, then the errors of cellFromJson() with the path as context.
Result<CellDescription> loadCellDescription(const std::string& path,
                                            std::vector<std::string>* warnings = nullptr);

/// Validates and writes the cell atomically (core::writeFileAtomically). kInvalidArgument for an invalid
/// cell (nothing written), kIoError with the OS's reason.
Result<void> saveCellDescription(const CellDescription& cell, const std::string& path);

}  // namespace specscan::core
