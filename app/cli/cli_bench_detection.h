// `specscan-cli bench detection`: detection throughput and quality, one JSON object per line.
#pragma once

#include <QStringList>

namespace specscan::app {

/// Runs the benchmark (arguments after "bench detection"); returns the process exit code.
int runDetectionBench(const QStringList& arguments);

}  // namespace specscan::app
