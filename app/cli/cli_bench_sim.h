#pragma once

#include <QStringList>

#include <Eigen/Geometry>

#include "core/planning/patch_planner.h"
#include "devices/line_scan_camera.h"
#include "devices/sim/sim_line_camera.h"

namespace specscan::app {

/// `bench sim [--json] [--quick] [--truth full|ids|none]`: simulated scans of the demo parts against their
/// real cycle time, one JSON line per part.
int runSimBench(const QStringList& arguments);

/// The camera config of a planned pass: the patch's ROI widened to what the camera accepts (offset and width
/// multiples of limits.widthIncrementPx, at least minWidthPx, inside the sensor; the planner's adaptive ROI
/// is pixel-exact), line rate of the patch, exposure 100 us or 80 % of the line period if shorter. Pure.
devices::LineCameraConfig simPassCameraConfig(const core::Patch& patch,
                                              const devices::LineCameraLimits& limits);

/// The simulator's pose source for a straight pass at constant speed from `T_part_cameraStart` (part frame,
/// m, s). The camera samples the pose at mid-exposure; the half-exposure shift makes line j's pose exactly
/// core::constantSpeedPass(start, speed, lineRate)(j), the model pixel mapping uses. Pure.
devices::SimLineCamera::PoseFn simPassPose(const Eigen::Isometry3d& T_part_cameraStart, double speedMps,
                                           double exposureS);

}  // namespace specscan::app
