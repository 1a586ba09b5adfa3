// specscan-cli export.
#pragma once

#include <QStringList>

namespace specscan::app {

/// `specscan-cli export ...`; returns the process exit code.
int runExport(const QStringList& arguments);

}  // namespace specscan::app
