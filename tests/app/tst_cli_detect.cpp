// specscan-cli detect as a user runs it: real BSData images with labelme truth, a synthetic image with a
// mask, and bad inputs with one-line errors.
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"

class TestCliDetect : public QObject {
  Q_OBJECT

  static specscan::tests::CliRun run(const QStringList& args, int timeoutMs = 240000) {
    return specscan::tests::runCli(args, timeoutMs);
  }

 private slots:
  void syntheticImageWithMask() {
    QTemporaryDir dir;
    QImage image(800, 400, QImage::Format_Grayscale8);
    image.fill(12);
    QImage mask(800, 400, QImage::Format_Grayscale8);
    mask.fill(0);
    for (QImage* target : {&image, &mask}) {
      QPainter p(target);
      p.setPen(QPen(
          QColor(target == &image ? 230 : 255, target == &image ? 230 : 255, target == &image ? 230 : 255),
          4));
      p.drawLine(100, 100, 400, 140);  // a scratch
      p.setBrush(
          QColor(target == &image ? 220 : 255, target == &image ? 220 : 255, target == &image ? 220 : 255));
      p.setPen(Qt::NoPen);
      p.drawEllipse(QPoint(600, 300), 12, 12);  // a dent
    }
    QVERIFY(image.save(dir.filePath("scan.png")));
    QDir().mkpath(dir.filePath("truth"));
    QVERIFY(mask.save(dir.filePath("truth/scan.png")));
    const auto r = run({"detect", dir.filePath("scan.png"), "--truth", dir.filePath("truth"),
                        "--truth-format", "mask", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out).object();
    for (const char* key : {"tp", "fp", "fn", "precision", "recall", "f1", "images", "megapixels", "seconds"})
      QVERIFY2(o.contains(key), key);
    QCOMPARE(o["images"].toInt(), 1);
    QCOMPARE(o["tp"].toInt(), 2);
    QCOMPARE(o["fn"].toInt(), 0);
  }
  void bsdataLabelme() {
    const QString root = SPECSCAN_SHARED_DATA_DIR "/defects/bsdata_pitting";
    if (!QFileInfo::exists(root)) QSKIP("shared data not present");
    const auto r = run({"detect", root + "/data", "--truth", root + "/label", "--truth-format", "labelme",
                        "--preset", "pitting", "--skip-unlabelled", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o["images"].toInt(), 70);
    QVERIFY(o["tp"].toInt() > 0);
    QVERIFY(o["f1"].toDouble() > 0.0);
  }
  void badInputs() {
    QTemporaryDir dir;
    const auto missing = run({"detect", dir.filePath("nope.png")});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(missing.err.startsWith("specscan-cli: error: "));
    QFile corrupt(dir.filePath("corrupt.png"));
    QVERIFY(corrupt.open(QIODevice::WriteOnly));
    corrupt.write("\x89PNG\r\n\x1a\n this is not really a png");
    corrupt.close();
    QCOMPARE(run({"detect", dir.filePath("corrupt.png")}).exitCode, 2);
    QFile empty(dir.filePath("empty.png"));
    QVERIFY(empty.open(QIODevice::WriteOnly));
    empty.close();
    QCOMPARE(run({"detect", dir.filePath("empty.png")}).exitCode, 2);
    QCOMPARE(run({"detect", dir.filePath("empty.png"), "--strategy", "magic"}).exitCode, 2);
    QCOMPARE(run({"detect"}).exitCode, 2);
  }
  void benchRecipeErrorsAreClear() {
    // `bench detection --recipe FILE`: a missing or malformed recipe is a clear error before any scan is
    // rendered.
    QTemporaryDir dir;
    const auto missing =
        run({"bench", "detection", "--case", "simulated", "--recipe", dir.filePath("none.json")});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY2(missing.err.contains("none.json"), missing.err.constData());
    QFile bad(dir.filePath("bad.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{ not json");
    bad.close();
    const auto malformed =
        run({"bench", "detection", "--case", "simulated", "--recipe", dir.filePath("bad.json")});
    QCOMPARE(malformed.exitCode, 2);
    QVERIFY(malformed.err.startsWith("specscan-cli: error: "));
  }
};

QTEST_GUILESS_MAIN(TestCliDetect)
#include "tst_cli_detect.moc"
