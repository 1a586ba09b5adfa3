// specscan: the GUI. Composition root: command line, translations, logging to stderr, the main window.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>

#include "core/common/log.h"
#include "core/version.h"
#include "ui/main/app_translations.h"
#include "ui/main/main_window.h"
#include "ui/settings_keys.h"
#include "ui/views/part_view.h"

namespace {

// Exit codes: 0 ok, 1 bad command line, 2 a file named on the command line is unusable.
constexpr int kExitUsage = 1;
constexpr int kExitBadFile = 2;

/// The UI language: --lang, else the saved preference, else the system locale. Needs QCoreApplication.
QLocale chooseLocale(int argc, char** argv) {
  // The parser (and its translated help) needs the translators first, so --lang is looked up by hand here.
  for (int i = 1; i < argc; ++i) {
    const QString arg = QString::fromLocal8Bit(argv[i]);
    if (arg == QLatin1String("--lang") && i + 1 < argc) return QLocale(QString::fromLocal8Bit(argv[i + 1]));
    if (arg.startsWith(QLatin1String("--lang="))) return QLocale(arg.mid(7));
  }
  const QString saved = QSettings().value(QLatin1String(specscan::ui::settings_keys::kLanguage)).toString();
  if (!saved.isEmpty()) return QLocale(saved);
  return QLocale::system();
}

void writeStderr(const QString& text) {
  std::fputs(text.toLocal8Bit().constData(), stderr);
  std::fputc('\n', stderr);
}

}  // namespace

int main(int argc, char** argv) {
  // Must precede QApplication: crisp on 4K/150 % screens, and the OpenGL format VTK needs.
  QCoreApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QCoreApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QSurfaceFormat::setDefaultFormat(specscan::ui::PartView::defaultSurfaceFormat());

  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("SpecScan"));
  QApplication::setApplicationName(QStringLiteral("SpecScan"));
  QApplication::setApplicationVersion(QString::fromLatin1(specscan::core::versionString()));
  QApplication::setDesktopFileName(QStringLiteral("specscan"));

  // Warnings and errors also go to stderr (a registered sink replaces the core's stderr fallback).
  const int stderrSink = specscan::core::addLogSink([](const specscan::core::LogRecord& record) {
    if (record.level >= specscan::core::LogLevel::kWarning) {
      std::fprintf(stderr, "specscan: %s: %s\n", specscan::core::logLevelName(record.level),
                   record.message.c_str());
    }
  });

  const QLocale locale = chooseLocale(argc, argv);
  QLocale::setDefault(locale);
  specscan::ui::installTranslations(app, locale);

  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
      "main", "SpecScan: robotic line-scan inspection of glossy free-form parts."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
      QStringLiteral("mesh"),
      QCoreApplication::translate("main",
                                  "Mesh or CAD file to open, or a demo part (demo:mirror, demo:mouse, "
                                  "demo:bottle, demo:ycb-bottle)."),
      QCoreApplication::translate("main", "[mesh]"));
  const QCommandLineOption langOption(
      QStringLiteral("lang"),
      QCoreApplication::translate("main", "User interface language, e.g. de or zh_CN."),
      QCoreApplication::translate("main", "language"));
  const QCommandLineOption cellOption(
      QStringLiteral("cell"),
      QCoreApplication::translate("main",
                                  "Cell description file (robot, camera, light) for the cell to use."),
      QCoreApplication::translate("main", "file"));
  parser.addOption(langOption);
  parser.addOption(cellOption);
  if (!parser.parse(QCoreApplication::arguments())) {
    writeStderr(parser.errorText());
    writeStderr(parser.helpText());
    return kExitUsage;
  }
  if (parser.isSet(QStringLiteral("help"))) parser.showHelp(0);
  if (parser.isSet(QStringLiteral("version"))) {
    std::printf("%s\n", specscan::core::buildDescription());
    return 0;
  }
  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1) {
    writeStderr(QCoreApplication::translate("main", "Only one mesh can be opened at a time."));
    return kExitUsage;
  }

  QString cellFile;
  if (parser.isSet(cellOption)) {
    cellFile = parser.value(cellOption);
    const QFileInfo info(cellFile);
    if (!info.exists() || !info.isFile() || !info.isReadable()) {
      const QString message = !info.exists()
                                  ? QCoreApplication::translate("main", "The cell file %1 does not exist.")
                                        .arg(QDir::toNativeSeparators(cellFile))
                                  : QCoreApplication::translate("main", "The cell file %1 cannot be read.")
                                        .arg(QDir::toNativeSeparators(cellFile));
      writeStderr(message);
      specscan::core::removeLogSink(stderrSink);
      if (qEnvironmentVariable("SPECSCAN_NO_MODAL_DIALOGS") != QLatin1String("1")) {
        QMessageBox::critical(nullptr, QCoreApplication::translate("main", "SpecScan"), message);
      }
      return kExitBadFile;
    }
    cellFile = info.absoluteFilePath();  // MainWindow::setCellFile logs it, into the log dock
  }

  int rc = 0;
  {
    specscan::ui::MainWindow window;
    window.setCellFile(cellFile);
    window.show();
    if (!positional.isEmpty()) {
      const QString source = positional.first();
      // Open once the event loop runs, so the window is on screen before the worker starts.
      QTimer::singleShot(0, &window, [&window, source] { window.openSource(source); });
    }
    rc = QApplication::exec();
  }
  specscan::core::removeLogSink(stderrSink);
  return rc;
}
