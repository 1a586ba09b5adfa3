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
//     "calibration": {"date": "2026-12-01", "residuals": {"hand_eye_rms_m": 0.0004, ...}},  // optional
//     "devices": {                                                                          // optional
//       "robot": {"driver": "ur", "address": "192.168.1.10", "ports": {"rtde": 30004, "dashboard": 29999},
//                 "timeouts": {"connect": 2.0, "reply": 1.0}},
//       "line_camera": {"driver": "aravis", "address": "21234567", "options": {"line_trigger_source":
//       "Line1"}}, "strobe": {"driver": "gardasoft-tcp", "address": "192.168.1.20", "options": {"channel":
//       1}}, "depth_camera": {"driver": "sim"}
//     }
//   }
//   POSE = {"position": [x, y, z], "rotation_vector": [rx, ry, rz]}   (axis * angle, as UR pose vectors)
// Every field except "calibration" and "devices" is required. Unknown keys are reported as warnings; a newer
// version is an error. A missing "devices" section (every file written before it existed) means the simulated
// cell: every device "sim". Each device entry needs only "driver"; see CellDeviceConfig for the rest and
// docs/cell-configuration.md for each driver's fields. The section is written only when some device differs
// from the simulated default, so files of a simulated cell stay as they were (version 1 either way: older
// readers report the section as an unknown key and ignore it).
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

/// Roles of the cell's devices, in the order of the "devices" section.
enum class CellDeviceRole { kRobot, kLineCamera, kStrobe, kDepthCamera };
/// "robot", "line_camera", "strobe", "depth_camera" (the keys in the file).
const char* cellDeviceRoleKey(CellDeviceRole role);
/// Drivers a role accepts, "sim" last: robot {ur, sim}; line_camera {aravis, sim}; strobe {gardasoft-tcp,
/// gardasoft-serial, sim}; depth_camera {openni2, file, sim}.
std::vector<std::string> cellDeviceDrivers(CellDeviceRole role);

/// Which driver runs one device and how to reach it. Meaning of `address` by driver: "ur" host/IP of the
/// controller; "aravis" camera id, serial number, IP or name (empty = first camera found); "gardasoft-tcp"
/// host/IP; "gardasoft-serial" serial port path (/dev/ttyUSB0, /dev/serial/by-id/...); "openni2" device URI
/// (empty = first); "file" path of a recorded depth file or folder; "sim" unused.
struct CellDeviceConfig {
  std::string driver = "sim";
  std::string name;     ///< display name; empty = the role's default ("UR3 arm", "line camera", ...)
  std::string address;  ///< see above
  /// Named TCP/UDP ports, 1..65535: "ur" {"rtde": 30004, "dashboard": 29999}; "gardasoft-tcp" {"command":
  /// 30313}. A missing entry means the driver's default.
  std::map<std::string, int> ports;
  /// Named timeouts in s, > 0: "connect", "reply" (per command), "frame" (silence while streaming). Missing =
  /// driver default.
  std::map<std::string, double> timeouts;
  /// Driver-specific options. In the file a value is a string, number or true/false; here its text (numbers
  /// in shortest round-trip form). Written back as a number or boolean when the text is one.
  std::map<std::string, std::string> options;

  bool isSimulated() const { return driver == "sim"; }
  /// The option's text, or `fallback` when absent.
  std::string option(const std::string& key, const std::string& fallback = {}) const;
  /// The port / timeout, or `fallback` when absent.
  int port(const std::string& key, int fallback) const;
  double timeout(const std::string& key, double fallback) const;
};

/// The "devices" section: one entry per role; the default is the simulated cell.
struct CellDevices {
  CellDeviceConfig robot;
  CellDeviceConfig lineCamera;
  CellDeviceConfig strobe;
  CellDeviceConfig depthCamera;

  CellDeviceConfig& operator[](CellDeviceRole role);
  const CellDeviceConfig& operator[](CellDeviceRole role) const;
  /// True when every device is "sim" with nothing else set (the section is then not written).
  bool isDefault() const;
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
  CellDevices devices;  ///< which drivers run the cell; default all simulated

  static Eigen::Isometry3d defaultFlangeCamera();
  static Eigen::Isometry3d defaultBaseDepth();
  static Eigen::Isometry3d defaultBasePart();
};

/// Checks every field; the error (kInvalidArgument) names the first bad one, e.g.
/// "cell file: depth_camera.intrinsics.fx must be positive" or "cell file: devices.line_camera.driver 'gige'
/// unknown (aravis, sim)". Devices: driver known for the role; an address where the driver needs one (ur,
/// gardasoft-tcp, gardasoft-serial, file); ports 1..65535; timeouts finite and > 0; names and keys non-empty.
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
