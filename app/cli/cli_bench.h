// `specscan-cli bench ...`: benchmarks that print one JSON object per line (see docs/benchmarks.md).
#pragma once

#include <QStringList>

namespace specscan::app {

/// `bench planning|detection [--json] [--quick]`; returns the exit code.
int runBench(const QStringList& arguments);

}  // namespace specscan::app
