// specscan-cli resume.
#pragma once

#include <QStringList>

namespace specscan::app {

/// `specscan-cli resume ...`; returns the process exit code.
int runResume(const QStringList& arguments);

}  // namespace specscan::app
