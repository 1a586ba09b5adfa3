// specscan-cli plan and bench planning as a user runs them.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"
#include "core/cell/cell_description.h"

class TestCliPlan : public QObject {
  Q_OBJECT

  static specscan::tests::CliRun run(const QStringList& args, int timeoutMs = 240000) {
    return specscan::tests::runCli(args, timeoutMs);
  }

 private slots:
  void jsonSummaryAndExports() {
    QTemporaryDir dir;
    const auto r = run({"plan", "demo:mirror", "--json", "--out", dir.filePath("plan.json"), "--csv",
                        dir.filePath("plan.csv"), "--urscript", dir.filePath("plan.script")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out).object();
    for (const char* key : {"N_E", "gamma", "N_R", "patches", "coverage", "segmentation_s", "plan_s",
                            "path_length_m", "scan_time_s"})
      QVERIFY2(o.contains(key), key);
    QCOMPARE(o["gamma"].toDouble(), 20.0);
    QVERIFY(o["patches"].toDouble() > 0);
    QVERIFY(o["coverage"].toDouble() > 0.95);
    QFile plan(dir.filePath("plan.json"));
    QVERIFY(plan.open(QIODevice::ReadOnly));
    const auto doc = QJsonDocument::fromJson(plan.readAll()).object();
    QCOMPARE(doc["format"].toString(), QString("specscan-plan"));
    QCOMPARE(doc["version"].toInt(), 1);
    QCOMPARE(doc["patches"].toArray().size(), o["patches"].toInt());
    QFile csv(dir.filePath("plan.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QCOMPARE(csv.readAll().count('\n'), o["patches"].toInt() + 1);
    QFile script(dir.filePath("plan.script"));
    QVERIFY(script.open(QIODevice::ReadOnly));
    const QByteArray s = script.readAll();
    QVERIFY(s.startsWith("def specscan_scan():") || s.contains("\ndef specscan_scan():"));
    QVERIFY(s.contains("movel(p["));
    QVERIFY(s.contains("set_tcp(p["));
  }
  void textSummary() {
    const auto r = run({"plan", "demo:mouse", "--samples", "2000", "--gamma", "18", "--strategy", "paper"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.contains("N_E"));
    QVERIFY(r.out.contains("coverage"));
    QVERIFY(r.out.contains("scan time"));
  }
  void reachabilitySummary() {
    const auto r = run({"plan", "demo:mouse", "--samples", "2000", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out).object();
    for (const char* key : {"reachable_patches", "unreachable_patches", "unreachable_reasons",
                            "joint_space_scan_time_s", "scan_time_s", "patches"})
      QVERIFY2(o.contains(key), key);
    const auto reasons = o["unreachable_reasons"].toObject();
    double sum = 0;
    for (const char* key :
         {"no_ik", "joint_limit", "singularity", "table_collision", "self_collision", "joint_flip"}) {
      QVERIFY2(reasons.contains(key), key);
      sum += reasons[key].toDouble();
    }
    QCOMPARE(sum, o["unreachable_patches"].toDouble());
    QCOMPARE(o["reachable_patches"].toDouble() + o["unreachable_patches"].toDouble(),
             o["patches"].toDouble());
    QVERIFY(o["reachable_patches"].toDouble() > 0);

    const auto text = run({"plan", "demo:mouse", "--samples", "2000"});
    QVERIFY2(text.exitCode == 0, text.err.constData());
    QVERIFY(text.out.contains("reachability"));
    QVERIFY(text.out.contains("passes reachable"));
  }
  void cellOption() {
    QTemporaryDir dir;
    specscan::core::CellDescription cell;
    cell.T_base_part.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);  // far out of the UR3's reach
    const QString path = dir.filePath("far.cell.json");
    QVERIFY(specscan::core::saveCellDescription(cell, path.toStdString()));
    const auto r = run({"plan", "demo:mouse", "--samples", "2000", "--json", "--cell", path});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o["reachable_patches"].toDouble(), 0.0);
    QCOMPARE(o["unreachable_reasons"].toObject()["no_ik"].toDouble(), o["patches"].toDouble());

    const auto missing =
        run({"plan", "demo:mouse", "--samples", "2000", "--cell", dir.filePath("none.json")});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(missing.err.startsWith("specscan-cli: error: "));
    QVERIFY(missing.err.contains("none.json"));
    QFile junk(dir.filePath("junk.json"));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("{not json");
    junk.close();
    const auto bad = run({"plan", "demo:mouse", "--samples", "2000", "--cell", junk.fileName()});
    QCOMPARE(bad.exitCode, 2);
    QCOMPARE(bad.err.count('\n'), 1);
  }
  void badParameters() {
    for (const QStringList& args :
         {QStringList{"--gamma", "0"}, QStringList{"--gamma", "90"}, QStringList{"--beta", "-5"},
          QStringList{"--beta", "90"}, QStringList{"--samples", "99"}, QStringList{"--working-distance", "0"},
          QStringList{"--f-number", "-1"}, QStringList{"--focal-length", "abc"},
          QStringList{"--strategy", "magic"}, QStringList{"--speed", "5"},
          QStringList{"--samples", "1000", "--density", "1"}, QStringList{"--coverage-rounds", "0"},
          QStringList{"--coverage-rounds", "x"}}) {
      const auto r = run(QStringList{"plan", "demo:mouse"} + args);
      QVERIFY2(r.exitCode == 2, qPrintable(args.join(' ')));
      QVERIFY(r.err.startsWith("specscan-cli: error: "));
      QCOMPARE(r.err.count('\n'), 1);
    }
  }
  void openMeshRefused() {
    const QString open = SPECSCAN_SHARED_DATA_DIR "/meshes/trimesh/featuretype.STL";
    if (!QFileInfo::exists(open)) QSKIP("shared data not present");
    const auto r = run({"plan", open});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("open"));
  }
  void benchQuick() {
    const auto r = run({"bench", "planning", "--quick", "--json"}, 600000);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    int table1 = 0, scaling = 0;
    for (const QByteArray& line : r.out.split('\n')) {
      if (line.isEmpty()) continue;
      const auto o = QJsonDocument::fromJson(line).object();
      QVERIFY2(!o.isEmpty(), line.constData());
      for (const char* key : {"case", "part", "points", "N_E", "gamma", "N_R", "strategy", "segmentation_s"})
        QVERIFY2(o.contains(key), key);
      if (o["case"] == "table1") ++table1;
      if (o["case"] == "scaling") {
        ++scaling;
        for (const char* key :
             {"normals_segmentation_s", "plan_s", "peak_rss_mb", "pcl_normals_regiongrowing_s"})
          QVERIFY2(o.contains(key), key);
      }
    }
    QVERIFY(table1 >= 6);
    QCOMPARE(scaling, 1);
  }
};

QTEST_GUILESS_MAIN(TestCliPlan)
#include "tst_cli_plan.moc"
