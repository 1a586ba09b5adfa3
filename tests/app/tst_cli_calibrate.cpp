// specscan-cli calibrate as a user runs it: synth, then hand-eye into a cell file; bad input exits 2.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"
#include "core/cell/cell_description.h"

using specscan::tests::runCli;

class TestCliCalibrate : public QObject {
  Q_OBJECT

 private slots:
  void synthThenHandEye() {
    QTemporaryDir dir;
    const QString data = dir.filePath("set");
    auto s = runCli({"calibrate", "synth", data, "--poses", "10", "--seed", "3", "--noise-px", "0.3",
                     "--without-board", "4"});
    QVERIFY2(s.exitCode == 0, s.err.constData());
    QVERIFY(QFile::exists(data + "/poses.json"));
    QVERIFY(QFile::exists(data + "/009.png"));
    const QString cell = dir.filePath("cell.json");
    auto r = runCli({"calibrate", "hand-eye", data, "--out", cell, "--method", "park", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out).object();
    for (const char* key :
         {"T_base_depth", "rms_mm", "rms_deg", "poses_used", "poses_skipped", "method", "residuals"})
      QVERIFY2(o.contains(key), key);
    QCOMPARE(o["poses_used"].toInt(), 9);
    QCOMPARE(o["poses_skipped"].toInt(), 1);
    QCOMPARE(o["method"].toString(), QString("park"));
    QCOMPARE(o["residuals"].toArray().size(), 9);
    QVERIFY(o["rms_mm"].toDouble() < 2.0);
    // The nominal depth camera is 0.9 m above (0, -0.3, 0).
    const auto T = o["T_base_depth"].toArray();
    QVERIFY(std::abs(T[0].toArray()[3].toDouble() - 0.0) < 0.006);
    QVERIFY(std::abs(T[1].toArray()[3].toDouble() + 0.30) < 0.006);
    QVERIFY(std::abs(T[2].toArray()[3].toDouble() - 0.90) < 0.006);
    auto back = specscan::core::loadCellDescription(cell.toStdString());
    QVERIFY(back.ok());
    QVERIFY(!back->calibration.date.empty());
    QCOMPARE(back->calibration.residuals.at("poses_used"), 9.0);
    QVERIFY(std::abs(back->T_base_depth.translation().z() - 0.90) < 0.006);

    auto text = runCli({"calibrate", "hand-eye", data, "--cell", cell, "--method", "tsai"});
    QVERIFY2(text.exitCode == 0, text.err.constData());
    QVERIFY(text.out.contains("T_base_depth"));
    QVERIFY(text.out.contains("skipped: 004.png"));
  }

  void boardAndIntrinsics() {
    QTemporaryDir dir;
    auto b = runCli({"calibrate", "board", dir.filePath("board.png"), "--dpi", "150"});
    QVERIFY2(b.exitCode == 0, b.err.constData());
    QVERIFY(QFile::exists(dir.filePath("board.png")));
    auto s = runCli({"calibrate", "synth", dir.filePath("set"), "--poses", "8"});
    QVERIFY2(s.exitCode == 0, s.err.constData());
    auto k = runCli({"calibrate", "intrinsics", dir.filePath("set"), "--json"});
    QVERIFY2(k.exitCode == 0, k.err.constData());
    QVERIFY(std::abs(QJsonDocument::fromJson(k.out).object()["fx"].toDouble() - 570) < 30);
  }

  void charucoBoardThenHandEye() {
    // The same flow with a ChArUco board: print, render, solve.
    QTemporaryDir dir;
    const QString spec = QStringLiteral("charuco:8x6:0.025:0.018:DICT_4X4_50");
    auto b = runCli({"calibrate", "board", dir.filePath("board.png"), "--board-spec", spec, "--dpi", "150"});
    QVERIFY2(b.exitCode == 0, b.err.constData());
    QVERIFY2(b.out.contains("ChArUco"), b.out.constData());
    QVERIFY(QFile::exists(dir.filePath("board.png")));
    const QString data = dir.filePath("set");
    auto s = runCli({"calibrate", "synth", data, "--board-spec", spec, "--poses", "12", "--seed", "5"});
    QVERIFY2(s.exitCode == 0, s.err.constData());
    auto r = runCli({"calibrate", "hand-eye", data, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o["poses_used"].toInt(), 12);
    QVERIFY2(o["rms_mm"].toDouble() < 5.0, qPrintable(QString::number(o["rms_mm"].toDouble())));
  }

  void badInput() {
    QTemporaryDir dir;
    auto s = runCli({"calibrate", "synth", dir.filePath("set"), "--poses", "6"});
    QVERIFY2(s.exitCode == 0, s.err.constData());
    const QString set = dir.filePath("set");
    for (const QStringList& args :
         {QStringList{"calibrate"}, QStringList{"calibrate", "magic"}, QStringList{"calibrate", "hand-eye"},
          QStringList{"calibrate", "hand-eye", dir.filePath("nope")},
          QStringList{"calibrate", "hand-eye", set, "--method", "magic"},
          QStringList{"calibrate", "hand-eye", set, "--board-spec", "4x3"},
          QStringList{"calibrate", "hand-eye", set, "--cell", dir.filePath("missing.json")},
          QStringList{"calibrate", "synth", dir.filePath("x"), "--poses", "0"},
          QStringList{"calibrate", "synth", dir.filePath("x"), "--noise-px", "abc"},
          QStringList{"calibrate", "board", dir.filePath("b.png"), "--dpi", "1"}}) {
      const auto r = runCli(args);
      QVERIFY2(r.exitCode == 2, qPrintable(args.join(' ') + ": exit " + QString::number(r.exitCode)));
      QVERIFY2(r.err.startsWith("specscan-cli: error:") || r.err.startsWith("usage:"), r.err.constData());
    }
    // A data set with too few poses: the reason names the problem.
    auto few = runCli({"calibrate", "synth", dir.filePath("few"), "--poses", "2"});
    QVERIFY(few.exitCode == 0);
    auto r = runCli({"calibrate", "hand-eye", dir.filePath("few")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("too few usable poses"), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestCliCalibrate)
#include "tst_cli_calibrate.moc"
