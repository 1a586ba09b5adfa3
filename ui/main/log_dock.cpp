#include "ui/main/log_dock.h"

#include <QEvent>
#include <QPlainTextEdit>

#include "core/common/log.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
constexpr int kMaxLogLines = 5000;
}  // namespace

LogDock::LogDock(QWidget* parent) : QDockWidget(parent) {
  setObjectName(QStringLiteral("logDock"));
  view_ = new QPlainTextEdit(this);
  view_->setObjectName(QStringLiteral("logView"));
  view_->setReadOnly(true);
  view_->setMaximumBlockCount(kMaxLogLines);
  view_->setLineWrapMode(QPlainTextEdit::NoWrap);
  QFont mono(QStringLiteral("monospace"));
  mono.setStyleHint(QFont::TypeWriter);
  view_->setFont(mono);
  setWidget(view_);
  retranslate();

  connect(this, &LogDock::recordArrived, this, &LogDock::appendRecord, Qt::QueuedConnection);
  // The sink is called under the core's log lock on any thread: convert and emit, nothing else.
  sinkId_ = core::addLogSink([this](const core::LogRecord& record) {
    const auto ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(record.time.time_since_epoch()).count();
    emit recordArrived(static_cast<int>(record.level), QString::fromStdString(record.message),
                       QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(ms)));
  });
}

LogDock::~LogDock() {
  core::removeLogSink(sinkId_);
}

QString LogDock::plainText() const {
  return view_->toPlainText();
}

void LogDock::appendRecord(int level, const QString& message, const QDateTime& time) {
  const auto logLevel = static_cast<core::LogLevel>(level);
  QString colour = QStringLiteral("#2b2f33");
  if (logLevel == core::LogLevel::kWarning) colour = QStringLiteral("#a86400");
  if (logLevel == core::LogLevel::kError) colour = QStringLiteral("#c0262d");
  if (logLevel == core::LogLevel::kDebug) colour = QStringLiteral("#7a8087");
  const QString line = QStringLiteral(
                           "<span style=\"color:#7a8087\">%1</span> "
                           "<span style=\"color:%2\">%3&nbsp;%4</span>")
                           .arg(time.toString(QStringLiteral("HH:mm:ss.zzz")), colour,
                                QString::fromLatin1(core::logLevelName(logLevel))
                                    .toUpper()
                                    .leftJustified(7, QLatin1Char(' '))
                                    .replace(QLatin1Char(' '), QStringLiteral("&nbsp;")),
                                message.toHtmlEscaped());
  view_->appendHtml(line);
}

void LogDock::retranslate() {
  setWindowTitle(tr("Log"));
}

void LogDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDockWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
