// specscan-cli runs.
#pragma once

#include <QStringList>

namespace specscan::app {

/// `specscan-cli runs ...`; returns the process exit code.
int runRuns(const QStringList& arguments);

}  // namespace specscan::app
