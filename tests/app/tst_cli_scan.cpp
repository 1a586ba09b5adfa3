// specscan-cli scan / runs / resume as a user runs them, including a process killed mid-scan.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <unistd.h>

#include <cmath>
#include <random>

#include "cli_runner.h"
#include "core/records/record_store.h"

using specscan::tests::runCli;

class TestCliScan : public QObject {
  Q_OBJECT

  static QJsonObject lastJson(const QByteArray& out) {
    const QList<QByteArray> lines = out.trimmed().split('\n');
    return QJsonDocument::fromJson(lines.isEmpty() ? QByteArray() : lines.back()).object();
  }

 private slots:
  void scanPrintsSummaryAndRecords() {
    QTemporaryDir dir;
    const QString db = dir.filePath("records.db");
    const auto r = runCli({"scan", "--part", "demo:mirror", "--serial", "SN-1", "--sim", "--max-patches", "2",
                           "--random-defects", "6", "--seed", "3", "--db", db, "--json"});
    QVERIFY2(r.exitCode == 0 || r.exitCode == 1, r.err.constData());
    const QJsonObject o = lastJson(r.out);
    for (const char* key : {"result_id", "state", "patches", "defects", "verdict", "cycle_time_s", "db"})
      QVERIFY2(o.contains(key), key);
    QCOMPARE(o["state"].toString(), QString("completed"));
    QCOMPARE(o["patches"].toInt(), 2);
    QCOMPARE(o["db"].toString(), db);
    QCOMPARE(r.exitCode, o["verdict"].toString() == "pass" ? 0 : 1);

    const auto list = runCli({"runs", "--db", db, "--json"});
    QVERIFY2(list.exitCode == 0, list.err.constData());
    const QJsonArray runs = lastJson(list.out)["runs"].toArray();
    QCOMPARE(runs.size(), 1);
    QCOMPARE(runs[0].toObject()["result_id"].toString(), o["result_id"].toString());
    QCOMPARE(runs[0].toObject()["serial"].toString(), QString("SN-1"));
    QCOMPARE(runs[0].toObject()["state"].toString(), QString("completed"));
    const auto text = runCli({"runs", "--db", db});
    QCOMPARE(text.exitCode, 0);
    QVERIFY(text.out.contains(o["result_id"].toString().toUtf8()));
    // A completed run is not resumed.
    const auto again = runCli({"resume", o["result_id"].toString(), "--db", db});
    QCOMPARE(again.exitCode, 2);
    QVERIFY(again.err.contains("not interrupted"));
  }

  void placedPartIsLocalised() {
    QTemporaryDir dir;
    const QString db = dir.filePath("records.db");
    const auto r = runCli({"scan", "--part", "demo:mirror", "--sim", "--max-patches", "1", "--place",
                           "6,-4,2", "--db", db, "--bench"});
    QVERIFY2(r.exitCode == 0 || r.exitCode == 1, r.err.constData());
    const QJsonObject o = lastJson(r.out);
    QCOMPARE(o["localisation"].toString(), QString("localised"));
    QCOMPARE(o["localisation_verdict"].toString(), QString("ok"));
    QVERIFY2(o["pose_error_mm"].toDouble(99) < 1.0,
             qPrintable(QString::number(o["pose_error_mm"].toDouble())));
    QVERIFY(o["localisation_rms_mm"].toDouble() > 0);
    QVERIFY(o["speedup"].toDouble() > 0);
    for (const char* key : {"move_s", "acquire_s", "detect_s", "encode_s", "store_s", "plan_s"})
      QVERIFY2(o["timings"].toObject().contains(key), key);
    // The record holds the localisation: how, the pose, rms and verdict.
    auto store = specscan::core::RecordStore::open(db.toStdString(), specscan::core::OpenMode::kReadOnly);
    QVERIFY(store);
    auto detail = (*store)->loadRun(o["result_id"].toString().toStdString());
    QVERIFY(detail);
    bool recorded = false;
    for (const auto& e : detail->events)
      recorded |= e.kind == "localisation" && e.message.find("\"verdict\":\"ok\"") != std::string::npos &&
                  e.message.find("T_base_part") != std::string::npos;
    QVERIFY(recorded);
  }

  void noLocaliseUsesTheNominalPose() {
    QTemporaryDir dir;
    const auto r = runCli({"scan", "--part", "demo:mirror", "--max-patches", "1", "--no-localise", "--place",
                           "6,-4,0", "--db", dir.filePath("r.db"), "--json"});
    QVERIFY2(r.exitCode == 0 || r.exitCode == 1, r.err.constData());
    const QJsonObject o = lastJson(r.out);
    QCOMPARE(o["localisation"].toString(), QString("nominal"));
    QVERIFY(std::abs(o["pose_error_mm"].toDouble() - 7.211) < 0.01);  // the placement, not found
  }

  void missingDepthCameraIsNamed() {
    QTemporaryDir dir;
    const auto r = runCli({"scan", "--part", "demo:mirror", "--max-patches", "1", "--inject", "depth-missing",
                           "--db", dir.filePath("r.db")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("depth camera"), r.err.constData());
  }

  void badArgumentsAreErrors() {
    QTemporaryDir dir;
    const QString db = dir.filePath("r.db");
    for (const QStringList& args :
         {QStringList{"scan", "--db", db}, QStringList{"scan", "--part", "demo:nope", "--db", db},
          QStringList{"scan", "--part", "demo:mirror", "--seed", "x", "--db", db},
          QStringList{"scan", "--part", "demo:mirror", "--inject", "meteor@patch1", "--db", db},
          QStringList{"scan", "--part", "demo:mirror", "--place", "1,2", "--db", db},
          QStringList{"scan", "--part", "demo:mirror", "--place", "1,2,x", "--db", db},
          QStringList{"scan", "--part", "demo:mirror", "--place", "500,0,0", "--db", db},
          QStringList{"scan", "--part", "demo:mirror", "--image-format", "jpg", "--db", db},
          QStringList{"scan", "--recipe", dir.filePath("missing.json"), "--db", db},
          QStringList{"resume", "--db", db}, QStringList{"resume", "no-such-run", "--db", db},
          QStringList{"runs", "--db", dir.filePath("missing.db")}}) {
      const auto r = runCli(args);
      QVERIFY2(r.exitCode == 2, qPrintable(args.join(' ')));
      QVERIFY2(r.err.startsWith("specscan-cli: error:"), r.err.constData());
    }
  }

  void unusableDatabaseIsAClearError() {
    QTemporaryDir dir;
    // A folder where the database file should be.
    QVERIFY(QDir().mkpath(dir.filePath("isdir.db")));
    const auto r =
        runCli({"scan", "--part", "demo:mirror", "--max-patches", "1", "--db", dir.filePath("isdir.db")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("isdir.db"), r.err.constData());
  }

  void readOnlyDatabaseIsAClearError() {
    if (geteuid() == 0) QSKIP("permissions do not apply to root");
    QTemporaryDir dir;
    const QString folder = dir.filePath("ro");
    QVERIFY(QDir().mkpath(folder));
    QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner);
    const auto r = runCli({"scan", "--part", "demo:mirror", "--max-patches", "1", "--db", folder + "/r.db"});
    QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("r.db"), r.err.constData());
    QVERIFY(!QFile::exists(folder + "/r.db"));
  }

  void injectedFaultsAreHandled() {
    QTemporaryDir dir;
    const QString db = dir.filePath("records.db");
    const auto r = runCli({"scan", "--part", "demo:mirror", "--max-patches", "3", "--db", db, "--json",
                           "--inject", "protective-stop@patch1", "--inject", "robot-disconnect@patch2"});
    QVERIFY2(r.exitCode == 0 || r.exitCode == 1, r.err.constData());
    QCOMPARE(lastJson(r.out)["state"].toString(), QString("completed"));
    auto store = specscan::core::RecordStore::open(db.toStdString(), specscan::core::OpenMode::kReadOnly);
    QVERIFY(store);
    auto detail = (*store)->loadRun(lastJson(r.out)["result_id"].toString().toStdString());
    QVERIFY(detail);
    bool stopped = false, reconnected = false;
    for (const auto& e : detail->events) {
      stopped |= e.kind == "protective_stop";
      reconnected |= e.kind == "reconnect";
    }
    QVERIFY(stopped);
    QVERIFY(reconnected);
  }

  void killedScanResumes() {
    QTemporaryDir dir;
    const QString db = dir.filePath("records.db");
    std::mt19937 rng(7);
    // The kill lands after a seeded number of committed patches plus a seeded part of the next one, so it
    // interrupts the scan on a fast machine as on a slow one.
    std::uniform_int_distribution<int> patchesBeforeKill(1, 10), extraMs(0, 400);
    int resumed = 0;
    for (int round = 0; round < 3; ++round) {
      const std::string serial = QString("K-%1").arg(round).toStdString();
      QProcess p;
      p.start(SPECSCAN_CLI_PATH, {"scan", "--part", "demo:mirror", "--serial", QString::fromStdString(serial),
                                  "--max-patches", "12", "--db", db, "--json"});
      QVERIFY(p.waitForStarted());
      const int killAfter = patchesBeforeKill(rng);
      const int extra = extraMs(rng);
      bool finished = false;
      for (;;) {
        if (p.waitForFinished(50)) {
          finished = true;
          break;
        }
        if (!QFile::exists(db)) continue;
        auto watch = specscan::core::RecordStore::open(db.toStdString(), specscan::core::OpenMode::kReadOnly);
        if (!watch) continue;
        specscan::core::RunFilter f;
        f.serialNumber = serial;
        auto current = (*watch)->listRuns(f);
        if (current && !current->empty() && current->front().patchesDone >= killAfter) break;
      }
      if (finished) continue;  // finished before the kill: nothing to resume
      p.waitForFinished(extra);
      if (p.state() == QProcess::NotRunning) continue;
      p.kill();  // SIGKILL
      QVERIFY(p.waitForFinished(10000));
      if (!QFile::exists(db)) continue;  // killed before the database was created

      auto store = specscan::core::RecordStore::open(db.toStdString(), specscan::core::OpenMode::kReadOnly);
      QVERIFY(store);
      auto integrity = (*store)->checkIntegrity();
      QVERIFY(integrity);
      QVERIFY2(integrity->ok(),
               integrity->integrityErrors.empty() ? "images" : integrity->integrityErrors[0].c_str());
      specscan::core::RunFilter filter;
      filter.serialNumber = QString("K-%1").arg(round).toStdString();
      auto runs = (*store)->listRuns(filter);
      QVERIFY(runs);
      if (runs->empty()) continue;  // killed before the record began
      const auto before = runs->front();
      QVERIFY(before.interrupted);
      auto detailBefore = (*store)->loadRun(before.resultId);
      QVERIFY(detailBefore);
      store->reset();

      const auto r = runCli({"resume", QString::fromStdString(before.resultId), "--db", db, "--json"});
      QVERIFY2(r.exitCode == 0 || r.exitCode == 1, r.err.constData());
      const QJsonObject o = lastJson(r.out);
      QCOMPARE(o["state"].toString(), QString("completed"));
      QCOMPARE(o["patches_done"].toInt(), 12);

      auto after = specscan::core::RecordStore::open(db.toStdString(), specscan::core::OpenMode::kReadOnly);
      QVERIFY(after);
      auto integrity2 = (*after)->checkIntegrity();
      QVERIFY(integrity2 && integrity2->ok());
      auto detail = (*after)->loadRun(before.resultId);
      QVERIFY(detail);
      // No finished patch is lost: what was done before the kill is still there, with the same image.
      for (const auto& img : detailBefore->images) {
        bool found = false;
        for (const auto& now : detail->images)
          found |= now.relativePath == img.relativePath && now.sha256 == img.sha256;
        QVERIFY(found);
      }
      QCOMPARE(detail->summary.patchesDone, 12);
      QCOMPARE(detail->summary.state, specscan::core::RunState::kCompleted);
      ++resumed;
    }
    QVERIFY(resumed > 0);  // the seeded kill times land inside the scan
  }
};

QTEST_GUILESS_MAIN(TestCliScan)
#include "tst_cli_scan.moc"
