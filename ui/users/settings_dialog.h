// Tools > Settings: the UI language and the theme, applied at once and kept in QSettings.
#pragma once

#include <QDialog>
#include <QString>

#include "ui/users/theme.h"

class QComboBox;
class QLabel;
class QPushButton;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Switches the running application's language: removes the translators installTranslations() added, sets
/// the default QLocale and installs the translations of `code` ("" = the system locale, "en", "de",
/// "zh_CN"). Every widget then gets QEvent::LanguageChange and retranslates itself. Returns true when a
/// SpecScan translation was installed (false for English, which needs none). GUI thread.
bool applyLanguage(const QString& code);

/// Language (System, English, Deutsch, 简体中文) and theme (light, dark). A choice applies immediately
/// (applyLanguage(), applyTheme()) and is stored (settings_keys::kLanguage, user_settings_keys::kTheme), so
/// the next start uses it too (a --lang option still wins for one run). GUI thread.
class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit SettingsDialog(QWidget* parent = nullptr);

  /// Selects and applies a language code ("" = system).
  void setLanguage(const QString& code);
  QString language() const;
  void setTheme(Theme theme);
  Theme theme() const;

  QComboBox* languageBox() const { return language_; }
  QComboBox* themeBox() const { return theme_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

  QLabel* languageLabel_ = nullptr;
  QLabel* themeLabel_ = nullptr;
  QLabel* note_ = nullptr;
  QComboBox* language_ = nullptr;
  QComboBox* theme_ = nullptr;
  QPushButton* close_ = nullptr;
  bool updating_ = false;
};

}  // namespace ui
}  // namespace specscan
