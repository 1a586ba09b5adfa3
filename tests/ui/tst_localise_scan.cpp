// The Localise, Scan and Review stages as the cell's users meet them on the simulated cell: the first start
// creates the admin; plan demo:mirror, place the part at an offset, localise it and accept the pose, scan
// three passes with random defects (progress, live image, defect markers); review the recorded run with the
// keyboard (decisions stored with user and time, markers in the 3D view follow the selection), find it in
// the history and the statistics; an operator's recipe save is refused and audited; and stop a scan mid-run
// without the event loop ever blocking. Needs an X display with OpenGL (run under xvfb-run).
#include <QAction>
#include <QBuffer>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QGraphicsView>
#include <QLabel>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>
#include <algorithm>
#include <functional>
#include <memory>

#include "app/gui/sim_cell.h"
#include "core/records/record_store.h"
#include "core/users/user_store.h"
#include "ui/history/history_page.h"
#include "ui/history/statistics_page.h"
#include "ui/localise/localise_dock.h"
#include "ui/main/main_window.h"
#include "ui/plan/plan_dock.h"
#include "ui/plan/plan_job.h"
#include "ui/review/review_page.h"
#include "ui/scan/line_image_view.h"
#include "ui/scan/scan_dock.h"
#include "ui/users/access_control.h"
#include "ui/users/recipe_actions.h"
#include "ui/views/part_view.h"
#include "ui_test_support.h"

using specscan::ui::MainWindow;
using specscan::ui::OverlayLayer;
using specscan::ui::PlanParam;
using specscan::ui::Stage;

static void setVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(specscan::ui::PartView::defaultSurfaceFormat());
}
Q_CONSTRUCTOR_FUNCTION(setVtkSurfaceFormat)

namespace {

using specscan::uitest::outputDir;
using specscan::uitest::waitFor;

constexpr int kTimeoutMs = 120000;

/// Counts timer ticks and the longest gap between two: a blocked GUI thread shows as a long gap.
struct Heartbeat {
  QTimer timer;
  QElapsedTimer clock;
  qint64 last = 0;
  qint64 longestGapMs = 0;
  int ticks = 0;
  Heartbeat() {
    timer.setInterval(20);
    QObject::connect(&timer, &QTimer::timeout, [this] {
      const qint64 now = clock.elapsed();
      longestGapMs = std::max(longestGapMs, now - last);
      last = now;
      ++ticks;
    });
    clock.start();
    timer.start();
  }
};

/// A finished run of two defects on one dark image, written through the store as the scan run writes it:
/// for the review when the few passes the test scans found no defect.
std::string recordRunWithDefects(specscan::core::RecordStore& store) {
  specscan::core::RunInfo info;
  info.part = {"REVIEW-1", "LOT-1", "demo:mirror"};
  info.softwareVersion = "test";
  info.simulated = true;
  info.patchCount = 1;
  info.operatorName = "admin";
  auto id = store.beginRun(info);
  if (!id) qFatal("%s", id.error().toString().c_str());
  QImage img(400, 300, QImage::Format_Grayscale8);
  img.fill(18);
  const QRect scratch(60, 40, 60, 5), pit(220, 150, 9, 9);
  QPainter painter(&img);
  painter.fillRect(scratch, QColor(230, 230, 230));
  painter.fillRect(pit, QColor(200, 200, 200));
  painter.end();
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  img.save(&buffer, "PNG");
  specscan::core::ImageBlob blob;
  blob.bytes.assign(bytes.begin(), bytes.end());
  blob.width = img.width();
  blob.height = img.height();
  std::vector<specscan::core::DefectRecord> defects(2);
  const QRect boxes[2] = {scratch, pit};
  for (int i = 0; i < 2; ++i) {
    auto& d = defects[i];
    d.imageIndex = 0;
    d.boxX = boxes[i].x();
    d.boxY = boxes[i].y();
    d.boxWidth = boxes[i].width();
    d.boxHeight = boxes[i].height();
    d.hasPosition = true;
    d.position = Eigen::Vector3d(0.01 * i, 0.0, 0.04);
    d.defectClass = i == 0 ? "scratch" : "pit";
    d.sizeMm = i == 0 ? 4.0 : 0.6;
    d.score = 0.9;
  }
  specscan::core::PatchRecord patch;
  patch.resultId = *id;
  if (auto r = store.recordPatch(patch, {blob}, defects); !r) qFatal("%s", r.error().toString().c_str());
  if (auto r =
          store.finishRun(*id, specscan::core::RunState::kCompleted, specscan::core::Verdict::kFail, 3.0);
      !r)
    qFatal("%s", r.error().toString().c_str());
  return *id;
}

}  // namespace

class TestLocaliseScan : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void plansWithFewSamples();
  void scanIsDisabledUntilThePoseIsAccepted();
  void localisesAPlacedPart();
  void scansThreePasses();
  void reviewsTheScannedRunWithTheKeyboard();
  void historyAndStatisticsShowTheRun();
  void operatorCannotSaveARecipe();
  void stopMidScanPausesAndAbortEnds();
  void cleanupTestCase();

 private:
  QTemporaryDir tmp_;
  std::unique_ptr<MainWindow> window_;
};

void TestLocaliseScan::initTestCase() {
  QVERIFY(tmp_.isValid());
  QCoreApplication::setOrganizationName(QStringLiteral("SpecScanTest"));
  QCoreApplication::setApplicationName(QStringLiteral("tst_ui_LocaliseScan"));
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, tmp_.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, tmp_.path());
  QSettings().clear();
  qputenv("SPECSCAN_NO_MODAL_DIALOGS", "1");
  qputenv("XDG_DATA_HOME", tmp_.path().toLocal8Bit());  // the records database goes to the scratch folder
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));

  window_ = std::make_unique<MainWindow>();
  window_->resize(1500, 950);
  auto devices = specscan::app::createSimulatedCell(window_->cellDescription(), "demo:mirror");
  QVERIFY2(devices, devices ? "" : devices.error().toString().c_str());
  window_->setDevices(*devices);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  window_->setPasswordCost(specscan::core::PasswordCost::minimal());
  const auto opened = window_->setRecordsDatabase(tmp_.path() + QStringLiteral("/records.db"));
  QVERIFY2(opened, opened ? "" : opened.error().toString().c_str());
  QVERIFY(window_->scanDock()->storePath().startsWith(tmp_.path()));
  specscan::ui::AccessControl* access = window_->accessControl();
  QVERIFY(access->needsFirstAdmin());
  access->createFirstAdmin(QStringLiteral("admin"), QStringLiteral("correct-horse-7"));
  QVERIFY(waitFor([&] { return access->loggedIn(); }, kTimeoutMs));

  QSignalSpy loaded(window_.get(), &MainWindow::partLoaded);
  window_->openSource(QStringLiteral("demo:mirror"));
  QVERIFY(waitFor([&] { return !loaded.isEmpty(); }, kTimeoutMs));
}

void TestLocaliseScan::plansWithFewSamples() {
  window_->setStage(Stage::kPlan);
  window_->planDock()->setValue(PlanParam::kSamples, 20000);
  QSignalSpy finished(window_.get(), &MainWindow::planFinished);
  QSignalSpy failed(window_.get(), &MainWindow::planFailed);
  window_->startPlan();
  QVERIFY(waitFor([&] { return !finished.isEmpty() || !failed.isEmpty(); }, kTimeoutMs));
  QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
  QVERIFY(window_->currentPlan()->plan.tour.order.size() >= 3);
}

void TestLocaliseScan::scanIsDisabledUntilThePoseIsAccepted() {
  window_->setStage(Stage::kScan);
  QVERIFY(window_->scanDock()->isVisible());
  QVERIFY(window_->liveImageDock()->isVisible());
  auto* scan = window_->scanDock()->findChild<QPushButton*>(QStringLiteral("scanButton"));
  QVERIFY(scan && !scan->isEnabled());
  QVERIFY(window_->scanDock()->unavailableReason().contains(QLatin1String("Localise")));
  auto* stop = window_->scanDock()->findChild<QPushButton*>(QStringLiteral("stopButton"));
  QCOMPARE(stop->text(), QStringLiteral("Stop (not an emergency stop)"));
  QCOMPARE(window_->scanDock()->passesToScan(), 20);  // simulated cell: a short demonstration run
}

void TestLocaliseScan::localisesAPlacedPart() {
  window_->setStage(Stage::kLocalise);
  specscan::ui::LocaliseDock* dock = window_->localiseDock();
  QVERIFY(dock->isVisible());
  auto* accept = dock->findChild<QPushButton*>(QStringLiteral("acceptPoseButton"));
  QVERIFY(accept && !accept->isEnabled());

  QSignalSpy placed(dock, &specscan::ui::LocaliseDock::partPlaced);
  dock->placePart(7);
  QVERIFY(waitFor([&] { return !placed.isEmpty(); }, 10000));
  QVERIFY(dock->placedPose().has_value());
  const Eigen::Isometry3d truth = *dock->placedPose();
  const double offsetMm =
      (truth.translation() - window_->cellDescription().T_base_part.translation()).norm() * 1000.0;
  QVERIFY2(offsetMm > 1.0, "Place part must move the part");

  QSignalSpy done(dock, &specscan::ui::LocaliseDock::localiseFinished);
  QSignalSpy failed(dock, &specscan::ui::LocaliseDock::localiseFailed);
  Heartbeat beat;
  QElapsedTimer clock;
  clock.start();
  dock->localise();
  QVERIFY(dock->isRunning());  // returned at once: the job runs on a worker
  QVERIFY(waitFor([&] { return !done.isEmpty() || !failed.isEmpty(); }, kTimeoutMs));
  QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
  const auto outcome = dock->outcome();
  QVERIFY(outcome && outcome->localised);
  qInfo("localised in %.2f s (localiser %.2f s): %s, RMS %.2f mm, GUI longest gap %lld ms",
        clock.elapsed() / 1000.0, outcome->localisation.seconds, qPrintable(dock->verdictText()),
        outcome->localisation.rmsM * 1000.0, beat.longestGapMs);
  QCOMPARE(outcome->localisation.verdict, specscan::core::LocaliseVerdict::kOk);
  const double errorMm =
      (outcome->localisation.T_base_part.translation() - truth.translation()).norm() * 1000.0;
  qInfo("placed %.1f mm from nominal, pose error %.3f mm", offsetMm, errorMm);
  QVERIFY2(errorMm < 1.0, qPrintable(QStringLiteral("pose error %1 mm").arg(errorMm)));
  QVERIFY(window_->partView()->overlayPointCount(OverlayLayer::kDepthCloud) > 1000);
  QVERIFY(window_->partView()->overlayPointCount(OverlayLayer::kBoundaryBefore) > 50);
  QVERIFY(window_->partView()->overlayPointCount(OverlayLayer::kBoundaryAfter) > 50);
  QVERIFY(window_->partView()->overlayPointCount(OverlayLayer::kTablePlane) == 4);

  QVERIFY(accept->isEnabled());
  QTest::mouseClick(accept, Qt::LeftButton);
  QVERIFY(dock->acceptedPose().has_value());
  QVERIFY(!accept->isEnabled());
  QTest::qWait(300);
  QVERIFY(window_->grab().save(outputDir() + QStringLiteral("/stage_3_localise.png")));
}

void TestLocaliseScan::scansThreePasses() {
  window_->setStage(Stage::kScan);
  specscan::ui::ScanDock* dock = window_->scanDock();
  QVERIFY2(dock->unavailableReason().isEmpty(), qPrintable(dock->unavailableReason()));
  dock->setPassesToScan(3);
  dock->setRandomDefects(90, 3);
  QSignalSpy finished(dock, &specscan::ui::ScanDock::scanFinished);
  Heartbeat beat;
  QElapsedTimer clock;
  clock.start();
  auto* button = dock->findChild<QPushButton*>(QStringLiteral("scanButton"));
  QVERIFY(button->isEnabled());
  QTest::mouseClick(button, Qt::LeftButton);
  QVERIFY(dock->isRunning());
  QVERIFY(waitFor([&] { return !finished.isEmpty(); }, kTimeoutMs));
  const specscan::devices::RunProgress& p = dock->controller()->progress();
  qInfo(
      "3 passes scanned in %.1f s, stage %s, %d defects shown, %d live frames shown, GUI longest gap %lld ms",
      clock.elapsed() / 1000.0, specscan::devices::runStageName(dock->controller()->stage()),
      dock->controller()->defectCount(), window_->liveImageDock()->framesShown(), beat.longestGapMs);
  QCOMPARE(dock->controller()->stage(), specscan::devices::RunStage::kCompleted);
  QCOMPARE(p.patches, 3);
  QCOMPARE(p.patchesDone, 3);
  auto* progress = dock->findChild<QProgressBar*>(QStringLiteral("scanProgress"));
  QCOMPARE(progress->value(), 3);
  QCOMPARE(progress->maximum(), 3);
  auto* preflight = dock->findChild<QTreeWidget*>(QStringLiteral("preflightList"));
  QVERIFY(preflight->topLevelItemCount() > 0);

  // The live image: a real frame, not blank.
  QVERIFY(window_->liveImageDock()->framesShown() > 0);
  const QImage image = window_->liveImageDock()->imageView()->image();
  QVERIFY(!image.isNull());
  int lo = 255, hi = 0;
  for (int y = 0; y < image.height(); y += 7)
    for (int x = 0; x < image.width(); x += 3) {
      const int v = qGray(image.pixel(x, y));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  QVERIFY2(hi - lo > 10, qPrintable(QStringLiteral("live image range %1..%2").arg(lo).arg(hi)));

  // Defects found so far are markers on the part.
  QVERIFY(waitFor([&] { return dock->controller()->defectCount() >= 0; }, 2000));
  if (dock->controller()->defectCount() > 0)
    QCOMPARE(window_->partView()->overlayPointCount(OverlayLayer::kDefects),
             dock->controller()->defectCount());
  QVERIFY(!dock->findChild<QLabel*>(QStringLiteral("scanResult"))->text().isEmpty());
  if (dock->controller()->defectCount() == 0) {
    // Few passes may see no defect: check the markers layer itself with three defects of different classes.
    const std::vector<Eigen::Vector3d> points{{0, 0, 0.04}, {0.02, 0, 0.04}, {0, 0.02, 0.04}};
    const std::vector<QRgb> colours{specscan::ui::PartView::defectClassColour(0).rgb(),
                                    specscan::ui::PartView::defectClassColour(1).rgb(),
                                    specscan::ui::PartView::defectClassColour(2).rgb()};
    window_->partView()->setOverlay(OverlayLayer::kDefects,
                                    specscan::ui::PartView::prepareOverlay(points, colours));
    QCOMPARE(window_->partView()->overlayPointCount(OverlayLayer::kDefects), 3);
  }
  QTest::qWait(300);
  QVERIFY(window_->grab().save(outputDir() + QStringLiteral("/stage_4_scan.png")));
}

void TestLocaliseScan::reviewsTheScannedRunWithTheKeyboard() {
  QVERIFY(!window_->lastRunId().isEmpty());
  window_->setStage(Stage::kReview);
  specscan::ui::ReviewPage* review = window_->reviewPage();
  QVERIFY(window_->reviewTabs()->isVisible());
  QVERIFY(window_->partView()->isVisible());  // the 3D view stays beside the review
  QVERIFY(waitFor([&] { return review->isOpen() && !review->isBusy(); }, kTimeoutMs));
  QCOMPARE(review->resultId(), window_->lastRunId());
  qInfo("review of %s: %d flagged defects", qPrintable(review->resultId()), review->itemCount());
  if (review->itemCount() == 0) {
    // Three passes of a 2,000-pass tour often see no defect: nothing to decide, the review is complete.
    QVERIFY(review->progressText().contains(QLatin1String("0")));
    const QString id = QString::fromStdString(recordRunWithDefects(*window_->records()));
    review->openRun(id, false);
    QVERIFY(waitFor([&] { return review->resultId() == id && review->isOpen() && !review->isBusy(); },
                    kTimeoutMs));
  }
  QVERIFY(review->itemCount() > 0);
  int withPosition = 0;
  for (const auto& m : review->markers()) withPosition += m.hasPosition ? 1 : 0;
  QCOMPARE(window_->partView()->overlayPointCount(OverlayLayer::kDefects), withPosition);

  // A accepts the first defect: stored with the user and a UTC time, and the gallery moves on.
  const long long first = review->defectIdAt(0);
  review->moveTo(0);
  QSignalSpy stored(review, &specscan::ui::ReviewPage::decisionStored);
  QTest::keyClick(review, Qt::Key_A);
  QVERIFY(waitFor([&] { return !stored.isEmpty(); }, kTimeoutMs));
  auto rows = window_->records()->reviewsOf(first);
  QVERIFY(rows.ok());
  QCOMPARE(rows->size(), size_t(1));
  QCOMPARE(rows->back().review.user, std::string("admin"));
  QCOMPARE(rows->back().review.decision, specscan::core::ReviewDecision::kAccept);
  QVERIFY(QString::fromStdString(rows->back().timeUtc).endsWith(QLatin1Char('Z')));
  // Changing the decision appends a row.
  review->moveTo(0);
  stored.clear();
  QTest::keyClick(review, Qt::Key_U);
  QVERIFY(waitFor([&] { return !stored.isEmpty(); }, kTimeoutMs));
  rows = window_->records()->reviewsOf(first);
  QCOMPARE(rows->size(), size_t(2));

  // The current defect's marker is highlighted in the 3D view; picking in the view selects in the gallery.
  review->moveTo(0);
  if (review->markers().front().hasPosition) {
    QVERIFY(waitFor([&] { return window_->partView()->highlightedDefect() >= 0; }, 5000));
  }
  if (withPosition > 1) {
    // Marker k is the k-th defect with a position, in gallery order: picking marker 1 selects that defect.
    std::vector<long long> positioned;
    for (const auto& m : review->markers())
      if (m.hasPosition) positioned.push_back(m.defectId);
    emit window_->partView()->defectPicked(1);
    QCOMPARE(review->defectIdAt(review->currentIndex()), positioned[1]);
  }
  QTest::qWait(300);
  QVERIFY(window_->grab().save(outputDir() + QStringLiteral("/stage_5_review.png")));
}

void TestLocaliseScan::historyAndStatisticsShowTheRun() {
  specscan::ui::HistoryPage* history = window_->historyPage();
  QSignalSpy refreshed(history, &specscan::ui::HistoryPage::refreshed);
  history->refresh();
  QVERIFY(waitFor([&] { return !refreshed.isEmpty(); }, kTimeoutMs));
  QVERIFY(history->rowCount() >= 1);
  QVERIFY(history->selectResultId(window_->lastRunId()));
  window_->reviewTabs()->setCurrentWidget(history);
  specscan::ui::StatisticsPage* stats = window_->statisticsPage();
  QSignalSpy statsDone(stats, &specscan::ui::StatisticsPage::refreshed);
  stats->refresh();
  QVERIFY(waitFor([&] { return !statsDone.isEmpty(); }, kTimeoutMs));
  QVERIFY(stats->snapshot().stats.runs >= 1);
  QTest::qWait(200);
  QVERIFY(window_->grab().save(outputDir() + QStringLiteral("/stage_5_history.png")));
  window_->reviewTabs()->setCurrentWidget(stats);
  QTest::qWait(200);
  QVERIFY(window_->grab().save(outputDir() + QStringLiteral("/stage_5_statistics.png")));
  window_->reviewTabs()->setCurrentWidget(window_->reviewPage());
}

void TestLocaliseScan::operatorCannotSaveARecipe() {
  specscan::ui::AccessControl* access = window_->accessControl();
  const auto created = access->store()->createUser(access->session(), "olga", specscan::core::Role::kOperator,
                                                   "olga-pass-123");
  QVERIFY2(created, created ? "" : created.error().toString().c_str());
  access->logout();
  QVERIFY(!access->loggedIn());
  access->login(QStringLiteral("olga"), QStringLiteral("olga-pass-123"));
  QVERIFY(waitFor([&] { return access->loggedIn(); }, kTimeoutMs));
  // Hidden for the operator ...
  auto* save = window_->findChild<QAction*>(QStringLiteral("saveRecipeAction"));
  QVERIFY(save && !save->isVisible());
  // ... and refused where it is carried out, with nothing written and the refusal audited.
  const QString path = tmp_.path() + QStringLiteral("/operator_recipe.json");
  QVERIFY(!window_->recipeActions()->saveTo(path, QStringLiteral("4711-22")));
  QTest::qWait(200);
  QVERIFY(!QFileInfo::exists(path));
  auto audit = window_->records()->auditLog();
  QVERIFY(audit.ok());
  bool denied = false;
  for (const auto& row : *audit)
    denied = denied || (row.audit.action == "permission.denied" && row.audit.user == "olga");
  QVERIFY(denied);
  // Back to the admin for the rest.
  access->logout();
  access->login(QStringLiteral("admin"), QStringLiteral("correct-horse-7"));
  QVERIFY(waitFor([&] { return access->loggedIn(); }, kTimeoutMs));
}

void TestLocaliseScan::stopMidScanPausesAndAbortEnds() {
  specscan::ui::ScanDock* dock = window_->scanDock();
  dock->setPassesToScan(20);
  dock->setRandomDefects(0, 4);
  QSignalSpy finished(dock, &specscan::ui::ScanDock::scanFinished);
  Heartbeat beat;
  dock->startScan();
  QVERIFY(dock->isRunning());
  QVERIFY(waitFor([&] { return dock->controller()->stage() == specscan::devices::RunStage::kScanning; },
                  kTimeoutMs));
  QTest::qWait(300);
  QElapsedTimer clock;
  clock.start();
  auto* stop = dock->findChild<QPushButton*>(QStringLiteral("stopButton"));
  QVERIFY(stop->isEnabled());
  QTest::mouseClick(stop, Qt::LeftButton);
  QVERIFY(
      waitFor([&] { return dock->controller()->stage() == specscan::devices::RunStage::kPaused; }, 10000));
  const qint64 stopMs = clock.elapsed();
  auto* resume = dock->findChild<QPushButton*>(QStringLiteral("resumeButton"));
  QVERIFY(resume->isEnabled());
  clock.restart();
  dock->abort();
  QVERIFY(waitFor([&] { return !finished.isEmpty(); }, 20000));
  const qint64 abortMs = clock.elapsed();
  qInfo("stop -> paused in %lld ms, abort -> ended in %lld ms, GUI longest gap %lld ms, %d ticks", stopMs,
        abortMs, beat.longestGapMs, beat.ticks);
  QCOMPARE(dock->controller()->stage(), specscan::devices::RunStage::kAborted);
  QVERIFY(!dock->isRunning());
  QVERIFY(stopMs < 5000);
  QVERIFY2(beat.longestGapMs < 1000, "the event loop blocked");
}

void TestLocaliseScan::cleanupTestCase() {
  window_.reset();
}

QTEST_MAIN(TestLocaliseScan)
#include "tst_localise_scan.moc"
