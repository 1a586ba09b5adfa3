// specscan-cli localise: finds the part on the table from one depth frame (a file or the simulated cell)
// and prints its pose, the registration quality and the verdict. Also the simulated scene that
// `bench registration` shares.
#pragma once

#include <QStringList>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/registration/part_localiser.h"
#include "devices/sim/sim_depth_camera.h"

namespace specscan::app {

/// `specscan-cli localise ...`; returns the process exit code.
int runLocalise(const QStringList& arguments);

/// The simulated cell of `localise --sim` and `bench registration`: the cell's depth camera over a table
/// centred under it, the part at T_base_part.
struct SimLocaliseScene {
  core::CellDescription cell;
  devices::SimDepthCameraConfig config;
  Eigen::Isometry3d T_depth_partNominal = Eigen::Isometry3d::Identity();
};

/// Builds the scene for `mesh` at the cell's nominal part pose; `clutterCount` diffuse boxes / cylinders
/// are placed on the table at least 0.12 m beyond the part's footprint (seeded).
SimLocaliseScene makeSimScene(const core::CellDescription& cell, const core::Mesh& mesh, int clutterCount,
                              uint64_t seed);

/// The true part pose in the base (= world) frame: the nominal one moved by (dx, dy) metres in the table
/// plane and turned by yaw radians about the table normal through the part origin.
Eigen::Isometry3d offsetPartPose(const Eigen::Isometry3d& T_base_partNominal, double dx, double dy,
                                 double yaw);

/// Localisation parameters for the cell: expected table from the cell, T_base_depth, the sim projector.
core::LocaliseParams cellLocaliseParams(const core::CellDescription& cell);

/// Translation (metres, of the part origin) and rotation (radians) between two poses.
void poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double& translationM,
               double& rotationRad);

}  // namespace specscan::app
