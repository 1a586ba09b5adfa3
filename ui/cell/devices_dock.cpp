#include "ui/cell/devices_dock.h"

#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>

#include "core/common/log.h"
#include "ui/cell/cell_header.h"
#include "ui/cell/cell_status.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
const char* const kAlarm = "color: #c62828; font-weight: bold;";
const char* const kWarn = "color: #9a6a00; font-weight: bold;";
}  // namespace

DevicesDock::DevicesDock(CellStatus* status, QWidget* parent) : QDockWidget(parent), status_(status) {
  setObjectName(QStringLiteral("devicesDock"));
  buildUi();
  connect(status_, &CellStatus::changed, this, &DevicesDock::refresh);
  connect(status_, &CellStatus::connectFinished, this, [this](DeviceKind kind, const QString& message) {
    connectButtons_[static_cast<int>(kind)]->setEnabled(true);
    if (!message.isEmpty()) details_[static_cast<int>(kind)]->setToolTip(message);
    refresh();
  });
  auto* timer = new QTimer(this);
  timer->setInterval(500);
  connect(timer, &QTimer::timeout, this, &DevicesDock::refresh);
  timer->start();
  refreshStatic();
  refresh();
}

void DevicesDock::buildUi() {
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* content = new QWidget(scroll);
  auto* column = new QVBoxLayout(content);
  for (int k = 0; k < 4; ++k) {
    auto* box = new QGroupBox(content);
    auto* form = new QFormLayout(box);
    titles_[k] = new QLabel(box);
    titles_[k]->setStyleSheet(QStringLiteral("font-weight: bold;"));
    states_[k] = new QLabel(box);
    states_[k]->setObjectName(QStringLiteral("deviceState%1").arg(k));
    states_[k]->setWordWrap(true);
    details_[k] = new QLabel(box);
    details_[k]->setWordWrap(true);
    details_[k]->setTextInteractionFlags(Qt::TextSelectableByMouse);
    connectButtons_[k] = new QPushButton(box);
    connectButtons_[k]->setObjectName(QStringLiteral("deviceConnect%1").arg(k));
    const auto kind = static_cast<DeviceKind>(k);
    connect(connectButtons_[k], &QPushButton::clicked, this, [this, kind, k] {
      connectButtons_[k]->setEnabled(false);
      status_->reconnect(kind);
    });
    form->addRow(titles_[k]);
    form->addRow(states_[k]);
    form->addRow(details_[k]);
    if (kind == DeviceKind::kRobot) {
      robotLive_ = new QLabel(box);
      robotLive_->setObjectName(QStringLiteral("robotLive"));
      robotLive_->setTextInteractionFlags(Qt::TextSelectableByMouse);
      form->addRow(robotLive_);
      auto* speedRow = new QHBoxLayout;
      speedSlider_ = new QSlider(Qt::Horizontal, box);
      speedSlider_->setObjectName(QStringLiteral("robotSpeedSlider"));
      speedSlider_->setRange(1, 100);
      speedSlider_->setValue(100);
      speedValue_ = new QLabel(box);
      speedRow->addWidget(speedSlider_, 1);
      speedRow->addWidget(speedValue_);
      form->addRow(speedRow);
      connect(speedSlider_, &QSlider::sliderReleased, this, [this] {
        if (!status_->devices().robot) return;
        const double fraction = speedSlider_->value() / 100.0;
        const auto r = status_->devices().robot->setSpeedScaling(fraction);
        if (!r) core::logWarning("speed slider: " + r.error().toString());
      });
      unlockButton_ = new QPushButton(box);
      unlockButton_->setObjectName(QStringLiteral("robotUnlockButton"));
      connect(unlockButton_, &QPushButton::clicked, this, [this] {
        if (!status_->devices().robot) return;
        const auto answer = QMessageBox::question(
            this, tr("Unlock Protective Stop"),
            tr("Unlock the protective stop only after the cause has been removed and the cell is clear. "
               "Unlock now?"));
        if (answer != QMessageBox::Yes) return;
        if (const auto allowed = checkAccess(access_, core::Permission::kRecoverProtectiveStop,
                                             tr("unlock the protective stop"));
            !allowed) {
          core::logWarning("protective stop unlock refused: " + allowed.error().message);
          QMessageBox::warning(this, tr("Unlock Protective Stop"),
                               QString::fromStdString(allowed.error().message));
          return;
        }
        core::logWarning("protective stop unlocked by the operator");
        // The controller round trip (Dashboard) may take a while: off the GUI thread.
        auto robot = status_->devices().robot;
        QtConcurrent::run([robot] {
          const auto r = robot->unlockProtectiveStop();
          if (!r) core::logWarning("unlock protective stop: " + r.error().toString());
        });
      });
      form->addRow(unlockButton_);
    } else if (kind == DeviceKind::kLineCamera) {
      cameraStats_ = new QLabel(box);
      form->addRow(cameraStats_);
    } else if (kind == DeviceKind::kStrobe) {
      strobeHealth_ = new QLabel(box);
      strobeHealth_->setWordWrap(true);
      form->addRow(strobeHealth_);
    }
    form->addRow(connectButtons_[k]);
    column->addWidget(box);
  }
  column->addStretch(1);
  scroll->setWidget(content);
  scroll->setMinimumWidth(260);  // 1280 px screens: the scroll area scrolls what does not fit
  setWidget(scroll);
}

QString DevicesDock::stateText(int kind) const {
  return states_[kind]->text();
}

// Texts that change only with the language or the devices.
void DevicesDock::refreshStatic() {
  setWindowTitle(tr("Devices"));
  const QString titles[4] = {tr("Robot"), tr("Line camera"), tr("Light"), tr("Depth camera")};
  const QLocale l;
  for (int k = 0; k < 4; ++k) {
    const devices::Device* d = status_->device(static_cast<DeviceKind>(k));
    titles_[k]->setText(d ? tr("%1 — %2").arg(titles[k], QString::fromStdString(d->name())) : titles[k]);
  }
  if (unlockButton_) unlockButton_->setText(tr("Unlock Protective Stop..."));
  QString cam;
  if (const auto& c = status_->devices().lineCamera) {
    const devices::LineCameraLimits lim = c->limits();
    cam = tr("Sensor %1 px, max. line rate %2 kHz, exposure %3–%4 µs")
              .arg(lim.sensorWidthPx)
              .arg(l.toString(lim.maxLineRateHz / 1000.0, 'f', 1))
              .arg(l.toString(lim.minExposureS * 1e6, 'f', 0), l.toString(lim.maxExposureS * 1e6, 'f', 0));
  }
  details_[1]->setText(cam);
  QString depth;
  if (const auto& c = status_->devices().depthCamera) {
    const devices::DepthIntrinsics in = c->intrinsics();
    depth = tr("%1 × %2 px, fx %3, fy %4, cx %5, cy %6 px, range %7–%8 m")
                .arg(in.width)
                .arg(in.height)
                .arg(l.toString(in.fx, 'f', 1), l.toString(in.fy, 'f', 1), l.toString(in.cx, 'f', 1),
                     l.toString(in.cy, 'f', 1), l.toString(in.minDepthM, 'f', 2),
                     l.toString(in.maxDepthM, 'f', 2));
  }
  details_[3]->setText(depth);
}

void DevicesDock::refresh() {
  refreshStatic();
  const QLocale l;
  for (int k = 0; k < 4; ++k) {
    const auto kind = static_cast<DeviceKind>(k);
    const devices::Device* d = status_->device(kind);
    if (!d) {
      states_[k]->setText(tr("Not configured in this cell."));
      states_[k]->setStyleSheet(QString());
      connectButtons_[k]->setVisible(false);
      continue;
    }
    const devices::DeviceStatus s = status_->deviceStatus(kind);
    const QString driver = d->isSimulated() ? tr("simulated (%1)").arg(QString::fromStdString(d->driver()))
                                            : tr("real (%1)").arg(QString::fromStdString(d->driver()));
    QString text = tr("%1 — driver: %2").arg(connectionStateText(static_cast<int>(s.state)), driver);
    if (!s.reason.empty()) text += QStringLiteral("\n") + QString::fromStdString(s.reason);
    if (!s.nextStep.empty())
      text += QStringLiteral("\n") + tr("Next step: %1").arg(QString::fromStdString(s.nextStep));
    states_[k]->setText(text);
    const bool ok = s.state == devices::ConnectionState::kConnected;
    const bool busy = s.state == devices::ConnectionState::kConnecting ||
                      s.state == devices::ConnectionState::kReconnecting;
    states_[k]->setStyleSheet(ok ? QString() : QLatin1String(busy ? kWarn : kAlarm));
    connectButtons_[k]->setVisible(true);
    connectButtons_[k]->setText(ok ? tr("Reconnect") : tr("Connect"));
  }

  if (const auto& robot = status_->robotState()) {
    QStringList joints;
    for (int j = 0; j < 6; ++j) joints << l.toString(robot->q[j] * kRadToDeg, 'f', 1);
    const Eigen::Vector3d p = robot->T_base_tool.translation() * 1000.0;
    const Eigen::AngleAxisd aa(robot->T_base_tool.rotation());
    const Eigen::Vector3d rv = aa.axis() * aa.angle();
    robotLive_->setText(
        tr("Robot mode: %1\nSafety mode: %2\nJoints (deg): %3\nTCP (mm): %4, %5, %6\nTCP rotation "
           "vector (rad): %7, %8, %9")
            .arg(robotModeText(static_cast<int>(robot->robotMode)),
                 safetyModeText(static_cast<int>(robot->safetyMode)), joints.join(QStringLiteral("  ")),
                 l.toString(p.x(), 'f', 1), l.toString(p.y(), 'f', 1), l.toString(p.z(), 'f', 1),
                 l.toString(rv.x(), 'f', 3), l.toString(rv.y(), 'f', 3), l.toString(rv.z(), 'f', 3)));
    if (!speedSlider_->isSliderDown()) {
      const QSignalBlocker block(speedSlider_);
      speedSlider_->setValue(static_cast<int>(std::lround(robot->speedScaling * 100.0)));
    }
    speedSlider_->setEnabled(true);
    unlockButton_->setEnabled(robot->safetyMode == devices::SafetyMode::kProtectiveStop);
  } else {
    robotLive_->setText(tr("No robot state (not connected)."));
    speedSlider_->setEnabled(false);
    unlockButton_->setEnabled(false);
  }
  speedValue_->setText(tr("Speed %1 %").arg(speedSlider_->value()));

  if (const auto& c = status_->devices().lineCamera) {
    const devices::LineCameraStats st = c->stats();
    const devices::LineCameraConfig cfg = c->config();
    cameraStats_->setText(tr("%1: %2 px at %3 kHz, exposure %4 µs\nFrames %5, lines %6, incomplete %7, "
                             "dropped %8")
                              .arg(c->isAcquiring() ? tr("Acquiring") : tr("Idle"))
                              .arg(cfg.widthPx)
                              .arg(l.toString(cfg.lineRateHz / 1000.0, 'f', 2),
                                   l.toString(cfg.exposureS * 1e6, 'f', 0),
                                   l.toString(static_cast<qulonglong>(st.frames)),
                                   l.toString(static_cast<qulonglong>(st.lines)),
                                   l.toString(static_cast<qulonglong>(st.incompleteFrames)),
                                   l.toString(static_cast<qulonglong>(st.droppedFrames))));
  }
  if (const auto& s = status_->devices().strobe) {
    const devices::StrobeConfig cfg = s->config();
    const devices::StrobeHealth h = s->health();
    QString text = tr("Mode: %1, brightness %2 %, %3")
                       .arg(cfg.mode == devices::StrobeMode::kContinuous ? tr("continuous") : tr("pulse"),
                            l.toString(cfg.brightnessPercent, 'f', 0),
                            h.enabled ? (h.lit ? tr("on") : tr("enabled, dark")) : tr("off"));
    for (const std::string& e : h.errors)
      text += QStringLiteral("\n") + tr("Fault: %1").arg(QString::fromStdString(e));
    for (const std::string& w : h.warnings)
      text += QStringLiteral("\n") + tr("Warning: %1").arg(QString::fromStdString(w));
    strobeHealth_->setText(text);
    strobeHealth_->setStyleSheet(h.errors.empty() ? QString() : QLatin1String(kAlarm));
  }
}

void DevicesDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    refreshStatic();
    refresh();
  }
  QDockWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
