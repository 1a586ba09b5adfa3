#include "ui/cell/cell_header.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>

#include "ui/cell/cell_status.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

// Calm palette: text colours only; a coloured background marks an abnormal state.
const char* const kNormalStyle = "QLabel { color: palette(window-text); padding: 2px 6px; }";
const char* const kWarnStyle =
    "QLabel { background: #e0a526; color: #1d1d1d; padding: 2px 6px; border-radius: 3px; font-weight: bold; "
    "}";
const char* const kAlarmStyle =
    "QLabel { background: #c62828; color: white; padding: 2px 6px; border-radius: 3px; font-weight: bold; }";
const char* const kBadgeStyle =
    "QLabel { border: 2px solid palette(window-text); padding: 1px 8px; border-radius: 3px; "
    "font-weight: bold; letter-spacing: 1px; }";

enum class Severity { kNormal, kWarn, kAlarm };

void setSeverity(QLabel* label, Severity s) {
  label->setStyleSheet(QLatin1String(s == Severity::kAlarm  ? kAlarmStyle
                                     : s == Severity::kWarn ? kWarnStyle
                                                            : kNormalStyle));
}

}  // namespace

QString connectionStateText(int state) {
  switch (static_cast<devices::ConnectionState>(state)) {
    case devices::ConnectionState::kDisconnected:
      return CellHeader::tr("Disconnected");
    case devices::ConnectionState::kConnecting:
      return CellHeader::tr("Connecting");
    case devices::ConnectionState::kConnected:
      return CellHeader::tr("Connected");
    case devices::ConnectionState::kReconnecting:
      return CellHeader::tr("Reconnecting");
    case devices::ConnectionState::kFault:
      return CellHeader::tr("Fault");
  }
  return CellHeader::tr("Unknown");
}

QString safetyModeText(int mode) {
  switch (static_cast<devices::SafetyMode>(mode)) {
    case devices::SafetyMode::kNormal:
      return CellHeader::tr("Normal");
    case devices::SafetyMode::kReduced:
      return CellHeader::tr("Reduced");
    case devices::SafetyMode::kProtectiveStop:
      return CellHeader::tr("Protective stop");
    case devices::SafetyMode::kRecovery:
      return CellHeader::tr("Recovery");
    case devices::SafetyMode::kSafeguardStop:
      return CellHeader::tr("Safeguard stop");
    case devices::SafetyMode::kSystemEmergencyStop:
      return CellHeader::tr("System emergency stop");
    case devices::SafetyMode::kRobotEmergencyStop:
      return CellHeader::tr("Robot emergency stop");
    case devices::SafetyMode::kViolation:
      return CellHeader::tr("Safety violation");
    case devices::SafetyMode::kFault:
      return CellHeader::tr("Safety fault");
    case devices::SafetyMode::kValidateJointId:
      return CellHeader::tr("Validate joint id");
    case devices::SafetyMode::kAutomaticModeSafeguardStop:
      return CellHeader::tr("Automatic mode safeguard stop");
    case devices::SafetyMode::kSystemThreePositionEnablingStop:
      return CellHeader::tr("Three-position enabling stop");
    case devices::SafetyMode::kUndefinedSafetyMode:
      break;
  }
  return CellHeader::tr("Undefined safety mode");
}

QString robotModeText(int mode) {
  switch (static_cast<devices::RobotMode>(mode)) {
    case devices::RobotMode::kNoController:
      return CellHeader::tr("No controller");
    case devices::RobotMode::kDisconnected:
      return CellHeader::tr("Disconnected");
    case devices::RobotMode::kConfirmSafety:
      return CellHeader::tr("Confirm safety");
    case devices::RobotMode::kBooting:
      return CellHeader::tr("Booting");
    case devices::RobotMode::kPowerOff:
      return CellHeader::tr("Power off");
    case devices::RobotMode::kPowerOn:
      return CellHeader::tr("Power on");
    case devices::RobotMode::kIdle:
      return CellHeader::tr("Idle");
    case devices::RobotMode::kBackdrive:
      return CellHeader::tr("Backdrive");
    case devices::RobotMode::kRunning:
      return CellHeader::tr("Running");
    case devices::RobotMode::kUpdatingFirmware:
      return CellHeader::tr("Updating firmware");
  }
  return CellHeader::tr("Unknown");
}

CellHeader::CellHeader(CellStatus* status, QWidget* parent) : QFrame(parent), status_(status) {
  setObjectName(QStringLiteral("cellHeader"));
  setFrameStyle(QFrame::StyledPanel | QFrame::Raised);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(8, 4, 8, 4);
  layout->setSpacing(10);
  auto make = [this, layout](const char* name) {
    auto* label = new QLabel(this);
    label->setObjectName(QLatin1String(name));
    layout->addWidget(label);
    return label;
  };
  cellKind_ = make("headerCellKind");
  cellKind_->setStyleSheet(QLatin1String(kBadgeStyle));
  cellState_ = make("headerCellState");
  safety_ = make("headerSafety");
  stop_ = make("headerStop");
  control_ = make("headerControl");
  speed_ = make("headerSpeed");
  layout->addStretch(1);
  const char* lightNames[4] = {"headerLightRobot", "headerLightLineCamera", "headerLightStrobe",
                               "headerLightDepthCamera"};
  for (int k = 0; k < 4; ++k) {
    lights_[k] = make(lightNames[k]);
    // On a narrow screen the device lights give way first; the safety labels keep their full width.
    lights_[k]->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
    lights_[k]->setMinimumWidth(24);
  }
  layout->addStretch(1);
  recipe_ = make("headerRecipe");
  recipe_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  recipe_->setMinimumWidth(60);
  connect(status_, &CellStatus::changed, this, &CellHeader::refresh);
  refresh();
}

QString CellHeader::cellStateText() const {
  return cellState_->text();
}
QString CellHeader::stopText() const {
  return stop_->text();
}
QString CellHeader::safetyText() const {
  return safety_->text();
}

void CellHeader::refresh() {
  const QLocale locale;
  if (!status_->hasDevices()) {
    cellKind_->setText(tr("NO CELL"));
  } else {
    cellKind_->setText(status_->isSimulated() ? tr("SIMULATED CELL") : tr("REAL CELL"));
  }
  cellKind_->setToolTip(status_->isSimulated()
                            ? tr("Every device is a simulator: nothing moves, images are rendered.")
                            : tr("Real devices are connected: the robot moves."));

  const CellState state = status_->cellState();
  QString stateText;
  Severity severity = Severity::kNormal;
  switch (state) {
    case CellState::kEmergencyStop:
      stateText = tr("Emergency stop");
      severity = Severity::kAlarm;
      break;
    case CellState::kProtectiveStop:
      stateText = tr("Stopped (safety)");
      severity = Severity::kAlarm;
      break;
    case CellState::kFault:
      stateText = tr("Device fault");
      severity = Severity::kAlarm;
      break;
    case CellState::kConnecting:
      stateText = tr("Connecting");
      severity = Severity::kWarn;
      break;
    case CellState::kNoDevices:
      stateText = tr("No devices");
      break;
    case CellState::kReady:
      stateText = tr("Ready");
      break;
    case CellState::kMoving:
      stateText = tr("Robot moving");
      break;
  }
  cellState_->setText(tr("Cell: %1").arg(stateText));
  setSeverity(cellState_, severity);

  const auto& robot = status_->robotState();
  if (robot) {
    const devices::SafetyMode mode = robot->safetyMode;
    safety_->setText(tr("Safety: %1").arg(safetyModeText(static_cast<int>(mode))));
    setSeverity(safety_, mode == devices::SafetyMode::kNormal    ? Severity::kNormal
                         : mode == devices::SafetyMode::kReduced ? Severity::kWarn
                                                                 : Severity::kAlarm);
    const bool estop =
        mode == devices::SafetyMode::kSystemEmergencyStop || mode == devices::SafetyMode::kRobotEmergencyStop;
    const bool stopped = !devices::safetyModeAllowsMotion(mode);
    stop_->setText(estop ? tr("EMERGENCY STOP") : stopped ? tr("PROTECTIVE STOP") : tr("No stop"));
    stop_->setToolTip(stopped ? tr("%1\nA protective stop is never reset automatically: remove the cause, "
                                   "then unlock it deliberately in the Devices panel.")
                                    .arg(QString::fromStdString(robot->stopMessage))
                              : QString());
    setSeverity(stop_, stopped ? Severity::kAlarm : Severity::kNormal);
    control_->setText(robot->remoteControl ? tr("Remote") : tr("Local"));
    control_->setToolTip(robot->remoteControl ? tr("The controller accepts commands from SpecScan.")
                                              : tr("The teach pendant has control: SpecScan cannot move "
                                                   "the robot."));
    speed_->setText(tr("Speed %1 %").arg(locale.toString(robot->speedScaling * 100.0, 'f', 0)));
    setSeverity(speed_, robot->speedScaling < 0.999 ? Severity::kWarn : Severity::kNormal);
  } else {
    safety_->setText(tr("Safety: —"));
    setSeverity(safety_, Severity::kNormal);
    stop_->setText(tr("Stop: —"));
    stop_->setToolTip(tr("No robot state: the robot is not connected."));
    setSeverity(stop_, Severity::kNormal);
    control_->setText(tr("Control: —"));
    speed_->setText(tr("Speed —"));
    setSeverity(speed_, Severity::kNormal);
  }

  const QString names[4] = {tr("Robot"), tr("Line camera"), tr("Light"), tr("Depth camera")};
  for (int k = 0; k < 4; ++k) {
    const auto kind = static_cast<DeviceKind>(k);
    const devices::DeviceStatus s = status_->deviceStatus(kind);
    const bool configured = status_->device(kind) != nullptr;
    QString glyph = QStringLiteral("\u25CF");  // filled circle
    Severity sev = Severity::kNormal;
    if (!configured) {
      glyph = QStringLiteral("\u25CB");  // hollow circle
    } else if (s.state == devices::ConnectionState::kConnecting ||
               s.state == devices::ConnectionState::kReconnecting) {
      sev = Severity::kWarn;
    } else if (s.state != devices::ConnectionState::kConnected) {
      sev = Severity::kAlarm;
    }
    lights_[k]->setText(QStringLiteral("%1 %2").arg(glyph, names[k]));
    setSeverity(lights_[k], sev);
    QString tip = configured ? QStringLiteral("%1 (%2): %3")
                                   .arg(QString::fromStdString(status_->device(kind)->name()),
                                        QString::fromStdString(status_->device(kind)->driver()),
                                        connectionStateText(static_cast<int>(s.state)))
                             : tr("Not configured");
    if (!s.reason.empty() && configured) tip += QStringLiteral("\n") + QString::fromStdString(s.reason);
    if (!s.nextStep.empty())
      tip += QStringLiteral("\n") + tr("Next step: %1").arg(QString::fromStdString(s.nextStep));
    lights_[k]->setToolTip(tip);
  }
  recipe_->setText(status_->recipeName().isEmpty()
                       ? tr("Recipe: none")
                       : tr("Recipe: %1 v%2").arg(status_->recipeName(), status_->recipeVersion()));
}

void CellHeader::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) refresh();
  QFrame::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
