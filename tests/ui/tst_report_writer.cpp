// The PDF report of a recorded run: written headless, its first page renders (pdftoppm) and is not blank,
// its text (pdftotext) names the serial, the recipe and the reviewer; bad inputs give clear errors.
#include <QBuffer>
#include <QGuiApplication>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "core/records/record_store.h"
#include "core/records/review.h"
#include "ui/reports/report_writer.h"

using namespace specscan;

namespace {

#define REQUIRE_OK(expr)                                             \
  do {                                                               \
    auto&& r_ = (expr);                                              \
    QVERIFY2(r_.ok(), r_.ok() ? "" : r_.error().toString().c_str()); \
  } while (0)

core::ImageBlob pngBlob() {
  QImage img(200, 120, QImage::Format_Grayscale8);
  img.fill(90);
  for (int y = 40; y < 50; ++y)
    for (int x = 30; x < 150; ++x) img.setPixel(x, y, qRgb(250, 250, 250));
  QByteArray bytes;
  QBuffer buf(&bytes);
  buf.open(QIODevice::WriteOnly);
  img.save(&buf, "PNG");
  core::ImageBlob b;
  b.format = "png";
  b.bytes.assign(bytes.begin(), bytes.end());
  b.width = img.width();
  b.height = img.height();
  return b;
}

}  // namespace

class TestReportWriter : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  std::string recordRun(core::RecordStore& store) {
    core::RunInfo info;
    info.part = {"SN-REPORT-0815", "LOT-9", "4711-22"};
    info.recipe = {"4711-22", 7, std::string(64, 'c'), ""};
    info.softwareVersion = "0.1.0";
    info.deviceSerialsJson = R"({"robot":"UR3-20235500123","camera":"LS-4711"})";
    info.patchCount = 1;
    auto id = store.beginRun(info);
    if (!id) return {};
    core::PatchRecord p;
    p.resultId = *id;
    core::DefectRecord d;
    d.imageIndex = 0;
    d.boxX = 30;
    d.boxY = 40;
    d.boxWidth = 120;
    d.boxHeight = 10;
    d.sizeMm = 3.2;
    d.score = 0.9;
    d.defectClass = "scratch";
    d.hasPosition = true;
    d.position = {0.01, 0.02, 0.003};
    core::DefectRecord d2 = d;
    d2.defectClass = "dust";
    d2.sizeMm = 0.3;
    d2.boxX = 500;  // outside the image: the crop is "not available"
    if (!store.recordPatch(p, {pngBlob()}, {d, d2})) return {};
    if (!store.finishRun(*id, core::RunState::kCompleted, core::Verdict::kFail, 42.0)) return {};
    return *id;
  }

 private slots:
  void writesAndRenders() {
    const QString pdftoppm = QStandardPaths::findExecutable("pdftoppm");
    const QString pdftotext = QStandardPaths::findExecutable("pdftotext");
    if (pdftoppm.isEmpty() || pdftotext.isEmpty()) QSKIP("poppler-utils (pdftoppm, pdftotext) not installed");
    auto store = core::RecordStore::open(dir_.filePath("records.sqlite").toStdString());
    REQUIRE_OK(store);
    const std::string id = recordRun(**store);
    QVERIFY(!id.empty());
    auto review = core::ReviewSession::open(**store, id, "olga");
    REQUIRE_OK(review);
    REQUIRE_OK(review->decide(0, core::ReviewDecision::kAccept, "scratch", "long scratch"));
    REQUIRE_OK(review->decide(1, core::ReviewDecision::kReject, "dust"));
    REQUIRE_OK(review->close());

    ui::ReportOptions options;
    options.snapshot = QImage(640, 480, QImage::Format_RGB32);
    options.snapshot.fill(QColor(200, 210, 220));
    auto detail = (*store)->loadRun(id);
    REQUIRE_OK(detail);
    options.markers.insert(detail->defects[0].id, QPointF(320, 240));

    const QString pdf = dir_.filePath("report.pdf");
    REQUIRE_OK(ui::ReportWriter::write(**store, id, pdf, options));
    QVERIFY(QFileInfo(pdf).size() > 1000);

    const QString prefix = dir_.filePath("page");
    QCOMPARE(QProcess::execute(pdftoppm, {"-png", "-r", "50", "-f", "1", "-l", "1", pdf, prefix}), 0);
    QDir d(dir_.path());
    const QStringList pngs = d.entryList({"page*.png"});
    QCOMPARE(pngs.size(), 1);
    QImage page(d.filePath(pngs.first()));
    QVERIFY(!page.isNull());
    QVERIFY(page.width() > 300);
    int dark = 0;
    for (int y = 0; y < page.height(); ++y)
      for (int x = 0; x < page.width(); ++x)
        if (qGray(page.pixel(x, y)) < 128) ++dark;
    QVERIFY2(dark > 200, qPrintable(QString("dark pixels: %1").arg(dark)));
    if (qEnvironmentVariableIsSet("SPECSCAN_KEEP_REPORT"))
      QFile::copy(pdf, qEnvironmentVariable("SPECSCAN_KEEP_REPORT"));

    QProcess text;
    text.start(pdftotext, {pdf, "-"});
    QVERIFY(text.waitForFinished(30000));
    const QString out = QString::fromUtf8(text.readAllStandardOutput());
    QVERIFY2(out.contains("SN-REPORT-0815"), qPrintable(out.left(500)));
    QVERIFY(out.contains("UR3-20235500123"));
    QVERIFY(out.contains("olga"));
    QVERIFY(out.contains("4711-22"));
    QVERIFY(out.simplified().contains("image not available"));
  }

  void badInputs() {
    auto store = core::RecordStore::open(dir_.filePath("bad.sqlite").toStdString());
    REQUIRE_OK(store);
    auto missing = ui::ReportWriter::write(**store, "no-such-run", dir_.filePath("x.pdf"));
    QVERIFY(!missing.ok());
    QCOMPARE(missing.error().code, core::ErrorCode::kNotFound);
    const std::string id = recordRun(**store);
    QVERIFY(!ui::ReportWriter::write(**store, id, QString()).ok());
    auto noDir = ui::ReportWriter::write(**store, id, dir_.filePath("no/such/dir/r.pdf"));
    QVERIFY(!noDir.ok());
    QCOMPARE(noDir.error().code, core::ErrorCode::kIoError);
    QVERIFY(noDir.error().message.find("r.pdf") != std::string::npos);
    // No snapshot, images deleted: still a report.
    auto detail = (*store)->loadRun(id);
    REQUIRE_OK(detail);
    QFile::remove(QString::fromStdString((*store)->imagePath(detail->images[0])));
    REQUIRE_OK(ui::ReportWriter::write(**store, id, dir_.filePath("plain.pdf")));
    QVERIFY(QFileInfo(dir_.filePath("plain.pdf")).size() > 500);
  }
};

int main(int argc, char** argv) {
  if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  TestReportWriter t;
  return QTest::qExec(&t, argc, argv);
}
#include "tst_report_writer.moc"
