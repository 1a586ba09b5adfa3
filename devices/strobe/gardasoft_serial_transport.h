// RS-232 transport for the Gardasoft RT-series strobe controllers with a serial port (RT260 / RT460 /
// RT860F, devices.md section 4): 115200 baud, 8 data bits, no parity, 1 stop bit, no hardware or software
// flow control. Commands end with CR; a reply block ends with the `>` prompt, exactly as over TCP, so
// GardasoftStrobe drives it unchanged (cell driver "gardasoft-serial").
//
// Implemented on POSIX termios (open with O_NOCTTY, cfmakeraw, cfsetispeed / cfsetospeed B115200, poll()
// with deadlines) rather than QSerialPort: QSerialPort needs a running Qt event loop in the thread that owns
// it, and GardasoftStrobe calls the transport from whichever thread issues a command; termios is a few
// blocking-with-deadline system calls and keeps the driver free of Qt.
//
// open() errors, each naming the path: kNotFound when the path does not exist; kDeviceError when it is not a
// terminal device (a regular file, a folder), when access is denied (the next step: membership of the
// `dialout` group), when the port is busy (another process holds it: the port is opened with TIOCEXCL and an
// exclusive flock(), as other serial programs do), or when the line settings are refused. transact():
// kTimeout when no `>` arrives within the timeout (a controller that stopped answering), kDeviceError when
// the port hangs up or fails (USB adapter unplugged, cable pulled on a pseudo terminal), kLimitExceeded
// after gardasoft::kMaxReplyBytes without a prompt. close() restores the line settings found at open().
//
// Thread-safety: none (GardasoftTransport's contract: the driver serialises every call).
#pragma once

#include <memory>
#include <string>

#include "devices/strobe/gardasoft_strobe.h"

namespace specscan::devices {

/// Baud rate of the RS-232 models (fixed by the controller).
inline constexpr int kGardasoftSerialBaud = 115200;

/// Serial transport on `path` (/dev/ttyUSB0, /dev/ttyS0, /dev/serial/by-id/...). Nothing is opened yet.
std::unique_ptr<GardasoftTransport> makeGardasoftSerialTransport(const std::string& path);

}  // namespace specscan::devices
