// Finding and installing the application's and Qt's own translations.
#pragma once

#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Directories searched for specscan_<lang>.qm, in order: $SPECSCAN_TRANSLATIONS_DIR, the build tree's
/// translations dir (compile-time), <exe dir>/translations, <exe dir>/../share/specscan/translations.
/// Needs a QCoreApplication (for the executable's path). GUI thread.
QStringList translationSearchDirs();

/// Path of the .qm file for `locale` (e.g. "specscan_de.qm" for de_DE), or an empty string when none exists.
QString findAppTranslation(const QLocale& locale);

/// Installs the app's translation and Qt's qtbase_<lang> translation for `locale` into `app`.
/// The translators are children of `app`. Returns true when the app's own translation was found; a missing
/// translation (English, or an unknown language) is not an error: the UI stays in English. GUI thread.
bool installTranslations(QCoreApplication& app, const QLocale& locale);

/// Removes the translators installTranslations() added (used by tests that switch language). GUI thread.
void removeInstalledTranslations(QCoreApplication& app);

}  // namespace ui
}  // namespace specscan
