// specscan-cli info as a user runs it: output, JSON and exit codes.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class TestCliInfo : public QObject {
  Q_OBJECT

  struct Run {
    int exitCode;
    QByteArray out, err;
  };
  static Run run(const QStringList& args) {
    QProcess p;
    p.start(SPECSCAN_CLI_PATH, args);
    if (!p.waitForFinished(120000)) return {-1, {}, "timeout"};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, p.readAllStandardOutput(),
            p.readAllStandardError()};
  }

 private slots:
  void jsonForDemoMirror() {
    const auto r = run({"info", "demo:mirror", "--json"});
    QCOMPARE(r.exitCode, 0);
    QJsonParseError pe{};
    const auto doc = QJsonDocument::fromJson(r.out, &pe);
    QVERIFY2(pe.error == QJsonParseError::NoError, r.out.constData());
    const auto o = doc.object();
    for (const char* key : {"vertices", "triangles", "area_m2", "size_mm", "bbox_min_m", "bbox_max_m", "watertight",
                            "degenerate_dropped", "non_manifold_edges", "boundary_edges"})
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
