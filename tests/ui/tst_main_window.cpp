// The first window as a user meets it: open a demo part, see it rendered, survive a bad file, switch
// language, keep the dock layout. Needs an X display with OpenGL (run under xvfb-run).
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QRandomGenerator>
#include <QScopeGuard>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QToolBar>
#include <QTranslator>
#include <QtTest>
#include <algorithm>
#include <cstdlib>
#include <memory>

#include "devices/sim/sim_robot.h"
#include "ui/cell/cell_header.h"
#include "ui/cell/cell_status.h"
#include "ui/main/app_translations.h"
#include "ui/main/log_dock.h"
#include "ui/main/main_window.h"
#include "ui/main/part_info_dock.h"
#include "ui/views/part_view.h"
#include "ui_test_support.h"

using specscan::ui::MainWindow;
using specscan::ui::Stage;

// VTK needs its OpenGL format as the default before QApplication exists; QTEST_MAIN creates the application,
// so this runs as a static constructor before main().
static void setVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(specscan::ui::PartView::defaultSurfaceFormat());
}
Q_CONSTRUCTOR_FUNCTION(setVtkSurfaceFormat)

namespace {

using specscan::uitest::outputDir;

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
  void fitsA1280PixelScreenInEveryStage();
  void protectiveStopStaysReadableWhenNarrow();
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
  QCOMPARE(window_->partStatusText(), label->toolTip());  // the full text; the label may elide it
  // The status bar's labels sit side by side, never over each other.
  QCoreApplication::processEvents();
  const QList<QLabel*> labels = window_->statusBar()->findChildren<QLabel*>();
  for (QLabel* a : labels)
    for (QLabel* b : labels)
      if (a != b && a->isVisible() && b->isVisible() && a->parentWidget() == b->parentWidget() &&
          !a->text().isEmpty() && !b->text().isEmpty())
        QVERIFY2(!a->geometry().intersects(b->geometry()),
                 qPrintable(a->objectName() + " overlaps " + b->objectName()));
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

namespace {

// The widest widgets under `root` by minimum width (what holds a window wide when a test fails).
void logWidestChildren(QWidget* root, int depth = 0) {
  if (depth > 4) return;
  QList<QWidget*> children;
  for (QObject* o : root->children())
    if (auto* w = qobject_cast<QWidget*>(o); w && w->isVisibleTo(root) && !w->isWindow()) children << w;
  std::sort(children.begin(), children.end(), [](QWidget* a, QWidget* b) {
    return a->minimumSizeHint().width() > b->minimumSizeHint().width();
  });
  for (int i = 0; i < std::min<int>(2, children.size()); ++i) {
    QWidget* w = children[i];
    const int minimum = std::max(w->minimumWidth(), w->minimumSizeHint().width());
    if (minimum < 200) continue;
    qInfo("%*s%s %s: minimum %d px", 2 * depth + 4, "", w->metaObject()->className(),
          qPrintable(w->objectName()), minimum);
    logWidestChildren(w, depth + 1);
  }
}

}  // namespace

// Plant PCs have 1280 to 1600 px wide screens: every stage, with its docks shown, fits 1280 px.
void TestMainWindow::fitsA1280PixelScreenInEveryStage() {
  const auto restore = qScopeGuard([this] {
    window_->setStage(Stage::kPart);
    window_->resize(1200, 800);
  });
  const char* names[] = {"part", "plan", "localise", "scan", "review"};
  QStringList tooWide;
  for (int i = 0; i < specscan::ui::kStageCount; ++i) {
    window_->setStage(static_cast<Stage>(i));
    QCoreApplication::processEvents();
    int docks = 0;
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>()) {
      if (!dock->isVisible()) continue;
      ++docks;
      qInfo("  %s dock %s: minimum %d px", names[i], qPrintable(dock->objectName()),
            dock->minimumSizeHint().width());
    }
    const int minimum = window_->minimumSizeHint().width();
    qInfo("%s stage: %d docks shown, window minimum %d px (header %d px)", names[i], docks, minimum,
          window_->cellHeader()->minimumSizeHint().width());
    if (minimum > 1280) {
      logWidestChildren(window_.get());
      for (QDockWidget* dock : window_->findChildren<QDockWidget*>())
        if (dock->isVisible() && dock->minimumSizeHint().width() > 260) logWidestChildren(dock);
    }
    QVERIFY(docks >= 1);
    if (minimum > 1280) tooWide << QLatin1String(names[i]);
  }
  QVERIFY2(tooWide.isEmpty(), qPrintable(tooWide.join(QLatin1Char(' '))));

  // What the operator sees on a 1280 x 800 screen.
  for (const Stage stage : {Stage::kScan, Stage::kReview}) {
    window_->setStage(stage);
    QCoreApplication::processEvents();
    window_->resize(1280, 800);  // as a maximised window on a 1280 x 800 screen
    QTest::qWait(300);
    qInfo("%s stage at 1280 px: window %d px wide, minimum %d px", stage == Stage::kScan ? "scan" : "review",
          window_->width(), window_->minimumSizeHint().width());
    QVERIFY2(window_->width() == 1280, qPrintable(QString::number(window_->width())));
    const QString file =
        outputDir() + (stage == Stage::kScan ? QStringLiteral("/ui_main_window_1280_scan.png")
                                             : QStringLiteral("/ui_main_window_1280_review.png"));
    QVERIFY(window_->grab().save(file));
    qInfo("saved %s", qPrintable(file));
  }
}

// A protective stop is never shortened: on the narrowest window the header still reads it in full.
void TestMainWindow::protectiveStopStaysReadableWhenNarrow() {
  specscan::devices::SimRobotOptions options;
  options.timeScale = 1.0;
  auto robot = std::make_shared<specscan::devices::SimRobot>(options);
  specscan::ui::CellDevices devices;
  devices.robot = robot;
  window_->setDevices(devices);
  const auto restore = qScopeGuard([this, robot] {
    (void)robot->unlockProtectiveStop();  // already unlocked when the test passed
    window_->setDevices(specscan::ui::CellDevices{});
    window_->setStage(Stage::kPart);
    window_->resize(1200, 800);
  });
  specscan::ui::CellStatus* status = window_->cellStatus();
  specscan::ui::CellHeader* header = window_->cellHeader();
  QTRY_VERIFY_WITH_TIMEOUT(status->robotState().has_value(), 10000);
  window_->setStage(Stage::kScan);
  const int normalMinimum = header->minimumSizeHint().width();
  QCoreApplication::processEvents();
  qInfo("scan stage with a robot, no stop: window minimum %d px", window_->minimumSizeHint().width());

  robot->injectProtectiveStop(status->robotState()->time + 0.05, "test: light curtain");
  QTRY_COMPARE_WITH_TIMEOUT(header->stopText(), QStringLiteral("PROTECTIVE STOP"), 5000);
  QCoreApplication::processEvents();
  const int narrowest = std::max(1024, window_->minimumSizeHint().width());
  window_->resize(narrowest, 800);
  QTest::qWait(300);
  qInfo("header minimum %d px normal, %d px in a protective stop; window %d px", normalMinimum,
        header->minimumSizeHint().width(), window_->width());
  QVERIFY(window_->minimumSizeHint().width() <= 1280);
  for (const char* name : {"headerStop", "headerSafety", "headerCellState"}) {
    auto* label = header->findChild<QLabel*>(QLatin1String(name));
    QVERIFY(label);
    QVERIFY2(!label->text().contains(QChar(0x2026)), qPrintable(label->text()));
    QVERIFY2(label->width() >= label->fontMetrics().horizontalAdvance(label->text()),
             qPrintable(QStringLiteral("%1: %2 px").arg(label->text()).arg(label->width())));
  }
  QCOMPARE(header->findChild<QLabel*>(QStringLiteral("headerStop"))->text(),
           QStringLiteral("PROTECTIVE STOP"));
  QVERIFY(header->findChild<QLabel*>(QStringLiteral("headerSafety"))
              ->text()
              .contains(QLatin1String("Protective stop")));
  QVERIFY(header->findChild<QLabel*>(QStringLiteral("headerCellState"))
              ->text()
              .contains(QLatin1String("Stopped")));
  QVERIFY(window_->grab().save(outputDir() + QStringLiteral("/ui_main_window_narrow_protective_stop.png")));

  QVERIFY(robot->unlockProtectiveStop());
  QTRY_COMPARE_WITH_TIMEOUT(header->stopText(), QStringLiteral("No stop"), 5000);

  // Meanwhile the calm device lights gave way to a dot; without a stop they show at least their short names.
  window_->resize(1280, 800);
  QTest::qWait(200);
  auto* light = header->findChild<QLabel*>(QStringLiteral("headerLightLineCamera"));
  QVERIFY(light && light->text().contains(QStringLiteral("\u25CB")));
  QVERIFY2(light->text().contains(QLatin1String("Line")), qPrintable(light->text()));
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
