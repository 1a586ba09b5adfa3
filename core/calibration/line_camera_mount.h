// The line-scan camera's mount on the flange: T_flange_camera. The nominal value comes from the holder's CAD
// (the cell file); refineLineCameraMount() improves it from measurements of a calibration artefact with
// known feature points (e.g. the corners of steps or the edges of grooves on a gauge block, measured in the
// base frame), which the camera locates in its own frame (x along the sensor line, z along the optical axis,
// from the line position and the working distance / a known step height) at known flange poses.
//
// For observation j at flange pose T_base_flange_j of the point p_base_j seen at q_camera_j:
//   T_base_flange_j * T_flange_camera * q_camera_j = p_base_j
// i.e. T_flange_camera * q_camera_j = r_flange_j := T_base_flange_j^-1 * p_base_j, an absolute-orientation
// problem solved in closed form (Eigen::umeyama, no scale), which is the exact least-squares solution.
//
// Thread-safety: reentrant.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/cell/cell_description.h"
#include "core/common/result.h"

namespace specscan::core {

struct LineCameraObservation {
  Eigen::Isometry3d T_base_flange = Eigen::Isometry3d::Identity();  ///< robot pose when it was seen
  Eigen::Vector3d point_base = Eigen::Vector3d::Zero();             ///< the artefact's feature, base frame, m
  Eigen::Vector3d point_camera = Eigen::Vector3d::Zero();           ///< where the camera located it, m
};

struct LineCameraMountResult {
  Eigen::Isometry3d T_flange_camera = Eigen::Isometry3d::Identity();
  std::vector<double> residualsM;  ///< |T_base_flange * T_flange_camera * q - p| per observation
  double rmsM = 0;
  double maxM = 0;
  double changeFromNominalM = 0;      ///< translation difference to the CAD value
  double changeFromNominalRad = 0;    ///< rotation difference to the CAD value
  std::vector<std::string> warnings;  ///< a change over 5 mm / 3 deg from the CAD: check the holder
};

/// Solves T_flange_camera. Errors (kInvalidArgument): fewer than 3 observations, a non-finite value, points
/// that are collinear in the flange frame ("observations are collinear: measure features off one line, or
/// at flange poses turned about the line"), both messages with the numbers.
Result<LineCameraMountResult> refineLineCameraMount(const std::vector<LineCameraObservation>& observations,
                                                    const Eigen::Isometry3d& T_flange_camera_nominal);

/// Writes the result into a cell: T_flange_camera, calibration.date, residuals "line_camera_mount_rms_m",
/// "line_camera_mount_max_m", "line_camera_mount_observations".
void applyLineCameraMountToCell(const LineCameraMountResult& result, size_t observations,
                                const std::string& dateUtc, CellDescription& cell);

}  // namespace specscan::core
