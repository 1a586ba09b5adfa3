// The URScript control program SpecScan runs on the UR controller, and the RTDE register protocol it speaks.
//
// The program is sent once per connection as text on the secondary interface (TCP 30002, devices.md 1.3) and
// then loops: every controller cycle it reads a command from the RTDE input registers and reports progress
// in the output registers, so a scan streams moveL commands without re-sending programs. Only registers
// 24-47 are used (0-23 belong to fieldbus / PLC clients, devices.md 1.1).
//
//   input_int_register_24     command id: a new command is any change of this value
//   input_int_register_25     command type (UrCommandType)
//   input_double_register_24-29  target: joints q1..q6 (rad) for movej; pose x, y, z (m), rx, ry, rz
//                             (rotation vector, rad) for movel and set_tcp
//   input_double_register_30  v: leading-joint speed (rad/s) or tool speed (m/s)
//   input_double_register_31  a: leading-joint (rad/s^2) or tool (m/s^2) acceleration
//   input_double_register_32  stop deceleration of joint moves (rad/s^2), stopj
//   input_double_register_33  stop deceleration of linear moves (m/s^2), stopl
//   output_int_register_24    id of the last command the program accepted
//   output_int_register_25    program state (UrScriptState)
//   output_int_register_26    session token written once at start: shows that THIS upload is running
//
// Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace specscan::devices::ur {

/// The secondary interface's TCP port (URScript as text).
constexpr int kSecondaryPort = 30002;

/// The program's name in `def <name>():`.
constexpr const char* kControlScriptName = "specscan_control";

// Register numbers (see the table above). All in 24-47.
constexpr int kRegCommandId = 24;       ///< input int
constexpr int kRegCommandType = 25;     ///< input int
constexpr int kRegTargetFirst = 24;     ///< input double 24..29
constexpr int kRegSpeed = 30;           ///< input double
constexpr int kRegAcceleration = 31;    ///< input double
constexpr int kRegStopJointDecel = 32;  ///< input double
constexpr int kRegStopToolDecel = 33;   ///< input double
constexpr int kRegAcceptedId = 24;      ///< output int
constexpr int kRegState = 25;           ///< output int
constexpr int kRegSessionToken = 26;    ///< output int

/// Values of input_int_register_25.
enum class UrCommandType : std::int32_t {
  kNone = 0,    ///< no command (written with id 0 before the program starts)
  kMoveJ = 1,   ///< movej(q, a, v)
  kMoveL = 2,   ///< movel(p, a, v)
  kStop = 3,    ///< end the running move at once: stopj / stopl with the stop decelerations
  kSetTcp = 4,  ///< set_tcp(p)
};

/// Values of output_int_register_25.
enum class UrScriptState : std::int32_t {
  kIdle = 0,    ///< waiting for a command (also after a stop)
  kMoving = 1,  ///< executing the accepted move
  kDone = 2,    ///< the accepted move reached its target
  kError = 3,   ///< the accepted command could not be executed (unknown type)
};

/// "idle", "moving", "done", "error"; "unknown" for other values.
const char* urScriptStateName(std::int32_t state);

/// The RTDE input recipe the program reads, in order: input_int_register_24, input_int_register_25,
/// input_double_register_24..33.
std::vector<std::string> controlInputNames();
/// The output registers the program writes: output_int_register_24..26.
std::vector<std::string> controlOutputNames();

/// The whole program text, "def specscan_control():\n ... end\n". `sessionToken` (any value but 0) is written
/// to output_int_register_26 at start so the driver can tell this upload from an earlier one.
std::string controlScript(std::int32_t sessionToken);

}  // namespace specscan::devices::ur
