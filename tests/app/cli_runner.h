// Runs specscan-cli (SPECSCAN_CLI_PATH) as a user would and captures what it printed.
#pragma once

#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace specscan::tests {

struct CliRun {
  int exitCode;  ///< -1 on timeout, -2 when the process crashed
  QByteArray out, err;
};

inline CliRun runCli(const QStringList& args, int timeoutMs = 240000) {
  QProcess p;
  p.start(SPECSCAN_CLI_PATH, args);
  if (!p.waitForFinished(timeoutMs)) return {-1, {}, "timeout"};
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, p.readAllStandardOutput(),
          p.readAllStandardError()};
}

}  // namespace specscan::tests
