#include "devices/robot.h"

namespace specscan::devices {

const char* robotModeName(RobotMode mode) {
  switch (mode) {
    case RobotMode::kNoController:
      return "no_controller";
    case RobotMode::kDisconnected:
      return "disconnected";
    case RobotMode::kConfirmSafety:
      return "confirm_safety";
    case RobotMode::kBooting:
      return "booting";
    case RobotMode::kPowerOff:
      return "power_off";
    case RobotMode::kPowerOn:
      return "power_on";
    case RobotMode::kIdle:
      return "idle";
    case RobotMode::kBackdrive:
      return "backdrive";
    case RobotMode::kRunning:
      return "running";
    case RobotMode::kUpdatingFirmware:
      return "updating_firmware";
  }
  return "unknown";
}

const char* safetyModeName(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::kNormal:
      return "normal";
    case SafetyMode::kReduced:
      return "reduced";
    case SafetyMode::kProtectiveStop:
      return "protective_stop";
    case SafetyMode::kRecovery:
      return "recovery";
    case SafetyMode::kSafeguardStop:
      return "safeguard_stop";
    case SafetyMode::kSystemEmergencyStop:
      return "system_emergency_stop";
    case SafetyMode::kRobotEmergencyStop:
      return "robot_emergency_stop";
    case SafetyMode::kViolation:
      return "violation";
    case SafetyMode::kFault:
      return "fault";
    case SafetyMode::kValidateJointId:
      return "validate_joint_id";
    case SafetyMode::kUndefinedSafetyMode:
      return "undefined_safety_mode";
    case SafetyMode::kAutomaticModeSafeguardStop:
      return "automatic_mode_safeguard_stop";
    case SafetyMode::kSystemThreePositionEnablingStop:
      return "system_three_position_enabling_stop";
  }
  return "unknown";
}

const char* motionStopReasonName(MotionStopReason reason) {
  switch (reason) {
    case MotionStopReason::kNone:
      return "none";
    case MotionStopReason::kCompleted:
      return "completed";
    case MotionStopReason::kStopRequested:
      return "stop_requested";
    case MotionStopReason::kProtectiveStop:
      return "protective_stop";
    case MotionStopReason::kDisconnected:
      return "disconnected";
    case MotionStopReason::kFault:
      return "fault";
  }
  return "unknown";
}

bool safetyModeAllowsMotion(SafetyMode mode) {
  return mode == SafetyMode::kNormal || mode == SafetyMode::kReduced || mode == SafetyMode::kRecovery;
}

}  // namespace specscan::devices
