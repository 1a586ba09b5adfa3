// The first window as a user meets it: open a demo part, see it rendered, survive a bad file, switch
// language, keep the dock layout. Needs an X display with OpenGL (run under xvfb-run).
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QRandomGenerator>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QToolBar>
#include <QTranslator>
#include <QtTest>
#include <cstdlib>
#include <memory>

#include "ui/main/app_translations.h"
#include "ui/main/log_dock.h"
#include "ui/main/main_window.h"
#include "ui/main/part_info_dock.h"
#include "ui/views/part_view.h"

using specscan::ui::MainWindow;

// VTK needs its OpenGL format as the default before QApplication exists; QTEST_MAIN creates the application,
// so this runs as a static constructor before main().
static void setVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(specscan::ui::PartView::defaultSurfaceFormat());
}
Q_CONSTRUCTOR_FUNCTION(setVtkSurfaceFormat)

namespace {

constexpr int kLoadTimeoutMs = 60000;

struct ImageCheck {
  double differingFraction = 0.0;  // pixels that differ from the background of their row
  int distinctColours = 0;
};

// The background is a vertical gradient, so each row's background is its right-most pixel (nothing is drawn
// at the right edge: the scale bar keeps a margin). A blank view has ~0 differing pixels.
ImageCheck analyse(const QImage& input) {
  const QImage image = input.convertToFormat(QImage::Format_RGB32);
  ImageCheck check;
  QSet<QRgb> colours;
  qint64 differing = 0;
  for (int y = 0; y < image.height(); ++y) {
    const QRgb* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    const QRgb background = row[image.width() - 1];
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = row[x];
      colours.insert(p);
      if (std::abs(qRed(p) - qRed(background)) + std::abs(qGreen(p) - qGreen(background)) +
              std::abs(qBlue(p) - qBlue(background)) >
          24) {
        ++differing;
      }
    }
  }
  check.differingFraction =
      static_cast<double>(differing) / std::max<qint64>(1, qint64(image.width()) * image.height());
  check.distinctColours = colours.size();
  return check;
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void opensDemoMirrorAndRendersIt();
  void badFileFailsAndKeepsThePart();
  void newerLoadSupersedesOlder();
  void cancelStopsALoad();
  void germanTranslationTranslatesMenus();
  void docksHaveNamesAndLayoutRoundTrips();
  void cleanupTestCase();

 private:
  bool waitForLoad(QSignalSpy& loaded, QSignalSpy& failed);

  QTemporaryDir tmp_;
  std::unique_ptr<MainWindow> window_;
};

void TestMainWindow::initTestCase() {
  QVERIFY(tmp_.isValid());
  // Keep the user's real settings (recent files, layout) out of the test.
  QCoreApplication::setOrganizationName(QStringLiteral("SpecScanTest"));
  QCoreApplication::setApplicationName(QStringLiteral("tst_ui_MainWindow"));
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, tmp_.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, tmp_.path());
  QSettings().clear();
  qputenv("SPECSCAN_NO_MODAL_DIALOGS", "1");
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));

  window_ = std::make_unique<MainWindow>();
  QVERIFY(!window_->modalDialogsEnabled());
  window_->resize(1200, 800);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

bool TestMainWindow::waitForLoad(QSignalSpy& loaded, QSignalSpy& failed) {
  QElapsedTimer timer;
  timer.start();
  while (loaded.isEmpty() && failed.isEmpty() && timer.elapsed() < kLoadTimeoutMs) loaded.wait(200);
  if (!failed.isEmpty()) qWarning() << "load failed:" << failed.first().first().toString();
  return !loaded.isEmpty();
}

void TestMainWindow::opensDemoMirrorAndRendersIt() {
  QSignalSpy loaded(window_.get(), &MainWindow::partLoaded);
  QSignalSpy failed(window_.get(), &MainWindow::loadFailed);
  window_->openSource(QStringLiteral("demo:mirror"));
  QVERIFY(window_->isLoading());
  QVERIFY(waitForLoad(loaded, failed));
  QCOMPARE(loaded.first().first().toString(), QStringLiteral("demo:mirror"));
  QVERIFY(!window_->isLoading());

  auto* label = window_->statusBar()->findChild<QLabel*>(QStringLiteral("partStatusLabel"));
  QVERIFY(label);
  const QString text = label->text();
  QVERIFY2(text.contains(QLatin1String("demo:mirror")), qPrintable(text));
  QVERIFY2(text.contains(QLatin1String(" mm")), qPrintable(text));
  QVERIFY2(text.contains(QLatin1String("triangles")), qPrintable(text));
  QCOMPARE(window_->partStatusText(), text);
  QVERIFY(window_->windowTitle().contains(QLatin1String("demo:mirror")));

  // The part dock shows the import and the topology.
  specscan::ui::PartInfoDock* dock = window_->partInfoDock();
  QCOMPARE(dock->valueOf(QStringLiteral("Source")), QStringLiteral("demo:mirror"));
  QVERIFY(!dock->valueOf(QStringLiteral("Triangles")).isEmpty());
  QVERIFY(dock->valueOf(QStringLiteral("Size")).endsWith(QLatin1String(" mm")));

  // The core's log records reach the dock through the queued sink.
  QTRY_VERIFY_WITH_TIMEOUT(window_->logDock()->plainText().contains(QLatin1String("loaded demo:mirror: ")),
                           5000);

  QTest::qWait(100);
  const QImage frame = window_->partView()->grabFramebuffer();
  QVERIFY(!frame.isNull());
  QVERIFY(frame.width() > 100 && frame.height() > 100);
  QDir().mkpath(QStringLiteral(SPECSCAN_TEST_OUTPUT_DIR));
  const QString out = QStringLiteral(SPECSCAN_TEST_OUTPUT_DIR "/ui_main_window_mirror.png");
  QVERIFY(frame.save(out));
  const ImageCheck check = analyse(frame);
  qInfo("rendered %dx%d, %.1f %% part pixels, %d colours, saved %s", frame.width(), frame.height(),
        100.0 * check.differingFraction, check.distinctColours, qPrintable(out));
  QVERIFY2(check.differingFraction > 0.05, "the view looks blank");
  QVERIFY2(check.distinctColours > 50, "the view has too few colours to be a shaded part");
}

void TestMainWindow::badFileFailsAndKeepsThePart() {
  QCOMPARE(window_->currentSource(), QStringLiteral("demo:mirror"));
  const QString path = tmp_.filePath(QStringLiteral("garbage.stl"));
  {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QRandomGenerator rng(1234);
    QByteArray bytes(4096, '\0');
    for (char& b : bytes) b = static_cast<char>(rng.bounded(256));
    file.write(bytes);
  }
  const QString statusBefore = window_->partStatusText();

  for (const QString& bad : {path, tmp_.filePath(QStringLiteral("does-not-exist.stl"))}) {
    QSignalSpy loaded(window_.get(), &MainWindow::partLoaded);
    QSignalSpy failed(window_.get(), &MainWindow::loadFailed);
    window_->openSource(bad);
    QTRY_VERIFY_WITH_TIMEOUT(!failed.isEmpty(), kLoadTimeoutMs);
    QCOMPARE(loaded.count(), 0);
    const QString message = failed.first().first().toString();
    qInfo("%s -> %s", qPrintable(QFileInfo(bad).fileName()), qPrintable(message));
    QVERIFY(!message.isEmpty());
    QVERIFY(!window_->isLoading());
    QCOMPARE(window_->currentSource(), QStringLiteral("demo:mirror"));
    QCOMPARE(window_->partStatusText(), statusBefore);
    QVERIFY(window_->partView()->hasPart());
  }
  QTRY_VERIFY_WITH_TIMEOUT(window_->logDock()->plainText().contains(QLatin1String("garbage.stl")), 5000);
  const ImageCheck check = analyse(window_->partView()->grabFramebuffer());
  QVERIFY2(check.differingFraction > 0.05, "the previous part is no longer shown");
}

void TestMainWindow::newerLoadSupersedesOlder() {
  QSignalSpy loaded(window_.get(), &MainWindow::partLoaded);
  QSignalSpy failed(window_.get(), &MainWindow::loadFailed);
  window_->openSource(QStringLiteral("demo:bottle"));
  window_->openSource(QStringLiteral("demo:mouse"));
  QVERIFY(waitForLoad(loaded, failed));
  QTest::qWait(500);  // a late result of the first job must not show up
  QCOMPARE(loaded.count(), 1);
  QCOMPARE(loaded.first().first().toString(), QStringLiteral("demo:mouse"));
  QCOMPARE(window_->currentSource(), QStringLiteral("demo:mouse"));
}

void TestMainWindow::cancelStopsALoad() {
  QSignalSpy loaded(window_.get(), &MainWindow::partLoaded);
  QSignalSpy cancelled(window_.get(), &MainWindow::loadCancelled);
  // Window shortcuts need the active window (Xvfb has no window manager to give it).
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  window_->openSource(QStringLiteral("demo:bottle"));
  QVERIFY(window_->isLoading());
  QTest::keyClick(window_.get(), Qt::Key_Escape);  // Esc cancels, as users expect
  QTRY_VERIFY_WITH_TIMEOUT(!cancelled.isEmpty(), 10000);
  QCOMPARE(loaded.count(), 0);
  QVERIFY(!window_->isLoading());
  QCOMPARE(window_->currentSource(), QStringLiteral("demo:mouse"));
}

void TestMainWindow::germanTranslationTranslatesMenus() {
  auto* fileMenu = window_->menuBar()->findChild<QMenu*>(QStringLiteral("fileMenu"));
  QVERIFY(fileMenu);
  QCOMPARE(fileMenu->title(), QStringLiteral("&File"));
  const QString qm = specscan::ui::findAppTranslation(QLocale(QLocale::German, QLocale::Germany));
  QVERIFY2(!qm.isEmpty(), qPrintable(specscan::ui::translationSearchDirs().join(QLatin1Char(';'))));
  QTranslator german;
  QVERIFY(german.load(qm));
  QVERIFY(QCoreApplication::installTranslator(&german));
  QTRY_COMPARE(fileMenu->title(), QStringLiteral("&Datei"));
  QVERIFY(window_->partStatusText().contains(QLatin1String("Dreiecke")));
  QCOMPARE(window_->logDock()->windowTitle(), QStringLiteral("Protokoll"));
  QVERIFY(QCoreApplication::removeTranslator(&german));
  QTRY_COMPARE(fileMenu->title(), QStringLiteral("&File"));

  // Chinese compiles too and translates the same menu.
  const QString zh = specscan::ui::findAppTranslation(QLocale(QLocale::Chinese, QLocale::China));
  QVERIFY(!zh.isEmpty());
  QTranslator chinese;
  QVERIFY(chinese.load(zh));
  QCOMPARE(chinese.translate("specscan::ui::MainWindow", "&File"), QStringLiteral("文件(&F)"));
}

void TestMainWindow::docksHaveNamesAndLayoutRoundTrips() {
  QSet<QString> names;
  const auto docks = window_->findChildren<QDockWidget*>();
  QVERIFY(docks.size() >= 2);
  for (QDockWidget* dock : docks) {
    QVERIFY2(!dock->objectName().isEmpty(), qPrintable(dock->windowTitle()));
    QVERIFY(!names.contains(dock->objectName()));
    names.insert(dock->objectName());
  }
  for (QToolBar* bar : window_->findChildren<QToolBar*>()) {
    QVERIFY2(!bar->objectName().isEmpty(), qPrintable(bar->windowTitle()));
  }
  QVERIFY(names.contains(QStringLiteral("logDock")));
  QVERIFY(names.contains(QStringLiteral("partDock")));

  auto* logDock = window_->findChild<QDockWidget*>(QStringLiteral("logDock"));
  auto* partDock = window_->findChild<QDockWidget*>(QStringLiteral("partDock"));
  QVERIFY(logDock->isVisible() && partDock->isVisible());
  const QByteArray state = window_->saveState();
  logDock->hide();
  QVERIFY(!logDock->isVisible());
  QVERIFY(window_->restoreState(state));
  QVERIFY(logDock->isVisible());

  // Closing saves the layout; a new window restores it (the part dock stays hidden).
  partDock->hide();
  window_->close();
  MainWindow second;
  second.show();
  QVERIFY(QTest::qWaitForWindowExposed(&second));
  auto* secondPartDock = second.findChild<QDockWidget*>(QStringLiteral("partDock"));
  QVERIFY(secondPartDock && !secondPartDock->isVisible());
  QVERIFY(second.findChild<QDockWidget*>(QStringLiteral("logDock"))->isVisible());
  auto* resetLayout = second.findChild<QAction*>(QStringLiteral("resetLayoutAction"));
  QVERIFY(resetLayout);
  resetLayout->trigger();
  QVERIFY(secondPartDock->isVisible());
  second.close();
}

void TestMainWindow::cleanupTestCase() {
  window_.reset();
}

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
