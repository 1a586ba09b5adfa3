#include "ui/cell/cell_header.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QResizeEvent>
#include <algorithm>

#include "ui/cell/cell_status.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

// Calm palette: text colours only; a coloured background marks an abnormal state.
// Calm labels are separated by the layout's spacing; coloured ones need their own padding.
const char* const kNormalStyle = "QLabel { color: palette(window-text); padding: 2px 2px; }";
const char* const kWarnStyle =
    "QLabel { background: #e0a526; color: #1d1d1d; padding: 2px 6px; border-radius: 3px; font-weight: bold; "
    "}";
const char* const kAlarmStyle =
    "QLabel { background: #c62828; color: white; padding: 2px 6px; border-radius: 3px; font-weight: bold; }";
const char* const kBadgeStyle =
    "QLabel { border: 2px solid palette(window-text); padding: 1px 8px; border-radius: 3px; "
    "font-weight: bold; letter-spacing: 1px; }";

}  // namespace

enum class Severity { kNormal, kWarn, kAlarm };

/// A header label with a full, a short and a tiny text. It shows the longest that fits, else the last one
/// elided. Its minimum is the short text, the tiny one while it yields its space to a stop indicator, and
/// the full text while it is locked (an abnormal state that must stay whole). Whenever it shows less than
/// the full text, the tooltip starts with the full text.
class HeaderLabel : public QLabel {
 public:
  explicit HeaderLabel(QWidget* parent) : QLabel(parent) {
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  }

  /// `shortText` empty: the label elides its full text. An abnormal label keeps its full text unless
  /// `shortIsEnough` (its short text, colour and tooltip carry the whole state).
  void setTexts(const QString& full, const QString& shortText, Severity severity, bool shortIsEnough = false,
                const QString& tinyText = QString()) {
    const bool changed = full != full_ || shortText != short_ || tinyText != tiny_ || severity != severity_ ||
                         shortIsEnough != shortIsEnough_;
    full_ = full;
    short_ = shortText;
    tiny_ = tinyText;
    shortIsEnough_ = shortIsEnough;
    if (severity != severity_ || styleSheet().isEmpty()) {
      severity_ = severity;
      setStyleSheet(QLatin1String(fixedStyle_                    ? fixedStyle_
                                  : severity == Severity::kAlarm ? kAlarmStyle
                                  : severity == Severity::kWarn  ? kWarnStyle
                                                                 : kNormalStyle));
    }
    if (!changed && !QLabel::text().isEmpty()) return;
    updateGeometry();
    updateShown();
  }
  /// A style sheet that replaces the severity colours (the cell kind badge); call before setTexts().
  void setFixedStyle(const char* style) { fixedStyle_ = style; }
  /// While true (a stop is shown), the label may shrink to its tiny text (a calm label without one: to a
  /// letter).
  void setYielding(bool yielding) {
    if (yielding == yielding_) return;
    yielding_ = yielding;
    updateGeometry();
    updateShown();
  }
  void setDetails(const QString& details) {
    if (details == details_) return;
    details_ = details;
    updateToolTip();
  }
  const QString& fullText() const { return full_; }
  /// True while the label must show its full text whatever its width.
  bool locked() const { return severity_ != Severity::kNormal && !shortIsEnough_; }

  QSize sizeHint() const override {
    return QSize(extraWidth() + textWidth(full_) + kSlack, QLabel::sizeHint().height());
  }
  QSize minimumSizeHint() const override {
    // Yielding to a stop, a calm label without a tiny form gives all its space (it shows nothing then).
    if (calm() && yielding_ && tiny_.isEmpty()) return QSize(0, QLabel::minimumSizeHint().height());
    const QStringList forms = ladder();
    const QString& last = forms.last();
    int w = textWidth(last);
    // A calm label without a short form elides its text down to a few characters.
    if (calm() && forms.size() == 1)
      w = std::min(w, fontMetrics().horizontalAdvance(last.left(3) + QChar(0x2026)) + 2);
    return QSize(extraWidth() + w + kSlack, QLabel::minimumSizeHint().height());
  }

 protected:
  void resizeEvent(QResizeEvent* event) override {
    QLabel::resizeEvent(event);
    updateShown();
  }
  void changeEvent(QEvent* event) override {
    QLabel::changeEvent(event);
    if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) {
      updateGeometry();
      updateShown();
    }
  }

 private:
  // QLabel measures its text with a bounding rectangle, the label with the advance: they may differ a pixel.
  static constexpr int kSlack = 1;

  // Only a calm label elides; an abnormal one always shows one of its forms whole.
  bool calm() const { return severity_ == Severity::kNormal; }
  // The texts it may show, longest first.
  QStringList ladder() const {
    QStringList forms{full_};
    if (locked()) return forms;
    if (!short_.isEmpty()) forms << short_;
    if (yielding_ && !tiny_.isEmpty()) forms << tiny_;
    return forms;
  }
  // Padding, margins and the style sheet's box around the text (QLabel's own hint less its text).
  int extraWidth() const {
    const QString shown = QLabel::text();
    return std::max(0, QLabel::sizeHint().width() - (shown.isEmpty() ? 0 : textWidth(shown)));
  }
  int textWidth(const QString& text) const { return fontMetrics().horizontalAdvance(text) + 1; }

  void updateShown() {
    const int room = width() - extraWidth();
    const QStringList forms = ladder();
    QString shown;
    for (const QString& form : forms) {
      if (textWidth(form) <= room) {
        shown = form;
        break;
      }
    }
    if (shown.isEmpty() && calm() && room < textWidth(QString(QChar(0x2026)))) {
      // No room at all (yielding to a stop): show nothing rather than a lone ellipsis.
    } else if (shown.isEmpty())
      shown = calm() ? fontMetrics().elidedText(forms.last(), Qt::ElideRight, std::max(0, room - 1))
                     : forms.last();
    if (shown != QLabel::text()) QLabel::setText(shown);
    updateToolTip();
  }
  void updateToolTip() {
    const bool whole = QLabel::text() == full_;
    QString tip = whole ? details_ : full_;
    if (!whole && !details_.isEmpty()) tip += QLatin1Char('\n') + details_;
    if (tip != toolTip()) setToolTip(tip);
  }

  QString full_;
  QString short_;
  QString tiny_;
  QString details_;
  Severity severity_ = Severity::kNormal;
  bool shortIsEnough_ = false;
  bool yielding_ = false;
  const char* fixedStyle_ = nullptr;
};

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

QString safetyModeShortText(int mode) {
  switch (static_cast<devices::SafetyMode>(mode)) {
    case devices::SafetyMode::kSystemEmergencyStop:
      return CellHeader::tr("System e-stop");
    case devices::SafetyMode::kRobotEmergencyStop:
      return CellHeader::tr("Robot e-stop");
    case devices::SafetyMode::kViolation:
      return CellHeader::tr("Violation");
    case devices::SafetyMode::kValidateJointId:
      return CellHeader::tr("Validate joints");
    case devices::SafetyMode::kAutomaticModeSafeguardStop:
      return CellHeader::tr("Auto safeguard stop");
    case devices::SafetyMode::kSystemThreePositionEnablingStop:
      return CellHeader::tr("Enabling stop");
    case devices::SafetyMode::kUndefinedSafetyMode:
      return CellHeader::tr("Undefined");
    default:
      break;
  }
  return safetyModeText(mode);  // already short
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
  layout->setSpacing(6);
  auto make = [this, layout](const char* name) {
    auto* label = new HeaderLabel(this);
    label->setObjectName(QLatin1String(name));
    layout->addWidget(label);
    return label;
  };
  cellKind_ = make("headerCellKind");
  cellKind_->setFixedStyle(kBadgeStyle);
  cellState_ = make("headerCellState");
  safety_ = make("headerSafety");
  stop_ = make("headerStop");
  control_ = make("headerControl");
  speed_ = make("headerSpeed");
  layout->addStretch(1);
  const char* lightNames[4] = {"headerLightRobot", "headerLightLineCamera", "headerLightStrobe",
                               "headerLightDepthCamera"};
  for (int k = 0; k < 4; ++k) lights_[k] = make(lightNames[k]);
  layout->addStretch(1);
  recipe_ = make("headerRecipe");
  recipe_->setYielding(true);  // the first to give way: on a narrow window the recipe is in the tooltip
  connect(status_, &CellStatus::changed, this, &CellHeader::refresh);
  refresh();
}

QString CellHeader::cellStateText() const {
  return cellState_->fullText();
}
QString CellHeader::stopText() const {
  return stop_->fullText();
}
QString CellHeader::safetyText() const {
  return safety_->fullText();
}

void CellHeader::refresh() {
  const QLocale locale;
  // Simulated or real (does the robot move?): the short form still says it.
  if (!status_->hasDevices())
    cellKind_->setTexts(tr("NO CELL"), tr("NONE"), Severity::kNormal);
  else if (status_->isSimulated())
    cellKind_->setTexts(tr("SIMULATED CELL"), tr("SIM"), Severity::kNormal);
  else
    cellKind_->setTexts(tr("REAL CELL"), tr("REAL"), Severity::kNormal);
  cellKind_->setDetails(status_->isSimulated()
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
  // The short forms of the cell state and the safety mode are the whole state: they may shorten to them
  // even when abnormal. The stop indicator never shortens.
  // While the stop indicator shows the stop, "Stopped" says the rest.
  const bool stopState = state == CellState::kEmergencyStop || state == CellState::kProtectiveStop;
  cellState_->setTexts(tr("Cell: %1").arg(stateText), stateText, severity, true,
                       stopState ? tr("Stopped") : QString());

  const auto& robot = status_->robotState();
  if (robot) {
    const devices::SafetyMode mode = robot->safetyMode;
    const QString shortMode = safetyModeShortText(static_cast<int>(mode));
    safety_->setTexts(tr("Safety: %1").arg(shortMode), shortMode,
                      mode == devices::SafetyMode::kNormal    ? Severity::kNormal
                      : mode == devices::SafetyMode::kReduced ? Severity::kWarn
                                                              : Severity::kAlarm,
                      true);
    const QString fullMode = safetyModeText(static_cast<int>(mode));
    safety_->setDetails(fullMode == shortMode ? QString() : tr("Robot safety mode: %1").arg(fullMode));
    const bool estop =
        mode == devices::SafetyMode::kSystemEmergencyStop || mode == devices::SafetyMode::kRobotEmergencyStop;
    const bool stopped = !devices::safetyModeAllowsMotion(mode);
    stop_->setTexts(estop     ? tr("EMERGENCY STOP")
                    : stopped ? tr("PROTECTIVE STOP")
                              : tr("No stop"),
                    QString(), stopped ? Severity::kAlarm : Severity::kNormal);
    stop_->setDetails(stopped ? tr("%1\nA protective stop is never reset automatically: remove the cause, "
                                   "then unlock it deliberately in the Devices panel.")
                                    .arg(QString::fromStdString(robot->stopMessage))
                              : QString());
    control_->setTexts(robot->remoteControl ? tr("Remote") : tr("Local"), QString(), Severity::kNormal);
    control_->setDetails(robot->remoteControl ? tr("The controller accepts commands from SpecScan.")
                                              : tr("The teach pendant has control: SpecScan cannot move "
                                                   "the robot."));
    const QString percent = tr("%1 %").arg(locale.toString(robot->speedScaling * 100.0, 'f', 0));
    speed_->setTexts(tr("Speed %1").arg(percent), percent,
                     robot->speedScaling < 0.999 ? Severity::kWarn : Severity::kNormal);
  } else {
    safety_->setTexts(tr("Safety: —"), QStringLiteral("—"), Severity::kNormal);
    safety_->setDetails(QString());
    stop_->setTexts(tr("Stop: —"), QStringLiteral("—"), Severity::kNormal);
    stop_->setDetails(tr("No robot state: the robot is not connected."));
    control_->setTexts(tr("Control: —"), QStringLiteral("—"), Severity::kNormal);
    control_->setDetails(QString());
    speed_->setTexts(tr("Speed —"), QStringLiteral("—"), Severity::kNormal);
  }

  const QString names[4] = {tr("Robot"), tr("Line camera"), tr("Light"), tr("Depth camera")};
  // The shortest names that still tell the devices apart (a light keeps its dot and its colour).
  const QString shortNames[4] = {tr("Robot"), tr("Line"), tr("Light"), tr("Depth")};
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
    QString tip = configured ? QStringLiteral("%1 (%2): %3")
                                   .arg(QString::fromStdString(status_->device(kind)->name()),
                                        QString::fromStdString(status_->device(kind)->driver()),
                                        connectionStateText(static_cast<int>(s.state)))
                             : tr("Not configured");
    if (!s.reason.empty() && configured) tip += QStringLiteral("\n") + QString::fromStdString(s.reason);
    if (!s.nextStep.empty())
      tip += QStringLiteral("\n") + tr("Next step: %1").arg(QString::fromStdString(s.nextStep));
    // A light in trouble may still shorten to its short name: the colour and the tooltip carry the state.
    lights_[k]->setTexts(QStringLiteral("%1 %2").arg(glyph, names[k]),
                         QStringLiteral("%1 %2").arg(glyph, shortNames[k]), sev, true,
                         sev == Severity::kNormal ? glyph : QString());
    lights_[k]->setDetails(tip);
  }
  recipe_->setTexts(status_->recipeName().isEmpty()
                        ? tr("Recipe: none")
                        : tr("Recipe: %1 v%2").arg(status_->recipeName(), status_->recipeVersion()),
                    QString(), Severity::kNormal);
  // A stop takes the space of the calm labels: they may shrink to a dot or a letter meanwhile.
  const bool stopShown = stop_->locked();
  for (HeaderLabel* label : {cellState_, control_, speed_, lights_[0], lights_[1], lights_[2], lights_[3]})
    label->setYielding(stopShown);
}

void CellHeader::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) refresh();
  QFrame::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
