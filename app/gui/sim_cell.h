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

/// The cell the window runs: the simulated cell when the cell file's `devices` section names only "sim"
/// drivers (or is absent), otherwise the configured drivers (devices/linescan/device_factory.h; a role left
/// at "sim" is simulated with `partSource` as the part). A real cell has no simulation controls (no Place
/// part, no random defects). Errors: those of createSimulatedCell or of the factory, naming the field.
core::Result<ui::CellDevices> createCell(const core::CellDescription& cell, const std::string& partSource);

}  // namespace specscan::app
