#include "ui/main/app_translations.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QTranslator>

#include "core/common/log.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
// Marks the translators we own so removeInstalledTranslations() finds exactly those.
constexpr char kTranslatorObjectName[] = "specscanTranslator";
}  // namespace

QStringList translationSearchDirs() {
  QStringList dirs;
  const QString fromEnv = qEnvironmentVariable("SPECSCAN_TRANSLATIONS_DIR");
  if (!fromEnv.isEmpty()) dirs << fromEnv;
  const QString exeDir = QCoreApplication::applicationDirPath();
  // An installed binary must not pick up a stale build tree, so the installed location comes first when the
  // executable sits in a bin/ directory next to share/.
  const QString installed =
      QDir::cleanPath(exeDir + QStringLiteral("/../") + QStringLiteral(SPECSCAN_INSTALL_TRANSLATIONS_SUBDIR));
  if (QFileInfo(installed).isDir()) dirs << installed;
  dirs << exeDir + QStringLiteral("/translations");
  dirs << QStringLiteral(SPECSCAN_BUILD_TRANSLATIONS_DIR);
  dirs.removeDuplicates();
  return dirs;
}

QString findAppTranslation(const QLocale& locale) {
  for (const QString& dir : translationSearchDirs()) {
    // QTranslator::load(locale, ...) tries de_DE, de, ... in the order the user prefers.
    QTranslator probe;
    if (probe.load(locale, QStringLiteral("specscan"), QStringLiteral("_"), dir, QStringLiteral(".qm"))) {
      return probe.filePath();
    }
  }
  return {};
}

bool installTranslations(QCoreApplication& app, const QLocale& locale) {
  auto* qtTranslator = new QTranslator(&app);
  qtTranslator->setObjectName(QString::fromLatin1(kTranslatorObjectName));
  if (qtTranslator->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                         QLibraryInfo::location(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qtTranslator);
  } else {
    delete qtTranslator;
  }

  const QString path = findAppTranslation(locale);
  if (path.isEmpty()) {
    if (locale.language() != QLocale::English && locale.language() != QLocale::C) {
      core::logInfo("no SpecScan translation for " + locale.name().toStdString() + "; using English");
    }
    return false;
  }
  auto* appTranslator = new QTranslator(&app);
  appTranslator->setObjectName(QString::fromLatin1(kTranslatorObjectName));
  if (!appTranslator->load(path)) {
    core::logWarning("cannot load translation " + path.toStdString());
    delete appTranslator;
    return false;
  }
  QCoreApplication::installTranslator(appTranslator);
  core::logInfo("translation: " + QDir::toNativeSeparators(path).toStdString());
  return true;
}

void removeInstalledTranslations(QCoreApplication& app) {
  const auto translators =
      app.findChildren<QTranslator*>(QString::fromLatin1(kTranslatorObjectName), Qt::FindDirectChildrenOnly);
  for (QTranslator* t : translators) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}

}  // namespace ui
}  // namespace specscan
