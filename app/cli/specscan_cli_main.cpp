// specscan-cli: the headless entry point. `specscan-cli <subcommand> [options]`.
#include <QCoreApplication>
#include <QStringList>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "app/cli/cli_bench.h"
#include "app/cli/cli_calibrate.h"
#include "app/cli/cli_common.h"
#include "app/cli/cli_detect.h"
#include "app/cli/cli_devices.h"
#include "app/cli/cli_export.h"
#include "app/cli/cli_info.h"
#include "app/cli/cli_localise.h"
#include "app/cli/cli_plan.h"
#include "app/cli/cli_resume.h"
#include "app/cli/cli_runs.h"
#include "app/cli/cli_scan.h"
#include "core/common/log.h"
#include "core/version.h"

namespace {

constexpr const char* kUsage =
    "Usage: specscan-cli <command> [options]\n"
    "\n"
    "Commands:\n"
    "  info MESH     size, topology and import report of a mesh or CAD file (or demo:NAME)\n"
    "  plan MESH     plan the scan: regions, passes, poses, tour; JSON / CSV / URScript export\n"
    "  detect IMG... defect detection on images or folders, scored against ground truth\n"
    "  localise      find the part's pose on the table from a depth cloud (or the simulated cell)\n"
    "  calibrate     hand-eye calibration of the depth camera from recorded robot poses and images\n"
    "  scan          run a complete inspection (simulated cell by default) and store its record\n"
    "  runs          list the inspection runs in a records database\n"
    "  resume ID     resume an interrupted inspection run from its first unfinished patch\n"
    "  export        defects and runs of a records database as CSV or JSON; statistics over a period\n"
    "  devices       list the cameras and serial ports found and probe a configured cell\n"
    "  bench SUITE   benchmarks printing JSON lines (planning, detection, sim, registration)\n"
    "\n"
    "Options:\n"
    "  -h, --help     this text; `specscan-cli <command> --help` for a command's options\n"
    "  -v, --version  version and build\n"
    "\n"
    "Exit codes: 0 success (pass), 1 inspection failed (defects found), 2 error (reason on stderr).\n";

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("specscan-cli");
  QCoreApplication::setOrganizationName("SpecScan");
  QCoreApplication::setApplicationVersion(specscan::core::versionString());

  // Warnings from the core go to stderr (every record from SPECSCAN_LOG_LEVEL on, when it is set); stdout
  // stays machine-readable.
  const bool echoAll = std::getenv("SPECSCAN_LOG_LEVEL") != nullptr;
  specscan::core::addLogSink([echoAll](const specscan::core::LogRecord& r) {
    if (r.level >= specscan::core::LogLevel::kWarning || echoAll)
      std::fprintf(stderr, "specscan-cli: %s: %s\n", specscan::core::logLevelName(r.level),
                   r.message.c_str());
  });

  QStringList args = QCoreApplication::arguments();
  args.removeFirst();
  if (args.isEmpty()) {
    std::fputs(kUsage, stderr);
    return specscan::app::kExitError;
  }
  const QString command = args.takeFirst();
  if (command == "-h" || command == "--help" || command == "help") {
    std::fputs(kUsage, stdout);
    return specscan::app::kExitOk;
  }
  if (command == "-v" || command == "--version") {
    std::printf("%s\n%s", specscan::core::buildDescription(), specscan::core::coreLibraryVersions());
    return specscan::app::kExitOk;
  }
  if (command == "info") return specscan::app::runInfo(args);
  if (command == "plan") return specscan::app::runPlan(args);
  if (command == "detect") return specscan::app::runDetect(args);
  if (command == "localise") return specscan::app::runLocalise(args);
  if (command == "calibrate") return specscan::app::runCalibrate(args);
  if (command == "scan") return specscan::app::runScan(args);
  if (command == "runs") return specscan::app::runRuns(args);
  if (command == "resume") return specscan::app::runResume(args);
  if (command == "devices") return specscan::app::runDevices(args);
  if (command == "export") return specscan::app::runExport(args);
  if (command == "bench") return specscan::app::runBench(args);
  return specscan::app::reportUsageError(
      QString("unknown command '%1' (see specscan-cli --help)").arg(command));
}
