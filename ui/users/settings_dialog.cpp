#include "ui/users/settings_dialog.h"

#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include "core/common/log.h"
#include "ui/main/app_translations.h"
#include "ui/settings_keys.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

bool applyLanguage(const QString& code) {
  QCoreApplication* app = QCoreApplication::instance();
  if (!app) return false;
  const QLocale locale = code.isEmpty() ? QLocale::system() : QLocale(code);
  removeInstalledTranslations(*app);
  QLocale::setDefault(locale);
  const bool installed = installTranslations(*app, locale);
  // Removing a translator already posted a LanguageChange; English after another language has no translator
  // to install, and the removal alone retranslates every widget back.
  core::logInfo("language: " + (code.isEmpty() ? std::string("system (") + locale.name().toStdString() + ")"
                                               : code.toStdString()));
  return installed;
}

SettingsDialog::SettingsDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("settingsDialog"));
  languageLabel_ = new QLabel(this);
  themeLabel_ = new QLabel(this);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  language_ = new QComboBox(this);
  language_->setObjectName(QStringLiteral("languageBox"));
  // Language names in their own language, so a user who cannot read the current one still finds theirs.
  language_->addItem(QString(), QString());
  language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
  language_->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
  language_->addItem(QStringLiteral("简体中文"), QStringLiteral("zh_CN"));
  theme_ = new QComboBox(this);
  theme_->setObjectName(QStringLiteral("themeBox"));
  theme_->addItem(QString(), themeName(Theme::kLight));
  theme_->addItem(QString(), themeName(Theme::kDark));
  languageLabel_->setBuddy(language_);
  themeLabel_->setBuddy(theme_);
  close_ = new QPushButton(this);
  close_->setDefault(true);

  auto* form = new QFormLayout;
  form->addRow(languageLabel_, language_);
  form->addRow(themeLabel_, theme_);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  buttons->addWidget(close_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(note_);
  layout->addStretch(1);
  layout->addLayout(buttons);
  setMinimumWidth(420);

  QSettings settings;
  const QString savedLanguage = settings.value(QString::fromLatin1(settings_keys::kLanguage)).toString();
  updating_ = true;
  const int languageIndex = language_->findData(savedLanguage);
  language_->setCurrentIndex(languageIndex >= 0 ? languageIndex : 0);
  theme_->setCurrentIndex(storedTheme() == Theme::kDark ? 1 : 0);
  updating_ = false;

  connect(language_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int) {
    if (updating_) return;
    const QString code = language();
    QSettings().setValue(QString::fromLatin1(settings_keys::kLanguage), code);
    applyLanguage(code);
  });
  connect(theme_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int) {
    if (updating_) return;
    storeTheme(theme());
    applyTheme(theme());
  });
  connect(close_, &QPushButton::clicked, this, &QDialog::accept);
  retranslateUi();
}

void SettingsDialog::setLanguage(const QString& code) {
  const int index = language_->findData(code);
  if (index < 0 || index == language_->currentIndex()) {
    if (index >= 0) applyLanguage(code);
    return;
  }
  language_->setCurrentIndex(index);
}

QString SettingsDialog::language() const {
  return language_->currentData().toString();
}

void SettingsDialog::setTheme(Theme theme) {
  theme_->setCurrentIndex(theme == Theme::kDark ? 1 : 0);
}

Theme SettingsDialog::theme() const {
  return parseTheme(theme_->currentData().toString());
}

void SettingsDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDialog::changeEvent(event);
}

void SettingsDialog::retranslateUi() {
  setWindowTitle(tr("Settings"));
  languageLabel_->setText(tr("&Language:"));
  themeLabel_->setText(tr("&Theme:"));
  language_->setItemText(0, tr("System (%1)").arg(QLocale::languageToString(QLocale::system().language())));
  language_->setToolTip(tr("The language of menus, panels and messages; applies at once"));
  theme_->setItemText(0, tr("Light"));
  theme_->setItemText(1, tr("Dark"));
  theme_->setToolTip(tr("Dark suits a dim cell. Both themes keep colour for abnormal states only."));
  note_->setText(
      tr("Both settings apply at once and are kept for the next start. The --lang option overrides "
         "the language for one run."));
  close_->setText(tr("Close"));
}

}  // namespace ui
}  // namespace specscan
