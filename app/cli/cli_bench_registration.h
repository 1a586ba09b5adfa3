// specscan-cli bench registration.
#pragma once

#include <QStringList>

namespace specscan::app {

/// `specscan-cli bench registration ...`; returns the process exit code.
int runRegistrationBench(const QStringList& arguments);

}  // namespace specscan::app
