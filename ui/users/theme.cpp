#include "ui/users/theme.h"

#include <QApplication>
#include <QSettings>
#include <QStyle>
#include <QStyleFactory>

#include "ui/users/user_settings_keys.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

QString themeName(Theme theme) {
  return theme == Theme::kDark ? QStringLiteral("dark") : QStringLiteral("light");
}

Theme parseTheme(const QString& name) {
  return name.compare(QLatin1String("dark"), Qt::CaseInsensitive) == 0 ? Theme::kDark : Theme::kLight;
}

QPalette themePalette(Theme theme) {
  QPalette p;
  const bool dark = theme == Theme::kDark;
  const QColor window = dark ? QColor(0x2b, 0x2b, 0x2b) : QColor(0xef, 0xef, 0xef);
  const QColor base = dark ? QColor(0x1f, 0x1f, 0x1f) : QColor(0xff, 0xff, 0xff);
  const QColor alternate = dark ? QColor(0x26, 0x26, 0x26) : QColor(0xf5, 0xf5, 0xf5);
  const QColor text = dark ? QColor(0xe0, 0xe0, 0xe0) : QColor(0x1e, 0x1e, 0x1e);
  const QColor button = dark ? QColor(0x35, 0x35, 0x35) : QColor(0xe6, 0xe6, 0xe6);
  const QColor disabled = dark ? QColor(0x80, 0x80, 0x80) : QColor(0x9a, 0x9a, 0x9a);
  // Selection: a grey-blue of low saturation, so it never reads as a state colour.
  const QColor highlight = dark ? QColor(0x4a, 0x55, 0x63) : QColor(0x8a, 0x98, 0xa8);
  const QColor link = dark ? QColor(0xa8, 0xb8, 0xc8) : QColor(0x40, 0x4c, 0x5a);

  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, alternate);
  p.setColor(QPalette::ToolTipBase, dark ? QColor(0x3a, 0x3a, 0x3a) : QColor(0xfa, 0xfa, 0xfa));
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, disabled);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, button);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, dark ? QColor(0xff, 0xff, 0xff) : QColor(0x00, 0x00, 0x00));
  p.setColor(QPalette::Highlight, highlight);
  p.setColor(QPalette::HighlightedText, QColor(0xff, 0xff, 0xff));
  p.setColor(QPalette::Link, link);
  p.setColor(QPalette::LinkVisited, link);
  p.setColor(QPalette::Light, dark ? QColor(0x45, 0x45, 0x45) : QColor(0xff, 0xff, 0xff));
  p.setColor(QPalette::Midlight, dark ? QColor(0x3a, 0x3a, 0x3a) : QColor(0xf0, 0xf0, 0xf0));
  p.setColor(QPalette::Mid, dark ? QColor(0x25, 0x25, 0x25) : QColor(0xb8, 0xb8, 0xb8));
  p.setColor(QPalette::Dark, dark ? QColor(0x18, 0x18, 0x18) : QColor(0x9f, 0x9f, 0x9f));
  p.setColor(QPalette::Shadow, QColor(0x00, 0x00, 0x00));
  for (const auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText}) {
    p.setColor(QPalette::Disabled, role, disabled);
  }
  p.setColor(QPalette::Disabled, QPalette::Highlight,
             dark ? QColor(0x40, 0x40, 0x40) : QColor(0xc8, 0xc8, 0xc8));
  return p;
}

void applyTheme(Theme theme) {
  if (QStyle* fusion = QStyleFactory::create(QStringLiteral("Fusion"))) QApplication::setStyle(fusion);
  QApplication::setPalette(themePalette(theme));
}

Theme storedTheme() {
  return parseTheme(QSettings().value(QString::fromLatin1(user_settings_keys::kTheme)).toString());
}

void storeTheme(Theme theme) {
  QSettings().setValue(QString::fromLatin1(user_settings_keys::kTheme), themeName(theme));
}

}  // namespace ui
}  // namespace specscan
