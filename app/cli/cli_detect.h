// `specscan-cli detect IMAGE|DIR...`: defect detection on images, scored against ground truth.
#pragma once

#include <QStringList>

namespace specscan::app {

/// Runs the subcommand (arguments after "detect"); returns the process exit code.
int runDetect(const QStringList& arguments);

}  // namespace specscan::app
