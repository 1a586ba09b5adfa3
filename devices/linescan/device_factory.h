// Builds the cell's devices from its cell file's "devices" section (core::CellDevices): the real driver where
// one is configured and available in this build, the simulator otherwise.
#pragma once

#include <memory>
#include <string>

#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/simulation/part_defects.h"
#include "devices/depth_camera.h"
#include "devices/line_scan_camera.h"
#include "devices/robot.h"
#include "devices/strobe.h"

namespace specscan::devices {

/// What the simulated devices show: the part (part frame, m) with its defects. An empty mesh makes the
/// simulated line camera image the built-in mirror housing (demo:mirror) and the simulated depth camera see
/// only the table, enough to probe a cell without a part.
struct SimScene {
  core::Mesh part;
  core::PartDefects defects;
};

/// One device per role; every pointer is set after a successful build. Devices are built, not connected.
struct CellDeviceSet {
  std::shared_ptr<Robot> robot;
  std::shared_ptr<LineScanCamera> lineCamera;
  std::shared_ptr<Strobe> strobe;
  std::shared_ptr<DepthCamera> depthCamera;

  /// The device of a role as the common Device interface (never null after a successful build).
  std::shared_ptr<Device> device(core::CellDeviceRole role) const;
};

/// Drivers this build can construct per role (subset of core::cellDeviceDrivers; today all of them): robot
/// ur (devices/ur/ur_robot.h), sim; line_camera aravis, sim; strobe gardasoft-tcp, gardasoft-serial (the
/// RS-232 transport, devices/strobe/gardasoft_serial_transport.h), sim; depth_camera openni2, file, sim. A
/// driver that is not available gives kUnsupportedFormat with "driver '<name>' is not available in this
/// build". The per-driver fields (address, ports, timeouts, options) are listed in
/// docs/cell-configuration.md.
bool isDriverAvailable(core::CellDeviceRole role, const std::string& driver);

/// Builds one role's device from the cell; nothing is connected (a missing port or controller shows at
/// connect()). kInvalidArgument for an invalid device entry or option value (the cell file's field named,
/// e.g. "cell file: devices.strobe.options.channel '9' must be an integer in 1..8"), kNotFound for a
/// missing intrinsics file, kUnsupportedFormat for a driver not available in this build, the driver's or
/// simulator's own construction errors.
/// `strobe` is the light the simulated line camera renders with (may be null).
core::Result<std::shared_ptr<Robot>> makeRobot(const core::CellDescription& cell);
core::Result<std::shared_ptr<LineScanCamera>> makeLineCamera(const core::CellDescription& cell,
                                                             const SimScene& scene,
                                                             std::shared_ptr<const Strobe> strobe);
core::Result<std::shared_ptr<Strobe>> makeStrobe(const core::CellDescription& cell);
core::Result<std::shared_ptr<DepthCamera>> makeDepthCamera(const core::CellDescription& cell,
                                                           const SimScene& scene);

/// All four; the first error, with the role as context ("building devices.line_camera").
core::Result<CellDeviceSet> buildCellDevices(const core::CellDescription& cell, const SimScene& scene = {});

}  // namespace specscan::devices
