// What every device of the cell (robot, line camera, strobe, depth camera) has in common.
#pragma once

#include <string>

#include "core/common/result.h"

namespace specscan::devices {

/// Supervised connection state shown in the header's status lights.
enum class ConnectionState { kDisconnected, kConnecting, kConnected, kReconnecting, kFault };

/// Stable lower-case name ("disconnected", ...) for logs and JSON.
const char* connectionStateName(ConnectionState state);

/// A device's health as the operator sees it: state, and when not healthy, why and what to do next.
struct DeviceStatus {
  ConnectionState state = ConnectionState::kDisconnected;
  std::string reason;    ///< empty when connected and healthy
  std::string nextStep;  ///< what the operator should do, e.g. "check the camera's network cable"
};

/// Base interface of every driver and simulator. Implementations are thread-safe: status() may be called from
/// any thread while the driver works on its own; no method blocks longer than its documented timeout.
class Device {
 public:
  virtual ~Device() = default;
  /// Human-readable name from the cell file ("UR3 arm", "line camera").
  virtual std::string name() const = 0;
  /// Driver identifier ("sim", "rtde", "aravis", ...).
  virtual std::string driver() const = 0;
  /// True for simulators: results from a simulated device are marked as simulated everywhere.
  virtual bool isSimulated() const = 0;
  /// Connects (or reconnects); returns an Error with the reason and leaves the state kFault/kDisconnected.
  virtual core::Result<void> connect() = 0;
  /// Disconnects; never fails, never blocks longer than ~1 s.
  virtual void disconnect() = 0;
  virtual DeviceStatus status() const = 0;
};

}  // namespace specscan::devices
