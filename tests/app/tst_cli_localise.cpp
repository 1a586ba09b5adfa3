// specscan-cli localise and bench registration as a user runs them.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"

class TestCliLocalise : public QObject {
  Q_OBJECT

 private slots:
  void simJson() {
    const auto r = specscan::tests::runCli({"localise", "--sim", "--sim-offset", "10,-8,5", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out).object();
    for (const char* key : {"verdict", "hole_found", "plane", "pose", "rms_mm", "translation_error_mm"})
      QVERIFY2(o.contains(key), key);
    QCOMPARE(o["verdict"].toString(), QString("ok"));
    QVERIFY(o["hole_found"].toBool());
    QCOMPARE(o["plane"].toArray().size(), 4);
    QCOMPARE(o["pose"].toArray().size(), 16);
    QVERIFY(o["translation_error_mm"].toDouble() < 2.0);
    // The mirror's outline pins both directions in the table plane: no free direction.
    QVERIFY(o.contains("translation_observability"));
    QVERIFY(o["translation_observability"].toDouble() > 0.1);
    QVERIFY(o["free_direction"].isNull());
  }

  void ambiguousBottleExits2() {
    const auto r = specscan::tests::runCli({"localise", "--sim", "--part", "demo:bottle", "--json"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("ambiguous"));
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["verdict"].toString(), QString("ambiguous"));
  }

  void badInputs() {
    QCOMPARE(specscan::tests::runCli({"localise"}).exitCode, 2);
    const auto missing = specscan::tests::runCli({"localise", "--cloud", "/nonexistent/cloud.pcd"});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(missing.err.contains("nonexistent"));
    QCOMPARE(specscan::tests::runCli({"localise", "--sim", "--sim-offset", "1,2"}).exitCode, 2);
    QCOMPARE(specscan::tests::runCli({"localise", "--sim", "--intrinsics", "a,b,c,d"}).exitCode, 2);
  }

  void benchQuickJson() {
    const auto r = specscan::tests::runCli({"bench", "registration", "--json", "--placements", "3",
                                            "--cloudcompare-placements", "1", "--part", "demo:mouse"},
                                           400000);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out.split('\n').first()).object();
    for (const char* key :
         {"part", "placements", "mean_translation_mm", "median_translation_mm", "p95_translation_mm",
          "mean_rotation_deg", "seconds_per_registration", "cloudcompare_mean_translation_mm",
          "cloudcompare_mean_rotation_deg", "cloudcompare_placements"})
      QVERIFY2(o.contains(key), key);
    QCOMPARE(o["placements"].toInt(), 3);
    QVERIFY(o["mean_translation_mm"].toDouble() < 2.0);
  }
};

QTEST_GUILESS_MAIN(TestCliLocalise)
#include "tst_cli_localise.moc"
