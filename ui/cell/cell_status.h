// The cell as the header and the devices dock show it: the devices' interfaces and their latest states, on
// the GUI thread.
#pragma once

#include <Eigen/Geometry>
#include <QObject>
#include <QString>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/planning/optics.h"
#include "devices/run/scan_run.h"

#include "devices/depth_camera.h"
#include "devices/line_scan_camera.h"
#include "devices/robot.h"
#include "devices/strobe.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// What one scan on a simulated cell asks of the composition root.
struct SimScanRequest {
  std::shared_ptr<const core::Mesh> part;  ///< the part to render (metres, part frame)
  core::CameraOptics optics;               ///< the plan's line camera optics
  int randomDefects = 6;                   ///< random defects placed on the simulated part (>= 0)
  uint64_t seed = 1;                       ///< seed of the defects and the camera noise
};

/// The devices and hooks of one scan run. `keepAlive` owns whatever the hooks refer to; keep it until the
/// run has ended.
struct ScanCell {
  devices::ScanRunDevices devices;
  std::function<void(devices::ScanRunConfig&)> attach;  ///< sets the run's pass hooks (may be empty)
  std::shared_ptr<void> keepAlive;
};

/// What only a simulated cell can do; both functions are empty on a real cell. They may block for a moment
/// (building a camera simulator): call them on a worker thread. Thread-safe.
struct SimulationControls {
  /// Puts the simulated part at a random offset from the nominal pose (seeded: up to +-15 mm in x and y,
  /// +-5 deg of yaw) and returns the true T_base_part (m). Errors: those of the depth simulator.
  std::function<core::Result<Eigen::Isometry3d>(uint64_t seed)> placePart;
  /// Builds the devices of a scan: the cell's robot, strobe and depth camera with a line camera that renders
  /// `part` with random defects.
  std::function<core::Result<ScanCell>(const SimScanRequest&)> scanCell;
};

/// The devices of one cell as interfaces. The composition root (app/gui) creates the drivers or simulators;
/// any pointer may be null (that device is "not configured").
struct CellDevices {
  std::shared_ptr<devices::Robot> robot;
  std::shared_ptr<devices::LineScanCamera> lineCamera;
  std::shared_ptr<devices::Strobe> strobe;
  std::shared_ptr<devices::DepthCamera> depthCamera;
  SimulationControls simulation;  ///< empty on a real cell
};

/// Which device a status refers to.
enum class DeviceKind { kRobot = 0, kLineCamera = 1, kStrobe = 2, kDepthCamera = 3 };
constexpr int kDeviceKindCount = 4;

/// Overall state of the cell, worst first.
enum class CellState {
  kEmergencyStop,   ///< robot in a (system or robot) emergency stop
  kProtectiveStop,  ///< robot in protective / safeguard stop, or another safety stop
  kFault,           ///< a device reports a fault or is disconnected
  kConnecting,      ///< a device is connecting or reconnecting
  kNoDevices,       ///< nothing configured
  kReady,           ///< everything connected and healthy, robot idle
  kMoving,          ///< ready, and the robot is moving
};

/// Model behind the header and the devices dock. The robot's state callbacks (driver thread) are coalesced
/// into one queued delivery at a time, so the GUI thread sees the newest state at most once per event-loop
/// turn and the driver thread never waits for the GUI; the other devices' status() is polled every 250 ms.
/// Connecting runs on a worker thread (connect() may block for its timeout). GUI thread only, except for the
/// internal callback.
class CellStatus : public QObject {
  Q_OBJECT

 public:
  explicit CellStatus(QObject* parent = nullptr);
  ~CellStatus() override;

  /// Replaces the devices (unsubscribes from the old robot, subscribes to the new one).
  void setDevices(CellDevices devices);
  const CellDevices& devices() const { return devices_; }
  /// True when at least one device is configured and every configured one is a simulator.
  bool isSimulated() const;
  bool hasDevices() const;

  /// Connects every configured device that is not connected, on a worker thread; connectFinished() per
  /// device.
  void connectAll();
  /// Disconnects and connects one device again, on a worker thread.
  void reconnect(DeviceKind kind);
  /// The device of that kind, null when not configured.
  devices::Device* device(DeviceKind kind) const;

  /// The newest robot state; empty before the first one or while disconnected.
  const std::optional<devices::RobotState>& robotState() const { return robotState_; }
  /// The newest polled status of a device (kDisconnected with reason "not configured" when null).
  devices::DeviceStatus deviceStatus(DeviceKind kind) const;
  CellState cellState() const;
  /// Robot states received since setDevices() (for tests and the dock's rate display).
  quint64 robotStatesReceived() const { return statesReceived_; }

  /// Active recipe; empty name = none.
  void setRecipe(const QString& name, const QString& version);
  QString recipeName() const { return recipeName_; }
  QString recipeVersion() const { return recipeVersion_; }

  /// Polls every device's status() now (also runs on the timer).
  void poll();

 signals:
  /// Something the header shows changed (robot state, a device status, the recipe).
  void changed();
  /// A connect attempt ended; message empty on success (the core Error's text otherwise).
  void connectFinished(specscan::ui::DeviceKind kind, const QString& message);

 private:
  struct Channel;
  void deliverRobotState();

  CellDevices devices_;
  std::shared_ptr<Channel> channel_;
  devices::Robot::SubscriptionId subscription_ = 0;
  std::optional<devices::RobotState> robotState_;
  devices::DeviceStatus statuses_[kDeviceKindCount];
  quint64 statesReceived_ = 0;
  QString recipeName_;
  QString recipeVersion_;
};

}  // namespace ui
}  // namespace specscan

Q_DECLARE_METATYPE(specscan::ui::DeviceKind)
