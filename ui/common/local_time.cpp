#include "ui/common/local_time.h"

#include <QLocale>

namespace specscan {
namespace ui {

QDateTime localFromUtcIso(const std::string& utcIso) {
  QDateTime t = QDateTime::fromString(QString::fromStdString(utcIso), Qt::ISODateWithMs);
  if (!t.isValid()) return {};
  if (t.timeSpec() == Qt::LocalTime) t.setTimeSpec(Qt::UTC);  // no zone in the text: stored times are UTC
  return t.toLocalTime();
}

QString localTimeText(const std::string& utcIso) {
  if (utcIso.empty()) return {};
  const QDateTime t = localFromUtcIso(utcIso);
  return t.isValid() ? QLocale().toString(t, QLocale::ShortFormat) : QString::fromStdString(utcIso);
}

}  // namespace ui
}  // namespace specscan
