#include "ui/localise/localise_dock.h"

#include <QCheckBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QShortcut>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>

#include "core/common/log.h"
#include "ui/views/part_view.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

double yawDeg(const Eigen::Isometry3d& T) {
  return std::atan2(T.linear()(1, 0), T.linear()(0, 0)) * kRadToDeg;
}

}  // namespace

LocaliseDock::LocaliseDock(PartView* view, QWidget* parent)
    : QDockWidget(parent), view_(view), channel_(std::make_shared<PostChannel<LocaliseDock>>(this)) {
  setObjectName(QStringLiteral("localiseDock"));
  setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
              QDockWidget::DockWidgetClosable);
  job_ = new LocaliseJob(this);
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);

  simGroup_ = new QGroupBox(body);
  auto* simLayout = new QHBoxLayout(simGroup_);
  seedLabel_ = new QLabel(simGroup_);
  seed_ = new QSpinBox(simGroup_);
  seed_->setObjectName(QStringLiteral("placeSeed"));
  seed_->setRange(1, 999999);
  seed_->setValue(1);
  placeButton_ = new QPushButton(simGroup_);
  placeButton_->setObjectName(QStringLiteral("placePartButton"));
  simLayout->addWidget(seedLabel_);
  simLayout->addWidget(seed_);
  simLayout->addWidget(placeButton_, 1);
  placedLabel_ = new QLabel(simGroup_);
  placedLabel_->setObjectName(QStringLiteral("placedLabel"));
  placedLabel_->setWordWrap(true);
  layout->addWidget(simGroup_);
  layout->addWidget(placedLabel_);

  auto* buttons = new QHBoxLayout();
  captureButton_ = new QPushButton(body);
  captureButton_->setObjectName(QStringLiteral("captureButton"));
  localiseButton_ = new QPushButton(body);
  localiseButton_->setObjectName(QStringLiteral("localiseButton"));
  localiseButton_->setDefault(true);
  cancelButton_ = new QPushButton(body);
  cancelButton_->setObjectName(QStringLiteral("localiseCancelButton"));
  buttons->addWidget(captureButton_);
  buttons->addWidget(localiseButton_);
  buttons->addWidget(cancelButton_);
  layout->addLayout(buttons);
  progress_ = new QProgressBar(body);
  progress_->setObjectName(QStringLiteral("localiseProgress"));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(true);
  progress_->setVisible(false);
  layout->addWidget(progress_);

  verdict_ = new QLabel(body);
  verdict_->setObjectName(QStringLiteral("localiseVerdict"));
  verdict_->setTextFormat(Qt::RichText);
  verdict_->setWordWrap(true);
  layout->addWidget(verdict_);
  nextStep_ = new QLabel(body);
  nextStep_->setObjectName(QStringLiteral("localiseNextStep"));
  nextStep_->setWordWrap(true);
  layout->addWidget(nextStep_);

  resultGroup_ = new QGroupBox(body);
  resultForm_ = new QFormLayout(resultGroup_);
  auto value = [this](const char* name) {
    auto* l = new QLabel(resultGroup_);
    l->setObjectName(QLatin1String(name));
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    l->setWordWrap(true);
    resultForm_->addRow(new QLabel(resultGroup_), l);
    return l;
  };
  poseValue_ = value("localisePose");
  offsetValue_ = value("localiseOffset");
  rmsValue_ = value("localiseRms");
  boundaryValue_ = value("localiseBoundary");
  fitValue_ = value("localiseFit");
  planeValue_ = value("localisePlane");
  cloudValue_ = value("localiseCloud");
  layout->addWidget(resultGroup_);

  layersGroup_ = new QGroupBox(body);
  auto* layersLayout = new QVBoxLayout(layersGroup_);
  for (int i = 0; i < 4; ++i) {
    layerBoxes_[i] = new QCheckBox(layersGroup_);
    layerBoxes_[i]->setChecked(true);
    connect(layerBoxes_[i], &QCheckBox::toggled, this, &LocaliseDock::applyOverlayVisibility);
    layersLayout->addWidget(layerBoxes_[i]);
  }
  layout->addWidget(layersGroup_);

  confirmSymmetric_ = new QCheckBox(body);
  confirmSymmetric_->setObjectName(QStringLiteral("confirmSymmetric"));
  layout->addWidget(confirmSymmetric_);
  acceptButton_ = new QPushButton(body);
  acceptButton_->setObjectName(QStringLiteral("acceptPoseButton"));
  layout->addWidget(acceptButton_);
  acceptedLabel_ = new QLabel(body);
  acceptedLabel_->setObjectName(QStringLiteral("acceptedLabel"));
  acceptedLabel_->setWordWrap(true);
  layout->addWidget(acceptedLabel_);
  layout->addStretch(1);
  // Narrow screens (1280 px): the dock may be narrower than its longest check box; the area scrolls.
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(body);
  scroll->setMinimumWidth(260);
  setWidget(scroll);

  auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), body);
  esc->setContext(Qt::WidgetWithChildrenShortcut);
  connect(esc, &QShortcut::activated, this, &LocaliseDock::cancel);
  connect(placeButton_, &QPushButton::clicked, this,
          [this] { placePart(static_cast<quint64>(seed_->value())); });
  connect(captureButton_, &QPushButton::clicked, this, &LocaliseDock::capture);
  connect(localiseButton_, &QPushButton::clicked, this, &LocaliseDock::localise);
  connect(cancelButton_, &QPushButton::clicked, this, &LocaliseDock::cancel);
  connect(acceptButton_, &QPushButton::clicked, this, &LocaliseDock::accept);
  connect(confirmSymmetric_, &QCheckBox::toggled, this, &LocaliseDock::updateButtons);
  connect(job_, &LocaliseJob::started, this, [this] {
    progress_->setValue(0);
    progress_->setVisible(true);
    updateButtons();
  });
  connect(job_, &LocaliseJob::progressChanged, this, [this](double fraction, const QString& stage) {
    progress_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000.0)));
    progress_->setFormat(QStringLiteral("%1 — %p%").arg(stage));
  });
  connect(job_, &LocaliseJob::finished, this, &LocaliseDock::onFinished);
  connect(job_, &LocaliseJob::failed, this, [this](const core::Error& error) {
    progress_->setVisible(false);
    core::logWarning("localisation failed: " + error.toString());
    verdict_->setText(QStringLiteral("<b style='color:#c62828'>%1</b>").arg(tr("Localisation failed")));
    nextStep_->setText(QString::fromStdString(error.message));
    updateButtons();
    emit localiseFailed(QString::fromStdString(error.toString()));
  });
  connect(job_, &LocaliseJob::cancelled, this, [this] {
    progress_->setVisible(false);
    core::logInfo("localisation cancelled");
    nextStep_->setText(tr("Cancelled."));
    updateButtons();
  });
  retranslateUi();
  showOutcome();
  updateButtons();
}

LocaliseDock::~LocaliseDock() {
  channel_->detach();
}

void LocaliseDock::setCell(const core::CellDescription& cell) {
  cell_ = cell;
}

void LocaliseDock::setDevices(const CellDevices& devices) {
  devices_ = devices;
  simGroup_->setVisible(static_cast<bool>(devices_.simulation.placePart));
  placedLabel_->setVisible(static_cast<bool>(devices_.simulation.placePart));
  updateButtons();
}

void LocaliseDock::setPart(std::shared_ptr<const core::Mesh> mesh, const QString& source) {
  job_->cancel();
  mesh_ = std::move(mesh);
  source_ = source;
  outcome_.reset();
  for (OverlayLayer l : {OverlayLayer::kDepthCloud, OverlayLayer::kTablePlane, OverlayLayer::kBoundaryBefore,
                         OverlayLayer::kBoundaryAfter})
    view_->setOverlay(l, nullptr);
  dropAccepted();
  showOutcome();
  updateButtons();
}

void LocaliseDock::setOverlaysShown(bool shown) {
  overlaysShown_ = shown;
  applyOverlayVisibility();
}

void LocaliseDock::applyOverlayVisibility() {
  const OverlayLayer layers[4] = {OverlayLayer::kDepthCloud, OverlayLayer::kTablePlane,
                                  OverlayLayer::kBoundaryBefore, OverlayLayer::kBoundaryAfter};
  for (int i = 0; i < 4; ++i)
    view_->setOverlayVisible(layers[i], overlaysShown_ && layerBoxes_[i]->isChecked());
}

bool LocaliseDock::isRunning() const {
  return job_->isRunning() || placing_;
}

void LocaliseDock::capture() {
  if (!devices_.depthCamera || isRunning()) return;
  lastWasLocalise_ = false;
  core::logInfo("capturing a depth frame");
  job_->start(devices_.depthCamera, nullptr, mesh_, cell_, false, static_cast<uint64_t>(seed_->value()));
}

void LocaliseDock::localise() {
  if (!mesh_ || isRunning()) return;
  if (!devices_.depthCamera && !(outcome_ && outcome_->cloud)) return;
  lastWasLocalise_ = true;
  core::logInfo("localising " + source_.toStdString());
  // A fresh frame when the camera is there (the part may have moved since the last capture).
  job_->start(devices_.depthCamera, devices_.depthCamera ? nullptr : outcome_->cloud, mesh_, cell_, true,
              static_cast<uint64_t>(seed_->value()));
}

void LocaliseDock::cancel() {
  if (job_->isRunning()) {
    core::logInfo("cancel requested for localisation");
    job_->cancel();
  }
}

void LocaliseDock::placePart(quint64 seed) {
  if (!devices_.simulation.placePart || isRunning()) return;
  placing_ = true;
  updateButtons();
  auto place = devices_.simulation.placePart;
  auto channel = channel_;
  (void)QtConcurrent::run([place, channel, seed] {
    core::Result<Eigen::Isometry3d> r = place(seed);
    channel->post([r](LocaliseDock* dock) {
      dock->placing_ = false;
      if (r) {
        dock->placed_ = r.value();
        const Eigen::Isometry3d& n = dock->cell_.T_base_part;
        const QLocale l;
        const Eigen::Vector3d d = (r.value().translation() - n.translation()) * 1000.0;
        dock->placedLabel_->setText(tr("Part placed at Δx %1 mm, Δy %2 mm, Δyaw %3° from nominal (the "
                                       "localisation should find this).")
                                        .arg(l.toString(d.x(), 'f', 1), l.toString(d.y(), 'f', 1),
                                             l.toString(yawDeg(r.value()) - yawDeg(n), 'f', 2)));
        core::logInfo("simulated part placed at an offset of " + std::to_string(d.x()) + ", " +
                      std::to_string(d.y()) + " mm");
        dock->dropAccepted();
        emit dock->partPlaced();
      } else {
        dock->placedLabel_->setText(QString::fromStdString(r.error().message));
      }
      dock->updateButtons();
    });
  });
}

void LocaliseDock::accept() {
  if (!acceptButton_->isEnabled() || !outcome_ || !outcome_->localised) return;
  accepted_ = outcome_->localisation.T_base_part;
  const QLocale l;
  const Eigen::Vector3d t = accepted_->translation() * 1000.0;
  acceptedLabel_->setText(
      QStringLiteral("<b style='color:#2e7d32'>%1</b>")
          .arg(tr("Accepted for the scan: x %1, y %2, z %3 mm, yaw %4°")
                   .arg(l.toString(t.x(), 'f', 1), l.toString(t.y(), 'f', 1), l.toString(t.z(), 'f', 1),
                        l.toString(yawDeg(*accepted_), 'f', 2))));
  core::logInfo("localised pose accepted for the scan");
  updateButtons();
  emit acceptedPoseChanged();
}

std::optional<devices::PartPose> LocaliseDock::acceptedPartPose() const {
  if (!accepted_ || !outcome_ || !outcome_->localised) return std::nullopt;
  devices::PartPose pose;
  pose.T_base_part = *accepted_;
  pose.rmsM = outcome_->localisation.rmsM;
  pose.verdict = core::localiseVerdictName(outcome_->localisation.verdict);
  pose.unobservable = outcome_->localisation.unobservable;
  pose.message = outcome_->localisation.message;
  return pose;
}

void LocaliseDock::dropAccepted() {
  const bool had = accepted_.has_value();
  accepted_.reset();
  acceptedLabel_->setText(tr("No pose accepted yet: the scan needs an accepted pose."));
  if (had) emit acceptedPoseChanged();
}

void LocaliseDock::onFinished(std::shared_ptr<const LocaliseOutcome> outcome) {
  progress_->setVisible(false);
  outcome_ = std::move(outcome);
  confirmSymmetric_->setChecked(false);
  view_->setOverlay(OverlayLayer::kDepthCloud, outcome_->cloudOverlay);
  view_->setOverlay(OverlayLayer::kTablePlane, outcome_->planeOverlay);
  view_->setOverlay(OverlayLayer::kBoundaryBefore, outcome_->beforeOverlay);
  view_->setOverlay(OverlayLayer::kBoundaryAfter, outcome_->afterOverlay);
  if (outcome_->localised) {
    const core::Localisation& r = outcome_->localisation;
    core::logInfo(std::string("localisation: ") + core::localiseVerdictName(r.verdict) + ", RMS " +
                  std::to_string(r.rmsM * 1000.0) + " mm, " + std::to_string(r.seconds) + " s" +
                  (r.message.empty() ? std::string() : ": " + r.message));
    dropAccepted();
  }
  showOutcome();
  updateButtons();
  if (outcome_->localised) emit localiseFinished();
}

QString LocaliseDock::verdictText() const {
  if (!outcome_ || !outcome_->localised) return QString();
  switch (outcome_->localisation.verdict) {
    case core::LocaliseVerdict::kOk:
      return tr("OK: the part was found");
    case core::LocaliseVerdict::kNoPlane:
      return tr("No table plane");
    case core::LocaliseVerdict::kNoHole:
      return tr("No hole: the part is not where it should be");
    case core::LocaliseVerdict::kFootprintMismatch:
      return tr("Footprint mismatch");
    case core::LocaliseVerdict::kNotConverged:
      return tr("Not converged");
    case core::LocaliseVerdict::kAmbiguous:
      return tr("Ambiguous: %1 cannot be determined")
          .arg(outcome_->localisation.unobservable.empty()
                   ? tr("a degree of freedom")
                   : QString::fromStdString(outcome_->localisation.unobservable));
  }
  return QString();
}

void LocaliseDock::showOutcome() {
  const QLocale l;
  const QString dash = QStringLiteral("—");
  for (QLabel* v : {poseValue_, offsetValue_, rmsValue_, boundaryValue_, fitValue_, planeValue_})
    v->setText(dash);
  cloudValue_->setText(dash);
  confirmSymmetric_->setVisible(false);
  if (!outcome_) {
    verdict_->setText(QStringLiteral("<b>%1</b>").arg(tr("Not localised")));
    nextStep_->setText(mesh_ ? tr("Capture a depth frame to see the table, then press Localise.")
                             : tr("Load a part first (Part stage)."));
    return;
  }
  cloudValue_->setText(tr("%1 × %2 pixels, %3 with depth")
                           .arg(outcome_->cloud->width)
                           .arg(outcome_->cloud->height)
                           .arg(l.toString(static_cast<qulonglong>(outcome_->validPoints))));
  if (!outcome_->localised) {
    verdict_->setText(QStringLiteral("<b>%1</b>").arg(tr("Depth frame captured")));
    nextStep_->setText(
        tr("Check that the table and the hole the part leaves are visible, then press "
           "Localise."));
    return;
  }
  const core::Localisation& r = outcome_->localisation;
  const bool ok = r.verdict == core::LocaliseVerdict::kOk;
  const bool ambiguous = r.verdict == core::LocaliseVerdict::kAmbiguous;
  const QString colour = ok          ? QStringLiteral("#2e7d32")
                         : ambiguous ? QStringLiteral("#ef6c00")
                                     : QStringLiteral("#c62828");
  verdict_->setText(QStringLiteral("<span style='font-size:12pt'><b style='color:%1'>%2</b></span>")
                        .arg(colour, verdictText()));
  QString next;
  switch (r.verdict) {
    case core::LocaliseVerdict::kOk:
      next = tr("Check the pose and the green boundary on the part, then press Accept.");
      break;
    case core::LocaliseVerdict::kNoPlane:
      next =
          tr("Check that the depth camera sees the table (lens clear, table 0.4 to 2 m away) and that the "
             "cell file's table plane is right, then capture again.");
      break;
    case core::LocaliseVerdict::kNoHole:
      next =
          tr("Check that the part lies on the table near its nominal position and in the depth camera's "
             "view, then localise again.");
      break;
    case core::LocaliseVerdict::kFootprintMismatch:
      next =
          tr("Check that the loaded part is the one on the table and that nothing touches it, then "
             "localise again.");
      break;
    case core::LocaliseVerdict::kNotConverged:
      next = tr("Move the part closer to its nominal position (within 50 mm and 20°) and localise again.");
      break;
    case core::LocaliseVerdict::kAmbiguous:
      next =
          tr("The outline of this part is symmetric. Only if the part itself is symmetric about that axis "
             "confirm below and accept; otherwise turn the part until it matches its nominal orientation.");
      break;
  }
  if (!r.message.empty() && !ok)
    next += QStringLiteral("\n") + tr("Details: %1").arg(QString::fromStdString(r.message));
  nextStep_->setText(next);
  confirmSymmetric_->setVisible(ambiguous);

  if (r.planeFound) {
    planeValue_->setText(
        tr("n = (%1, %2, %3), d = %4 mm, %5 inliers, RMS %6 mm")
            .arg(l.toString(r.plane.normal.x(), 'f', 3), l.toString(r.plane.normal.y(), 'f', 3),
                 l.toString(r.plane.normal.z(), 'f', 3), l.toString(r.plane.d * 1000.0, 'f', 1),
                 l.toString(static_cast<qulonglong>(r.plane.inlierCount)),
                 l.toString(r.plane.rmsM * 1000.0, 'f', 2)));
  }
  if (ok || ambiguous) {
    const Eigen::Vector3d t = r.T_base_part.translation() * 1000.0;
    poseValue_->setText(tr("x %1, y %2, z %3 mm, yaw %4°")
                            .arg(l.toString(t.x(), 'f', 1), l.toString(t.y(), 'f', 1),
                                 l.toString(t.z(), 'f', 1), l.toString(yawDeg(r.T_base_part), 'f', 2)));
    offsetValue_->setText(tr("Δ %1, %2 mm, Δyaw %3°")
                              .arg(l.toString(r.offsetM.x() * 1000.0, 'f', 1),
                                   l.toString(r.offsetM.y() * 1000.0, 'f', 1),
                                   l.toString(r.yawOffsetRad * kRadToDeg, 'f', 2)));
  }
  if (r.holeFound) {
    rmsValue_->setText(tr("%1 mm (%2 ICP iterations, %3 s)")
                           .arg(l.toString(r.rmsM * 1000.0, 'f', 2))
                           .arg(r.iterations)
                           .arg(l.toString(r.seconds, 'f', 2)));
    boundaryValue_->setText(tr("mean %1 mm, std %2 mm, %3 points")
                                .arg(l.toString(r.boundaryMeanM * 1000.0, 'f', 2),
                                     l.toString(r.boundaryStdM * 1000.0, 'f', 2),
                                     l.toString(static_cast<qulonglong>(r.measuredBoundaryCount))));
    fitValue_->setText(tr("%1 % of the boundary within 3 mm, hole / footprint area %2")
                           .arg(l.toString(r.fitness * 100.0, 'f', 1), l.toString(r.areaRatio, 'f', 2)));
  }
}

void LocaliseDock::updateButtons() {
  const bool busy = isRunning();
  const bool camera = devices_.depthCamera != nullptr;
  placeButton_->setEnabled(!busy && static_cast<bool>(devices_.simulation.placePart));
  captureButton_->setEnabled(!busy && camera);
  localiseButton_->setEnabled(!busy && mesh_ && (camera || (outcome_ && outcome_->cloud)));
  cancelButton_->setEnabled(job_->isRunning());
  captureButton_->setToolTip(camera ? QString() : tr("No depth camera is configured for this cell."));
  localiseButton_->setToolTip(mesh_ ? QString() : tr("Load a part first (Part stage)."));
  bool acceptable = false;
  if (!busy && outcome_ && outcome_->localised) {
    const core::LocaliseVerdict v = outcome_->localisation.verdict;
    acceptable = v == core::LocaliseVerdict::kOk ||
                 (v == core::LocaliseVerdict::kAmbiguous && confirmSymmetric_->isChecked());
  }
  acceptButton_->setEnabled(acceptable && !accepted_);
}

void LocaliseDock::retranslateUi() {
  setWindowTitle(tr("Localise"));
  simGroup_->setTitle(tr("Simulated cell"));
  seedLabel_->setText(tr("Seed"));
  placeButton_->setText(tr("Place part"));
  placeButton_->setToolTip(
      tr("Put the simulated part at a random offset from its nominal pose (up to "
         "15 mm and 5°), so that the localisation has something to find."));
  if (!placed_) placedLabel_->setText(tr("The simulated part lies at its nominal pose."));
  captureButton_->setText(tr("Capture"));
  localiseButton_->setText(tr("Localise"));
  cancelButton_->setText(tr("Cancel (Esc)"));
  resultGroup_->setTitle(tr("Result"));
  const QString rows[7] = {
      tr("Pose (base)"), tr("Offset from nominal"), tr("RMS"),        tr("Boundary distance"),
      tr("Fit"),         tr("Table plane"),         tr("Depth frame")};
  QLabel* values[7] = {poseValue_, offsetValue_, rmsValue_,  boundaryValue_,
                       fitValue_,  planeValue_,  cloudValue_};
  for (int i = 0; i < 7; ++i)
    if (auto* label = qobject_cast<QLabel*>(resultForm_->labelForField(values[i]))) label->setText(rows[i]);
  layersGroup_->setTitle(tr("Shown in the 3D view"));
  layerBoxes_[0]->setText(tr("Depth cloud (grey: table, amber: objects)"));
  layerBoxes_[1]->setText(tr("Table plane"));
  layerBoxes_[2]->setText(tr("Hole boundary before ICP (orange)"));
  layerBoxes_[3]->setText(tr("Hole boundary after ICP (green)"));
  confirmSymmetric_->setText(tr("The part is symmetric: accept the ambiguous pose"));
  acceptButton_->setText(tr("Accept pose"));
  acceptButton_->setToolTip(
      tr("Use this pose for the scan. Enabled when the verdict is OK (or ambiguous and "
         "confirmed for a symmetric part)."));
  if (!accepted_) acceptedLabel_->setText(tr("No pose accepted yet: the scan needs an accepted pose."));
  showOutcome();
}

void LocaliseDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDockWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
