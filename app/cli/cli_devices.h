// specscan-cli devices: what is connected to this PC (GigE Vision cameras, serial ports) and, with a cell
// file, whether each configured device answers.
#pragma once

#include <QStringList>

namespace specscan::app {

/// `specscan-cli devices [--cell FILE] [--probe] [--json] [--no-discovery]`; returns the process exit code:
/// 0 listed (and every probed device answered), 1 a probed device failed, 2 bad arguments or an unreadable
/// or invalid cell file. Discovery takes about a second (Aravis GVCP broadcast); probing a device waits at
/// most its connect timeout from the cell file (every driver: ur, aravis, gardasoft-tcp, gardasoft-serial,
/// openni2, file, sim); a depth camera is also asked for one frame (its "frame" timeout, default 2 s), whose
/// size is reported.
int runDevices(const QStringList& arguments);

}  // namespace specscan::app
