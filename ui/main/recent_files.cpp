#include "ui/main/recent_files.h"

#include <QFileInfo>
#include <QSettings>

#include "ui/settings_keys.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
// Paths are compared in their absolute, clean form so "./a.stl" and "/home/x/a.stl" are one entry.
QString normalised(const QString& source) {
  if (source.startsWith(QLatin1String("demo:"))) return source;
  return QFileInfo(source).absoluteFilePath();
}
}  // namespace

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {
  const QStringList stored = QSettings().value(QLatin1String(settings_keys::kRecentFiles)).toStringList();
  for (const QString& s : stored) {
    if (!s.isEmpty() && !entries_.contains(s) && entries_.size() < kMaxEntries) entries_ << s;
  }
}

void RecentFiles::add(const QString& source) {
  const QString entry = normalised(source);
  entries_.removeAll(entry);
  entries_.prepend(entry);
  while (entries_.size() > kMaxEntries) entries_.removeLast();
  store();
}

void RecentFiles::remove(const QString& source) {
  if (entries_.removeAll(normalised(source)) > 0) store();
}

void RecentFiles::clear() {
  entries_.clear();
  store();
}

void RecentFiles::store() {
  QSettings().setValue(QLatin1String(settings_keys::kRecentFiles), entries_);
  emit changed();
}

}  // namespace ui
}  // namespace specscan
