// specscan-cli calibrate: hand-eye calibration of the depth camera from a recorded data set (written into the
// cell file), synthetic data sets, the printable board and area-camera intrinsics.
#pragma once

#include <QStringList>

namespace specscan::app {

/// `specscan-cli calibrate hand-eye|synth|intrinsics|board ...`; returns the process exit code
/// (0 done, 2 bad input or a calibration that the data cannot support, with the reason on stderr).
int runCalibrate(const QStringList& arguments);

}  // namespace specscan::app
