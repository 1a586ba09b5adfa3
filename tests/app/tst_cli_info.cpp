// specscan-cli info as a user runs it: output, JSON and exit codes.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"

#include <BRepPrimAPI_MakeBox.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <STEPControl_Writer.hxx>

class TestCliInfo : public QObject {
  Q_OBJECT

  static specscan::tests::CliRun run(const QStringList& args, int timeoutMs = 240000) {
    return specscan::tests::runCli(args, timeoutMs);
  }

 private slots:
  void jsonForDemoMirror() {
    const auto r = run({"info", "demo:mirror", "--json"});
    QCOMPARE(r.exitCode, 0);
    QJsonParseError pe{};
    const auto doc = QJsonDocument::fromJson(r.out, &pe);
    QVERIFY2(pe.error == QJsonParseError::NoError, r.out.constData());
    const auto o = doc.object();
    for (const char* key : {"vertices", "triangles", "area_m2", "size_mm", "bbox_min_m", "bbox_max_m",
                            "watertight", "degenerate_dropped", "non_manifold_edges", "boundary_edges"})
      QVERIFY2(o.contains(key), key);
    QVERIFY(o["watertight"].toBool());
    QVERIFY(o["triangles"].toDouble() > 1000);
    const double x = o["size_mm"].toArray()[0].toDouble();
    QVERIFY2(x > 190 && x < 210, qPrintable(QString::number(x)));
  }
  void textReport() {
    const auto r = run({"info", "demo:bottle"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("bounding box"));
    QVERIFY(r.out.contains("watertight     yes"));
  }
  void errorsAreOneLineWithNonZeroExit() {
    QTemporaryDir dir;
    const auto missing = run({"info", dir.filePath("nope.stl")});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(missing.err.startsWith("specscan-cli: error: file not found"));
    QCOMPARE(missing.err.count('\n'), 1);
    QVERIFY(missing.out.isEmpty());
    QCOMPARE(run({"info", "demo:mirror", "--units", "cubits"}).exitCode, 2);
    QCOMPARE(run({"info"}).exitCode, 2);
    QCOMPARE(run({"frobnicate"}).exitCode, 2);
    QCOMPARE(run({}).exitCode, 2);
  }
  // Open CASCADE prints reader statistics by default; stdout must stay one JSON object.
  void cadJsonIsClean() {
    QTemporaryDir dir;
    const TopoDS_Shape box = BRepPrimAPI_MakeBox(100, 50, 20).Shape();
    STEPControl_Writer step;
    step.Transfer(box, STEPControl_AsIs);
    QCOMPARE(step.Write(dir.filePath("box.step").toLocal8Bit().constData()), IFSelect_RetDone);
    IGESControl_Controller::Init();
    IGESControl_Writer iges;
    iges.AddShape(box);
    iges.ComputeModel();
    QVERIFY(iges.Write(dir.filePath("box.igs").toLocal8Bit().constData()));
    for (const char* name : {"box.step", "box.igs"}) {
      const auto r = run({"info", dir.filePath(name), "--json"});
      QCOMPARE(r.exitCode, 0);
      QJsonParseError pe{};
      const auto o = QJsonDocument::fromJson(r.out, &pe).object();
      QVERIFY2(pe.error == QJsonParseError::NoError, r.out.constData());
      QVERIFY(o["watertight"].toBool());
      QCOMPARE(o["size_mm"].toArray()[0].toDouble(), 100.0);
      QCOMPARE(o["triangles"].toDouble(), 12.0);
    }
  }
  void helpAndVersion() {
    QCOMPARE(run({"--help"}).exitCode, 0);
    const auto v = run({"--version"});
    QCOMPARE(v.exitCode, 0);
    QVERIFY(v.out.contains("SpecScan"));
    QVERIFY(v.out.contains("assimp"));
  }
};

QTEST_GUILESS_MAIN(TestCliInfo)
#include "tst_cli_info.moc"
