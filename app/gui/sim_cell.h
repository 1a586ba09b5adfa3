// The simulated cell the GUI starts with: SimRobot, SimLineCamera, SimStrobe and SimDepthCamera placed as the
// cell description says, with a part on the table.
#pragma once

#include <string>

#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "ui/cell/cell_status.h"

namespace specscan::app {

/// Builds the simulated devices (not yet connected). `partSource` is the part the simulated cameras see
/// (a mesh path or demo:name). Errors: those of loadMesh and the simulators' create().
core::Result<ui::CellDevices> createSimulatedCell(const core::CellDescription& cell,
                                                  const std::string& partSource);

}  // namespace specscan::app
