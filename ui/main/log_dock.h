// Dock that shows the core's log records, from any thread.
#pragma once

#include <QDateTime>
#include <QDockWidget>

class QPlainTextEdit;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// objectName "logDock". Registers a core log sink on construction and removes it on destruction.
/// The sink runs on whatever thread logs; it only forwards the record through a queued signal, so the text is
/// appended on the GUI thread. Warnings are shown in amber, errors in red.
class LogDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit LogDock(QWidget* parent = nullptr);
  ~LogDock() override;

  /// Plain text of everything shown (for tests and "copy all").
  QString plainText() const;

 signals:
  /// Emitted from the logging thread; connected queued to appendRecord(). level: core::LogLevel as int.
  void recordArrived(int level, const QString& message, const QDateTime& time);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void appendRecord(int level, const QString& message, const QDateTime& time);
  void retranslate();

  QPlainTextEdit* view_ = nullptr;
  int sinkId_ = -1;
};

}  // namespace ui
}  // namespace specscan
