// Result/Error, JobContext and the log sink: the error model every module relies on.
#include <QtTest>
#include <atomic>
#include <thread>

#include "core/common/job_context.h"
#include "core/common/log.h"
#include "core/common/result.h"

using namespace specscan::core;

namespace {
Result<int> parsePositive(int v) {
  if (v <= 0) return Error(ErrorCode::kInvalidArgument, "must be positive");
  return v;
}
Result<int> doubled(int v) {
  auto r = parsePositive(v);
  if (!r) return std::move(r).withContext("doubling");
  return *r * 2;
}
}  // namespace

class TestResult : public QObject {
  Q_OBJECT
 private slots:
  void valueAndError() {
    auto ok = doubled(4);
    QVERIFY(ok.ok());
    QCOMPARE(*ok, 8);
    auto bad = doubled(-1);
    QVERIFY(!bad);
    QCOMPARE(bad.error().code, ErrorCode::kInvalidArgument);
    QCOMPARE(QString::fromStdString(bad.error().toString()), QString("must be positive (while doubling)"));
  }
  void contextNests() {
    Error e(ErrorCode::kNotFound, "file not found");
    e.withContext("reading mesh").withContext("loading part.stl");
    QCOMPARE(QString::fromStdString(e.toString()),
             QString("file not found (while reading mesh; while loading part.stl)"));
    QCOMPARE(QString(errorCodeName(ErrorCode::kCancelled)), QString("cancelled"));
  }
  void voidResult() {
    Result<void> fine;
    QVERIFY(fine.ok());
    Result<void> failed = Error(ErrorCode::kIoError, "disk full");
    QVERIFY(!failed.ok());
    QCOMPARE(failed.error().code, ErrorCode::kIoError);
  }
  void cancelFromAnotherThread() {
    JobContext job;
    std::thread t([&] { job.cancel(); });
    t.join();
    QVERIFY(job.cancelled());
    QCOMPARE(JobContext::cancelledError("x").code, ErrorCode::kCancelled);
  }
  void progressRateLimitedButFinalDelivered() {
    int calls = 0;
    double last = -1;
    JobContext job([&](double f, const std::string&) {
      ++calls;
      last = f;
    });
    for (int i = 0; i < 100000; ++i) job.progress(i / 100000.0, "loop");
    job.progress(1.0, "loop");
    QVERIFY(calls >= 2);
    QVERIFY(calls < 1000);
    QCOMPARE(last, 1.0);
  }
  void logSinks() {
    std::atomic<int> seen{0};
    const int id = addLogSink([&](const LogRecord& r) {
      if (r.message == "hello") ++seen;
    });
    logInfo("hello");
    logDebug("hello");  // below the default level
    std::thread t([] { logWarning("hello"); });
    t.join();
    removeLogSink(id);
    logInfo("hello");
    QCOMPARE(seen.load(), 2);
  }
};

QTEST_GUILESS_MAIN(TestResult)
#include "tst_result.moc"
