// The "Open Recent" list, persisted in QSettings.
#pragma once

#include <QObject>
#include <QStringList>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Most-recent-first list of sources (file paths, demo:names), at most kMaxEntries, stored under
/// settings_keys::kRecentFiles. Every change is written to QSettings at once. GUI thread only.
class RecentFiles : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaxEntries = 10;

  explicit RecentFiles(QObject* parent = nullptr);

  QStringList entries() const { return entries_; }
  /// Moves `source` to the front (adding it if new) and drops the oldest beyond kMaxEntries.
  void add(const QString& source);
  void remove(const QString& source);
  void clear();

 signals:
  void changed();

 private:
  void store();
  QStringList entries_;
};

}  // namespace ui
}  // namespace specscan
