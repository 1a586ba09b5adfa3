#include "ui/scan/scan_dock.h"

#include "core/records/record_store.h"

#include <QDateTime>
#include <QDir>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>

#include "core/common/log.h"
#include "core/inspection/defect_detector.h"
#include "core/records/recipe.h"
#include "ui/scan/line_image_view.h"
#include "ui/views/part_view.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

constexpr int kSimulatedDefaultPasses = 20;

QString duration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return QStringLiteral("—");
  const qint64 s = static_cast<qint64>(std::llround(seconds));
  return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

QString stageName(devices::RunStage stage) {
  switch (stage) {
    case devices::RunStage::kIdle:
      return ScanDock::tr("Idle");
    case devices::RunStage::kPreflight:
      return ScanDock::tr("Preflight");
    case devices::RunStage::kLocalise:
      return ScanDock::tr("Localising");
    case devices::RunStage::kScanning:
      return ScanDock::tr("Scanning");
    case devices::RunStage::kPaused:
      return ScanDock::tr("Paused");
    case devices::RunStage::kReconnecting:
      return ScanDock::tr("Reconnecting");
    case devices::RunStage::kFinishing:
      return ScanDock::tr("Finishing");
    case devices::RunStage::kCompleted:
      return ScanDock::tr("Completed");
    case devices::RunStage::kAborted:
      return ScanDock::tr("Aborted");
    case devices::RunStage::kFailed:
      return ScanDock::tr("Failed");
  }
  return QString();
}

}  // namespace

QString defaultRecordsDatabase() {
  return QString::fromStdString(core::defaultRecordsPath());
}

ScanDock::ScanDock(PartView* view, LiveImageDock* live, QWidget* parent)
    : QDockWidget(parent), view_(view), live_(live), storePath_(defaultRecordsDatabase()) {
  setObjectName(QStringLiteral("scanDock"));
  setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
              QDockWidget::DockWidgetClosable);
  controller_ = new ScanController(this);
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  availability_ = new QLabel(body);
  availability_->setObjectName(QStringLiteral("scanAvailability"));
  availability_->setWordWrap(true);
  layout->addWidget(availability_);

  setupGroup_ = new QGroupBox(body);
  setupForm_ = new QFormLayout(setupGroup_);
  passes_ = new QSpinBox(setupGroup_);
  passes_->setObjectName(QStringLiteral("passesToScan"));
  passes_->setRange(0, 100000);
  passes_->setValue(0);
  defects_ = new QSpinBox(setupGroup_);
  defects_->setObjectName(QStringLiteral("randomDefects"));
  defects_->setRange(0, 200);
  defects_->setValue(6);
  seed_ = new QSpinBox(setupGroup_);
  seed_->setObjectName(QStringLiteral("scanSeed"));
  seed_->setRange(1, 999999);
  seed_->setValue(1);
  serial_ = new QLineEdit(setupGroup_);
  serial_->setObjectName(QStringLiteral("scanSerial"));
  serial_->setMaxLength(64);
  lot_ = new QLineEdit(setupGroup_);
  lot_->setObjectName(QStringLiteral("scanLot"));
  lot_->setMaxLength(64);
  dbValue_ = new QLabel(setupGroup_);
  dbValue_->setObjectName(QStringLiteral("recordsDatabase"));
  dbValue_->setWordWrap(true);
  dbValue_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  setupForm_->addRow(new QLabel(setupGroup_), serial_);
  setupForm_->addRow(new QLabel(setupGroup_), lot_);
  setupForm_->addRow(new QLabel(setupGroup_), passes_);
  setupForm_->addRow(new QLabel(setupGroup_), defects_);
  setupForm_->addRow(new QLabel(setupGroup_), seed_);
  setupForm_->addRow(new QLabel(setupGroup_), dbValue_);
  layout->addWidget(setupGroup_);
  connect(passes_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] { passesTouched_ = true; });

  auto* row1 = new QHBoxLayout();
  scanButton_ = new QPushButton(body);
  scanButton_->setObjectName(QStringLiteral("scanButton"));
  scanButton_->setDefault(true);
  pauseButton_ = new QPushButton(body);
  pauseButton_->setObjectName(QStringLiteral("pauseButton"));
  resumeButton_ = new QPushButton(body);
  resumeButton_->setObjectName(QStringLiteral("resumeButton"));
  row1->addWidget(scanButton_, 1);
  row1->addWidget(pauseButton_);
  row1->addWidget(resumeButton_);
  layout->addLayout(row1);
  // Stop and Abort on rows of their own: the long Stop label must never be cut, and the dock stays narrow.
  stopButton_ = new QPushButton(body);
  stopButton_->setObjectName(QStringLiteral("stopButton"));
  stopButton_->setStyleSheet(QStringLiteral("QPushButton:enabled { color: #b71c1c; font-weight: bold; }"));
  abortButton_ = new QPushButton(body);
  abortButton_->setObjectName(QStringLiteral("abortButton"));
  layout->addWidget(stopButton_);
  layout->addWidget(abortButton_);

  preflightGroup_ = new QGroupBox(body);
  auto* pfLayout = new QVBoxLayout(preflightGroup_);
  preflight_ = new QTreeWidget(preflightGroup_);
  preflight_->setObjectName(QStringLiteral("preflightList"));
  preflight_->setColumnCount(2);
  preflight_->setRootIsDecorated(false);
  preflight_->setWordWrap(true);
  preflight_->header()->setStretchLastSection(true);
  preflight_->setMinimumHeight(120);
  pfLayout->addWidget(preflight_);
  layout->addWidget(preflightGroup_);

  progressGroup_ = new QGroupBox(body);
  auto* prLayout = new QVBoxLayout(progressGroup_);
  progress_ = new QProgressBar(progressGroup_);
  progress_->setObjectName(QStringLiteral("scanProgress"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  stageValue_ = new QLabel(progressGroup_);
  stageValue_->setObjectName(QStringLiteral("scanStage"));
  timesValue_ = new QLabel(progressGroup_);
  timesValue_->setObjectName(QStringLiteral("scanTimes"));
  timesValue_->setWordWrap(true);
  prLayout->addWidget(progress_);
  prLayout->addWidget(stageValue_);
  prLayout->addWidget(timesValue_);
  layout->addWidget(progressGroup_);

  fault_ = new QLabel(body);
  fault_->setObjectName(QStringLiteral("scanFault"));
  fault_->setWordWrap(true);
  fault_->setTextFormat(Qt::RichText);
  fault_->setStyleSheet(QStringLiteral(
      "QLabel { border: 2px solid #c62828; border-radius: 4px; padding: 6px; background: #fdecea; }"));
  fault_->setVisible(false);
  layout->addWidget(fault_);
  result_ = new QLabel(body);
  result_->setObjectName(QStringLiteral("scanResult"));
  result_->setWordWrap(true);
  result_->setTextFormat(Qt::RichText);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(result_);
  layout->addStretch(1);
  setWidget(body);

  connect(scanButton_, &QPushButton::clicked, this, &ScanDock::startScan);
  connect(pauseButton_, &QPushButton::clicked, this, &ScanDock::pause);
  connect(resumeButton_, &QPushButton::clicked, this, &ScanDock::resume);
  connect(stopButton_, &QPushButton::clicked, this, &ScanDock::stop);
  connect(abortButton_, &QPushButton::clicked, this, &ScanDock::abort);
  connect(controller_, &ScanController::preflightReady, this, &ScanDock::showPreflight);
  connect(controller_, &ScanController::progressChanged, this, &ScanDock::showProgress);
  connect(controller_, &ScanController::eventReported, this, &ScanDock::showEvent);
  connect(controller_, &ScanController::finished, this, &ScanDock::showOutcome);
  connect(controller_, &ScanController::liveFrameReady, this,
          [this](std::shared_ptr<const LiveFrame> f) { live_->showFrame(std::move(f)); });
  connect(controller_, &ScanController::defectsUpdated, this,
          [this](std::shared_ptr<const PartView::PreparedOverlay> markers, int) {
            view_->setOverlay(OverlayLayer::kDefects, std::move(markers));
          });
  connect(controller_, &ScanController::failed, this, [this](const QString& message) {
    fault_->setText(QStringLiteral("<b>%1</b><br>%2<br><i>%3</i>")
                        .arg(tr("The scan could not start"), message.toHtmlEscaped(),
                             tr("Fix the failed preflight items (see the list and what to do), then press "
                                "Scan again.")));
    fault_->setVisible(true);
    stageValue_->setText(stageName(devices::RunStage::kFailed));
    updateButtons();
    emit scanFinished();
  });
  connect(controller_, &ScanController::resumeFailed, this, [this](const QString& message) {
    fault_->setText(QStringLiteral("<b>%1</b><br>%2<br><i>%3</i>")
                        .arg(tr("Cannot resume yet"), message.toHtmlEscaped(),
                             tr("Clear the stop in the Devices dock (Unlock), then press Resume.")));
    fault_->setVisible(true);
  });
  retranslateUi();
  updateButtons();
}

ScanDock::~ScanDock() = default;

void ScanDock::setCell(const core::CellDescription& cell) {
  cell_ = cell;
}

void ScanDock::setDevices(const CellDevices& devices) {
  devices_ = devices;
  const bool sim = static_cast<bool>(devices_.simulation.scanCell);
  for (QWidget* field : {static_cast<QWidget*>(defects_), static_cast<QWidget*>(seed_)}) {
    field->setVisible(sim);
    if (QWidget* label = setupForm_->labelForField(field)) label->setVisible(sim);
  }
  if (!passesTouched_) {
    passes_->setValue(sim ? kSimulatedDefaultPasses : 0);
    passesTouched_ = false;
  }
  retranslateUi();  // the serial's placeholder depends on the cell
}

void ScanDock::setPart(std::shared_ptr<const core::Mesh> mesh, const QString& source) {
  mesh_ = std::move(mesh);
  source_ = source;
  if (!isRunning()) view_->setOverlay(OverlayLayer::kDefects, nullptr);
  updateButtons();
}

void ScanDock::setPlan(std::shared_ptr<const core::ScanPlan> plan, const core::PlanParams& params,
                       bool stale) {
  plan_ = std::move(plan);
  planParams_ = params;
  planStale_ = stale;
  updateButtons();
}

void ScanDock::setAcceptedPose(const std::optional<devices::PartPose>& pose) {
  pose_ = pose;
  updateButtons();
}

void ScanDock::setStorePath(const QString& path) {
  storePath_ = path;
  dbValue_->setText(QDir::toNativeSeparators(storePath_));
}

void ScanDock::setPassesToScan(int passes) {
  passes_->setValue(passes);
}

int ScanDock::passesToScan() const {
  return passes_->value();
}

void ScanDock::setRandomDefects(int count, int seed) {
  defects_->setValue(count);
  seed_->setValue(seed);
}

bool ScanDock::isRunning() const {
  return controller_->isRunning();
}

QString ScanDock::unavailableReason() const {
  if (!mesh_) return tr("Load a part first (Part stage).");
  if (!plan_) return tr("Plan the part first (Plan stage).");
  if (planStale_) return tr("The plan is out of date: plan again (Plan stage).");
  if (!pose_) return tr("Localise the part and accept its pose first (Localise stage).");
  if (!devices_.robot) return tr("No robot is configured for this cell.");
  if (!devices_.lineCamera && !devices_.simulation.scanCell) return tr("No line camera is configured.");
  return QString();
}

void ScanDock::setSerial(const QString& serial, const QString& lot) {
  serial_->setText(serial);
  lot_->setText(lot);
}

QString ScanDock::serial() const {
  return serial_->text().trimmed();
}

void ScanDock::showRefusal(const QString& title, const QString& message) {
  fault_->setText(QStringLiteral("<b>%1</b><br>%2").arg(title, message.toHtmlEscaped()));
  fault_->setVisible(true);
}

void ScanDock::startScan() {
  if (isRunning() || !unavailableReason().isEmpty()) return;
  const bool simulated = static_cast<bool>(devices_.simulation.scanCell);
  QString serial = serial_->text().trimmed();
  if (serial.isEmpty() && !simulated) {
    showRefusal(tr("Enter the part's serial number"),
                tr("Every record is filed under the serial number of the part on the table."));
    serial_->setFocus();
    return;
  }
  if (serial.isEmpty())
    serial = QStringLiteral("SIM-%1").arg(
        QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")));
  if (const auto allowed =
          checkAccess(access_, core::Permission::kRunScan, tr("start a scan of %1").arg(serial));
      !allowed) {
    showRefusal(tr("Scan refused"), QString::fromStdString(allowed.error().message));
    return;
  }
  core::Recipe recipe;
  if (recipe_) {
    recipe = *recipe_;
  } else {
    recipe.partNumber = source_.toStdString();
    recipe.cad.reference = source_.toStdString();
    recipe.detection =
        core::detectorPreset(core::DetectorPreset::kDarkField, core::DetectorStrategy::kDefault);
    recipe.camera.exposureS = 100e-6;  // the simulator's reference exposure
  }
  recipe.plan = planParams_;  // the plan being scanned was made with the Plan dock's parameters
  if (auto v = core::validateRecipe(recipe); !v) {
    fault_->setText(QStringLiteral("<b>%1</b><br>%2")
                        .arg(tr("The scan settings are not valid"),
                             QString::fromStdString(v.error().message).toHtmlEscaped()));
    fault_->setVisible(true);
    return;
  }
  ScanRequest request;
  request.recipe = recipe;
  request.part = mesh_;
  request.plan = plan_;
  request.cell = cell_;
  request.pose = *pose_;
  request.storePath = storePath_;
  request.maxPatches = passes_->value();
  request.serial = serial.toStdString();
  request.lot = lot_->text().trimmed().toStdString();
  request.operatorName = operator_.toStdString();
  request.simulated = simulated;
  if (devices_.simulation.scanCell) {
    SimScanRequest sim;
    sim.part = mesh_;
    sim.optics = planParams_.patches.optics;
    sim.randomDefects = defects_->value();
    sim.seed = static_cast<uint64_t>(seed_->value());
    auto factory = devices_.simulation.scanCell;
    request.makeCell = [factory, sim] { return factory(sim); };
  } else {
    const CellDevices d = devices_;
    request.makeCell = [d]() -> core::Result<ScanCell> {
      ScanCell cell;
      cell.devices = {d.robot, d.lineCamera, d.strobe, d.depthCamera};
      return cell;
    };
  }
  const int planned = static_cast<int>(plan_->tour.order.size());
  const int n = request.maxPatches > 0 ? std::min(request.maxPatches, planned) : planned;
  core::logInfo("scan started: " + std::to_string(n) + " of " + std::to_string(planned) +
                " passes, records " + storePath_.toStdString());
  preflight_->clear();
  fault_->setVisible(false);
  result_->clear();
  progress_->setRange(0, std::max(1, n));
  progress_->setValue(0);
  progress_->setFormat(tr("%v of %m patches"));
  stageValue_->setText(stageName(devices::RunStage::kPreflight));
  timesValue_->clear();
  view_->setOverlay(OverlayLayer::kDefects, nullptr);
  controller_->start(std::move(request));
  updateButtons();
  emit scanStarted();
}

void ScanDock::pause() {
  controller_->pause();
}

void ScanDock::resume() {
  fault_->setVisible(false);
  controller_->resume();
}

void ScanDock::stop() {
  core::logInfo("scan: stop requested (motion halts, the run pauses)");
  controller_->stop();
}

void ScanDock::abort() {
  core::logInfo("scan: abort requested");
  controller_->abort();
}

void ScanDock::showPreflight(const std::vector<devices::PreflightItem>& items) {
  preflight_->clear();
  int failed = 0;
  for (const devices::PreflightItem& item : items) {
    auto* row = new QTreeWidgetItem(preflight_);
    row->setText(0, QString::fromStdString(item.check));
    if (item.ok) {
      row->setText(1, tr("OK"));
      row->setForeground(1, QColor(46, 125, 50));
    } else {
      ++failed;
      row->setText(1, QString::fromStdString(item.message) + QStringLiteral("\n") +
                          tr("What to do: %1").arg(QString::fromStdString(item.action)));
      row->setForeground(0, QColor(198, 40, 40));
      row->setForeground(1, QColor(198, 40, 40));
      row->setToolTip(1, row->text(1));
    }
  }
  preflightGroup_->setTitle(failed == 0
                                ? tr("Preflight: all %1 checks passed").arg(items.size())
                                : tr("Preflight: %1 of %2 checks failed").arg(failed).arg(items.size()));
  preflight_->resizeColumnToContents(0);
}

void ScanDock::showProgress(const devices::RunProgress& p) {
  const QLocale l;
  if (p.patches > 0) progress_->setRange(0, p.patches);
  progress_->setValue(std::min(p.patchesDone, std::max(1, p.patches)));
  progress_->setFormat(tr("%1 of %2 patches").arg(p.patchesDone).arg(p.patches));
  stageValue_->setText(p.stage == devices::RunStage::kScanning && p.patches > 0
                           ? tr("%1: patch %2 of %3").arg(stageName(p.stage)).arg(p.patch + 1).arg(p.patches)
                           : stageName(p.stage));
  const double cycle = p.patchesDone > 0 && p.scanS > 0 ? p.scanS / p.patchesDone : 0.0;
  timesValue_->setText(tr("Elapsed %1, remaining about %2, %3 s per patch")
                           .arg(duration(p.elapsedS), duration(p.etaS),
                                cycle > 0 ? l.toString(cycle, 'f', 1) : QStringLiteral("—")));
  if (p.stage != devices::RunStage::kPaused && p.stage != devices::RunStage::kReconnecting &&
      fault_->isVisible() && p.stage == devices::RunStage::kScanning)
    fault_->setVisible(false);
  updateButtons();
}

void ScanDock::showEvent(const devices::RunEvent& e) {
  const QString message = QString::fromStdString(e.message);
  if (e.level >= core::EventLevel::kWarning) core::logWarning("scan: " + e.kind + ": " + e.message);
  QString cause, next;
  if (e.kind == "protective_stop") {
    cause = tr("Protective stop");
    next =
        tr("The run is paused. Make the cell safe, clear the stop in the Devices dock (Unlock), then "
           "press Resume. The interrupted patch is scanned again.");
  } else if (e.kind == "disconnect") {
    cause = tr("Device lost");
    next =
        tr("The run tries to reconnect. Check the device's cable and power; press Resume when it is back, "
           "or Abort to end the run (the record is kept as partial).");
  } else if (e.kind == "stop") {
    cause = tr("Stopped by the operator");
    next =
        tr("Motion is halted and the run is paused. Press Resume to scan the interrupted patch again, or "
           "Abort to end the run.");
  } else if (e.kind == "patch_failed") {
    cause = tr("Patch failed");
    next =
        tr("The patch stays without results and the record becomes partial. Check the line camera and the "
           "light; the run goes on with the next patch.");
  } else if (e.kind == "error") {
    cause = tr("Error");
    next = tr("Fix the cause named above and start a new scan.");
  } else {
    return;
  }
  fault_->setText(QStringLiteral("<b>%1</b><br>%2<br><i>%3</i>").arg(cause, message.toHtmlEscaped(), next));
  fault_->setVisible(true);
}

void ScanDock::showOutcome(const devices::RunOutcome& o) {
  const QLocale l;
  stageValue_->setText(stageName(o.stage));
  const bool done = o.stage == devices::RunStage::kCompleted;
  const QString verdict = QString::fromLatin1(core::verdictName(o.verdict));
  result_->setText(tr("<b>%1</b>: verdict %2, %3 of %4 patches done (%5 failed), %6 defects, %7 s<br>"
                      "Record %8 in %9")
                       .arg(stageName(o.stage), verdict)
                       .arg(o.patchesDone)
                       .arg(o.patches)
                       .arg(o.patchesFailed)
                       .arg(o.defects)
                       .arg(l.toString(o.cycleTimeS, 'f', 1))
                       .arg(QString::fromStdString(o.resultId), QDir::toNativeSeparators(storePath_)));
  if (!done && o.error) {
    fault_->setText(QStringLiteral("<b>%1</b><br>%2")
                        .arg(stageName(o.stage), QString::fromStdString(o.error->message).toHtmlEscaped()));
    fault_->setVisible(true);
  }
  core::logInfo("scan " + std::string(devices::runStageName(o.stage)) + ": verdict " +
                core::verdictName(o.verdict) + ", " + std::to_string(o.defects) + " defects, record " +
                o.resultId);
  updateButtons();
  emit scanFinished();
  if (!o.resultId.empty()) emit runRecorded(QString::fromStdString(o.resultId));
}

void ScanDock::updateButtons() {
  const bool running = isRunning();
  const QString reason = unavailableReason();
  const devices::RunStage s = controller_->stage();
  const bool paused = running && s == devices::RunStage::kPaused;
  scanButton_->setEnabled(!running && reason.isEmpty());
  pauseButton_->setEnabled(running && !paused);
  resumeButton_->setEnabled(paused);
  stopButton_->setEnabled(running && !paused);
  abortButton_->setEnabled(running);
  serial_->setEnabled(!running);
  lot_->setEnabled(!running);
  passes_->setEnabled(!running);
  defects_->setEnabled(!running);
  seed_->setEnabled(!running);
  availability_->setVisible(!reason.isEmpty() && !running);
  availability_->setText(reason);
}

void ScanDock::retranslateUi() {
  setWindowTitle(tr("Scan"));
  setupGroup_->setTitle(tr("Run"));
  const QString labels[6] = {tr("Serial number"),  tr("Lot"),  tr("Passes to scan"),
                             tr("Random defects"), tr("Seed"), tr("Records")};
  QWidget* fields[6] = {serial_, lot_, passes_, defects_, seed_, dbValue_};
  for (int i = 0; i < 6; ++i)
    if (auto* label = qobject_cast<QLabel*>(setupForm_->labelForField(fields[i]))) label->setText(labels[i]);
  serial_->setPlaceholderText(static_cast<bool>(devices_.simulation.scanCell) ? tr("SIM-<time> if empty")
                                                                              : tr("required"));
  serial_->setToolTip(tr("The serial number of the part on the table; the record is filed under it."));
  lot_->setToolTip(tr("The production lot of the part (optional)."));
  passes_->setSpecialValueText(tr("All"));
  passes_->setToolTip(tr("Scan only the first passes of the tour (a partial record). 0 scans all of them."));
  defects_->setToolTip(tr("Simulated cell: defects placed at random on the simulated part."));
  dbValue_->setText(QDir::toNativeSeparators(storePath_));
  scanButton_->setText(tr("Scan"));
  pauseButton_->setText(tr("Pause"));
  pauseButton_->setToolTip(tr("Pause after the current patch."));
  resumeButton_->setText(tr("Resume"));
  stopButton_->setText(tr("Stop (not an emergency stop)"));
  stopButton_->setToolTip(
      tr("Halts the robot's motion and pauses the run. For danger use the emergency stop "
         "button of the cell."));
  abortButton_->setText(tr("Abort"));
  abortButton_->setToolTip(tr("End the run; the record is closed as aborted (partial)."));
  preflightGroup_->setTitle(tr("Preflight"));
  preflight_->setHeaderLabels({tr("Check"), tr("Result")});
  progressGroup_->setTitle(tr("Progress"));
  if (controller_->stage() == devices::RunStage::kIdle)
    stageValue_->setText(stageName(devices::RunStage::kIdle));
  updateButtons();
}

void ScanDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDockWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
