// specscan: the GUI. Composition root: command line, translations, logging to stderr, the main window.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <numeric>
#include <vector>

#include "app/gui/sim_cell.h"
#include "core/cell/cell_description.h"
#include "ui/plan/plan_dock.h"
#include "ui/plan/plan_job.h"

#include "core/common/log.h"
#include "core/records/record_store.h"
#include "core/version.h"
#include "ui/main/app_translations.h"
#include "ui/main/main_window.h"
#include "ui/settings_keys.h"
#include "ui/users/theme.h"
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

/// --bench-render: demo:mirror, a default plan (time from Plan to shown), a plan of `samples` points, then
/// `frames` orbit frames as during a mouse drag (level of detail) and a shorter orbit at full detail (the
/// still frame after an interaction); one JSON line on stdout; quits the application. The worker's share
/// of each plan (planning + preparing the view) is reported next to click-to-shown, so the rest is the GUI
/// thread's (showing the plan, the first render, the dock's tables).
void runRenderBenchmark(specscan::ui::MainWindow& window, int frames, int samples) {
  using specscan::ui::PlanParam;
  struct State {
    int phase = 0;
    QElapsedTimer clock;
    double defaultPlanS = 0;
    double defaultWorkerS = 0;
    size_t defaultPatches = 0;
  };
  auto state = std::make_shared<State>();
  QObject::connect(&window, &specscan::ui::MainWindow::partLoaded, &window, [&window, state] {
    window.setStage(specscan::ui::Stage::kPlan);
    state->phase = 1;
    state->clock.start();
    window.startPlan();
  });
  auto fail = [](const QString& message) {
    std::printf("{\"benchmark\":\"render\",\"error\":\"%s\"}\n", message.toUtf8().constData());
    std::fflush(stdout);
    QCoreApplication::exit(2);
  };
  QObject::connect(&window, &specscan::ui::MainWindow::loadFailed, &window, fail);
  QObject::connect(&window, &specscan::ui::MainWindow::planFailed, &window, fail);
  QObject::connect(
      &window, &specscan::ui::MainWindow::planFinished, &window, [&window, state, frames, samples] {
        if (state->phase == 1) {
          state->defaultPlanS = static_cast<double>(state->clock.nsecsElapsed()) / 1e9;
          state->defaultPatches = window.currentPlan()->plan.stats.patches;
          state->defaultWorkerS = window.currentPlan()->wallS;
          state->phase = 2;
          window.planDock()->setValue(PlanParam::kSamples, samples);
          state->clock.start();
          window.startPlan();
          return;
        }
        const double bigPlanS = static_cast<double>(state->clock.nsecsElapsed()) / 1e9;
        // Let the window show the plan once before measuring.
        QTimer::singleShot(200, &window, [&window, state, frames, bigPlanS] {
          auto summarise = [](std::vector<double> ms, double& mean, double& p95) {
            mean = ms.empty() ? 0.0 : std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
            std::sort(ms.begin(), ms.end());
            p95 = ms.empty() ? 0.0 : ms[std::min(ms.size() - 1, static_cast<size_t>(0.95 * ms.size()))];
          };
          specscan::ui::PartView::OrbitStats drag;
          const std::vector<double> ms = window.partView()->benchmarkOrbit(frames, true, &drag);
          double mean = 0, p95 = 0, cpuMean = 0, cpuP95 = 0;
          summarise(ms, mean, p95);
          summarise(drag.cpuMs, cpuMean, cpuP95);
          // The full-detail frame is what the user sees once the view stops; fewer frames, as it is slow.
          specscan::ui::PartView::OrbitStats stillStats;
          const std::vector<double> still =
              window.partView()->benchmarkOrbit(std::max(4, frames / 10), false, &stillStats);
          double stillMean = 0, stillP95 = 0, stillCpuMean = 0, stillCpuP95 = 0;
          summarise(still, stillMean, stillP95);
          summarise(stillStats.cpuMs, stillCpuMean, stillCpuP95);
          const double bigWorkerS = window.currentPlan()->wallS;
          const auto& s = window.currentPlan()->plan.stats;
          const QSize size = window.partView()->size() * window.devicePixelRatioF();
          std::printf(
              "{\"benchmark\":\"render\",\"part\":\"demo:mirror\",\"frames\":%zu,\"frame_ms_mean\":%.2f,"
              "\"frame_ms_p95\":%.2f,\"frame_cpu_ms_mean\":%.2f,\"viewport\":[%d,%d],\"drag_viewport\":[%d,%"
              "d],\"cloud_points\":%zu,\"patches\":%zu,\"regions\":%"
              "zu,"
              "\"default_plan_patches\":%zu,\"default_plan_click_to_shown_s\":%.3f,"
              "\"default_plan_worker_s\":%.3f,\"big_plan_samples\":%zu,"
              "\"big_plan_click_to_shown_s\":%.3f,\"big_plan_worker_s\":%.3f,\"still_frames\":%zu,"
              "\"still_frame_ms_mean\":%.2f,\"still_frame_ms_p95\":%.2f,\"still_frame_cpu_ms_mean\":%.2f}\n",
              ms.size(), mean, p95, cpuMean, size.width(), size.height(), drag.renderedSize.width(),
              drag.renderedSize.height(), s.exterior, s.patches, s.regions, state->defaultPatches,
              state->defaultPlanS, state->defaultWorkerS, s.sampled, bigPlanS, bigWorkerS, still.size(),
              stillMean, stillP95, stillCpuMean);
          std::fflush(stdout);
          QCoreApplication::exit(0);
        });
      });
  QTimer::singleShot(0, &window, [&window] { window.openSource(QStringLiteral("demo:mirror")); });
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
  specscan::ui::applyTheme(specscan::ui::storedTheme());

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
  const QCommandLineOption benchOption(
      QStringLiteral("bench-render"),
      QCoreApplication::translate(
          "main",
          "Render benchmark: open demo:mirror, plan it, orbit the camera for the given "
          "number of frames and print one JSON line."),
      QCoreApplication::translate("main", "frames"), QStringLiteral("120"));
  const QCommandLineOption benchSamplesOption(
      QStringLiteral("bench-samples"),
      QCoreApplication::translate("main", "Sample count of the benchmark's large plan (default 1000000)."),
      QCoreApplication::translate("main", "count"), QStringLiteral("1000000"));
  const QCommandLineOption simPartOption(
      QStringLiteral("sim-part"),
      QCoreApplication::translate("main", "Part on the simulated cell's table (default demo:mirror)."),
      QCoreApplication::translate("main", "mesh"), QStringLiteral("demo:mirror"));
  parser.addOption(langOption);
  parser.addOption(cellOption);
  parser.addOption(benchOption);
  parser.addOption(benchSamplesOption);
  parser.addOption(simPartOption);
  const QCommandLineOption recordsOption(
      QStringLiteral("records"),
      QCoreApplication::translate("main", "Records database (runs, reviews, accounts); default %1.")
          .arg(QString::fromStdString(specscan::core::defaultRecordsPath())),
      QCoreApplication::translate("main", "file"));
  parser.addOption(recordsOption);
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
    // The composition root: the devices the cell file configures (the simulated cell when it names none),
    // handed to the UI as device interfaces.
    auto devices =
        specscan::app::createCell(window.cellDescription(), parser.value(simPartOption).toStdString());
    if (devices) {
      window.setDevices(*devices);
    } else {
      specscan::core::logError("cell devices not available: " + devices.error().toString());
    }
    const QString records = parser.isSet(recordsOption)
                                ? parser.value(recordsOption)
                                : QString::fromStdString(specscan::core::defaultRecordsPath());
    if (const auto opened = window.setRecordsDatabase(records); !opened) {
      specscan::core::logError("records database not available: " + opened.error().toString());
    }
    window.show();
    // First start: create the admin; later: who is at the cell. Not for the benchmark or without dialogs.
    if (!parser.isSet(benchOption) && window.modalDialogsEnabled())
      QTimer::singleShot(0, &window, [&window] { window.startLoginFlow(); });
    if (parser.isSet(benchOption)) {
      bool ok = false;
      const int frames = parser.value(benchOption).toInt(&ok);
      const int samples = parser.value(benchSamplesOption).toInt();
      if (!ok || frames <= 0 || samples < 0) {
        writeStderr(QCoreApplication::translate("main", "--bench-render needs a positive number of frames."));
        return kExitUsage;
      }
      runRenderBenchmark(window, frames, samples);
    }
    if (!positional.isEmpty() && !parser.isSet(benchOption)) {
      const QString source = positional.first();
      // Open once the event loop runs, so the window is on screen before the worker starts.
      QTimer::singleShot(0, &window, [&window, source] { window.openSource(source); });
    }
    rc = QApplication::exec();
  }
  specscan::core::removeLogSink(stderrSink);
  return rc;
}
