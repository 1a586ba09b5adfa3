#include "devices/device.h"

namespace specscan::devices {

const char* connectionStateName(ConnectionState state) {
  switch (state) {
    case ConnectionState::kDisconnected:
      return "disconnected";
    case ConnectionState::kConnecting:
      return "connecting";
    case ConnectionState::kConnected:
      return "connected";
    case ConnectionState::kReconnecting:
      return "reconnecting";
    case ConnectionState::kFault:
      return "fault";
  }
  return "disconnected";
}

}  // namespace specscan::devices
