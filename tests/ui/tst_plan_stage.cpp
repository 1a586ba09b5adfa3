// The Plan stage as an operator meets it: plan demo:mirror in the background, see Table I and the regions in
// the 3D view, cancel a large plan, undo a parameter, preview the path, and see a protective stop of the
// (simulated) robot in the header. Needs an X display with OpenGL (run under xvfb-run).
#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "core/mesh/mesh_loader.h"
#include "devices/sim/sim_robot.h"
#include "ui/cell/cell_header.h"
#include "ui/cell/cell_status.h"
#include "ui/cell/devices_dock.h"
#include "ui/main/main_window.h"
#include "ui/plan/path_preview.h"
#include "ui/plan/plan_dock.h"
#include "ui/plan/plan_job.h"
#include "ui/views/part_view.h"
#include "ui_test_support.h"

using specscan::ui::MainWindow;
using specscan::ui::PlanLayer;
using specscan::ui::PlanParam;
using specscan::ui::Stage;

static void setVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(specscan::ui::PartView::defaultSurfaceFormat());
}
Q_CONSTRUCTOR_FUNCTION(setVtkSurfaceFormat)

namespace {

using specscan::uitest::outputDir;
using specscan::uitest::waitFor;

constexpr int kTimeoutMs = 90000;

}  // namespace

class TestPlanStage : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void plansDemoMirrorInTheBackground();
  void viewShowsRegionColours();
  void unreachablePassesAreShownInRed();
  void pickingAPatchShowsItsNumbers();
  void defectMarkersHighlightPickAndRecolour();
  void dragShowsTheLevelOfDetailThenFullDetail();
  void parameterEditsUndoAndRedo();
  void lineRateAboveTheCameraMaximumIsRed();
  void eventLoopTurnsWhilePlanningOneMillionPoints();
  void progressDoesNotQueueUpBehindABusyWindow();
  void cancelStopsALargePlan();
  void pathPreviewSteps();
  void protectiveStopShowsInTheHeader();
  void screenshotsOfEveryStage();
  void cleanupTestCase();

 private:
  QTemporaryDir tmp_;
  std::unique_ptr<MainWindow> window_;
  std::shared_ptr<specscan::devices::SimRobot> robot_;
};

void TestPlanStage::initTestCase() {
  QVERIFY(tmp_.isValid());
  QCoreApplication::setOrganizationName(QStringLiteral("SpecScanTest"));
  QCoreApplication::setApplicationName(QStringLiteral("tst_ui_PlanStage"));
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, tmp_.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, tmp_.path());
  QSettings().clear();
  qputenv("SPECSCAN_NO_MODAL_DIALOGS", "1");
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));

  window_ = std::make_unique<MainWindow>();
  window_->resize(1500, 950);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));

  QSignalSpy loaded(window_.get(), &MainWindow::partLoaded);
  window_->openSource(QStringLiteral("demo:mirror"));
  QVERIFY(waitFor([&] { return !loaded.isEmpty(); }, kTimeoutMs));
}

void TestPlanStage::plansDemoMirrorInTheBackground() {
  window_->setStage(Stage::kPlan);
  QCOMPARE(window_->stage(), Stage::kPlan);
  auto* planDock = window_->findChild<QDockWidget*>(QStringLiteral("planDock"));
  QVERIFY(planDock && planDock->isVisible());
  auto* button = window_->findChild<QPushButton*>(QStringLiteral("planButton"));
  QVERIFY(button && button->isEnabled());

  QSignalSpy finished(window_.get(), &MainWindow::planFinished);
  QSignalSpy failed(window_.get(), &MainWindow::planFailed);
  QElapsedTimer clock;
  clock.start();
  QTest::mouseClick(button, Qt::LeftButton);
  QVERIFY(window_->isPlanning());  // the click returned at once: the plan runs on a worker
  QVERIFY(waitFor([&] { return !finished.isEmpty() || !failed.isEmpty(); }, kTimeoutMs));
  QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
  qInfo("demo:mirror planned and shown %.2f s after the click", clock.elapsed() / 1000.0);

  QTableWidget* table = window_->planDock()->resultsTable();
  const QLocale l;
  auto number = [&](int row) { return l.toDouble(table->item(row, 1)->text()); };
  QVERIFY(number(0) > 1000);                         // N_M
  QVERIFY(number(1) > 0 && number(1) <= number(0));  // N_E
  QVERIFY(number(2) > 0);                            // N_R
  QVERIFY(number(3) > 0);                            // patches
  QVERIFY(table->item(4, 1)->text().contains(QLatin1Char('%')));
  QVERIFY(window_->partView()->hasPlan());
  QCOMPARE(static_cast<double>(window_->currentPlan()->plan.stats.regions), number(2));
}

void TestPlanStage::viewShowsRegionColours() {
  QVERIFY(window_->currentPlan());
  specscan::ui::PartView* view = window_->partView();
  // Only the region cloud: every other layer off (through the same checkable actions a user has).
  for (int k = 0; k < specscan::ui::kPlanLayerCount; ++k) window_->layerAction(k)->setChecked(k == 0);
  QVERIFY(view->layerVisible(PlanLayer::kRegions));
  QVERIFY(!view->layerVisible(PlanLayer::kPatches));
  const QImage frame = view->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  frame.save(outputDir() + QStringLiteral("/plan_regions.png"));
  const int regions = static_cast<int>(window_->currentPlan()->plan.regions.regionCount());
  std::vector<QColor> palette;
  for (int r = 0; r < regions; ++r) palette.push_back(specscan::ui::PartView::regionColour(r));
  QSet<int> seen;
  int matching = 0;
  for (int y = 0; y < frame.height(); y += 2) {
    const QRgb* row = reinterpret_cast<const QRgb*>(frame.constScanLine(y));
    for (int x = 0; x < frame.width(); x += 2) {
      for (int r = 0; r < regions; ++r) {
        const QColor& c = palette[static_cast<size_t>(r)];
        if (std::abs(qRed(row[x]) - c.red()) + std::abs(qGreen(row[x]) - c.green()) +
                std::abs(qBlue(row[x]) - c.blue()) <=
            6) {
          ++matching;
          seen.insert(r);
          break;
        }
      }
    }
  }
  qInfo("%d sampled pixels in region colours, %d of %d regions visible", matching, int(seen.size()), regions);
  QVERIFY(matching > 500);
  QVERIFY(seen.size() >= std::min(3, regions));
  for (int k = 0; k < specscan::ui::kPlanLayerCount; ++k)
    window_->layerAction(k)->setChecked(k == 0 || k == 1 || k == 5 || k == 6);
}

void TestPlanStage::unreachablePassesAreShownInRed() {
  // The plan is checked on the cell's arm; the passes it cannot follow are counted in the dock, drawn red.
  const auto plan = window_->currentPlan();
  QVERIFY(plan && plan->reachability);
  const specscan::core::ReachabilityReport& reach = *plan->reachability;
  QCOMPARE(reach.patches.size(), plan->plan.tour.order.size());
  QVERIFY(reach.unreachable > 0);  // the default cell cannot reach the mirror's far side
  specscan::ui::PartView* view = window_->partView();
  QCOMPARE(view->unreachablePatchCount(), static_cast<int>(reach.unreachable));
  QTableWidget* table = window_->planDock()->resultsTable();
  const QString row = table->item(7, 1)->text();
  QVERIFY2(row.contains(QLocale().toString(static_cast<qulonglong>(reach.reachable))), qPrintable(row));
  // Only the unreachable layer on: red outlines, and nothing red with the layer off.
  auto redPixels = [&] {
    const QImage frame = view->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    int red = 0;
    for (int y = 0; y < frame.height(); ++y) {
      const QRgb* line = reinterpret_cast<const QRgb*>(frame.constScanLine(y));
      for (int x = 0; x < frame.width(); ++x)
        red += qRed(line[x]) > 180 && qGreen(line[x]) < 90 && qBlue(line[x]) < 90 ? 1 : 0;
    }
    return red;
  };
  for (int k = 0; k < specscan::ui::kPlanLayerCount; ++k)
    window_->layerAction(k)->setChecked(k == static_cast<int>(PlanLayer::kUnreachable));
  QVERIFY(view->layerVisible(PlanLayer::kUnreachable));
  view->grabFramebuffer().save(outputDir() + QStringLiteral("/plan_unreachable.png"));
  const int withLayer = redPixels();
  window_->layerAction(static_cast<int>(PlanLayer::kUnreachable))->setChecked(false);
  const int without = redPixels();
  qInfo("%zu of %zu passes unreachable; %d red pixels with the layer, %d without", reach.unreachable,
        reach.patches.size(), withLayer, without);
  QVERIFY(withLayer > 200);
  QVERIFY(without * 20 < withLayer);  // the axes marker's x axis is red too
  for (int k = 0; k < specscan::ui::kPlanLayerCount; ++k)
    window_->layerAction(k)->setChecked(k == 0 || k == 1 || k == 5 || k == 6 || k == 7);
}

void TestPlanStage::pickingAPatchShowsItsNumbers() {
  specscan::ui::PartView* view = window_->partView();
  QSignalSpy patch(view, &specscan::ui::PartView::patchPicked);
  QSignalSpy region(view, &specscan::ui::PartView::regionPicked);
  QWidget* gl = view->renderWidget();
  // Click around the centre until something of the plan is under the cursor.
  for (int dy = -60; dy <= 60 && patch.isEmpty() && region.isEmpty(); dy += 12) {
    for (int dx = -60; dx <= 60 && patch.isEmpty() && region.isEmpty(); dx += 12) {
      const QPoint p = gl->rect().center() + QPoint(dx, dy);
      QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, p);
      QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, p);
    }
  }
  QVERIFY(!patch.isEmpty() || !region.isEmpty());
  auto* info = window_->findChild<QLabel*>(QStringLiteral("pickInfo"));
  QVERIFY(info);
  QVERIFY2(info->text().contains(QLatin1String("Patch")) || info->text().contains(QLatin1String("Region")),
           qPrintable(info->text()));
}

void TestPlanStage::defectMarkersHighlightPickAndRecolour() {
  using specscan::ui::OverlayLayer;
  using specscan::ui::PartView;
  PartView* view = window_->partView();
  const auto& points = window_->currentPlan()->plan.points;
  QVERIFY(points.size() > 100);
  // Four defects, the second one without a position: indices stay those given to prepareOverlay.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector3d> defects = {points[10], Eigen::Vector3d(nan, 0.0, 0.0),
                                                points[points.size() / 2], points[points.size() - 10]};
  const std::vector<QRgb> classColours = {
      PartView::defectClassColour(0).rgb(), PartView::defectClassColour(1).rgb(),
      PartView::defectClassColour(2).rgb(), PartView::defectClassColour(3).rgb()};
  view->setOverlay(OverlayLayer::kDefects, PartView::prepareOverlay(defects, classColours));
  view->setOverlayVisible(OverlayLayer::kDefects, true);
  QCOMPARE(view->overlayPointCount(OverlayLayer::kDefects), 3);

  // Highlight and focus defect 2: it moves to the middle of the view, yellow, with its ring.
  view->setHighlightedDefect(2);
  QCOMPARE(view->highlightedDefect(), 2);
  view->focusPoint(defects[2]);
  QTest::qWait(100);  // the view renders at the next event-loop turn
  const QImage frame = view->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  frame.save(outputDir() + QStringLiteral("/defect_highlight.png"));
  const QPoint centre(frame.width() / 2, frame.height() / 2);
  const int reach = static_cast<int>(40 * view->devicePixelRatioF());
  int yellow = 0;
  for (int y = centre.y() - reach; y <= centre.y() + reach; ++y) {
    for (int x = centre.x() - reach; x <= centre.x() + reach; ++x) {
      if (!frame.rect().contains(x, y)) continue;
      const QRgb c = frame.pixel(x, y);
      if (qRed(c) > 200 && qGreen(c) > 180 && qBlue(c) < 120) ++yellow;
    }
  }
  qInfo("%d highlight-yellow pixels around the focused defect", yellow);
  QVERIFY(yellow > 50);

  // A click on the marker picks it (before the plan layers under it).
  QSignalSpy picked(view, &PartView::defectPicked);
  QSignalSpy patch(view, &PartView::patchPicked);
  QWidget* gl = view->renderWidget();
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, gl->rect().center());
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, gl->rect().center());
  QCOMPARE(picked.size(), 1);
  QCOMPARE(picked.first().first().toInt(), 2);
  QVERIFY(patch.isEmpty());

  // Recolour by review decision without rebuilding: wrong sizes are refused, the highlight stays.
  QVERIFY(!view->setOverlayColours(OverlayLayer::kDefects, {qRgb(0, 200, 0)}));
  QVERIFY(!view->setOverlayColours(OverlayLayer::kBoundaryAfter, {}));  // none shown
  QVERIFY(view->setOverlayColours(OverlayLayer::kDefects,
                                  {qRgb(0, 160, 0), qRgb(0, 160, 0), qRgb(120, 120, 120), qRgb(0, 160, 0)}));
  QCOMPARE(view->overlayPointCount(OverlayLayer::kDefects), 3);
  QCOMPARE(view->highlightedDefect(), 2);

  // Unknown and negative indices, a non-finite focus: nothing shown, no crash.
  view->setHighlightedDefect(99);
  view->grabFramebuffer();
  view->clearHighlightedDefect();
  QCOMPARE(view->highlightedDefect(), -1);
  view->focusPoint(Eigen::Vector3d(nan, nan, nan));
  view->setOverlay(OverlayLayer::kDefects, nullptr);
  QCOMPARE(view->overlayPointCount(OverlayLayer::kDefects), 0);
  view->setOverlayVisible(OverlayLayer::kDefects, false);
  view->resetCamera();
}

void TestPlanStage::dragShowsTheLevelOfDetailThenFullDetail() {
  specscan::ui::PartView* view = window_->partView();
  QWidget* gl = view->renderWidget();
  const QPoint p = gl->rect().center() + QPoint(40, 30);
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, p);
  QVERIFY(view->isInteracting());  // the trackball's StartInteraction: the level of detail
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, p);
  QVERIFY(waitFor([&] { return !view->isInteracting(); }, 2000));
  // The benchmark's interactive orbit ends on a full-detail frame too.
  const std::vector<double> ms = view->benchmarkOrbit(4, true);
  QCOMPARE(ms.size(), size_t{4});
  QVERIFY(!view->isInteracting());
  view->resetCamera();
}

void TestPlanStage::parameterEditsUndoAndRedo() {
  specscan::ui::PlanDock* dock = window_->planDock();
  QUndoStack* undo = window_->undoStack();
  const double before = dock->value(PlanParam::kGammaDeg);
  QCOMPARE(before, 20.0);
  dock->setValue(PlanParam::kGammaDeg, 30.0);
  QCOMPARE(dock->value(PlanParam::kGammaDeg), 30.0);
  QVERIFY(dock->isStale());  // the shown plan no longer matches the parameters
  QVERIFY(undo->canUndo());
  auto* undoAction = window_->findChild<QAction*>(QStringLiteral("undoAction"));
  auto* redoAction = window_->findChild<QAction*>(QStringLiteral("redoAction"));
  QVERIFY(undoAction && redoAction);
  QCOMPARE(undoAction->shortcut(), QKeySequence(QKeySequence::Undo));
  undoAction->trigger();
  QCOMPARE(dock->value(PlanParam::kGammaDeg), 20.0);
  auto* field = window_->findChild<QDoubleSpinBox*>(QStringLiteral("gammaField"));
  QVERIFY(field);
  QCOMPARE(field->value(), 20.0);
  redoAction->trigger();
  QCOMPARE(field->value(), 30.0);
  undoAction->trigger();
  QCOMPARE(dock->params().segmentation.gammaRad, 20.0 * M_PI / 180.0);
}

void TestPlanStage::lineRateAboveTheCameraMaximumIsRed() {
  specscan::ui::PlanDock* dock = window_->planDock();
  auto* label = window_->findChild<QLabel*>(QStringLiteral("lineRateLabel"));
  QVERIFY(label);
  QVERIFY(!dock->lineRateExceeded());
  dock->setValue(PlanParam::kSpeedMmPerS, 1000.0);
  QVERIFY(dock->lineRateExceeded());
  QVERIFY(label->styleSheet().contains(QLatin1String("#c62828")));
  window_->undoStack()->undo();
  QVERIFY(!dock->lineRateExceeded());
  QVERIFY(label->styleSheet().isEmpty());
}

void TestPlanStage::eventLoopTurnsWhilePlanningOneMillionPoints() {
  specscan::ui::PlanDock* dock = window_->planDock();
  dock->setValue(PlanParam::kSamples, 1000000);
  int ticks = 0;
  QTimer timer;
  timer.setInterval(20);
  connect(&timer, &QTimer::timeout, [&] { ++ticks; });
  timer.start();
  QSignalSpy cancelled(window_.get(), &MainWindow::planCancelled);
  window_->startPlan();
  QVERIFY(window_->isPlanning());
  QTest::qWait(1500);
  const bool stillPlanning = window_->isPlanning();
  qInfo("%d timer ticks of 20 ms in 1.5 s while planning 1,000,000 points", ticks);
  // A GUI thread that waited for the planner would see no tick at all. The bound is loose because this
  // machine's cores are shared with the planner's worker threads (and other processes).
  QVERIFY(ticks >= 10);
  if (stillPlanning) {
    window_->cancelPlan();
    QVERIFY(waitFor([&] { return !cancelled.isEmpty(); }, 5000));
  }
  QVERIFY(!window_->isPlanning());
}

void TestPlanStage::progressDoesNotQueueUpBehindABusyWindow() {
  // A window busy for a while (a slow software-OpenGL frame) must find at most one progress update waiting,
  // not one per planner tick: otherwise the finished plan waits behind a queue of repaints.
  specscan::core::Result<specscan::core::LoadedMesh> loaded = specscan::core::loadMesh("demo:mirror");
  QVERIFY(loaded);
  auto mesh = std::make_shared<const specscan::core::Mesh>(loaded.value().mesh);
  specscan::core::PlanParams params = window_->planDock()->params();
  params.sampling.count = 1000000;
  specscan::ui::PlanJob job;
  QSignalSpy progress(&job, &specscan::ui::PlanJob::progressChanged);
  QSignalSpy cancelled(&job, &specscan::ui::PlanJob::cancelled);
  job.start(QStringLiteral("demo:mirror"), mesh, params, specscan::core::CellDescription());
  QTest::qWait(200);
  QThread::msleep(800);  // the GUI thread is busy: the planner keeps reporting meanwhile
  const int before = progress.count();
  QCoreApplication::sendPostedEvents(&job);  // exactly what waited in the queue
  const int queued = progress.count() - before;
  qInfo("%d progress updates waited after an 800 ms busy GUI thread", queued);
  QVERIFY(job.isRunning());
  QVERIFY(queued <= 1);
  job.cancel();
  QVERIFY(waitFor([&] { return !cancelled.isEmpty(); }, 10000));
}

void TestPlanStage::cancelStopsALargePlan() {
  specscan::ui::PlanDock* dock = window_->planDock();
  dock->setValue(PlanParam::kSamples, 2000000);
  QSignalSpy cancelled(window_.get(), &MainWindow::planCancelled);
  QSignalSpy finished(window_.get(), &MainWindow::planFinished);
  window_->startPlan();
  QTest::qWait(400);
  QVERIFY(window_->isPlanning());
  auto* cancel = window_->findChild<QPushButton*>(QStringLiteral("planCancelButton"));
  QVERIFY(cancel && cancel->isEnabled());
  QElapsedTimer clock;
  clock.start();
  auto* cancelAction = window_->findChild<QAction*>(QStringLiteral("cancelLoadAction"));
  QVERIFY(cancelAction && cancelAction->isEnabled());
  QCOMPARE(cancelAction->shortcut(), QKeySequence(Qt::Key_Escape));  // Esc cancels, like the button
  QTest::mouseClick(cancel, Qt::LeftButton);
  QVERIFY(waitFor([&] { return !cancelled.isEmpty(); }, 10000));
  qInfo("cancel took effect after %lld ms", static_cast<long long>(clock.elapsed()));
  QVERIFY(clock.elapsed() < 3000);
  QVERIFY(finished.isEmpty());
  QVERIFY(!window_->isPlanning());
  QVERIFY(window_->partView()->hasPlan());  // the previous plan stays shown
  dock->setValue(PlanParam::kSamples, 0);
}

void TestPlanStage::pathPreviewSteps() {
  specscan::ui::PathPreview* preview = window_->pathPreview();
  // The poses follow the plan: its inverse kinematics run after the plan is shown. Plan again (the last
  // plans were cancelled) and wait for them.
  QSignalSpy finished(window_.get(), &MainWindow::planFinished);
  window_->startPlan();
  QVERIFY(waitFor([&] { return !finished.isEmpty(); }, kTimeoutMs));
  QVERIFY(waitFor([&] { return preview->poseCount() > 0; }, kTimeoutMs));
  QVERIFY(preview->poseCount() >= 2);
  QCOMPARE(preview->poseCount(), 2 * static_cast<int>(window_->currentPlan()->plan.tour.order.size()));
  preview->setCurrentPose(5);
  QCOMPARE(preview->currentPose(), 5);
  QVERIFY2(preview->statusText().startsWith(QLatin1String("Pose 6 of")), qPrintable(preview->statusText()));
  auto* forward = preview->findChild<QToolButton*>(QStringLiteral("previewForward"));
  QVERIFY(forward);
  QTest::mouseClick(forward, Qt::LeftButton);
  QCOMPARE(preview->currentPose(), 6);
  preview->play();
  QVERIFY(preview->isPlaying());
  QVERIFY(waitFor([&] { return preview->currentPose() > 6; }, 8000));
  preview->pause();
  QVERIFY(!preview->isPlaying());
}

void TestPlanStage::protectiveStopShowsInTheHeader() {
  specscan::devices::SimRobotOptions options;
  options.timeScale = 1.0;
  robot_ = std::make_shared<specscan::devices::SimRobot>(options);
  specscan::ui::CellDevices devices;
  devices.robot = robot_;
  window_->setDevices(devices);
  specscan::ui::CellStatus* status = window_->cellStatus();
  specscan::ui::CellHeader* header = window_->cellHeader();
  QVERIFY(waitFor([&] { return status->robotState().has_value(); }, 10000));
  QVERIFY2(header->stopText() == QLatin1String("No stop"), qPrintable(header->stopText()));
  QVERIFY(header->safetyText().contains(QLatin1String("Normal")));
  auto* kind = header->findChild<QLabel*>(QStringLiteral("headerCellKind"));
  QVERIFY(kind && kind->text() == QLatin1String("SIMULATED CELL"));

  robot_->injectProtectiveStop(status->robotState()->time + 0.05, "test: light curtain");
  QVERIFY(waitFor([&] { return header->stopText() == QLatin1String("PROTECTIVE STOP"); }, 5000));
  QVERIFY(header->safetyText().contains(QLatin1String("Protective stop")));
  QCOMPARE(status->cellState(), specscan::ui::CellState::kProtectiveStop);
  auto* stop = header->findChild<QLabel*>(QStringLiteral("headerStop"));
  QVERIFY(stop->styleSheet().contains(QLatin1String("#c62828")));  // red: abnormal
  // Never reset automatically: still stopped a moment later.
  QTest::qWait(300);
  QCOMPARE(header->stopText(), QStringLiteral("PROTECTIVE STOP"));
  window_->setStage(Stage::kScan);
  QTest::qWait(200);
  window_->grab().save(outputDir() + QStringLiteral("/header_protective_stop.png"));
  QVERIFY(window_->devicesDock()->stateText(0).contains(QLatin1String("simulated")));
  QVERIFY(robot_->unlockProtectiveStop());
  QVERIFY(waitFor([&] { return header->stopText() == QLatin1String("No stop"); }, 5000));
}

void TestPlanStage::screenshotsOfEveryStage() {
  const char* names[5] = {"part", "plan", "localise", "scan", "review"};
  for (int i = 0; i < 5; ++i) {
    window_->setStage(static_cast<Stage>(i));
    QCOMPARE(static_cast<int>(window_->stage()), i);
    QTest::qWait(250);
    const QImage shot = window_->grab().toImage();
    QVERIFY(!shot.isNull());
    QVERIFY(
        shot.save(outputDir() + QStringLiteral("/stage_%1_%2.png").arg(i + 1).arg(QLatin1String(names[i]))));
  }
  // Each stage keeps its own layout: the Plan dock belongs to Plan, the Devices dock to Scan.
  window_->setStage(Stage::kPlan);
  QVERIFY(window_->planDock()->isVisible());
  QVERIFY(!window_->devicesDock()->isVisible());
  window_->setStage(Stage::kScan);
  QVERIFY(window_->devicesDock()->isVisible());
  QVERIFY(!window_->planDock()->isVisible());
}

void TestPlanStage::cleanupTestCase() {
  window_.reset();
  robot_.reset();
}

QTEST_MAIN(TestPlanStage)
#include "tst_plan_stage.moc"
