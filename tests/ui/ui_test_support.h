// Small helpers every GUI test uses: the folder screenshots go to, and waiting for a condition while the
// event loop keeps turning (queued results of worker threads arrive meanwhile).
#pragma once

#include <QDir>
#include <QElapsedTimer>
#include <QString>
#include <QtTest>
#include <functional>

namespace specscan::uitest {

/// SPECSCAN_TEST_OUTPUT_DIR (the build tree's test-output folder), created if missing.
inline QString outputDir() {
  const QString dir = QStringLiteral(SPECSCAN_TEST_OUTPUT_DIR);
  QDir().mkpath(dir);
  return dir;
}

/// Turns the event loop in 10 ms steps until `condition` holds or `timeoutMs` passed; returns the condition.
inline bool waitFor(const std::function<bool()>& condition, int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  while (!condition() && timer.elapsed() < timeoutMs) QTest::qWait(10);
  return condition();
}

}  // namespace specscan::uitest
